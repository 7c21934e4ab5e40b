# The map is wrong: a box hidden from the planner (geom group 3) stands in the living-room
# to kitchen doorway the first plan goes through. The lidar sees it, the live costmap marks
# it, the navigator replans and the robot goes round through the bedroom and the study.
scene: ../assets/scenes/apartment_hidden_box.xml
start: [5.3, 3.6, -0.6]
goal: [8.0, 1.6]
controller: {lookahead_dist: 0.4, desired_linear_vel: 0.4, goal_tolerance: 0.15}
limits: {time: 90}
expect: reached
