<!--
  carrier: a box-shaped warehouse carrier, 0.56 m long and 0.44 m wide (about three times
  the diffbot's area), 0.24 m high, 18 kg, with a loading deck on top and a laser
  scanner low in the front face (its scan plane at 0.16 m, below the lowest box a sweep
  scatters: a scanner above an obstacle cannot see it).
  Drive: two wheels (radius 0.075 m, track 0.38 m) in the middle of the chassis, on hinge
  joints with velocity actuators; a frictionless ball caster at each end.
  Its parts do not use the built-in robot's names, so a scenario names them:
    robot: {file: ../assets/robots/carrier.xml, base: carrier, left_wheel: wheel_l,
            right_wheel: wheel_r, left_actuator: drive_l, right_actuator: drive_r}
  The laser scanner's site is "lidar" (robot_nav's default sensors.lidar.site). +x is
  forward. Physics options belong to the scene, so this file sets none.
-->
<mujoco model="carrier">
  <compiler autolimits="true"/>

  <default>
    <default class="carrier">
      <geom contype="1" conaffinity="1" group="1"/>
      <default class="carrier_wheel">
        <geom type="cylinder" size="0.075 0.02" zaxis="0 1 0" friction="1.2 0.01 0.0002"
              mass="0.8" rgba="0.1 0.1 0.1 1"/>
        <joint type="hinge" axis="0 1 0" damping="0.01" armature="0.002"/>
      </default>
      <default class="carrier_caster">
        <geom type="sphere" size="0.03" condim="1" priority="1" friction="0 0 0" mass="0.1" rgba="0.6 0.6 0.6 1"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="carrier_shell" rgba="0.95 0.65 0.1 1" specular="0.3" shininess="0.4"/>
    <material name="carrier_deck" rgba="0.25 0.25 0.28 1" specular="0.2"/>
    <material name="carrier_sensor" rgba="0.08 0.08 0.08 1" specular="0.8" shininess="0.9"/>
  </asset>

  <worldbody>
    <body name="carrier" childclass="carrier">
      <freejoint name="carrier_free"/>
      <geom name="chassis" type="box" size="0.28 0.22 0.09" pos="0 0 0.13" mass="16" material="carrier_shell"/>
      <geom name="deck" type="box" size="0.26 0.2 0.01" pos="0 0 0.23" mass="1" material="carrier_deck"/>
      <geom name="scanner" type="cylinder" size="0.035 0.025" pos="0.26 0 0.16" mass="0.2" material="carrier_sensor"/>
      <!-- a status light: drawn only (no collisions), so it is not part of the footprint -->
      <geom name="beacon" type="sphere" size="0.02" pos="-0.24 0 0.25" contype="0" conaffinity="0" mass="0.01"
            rgba="0.1 0.9 0.2 1"/>
      <geom name="caster_front" class="carrier_caster" pos="0.22 0 0.03"/>
      <geom name="caster_back" class="carrier_caster" pos="-0.22 0 0.03"/>
      <!-- the laser scanner's optical centre, inside its housing (robot_nav's sensors.lidar.site) -->
      <site name="lidar" pos="0.26 0 0.16" size="0.01" rgba="0 1 0 0"/>
      <body name="wheel_l_link" pos="0 0.19 0.075">
        <joint name="wheel_l" class="carrier_wheel"/>
        <geom name="tyre_l" class="carrier_wheel"/>
      </body>
      <body name="wheel_r_link" pos="0 -0.19 0.075">
        <joint name="wheel_r" class="carrier_wheel"/>
        <geom name="tyre_r" class="carrier_wheel"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <velocity name="drive_l" joint="wheel_l" kv="3" ctrlrange="-20 20" forcerange="-3 3"/>
    <velocity name="drive_r" joint="wheel_r" kv="3" ctrlrange="-20 20" forcerange="-3 3"/>
  </actuator>
</mujoco>
