# Across the apartment: living room -> kitchen doorway -> past the round dining table and
# its chairs -> the 0.85 m doorway into the study, beside its table on four legs.
name: apartment_living_to_study
scene: ../assets/scenes/apartment.xml
start: [1.5, 2.0, 0.0]
goal: [10.6, 6.2]
planner: {method: improved_astar, heuristic: line_euclidean, increment_limit: 0.5, smooth: true}
controller: {lookahead_dist: 0.4, desired_linear_vel: 0.5, goal_tolerance: 0.15}
limits: {time: 120}
expect: reached
