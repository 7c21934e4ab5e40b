<!--
  diffbot: a differential-drive robot of TurtleBot 2 size.
  Footprint: a 0.17 m radius round chassis; two driven wheels (radius 0.035 m, track
  0.23 m) on hinge joints with velocity actuators; two frictionless ball casters.
  The code reads wheel radius and track width from this model (the wheel geoms and
  the wheel bodies' positions), never from Python constants.
  Convention: the root body is named "base"; wheel joints "left_wheel"/"right_wheel";
  actuators "left_motor"/"right_motor". +x is forward.
  Physics options (timestep, integrator) belong to the scene the robot is placed in, so
  this file sets none; the bundled scenes use a 2 ms step with implicitfast.
-->
<mujoco model="diffbot">
  <compiler autolimits="true"/>

  <default>
    <default class="diffbot">
      <geom contype="1" conaffinity="1" group="1"/>
      <default class="wheel">
        <geom type="cylinder" size="0.035 0.011" zaxis="0 1 0" friction="1.2 0.01 0.0002"
              mass="0.25" rgba="0.12 0.12 0.12 1"/>
        <joint type="hinge" axis="0 1 0" damping="0.002" armature="0.0005"/>
      </default>
      <default class="caster">
        <geom type="sphere" size="0.015" condim="1" priority="1" friction="0 0 0" mass="0.03" rgba="0.6 0.6 0.6 1"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="diffbot_shell" rgba="0.15 0.35 0.75 1" specular="0.4" shininess="0.5"/>
    <material name="diffbot_plate" rgba="0.85 0.85 0.88 1" specular="0.2"/>
    <material name="diffbot_sensor" rgba="0.08 0.08 0.08 1" specular="0.8" shininess="0.9"/>
  </asset>

  <worldbody>
    <body name="base" childclass="diffbot">
      <freejoint name="base_free"/>
      <geom name="chassis" type="cylinder" size="0.17 0.04" pos="0 0 0.075" mass="3.2" material="diffbot_shell"/>
      <geom name="deck" type="cylinder" size="0.16 0.005" pos="0 0 0.145" mass="0.3" material="diffbot_plate"/>
      <geom name="post_front" type="capsule" size="0.008 0.015" pos="0.1 0 0.13" mass="0.01" material="diffbot_plate"/>
      <geom name="post_back" type="capsule" size="0.008 0.015" pos="-0.1 0 0.13" mass="0.01" material="diffbot_plate"/>
      <geom name="lidar" type="cylinder" size="0.035 0.02" pos="0.03 0 0.17" mass="0.2" material="diffbot_sensor"/>
      <geom name="bumper" type="box" size="0.01 0.08 0.015" pos="0.165 0 0.06" mass="0.02" rgba="0.1 0.1 0.1 1"/>
      <geom name="caster_front" class="caster" pos="0.13 0 0.015"/>
      <geom name="caster_back" class="caster" pos="-0.13 0 0.015"/>
      <site name="base_centre" pos="0 0 0.01" size="0.01" rgba="1 0 0 0"/>
      <!-- the laser scanner's optical centre, inside the lidar housing (robot_nav's sensors.lidar.site) -->
      <site name="lidar" pos="0.03 0 0.175" size="0.01" rgba="0 1 0 0"/>
      <body name="left_wheel_link" pos="0 0.115 0.035">
        <joint name="left_wheel" class="wheel"/>
        <geom name="left_tyre" class="wheel"/>
      </body>
      <body name="right_wheel_link" pos="0 -0.115 0.035">
        <joint name="right_wheel" class="wheel"/>
        <geom name="right_tyre" class="wheel"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <velocity name="left_motor" joint="left_wheel" kv="0.4" ctrlrange="-30 30" forcerange="-0.3 0.3"/>
    <velocity name="right_motor" joint="right_wheel" kv="0.4" ctrlrange="-30 30" forcerange="-0.3 0.3"/>
  </actuator>
</mujoco>
