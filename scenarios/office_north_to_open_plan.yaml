# From beside the desk in the north-west office, past the sofa and a corridor column, into
# the open-plan area between the desk rows; plain A* (octile) and a velocity-scaled lookahead.
scene: ../assets/scenes/office.xml
start: [1.2, 8.8, -1.5708]
goal: [10.0, 1.8]
planner: {method: astar, heuristic: octile}
controller: {use_velocity_scaled_lookahead_dist: true, lookahead_time: 1.2, min_lookahead_dist: 0.3, max_lookahead_dist: 0.7, desired_linear_vel: 0.6, goal_tolerance: 0.15}
limits: {time: 150}
expect: reached
