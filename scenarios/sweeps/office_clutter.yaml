# 200 random start/goal tasks in the office, at the default speed (0.5 m/s), with five
# unmapped boxes (robot-nav sweep): the measure of sensing and replanning. The boxes
# (sides and height drawn from 0.3-0.6 m, seed 3) stand in the free space inside the
# building, in geom group 3, so they are left off the planner's map; the robot must see
# them with its lidar and plan around them. The task recipe is that of office_random.yaml
# but drawn on the map with the boxes on it: start and goal at least 0.3 m from every
# obstacle and box, 3 m apart, in one region, so a route around the boxes always exists.
name: office_clutter
scene: ../../assets/scenes/office.xml
tasks: {count: 200, seed: 1, min_distance: 3.0, clearance: 0.3}
unmapped: {count: 5, size: [0.3, 0.6], seed: 3}
limits: {time: 120}
expect: {min_success: 0.98, max_collisions: 0}
