# The box-shaped carrier from the loading area into the back aisle between racks 3 and 4,
# with five boxes left off its map (sides 0.3-0.6 m, seed 3): it must see them with the
# scanner in its front face and plan around them (the route of warehouse_dock_to_back_aisle.yaml).
scene: ../assets/scenes/warehouse.xml
robot: {file: ../assets/robots/carrier.xml, base: carrier, left_wheel: wheel_l, right_wheel: wheel_r,
        left_actuator: drive_l, right_actuator: drive_r}
start: [17.0, 12.6, 3.1416]
goal: [2.0, 10.25]
unmapped: {count: 5, size: [0.3, 0.6], seed: 3}
controller: {lookahead_dist: 0.6, desired_linear_vel: 0.7, goal_tolerance: 0.2}
limits: {time: 150}
expect: reached
