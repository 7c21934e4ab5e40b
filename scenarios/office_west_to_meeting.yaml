# The length of the office: out of the south-west office, along the corridor between the
# round columns, into the meeting room through its glass door.
scene: ../assets/scenes/office.xml
start: [1.0, 2.6, 0.0]
goal: [15.2, 6.6]
controller: {lookahead_dist: 0.5, desired_linear_vel: 0.5, goal_tolerance: 0.15}
limits: {time: 150}
expect: reached
