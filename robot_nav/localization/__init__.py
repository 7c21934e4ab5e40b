"""Localisation: what the robot believes its pose is. ``ground_truth`` (the default) is
the simulator's pose; ``odometry`` dead-reckons from the wheel joints' encoder readings
(:mod:`robot_nav.localization.odometry`), so slip, skid and encoder faults show up as
drift. The navigator, costmap, controller and recoveries see the estimate; the monitors
and the metrics judge the true pose (:mod:`robot_nav.localization.errors` compares them).
"""
