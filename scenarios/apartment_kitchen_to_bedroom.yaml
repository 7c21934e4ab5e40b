# From the kitchen counter to the bedside, through two doorways.
scene: ../assets/scenes/apartment.xml
start: [10.8, 1.4, 1.5708]
goal: [1.4, 6.3]
controller: {lookahead_dist: 0.4, desired_linear_vel: 0.5, goal_tolerance: 0.15}
limits: {time: 120}
expect: reached
