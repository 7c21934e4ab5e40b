# 200 random start/goal tasks in the office, at the default speed (0.5 m/s): the
# measure of the reference stack (robot-nav sweep). Tasks: start and goal at least 0.3 m
# from every mapped obstacle and 3 m apart, in one region inside the building.
name: office_random
scene: ../../assets/scenes/office.xml
tasks: {count: 200, seed: 1, min_distance: 3.0, clearance: 0.3}
limits: {time: 120}
expect: {min_success: 0.995, max_collisions: 0}
