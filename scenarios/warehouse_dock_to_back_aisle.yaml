# From the loading area into the back aisle between racks 3 and 4.
scene: ../assets/scenes/warehouse.xml
start: [17.0, 12.6, 3.1416]
goal: [2.0, 10.25]
controller: {lookahead_dist: 0.6, desired_linear_vel: 0.7, goal_tolerance: 0.2}
limits: {time: 150}
expect: reached
