<!-- The apartment with a moving box left in the living-room-to-kitchen doorway. The box is
     in geom group 3, so it is left off the planner's map: the robot plans straight
     through the doorway and should hit it (a test that collisions are logged). -->
<mujoco model="apartment_hidden_box">
  <include file="apartment.xml"/>
  <worldbody>
    <geom name="hidden_moving_box" type="box" size="0.25 0.3 0.25" pos="6.35 2.45 0.25" group="3"
          material="hidden_obstacle"/>
  </worldbody>
</mujoco>
