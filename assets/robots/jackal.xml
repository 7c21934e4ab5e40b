<!--
  jackal: a differential-drive robot of Clearpath Jackal size, the robot of the BARN
  Challenge: a box base 0.508 m long, 0.430 m wide (footprint radius 0.333 m, the half
  diagonal), about 17 kg, for 2 m/s.
  Drive: two wheels (radius 0.098 m, track 0.38 m) in the middle of the base, inside its
  outline, on hinge joints with velocity actuators (up to 40 rad/s, 3.9 m/s at the rim, and
  8 N m each); a frictionless ball caster at each end. (The Jackal has four wheels and skid
  steers; two wheels and casters drive the same way without the skid.)
  The laser scanner: a Hokuyo UST-10 class unit on the top deck, its scan plane at 0.29 m.
  Its rays are the scenario's (sensors.lidar); BARN's UST-10 is 270 degrees, 0.06-10 m:
    sensors: {lidar: {rays: 720, fov: 4.7124, range_min: 0.06, range_max: 10.0, rate: 20}}
  Its parts have the built-in robot's names (base, left_wheel/right_wheel,
  left_motor/right_motor, site lidar), so a scenario names it as
    robot: builtin:robots/jackal.xml
  +x is forward. Physics options belong to the scene, so this file sets none.
-->
<mujoco model="jackal">
  <compiler autolimits="true"/>

  <default>
    <default class="jackal">
      <geom contype="1" conaffinity="1" group="1"/>
      <default class="jackal_wheel">
        <geom type="cylinder" size="0.098 0.02" zaxis="0 1 0" friction="1.2 0.01 0.0002"
              mass="0.5" rgba="0.1 0.1 0.1 1"/>
        <joint type="hinge" axis="0 1 0" damping="0.01" armature="0.002"/>
      </default>
      <default class="jackal_caster">
        <geom type="sphere" size="0.03" condim="1" priority="1" friction="0 0 0" mass="0.1" rgba="0.6 0.6 0.6 1"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="jackal_shell" rgba="0.95 0.8 0.1 1" specular="0.3" shininess="0.4"/>
    <material name="jackal_deck" rgba="0.15 0.15 0.17 1" specular="0.2"/>
    <material name="jackal_sensor" rgba="0.08 0.08 0.08 1" specular="0.8" shininess="0.9"/>
  </asset>

  <worldbody>
    <body name="base" childclass="jackal">
      <freejoint name="base_free"/>
      <geom name="chassis" type="box" size="0.254 0.215 0.07" pos="0 0 0.14" mass="15" material="jackal_shell"/>
      <geom name="deck" type="box" size="0.2 0.16 0.01" pos="0 0 0.22" mass="0.5" material="jackal_deck"/>
      <geom name="scanner" type="cylinder" size="0.03 0.035" pos="0.12 0 0.265" mass="0.15" material="jackal_sensor"/>
      <geom name="caster_front" class="jackal_caster" pos="0.2 0 0.03"/>
      <geom name="caster_back" class="jackal_caster" pos="-0.2 0 0.03"/>
      <site name="base_centre" pos="0 0 0.01" size="0.01" rgba="1 0 0 0"/>
      <!-- the laser scanner's optical centre, inside its housing (robot_nav's sensors.lidar.site) -->
      <site name="lidar" pos="0.12 0 0.29" size="0.01" rgba="0 1 0 0"/>
      <body name="left_wheel_link" pos="0 0.19 0.098">
        <joint name="left_wheel" class="jackal_wheel"/>
        <geom name="left_tyre" class="jackal_wheel"/>
      </body>
      <body name="right_wheel_link" pos="0 -0.19 0.098">
        <joint name="right_wheel" class="jackal_wheel"/>
        <geom name="right_tyre" class="jackal_wheel"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <velocity name="left_motor" joint="left_wheel" kv="3" ctrlrange="-40 40" forcerange="-8 8"/>
    <velocity name="right_motor" joint="right_wheel" kv="3" ctrlrange="-40 40" forcerange="-8 8"/>
  </actuator>
</mujoco>
