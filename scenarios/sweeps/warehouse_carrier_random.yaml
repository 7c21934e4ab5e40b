# 200 random start/goal tasks in the warehouse for the box-shaped carrier (0.56 m x 0.44 m,
# footprint radius 0.36 m, nearly twice the diffbot's) at the default speed (0.5 m/s),
# with five unmapped boxes it must see and plan around (robot-nav sweep). The task recipe
# is that of warehouse_clutter.yaml, drawn on the carrier's own inflated map (with the
# boxes on it), so every task is solvable for this robot. Start and goal at least 0.46 m
# from every mapped obstacle: the carrier's footprint radius (0.36 m) plus grid.margin, the
# clearance its tasks had when it planned as a disc (its map is now inflated by its
# footprint's inscribed radius, 0.22 m, plus the margin), so the box fits at any start
# heading and the tasks are those it always had.
name: warehouse_carrier_random
scene: ../../assets/scenes/warehouse.xml
robot: {file: ../../assets/robots/carrier.xml, base: carrier, left_wheel: wheel_l, right_wheel: wheel_r,
        left_actuator: drive_l, right_actuator: drive_r}
tasks: {count: 200, seed: 1, min_distance: 3.0, clearance: 0.46}
unmapped: {count: 5, size: [0.3, 0.6], seed: 3}
limits: {time: 120}
expect: {min_success: 0.98, max_collisions: 0}
