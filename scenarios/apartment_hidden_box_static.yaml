# The hidden-box scenario with the global planner alone (the paper's setting): one plan on
# the map, no sensing. The robot drives into the box and the run logs the collision.
scene: ../assets/scenes/apartment_hidden_box.xml
start: [5.3, 3.6, -0.6]
goal: [8.0, 1.6]
controller: {lookahead_dist: 0.4, desired_linear_vel: 0.4, goal_tolerance: 0.15}
navigation: {mode: static}
limits: {time: 60}
expect: collision
