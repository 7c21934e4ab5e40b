# From the west end of the first aisle, out past the columns and pallets to the dock.
scene: ../assets/scenes/warehouse.xml
start: [1.0, 3.65, 0.0]
goal: [17.2, 9.2]
grid: {resolution: 0.05, margin: 0.1}
controller: {lookahead_dist: 0.6, desired_linear_vel: 0.7, goal_tolerance: 0.2}
limits: {time: 150}
expect: reached
