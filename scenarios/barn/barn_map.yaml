# BARN (Perille et al. 2020; the ICRA BARN Challenge's 300 worlds, bundled from
# https://github.com/Daffan/the-barn-challenge, MIT licence) with BARN's rules, the
# cylinders on the map: the planner knows every obstacle from the start. The bundled
# Jackal-like robot with BARN's Hokuyo UST-10 (270 degrees, 720 rays at 20 Hz, 0.06-10 m),
# BARN's start (-2.25, 3, yaw 1.57) and goal 10 m ahead, success within 1 m in 100 s, a
# collision fails the run. robot-nav sweep prints BARN's report (success, collision,
# timeout, mean time, mean BARN score) after robot_nav's.
# The Jackal plans on its box footprint's inscribed inflation (0.215 m plus grid.margin),
# its paths checked for the box at their heading (every world is passable by the 0.43 m
# wide robot).
name: barn_map
worlds: {barn: {mapped: true}}
tasks: {count: 1}
robot: builtin:robots/jackal.xml
sensors: {lidar: {rays: 720, fov: 4.71238898, range_min: 0.06, range_max: 10.0, rate: 20}}
controller: {desired_linear_vel: 0.5, goal_tolerance: 1.0}
limits: {time: 100}
stop_on_collision: true
# BARN's score (every row's barn_score and BARN's report): the optimal time is BARN's path
# of the world over 2 m/s, the actual time clipped to [2, 8] x optimal. Named here, it also
# goes into the result of a task exported with --export-task and run with robot-nav run
# (there against the shortest path on the inflated grid: the scenario knows no BARN world).
barn_score: {reference_speed: 2.0, min_factor: 2.0, max_factor: 8.0}
