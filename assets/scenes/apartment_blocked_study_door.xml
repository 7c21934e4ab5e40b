<!-- The apartment with a laundry basket left in the kitchen-to-study doorway (y = 5,
     x 9.0-9.85). The basket is in geom group 3, left off the planner's map: a robot that
     senses it must go round through the living room and the bedroom. -->
<mujoco model="apartment_blocked_study_door">
  <include file="apartment.xml"/>
  <worldbody>
    <geom name="laundry_basket" type="box" size="0.45 0.2 0.3" pos="9.425 5.0 0.3" group="3"
          material="hidden_obstacle"/>
  </worldbody>
</mujoco>
