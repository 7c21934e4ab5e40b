# The office_random.yaml tasks' recipe (200 random start/goal tasks at the default speed,
# 0.5 m/s) for the bundled Jackal-like robot, a 0.508 x 0.430 m box base: a robot that is
# not round (issue 25). Its planning grid is inflated by the footprint's inscribed radius
# plus grid.margin, its paths are checked for the footprint at their heading (and
# repaired with hybrid_astar where it cannot follow them), and its controller checks the
# footprint polygon. Tasks are drawn on the Jackal's own inflated map, start and goal at
# least 0.4 m from every mapped obstacle (0.3 m in the disc robot's sweeps): the Jackal's
# circumscribed radius (0.333 m) plus a cell, so the box fits at any start heading.
name: office_jackal_random
scene: ../../assets/scenes/office.xml
robot: builtin:robots/jackal.xml
tasks: {count: 200, seed: 1, min_distance: 3.0, clearance: 0.4}
limits: {time: 120}
expect: {min_success: 0.99, max_collisions: 0}
