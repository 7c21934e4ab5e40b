<!-- The office with a stack of boxes in the only door of the north-west office (y = 6,
     x 3.0-3.9). The boxes are in geom group 3, left off the planner's map: the office has
     no other way out. -->
<mujoco model="office_blocked_door">
  <include file="office.xml"/>
  <worldbody>
    <geom name="box_stack" type="box" size="0.5 0.25 0.5" pos="3.45 6.0 0.5" group="3"
          material="hidden_obstacle"/>
  </worldbody>
</mujoco>
