"""The robot: which bodies, joints and actuators of an MJCF file make a differential-drive
robot (:mod:`~robot_nav.robot.spec`), binding it in a compiled model
(:mod:`~robot_nav.robot.model`), and the one object that reads its geometry, pose and
velocity and drives its wheels (:mod:`~robot_nav.robot.parts`); its outline on the floor,
with Nav2's footprint semantics (:mod:`~robot_nav.robot.footprint`)."""
