# The same 200 tasks as office_random, driven at 1.0 m/s.
name: office_random_fast
scene: ../../assets/scenes/office.xml
tasks: {count: 200, seed: 1, min_distance: 3.0, clearance: 0.3}
controller: {desired_linear_vel: 1.0}
limits: {time: 120}
expect: {min_success: 0.99, max_collisions: 0}
