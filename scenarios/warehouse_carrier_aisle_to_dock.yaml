# The box-shaped carrier (assets/robots/carrier.xml, its parts named below) from the west
# end of the first aisle, out past the columns and pallets to the dock: the route of
# warehouse_aisle_to_dock.yaml for a robot with nearly twice the diffbot's footprint.
scene: ../assets/scenes/warehouse.xml
robot: {file: ../assets/robots/carrier.xml, base: carrier, left_wheel: wheel_l, right_wheel: wheel_r,
        left_actuator: drive_l, right_actuator: drive_r}
start: [1.0, 3.65, 0.0]
goal: [17.2, 9.2]
controller: {lookahead_dist: 0.6, desired_linear_vel: 0.7, goal_tolerance: 0.2}
limits: {time: 150}
expect: reached
