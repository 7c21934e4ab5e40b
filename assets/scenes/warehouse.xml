<!-- Warehouse hall, 20 m x 14 m: four rows of pallet racking (west half) with 2.4 m
     aisles, a cross aisle, pallets and boxes (some turned), columns, and a loading area
     with dock doors on the east wall. Walls 5 m high. Floor at z = 0, x east, y north. -->
<mujoco model="warehouse">
  <include file="common.xml"/>
  <default>
    <default class="rack">
      <geom material="rack_orange"/>
    </default>
  </default>
  <worldbody>
    <light name="hall_1" pos="5 7 8" dir="0 0 -1" directional="true" diffuse="0.45 0.45 0.45" castshadow="true"/>
    <light name="hall_2" pos="15 7 4.8" dir="0 0 -1" diffuse="0.3 0.3 0.3" attenuation="1 0.02 0.005" castshadow="false"/>
    <geom name="floor" type="plane" size="11 8 0.1" pos="10 7 0" material="concrete_floor"/>
    <geom name="dock_marking" type="box" size="2.4 5.0 0.002" pos="17.4 7 0.002" material="hazard" contype="0" conaffinity="0"/>

    <geom name="wall_south" class="wall" size="10.05 0.1 2.5" pos="10 0 2.5"/>
    <geom name="wall_north" class="wall" size="10.05 0.1 2.5" pos="10 14 2.5"/>
    <geom name="wall_west" class="wall" size="0.1 6.9 2.5" pos="0 7 2.5"/>
    <!-- east wall with two closed dock doors (darker panels) -->
    <geom name="wall_east" class="wall" size="0.1 6.9 2.5" pos="20 7 2.5"/>
    <geom name="dock_door_1" type="box" size="0.02 1.5 1.5" pos="19.88 4.5 1.5" material="steel_blue"/>
    <geom name="dock_door_2" type="box" size="0.02 1.5 1.5" pos="19.88 9.5 1.5" material="steel_blue"/>

    <!-- racking: each row is a 0.9 m deep, 7.2 m long rack with a bottom deck at 0.12 m
         (so the robot cannot pass under it) and two upper beams -->
    <body name="rack_row_1" pos="5 2.0 0">
      <geom name="rack_1_deck" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 0.15"/>
      <geom name="rack_1_beam_low" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 1.5"/>
      <geom name="rack_1_beam_high" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 2.9"/>
      <geom name="rack_1_post_w" type="box" size="0.05 0.45 1.5" pos="-3.55 0 1.5" material="steel_blue"/>
      <geom name="rack_1_post_m" type="box" size="0.05 0.45 1.5" pos="0 0 1.5" material="steel_blue"/>
      <geom name="rack_1_post_e" type="box" size="0.05 0.45 1.5" pos="3.55 0 1.5" material="steel_blue"/>
      <geom name="rack_1_goods_a" type="box" size="0.6 0.4 0.4" pos="-2 0 0.58" material="cardboard"/>
      <geom name="rack_1_goods_b" type="box" size="0.6 0.4 0.5" pos="1.8 0 2.05" material="cardboard"/>
    </body>
    <body name="rack_row_2" pos="5 5.3 0">
      <geom name="rack_2_deck" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 0.15"/>
      <geom name="rack_2_beam_low" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 1.5"/>
      <geom name="rack_2_beam_high" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 2.9"/>
      <geom name="rack_2_post_w" type="box" size="0.05 0.45 1.5" pos="-3.55 0 1.5" material="steel_blue"/>
      <geom name="rack_2_post_m" type="box" size="0.05 0.45 1.5" pos="0 0 1.5" material="steel_blue"/>
      <geom name="rack_2_post_e" type="box" size="0.05 0.45 1.5" pos="3.55 0 1.5" material="steel_blue"/>
      <geom name="rack_2_goods_a" type="box" size="0.6 0.4 0.45" pos="-1 0 0.63" material="cardboard"/>
    </body>
    <body name="rack_row_3" pos="5 8.6 0">
      <geom name="rack_3_deck" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 0.15"/>
      <geom name="rack_3_beam_low" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 1.5"/>
      <geom name="rack_3_beam_high" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 2.9"/>
      <geom name="rack_3_post_w" type="box" size="0.05 0.45 1.5" pos="-3.55 0 1.5" material="steel_blue"/>
      <geom name="rack_3_post_m" type="box" size="0.05 0.45 1.5" pos="0 0 1.5" material="steel_blue"/>
      <geom name="rack_3_post_e" type="box" size="0.05 0.45 1.5" pos="3.55 0 1.5" material="steel_blue"/>
      <geom name="rack_3_goods_a" type="box" size="0.6 0.4 0.4" pos="2 0 0.58" material="cardboard"/>
    </body>
    <body name="rack_row_4" pos="5 11.9 0">
      <geom name="rack_4_deck" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 0.15"/>
      <geom name="rack_4_beam_low" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 1.5"/>
      <geom name="rack_4_beam_high" class="rack" type="box" size="3.6 0.45 0.03" pos="0 0 2.9"/>
      <geom name="rack_4_post_w" type="box" size="0.05 0.45 1.5" pos="-3.55 0 1.5" material="steel_blue"/>
      <geom name="rack_4_post_m" type="box" size="0.05 0.45 1.5" pos="0 0 1.5" material="steel_blue"/>
      <geom name="rack_4_post_e" type="box" size="0.05 0.45 1.5" pos="3.55 0 1.5" material="steel_blue"/>
    </body>

    <!-- hall columns -->
    <geom name="column_a" type="cylinder" size="0.25 2.5" pos="11 3.5 2.5" material="white"/>
    <geom name="column_b" type="cylinder" size="0.25 2.5" pos="11 10.5 2.5" material="white"/>

    <!-- pallets in the middle of the hall and in the loading area, some turned -->
    <body name="pallet_1" pos="13.2 2.0 0" euler="0 0 0.3">
      <geom name="pallet_1_base" type="box" size="0.6 0.4 0.07" pos="0 0 0.07" material="pallet_wood"/>
      <geom name="pallet_1_load" type="box" size="0.55 0.38 0.45" pos="0 0 0.59" material="cardboard"/>
    </body>
    <body name="pallet_2" pos="13.5 12.0 0" euler="0 0 -0.7">
      <geom name="pallet_2_base" type="box" size="0.6 0.4 0.07" pos="0 0 0.07" material="pallet_wood"/>
      <geom name="pallet_2_load" type="box" size="0.5 0.35 0.3" pos="0 0 0.44" material="cardboard"/>
    </body>
    <body name="pallet_stack" pos="16.5 1.2 0">
      <geom name="pallet_stack_1" type="box" size="0.6 0.4 0.07" pos="0 0 0.07" material="pallet_wood"/>
      <geom name="pallet_stack_2" type="box" size="0.6 0.4 0.07" pos="0 0 0.21" material="pallet_wood"/>
      <geom name="pallet_stack_3" type="box" size="0.6 0.4 0.07" pos="0 0 0.35" material="pallet_wood"/>
    </body>
    <body name="pallet_dock" pos="18.2 7.0 0" euler="0 0 1.5708">
      <geom name="pallet_dock_base" type="box" size="0.6 0.4 0.07" pos="0 0 0.07" material="pallet_wood"/>
      <geom name="pallet_dock_drum_1" type="cylinder" size="0.28 0.45" pos="-0.3 0 0.59" material="steel_blue"/>
      <geom name="pallet_dock_drum_2" type="cylinder" size="0.28 0.45" pos="0.3 0 0.59" material="steel_blue"/>
    </body>
    <!-- traffic cones (meshes) marking the loading area -->
    <geom name="cone_1" type="mesh" mesh="cone" pos="15.0 2.2 0" material="hazard"/>
    <geom name="cone_2" type="mesh" mesh="cone" pos="15.0 11.8 0" material="hazard"/>
    <!-- a parked hand truck: a capsule handle frame over a low plate -->
    <body name="hand_truck" pos="12.5 7.0 0" euler="0 0 0.8">
      <geom name="hand_truck_plate" type="box" size="0.25 0.2 0.02" pos="0 0 0.03" material="metal"/>
      <geom name="hand_truck_wheel_l" type="cylinder" size="0.1 0.03" pos="-0.2 0.22 0.1" zaxis="0 1 0" rgba="0.1 0.1 0.1 1"/>
      <geom name="hand_truck_wheel_r" type="cylinder" size="0.1 0.03" pos="-0.2 -0.22 0.1" zaxis="0 1 0" rgba="0.1 0.1 0.1 1"/>
      <geom name="hand_truck_frame" type="capsule" size="0.02 0.55" pos="-0.22 0 0.65" material="steel_blue"/>
    </body>
    <geom name="office_box" type="box" size="1.0 1.5 1.3" pos="18.9 1.6 1.3" material="wall_accent"/>

    <camera name="overview" pos="10 -6 17" xyaxes="1 0 0 0 0.94 0.34" fovy="60"/>
  </worldbody>
</mujoco>
