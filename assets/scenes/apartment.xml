<!-- Apartment, 12 m x 9 m: a living room (south-west), a kitchen with a dining area
     (south-east), a bedroom (north-west) and a study (north-east), joined by doorways of
     0.8 to 0.9 m. Walls 2.5 m high and 0.1 m thick. Floor at z = 0, x east, y north. -->
<mujoco model="apartment">
  <include file="common.xml"/>
  <worldbody>
    <light name="sun" pos="6 4.5 8" dir="0 0 -1" directional="true" diffuse="0.5 0.5 0.5" castshadow="true"/>
    <light name="living_lamp" pos="3 2.5 2.4" dir="0 0 -1" diffuse="0.35 0.33 0.3" attenuation="1 0.05 0.01" castshadow="false"/>
    <light name="kitchen_lamp" pos="9 2.5 2.4" dir="0 0 -1" diffuse="0.35 0.35 0.35" attenuation="1 0.05 0.01" castshadow="false"/>
    <geom name="floor" type="plane" size="7 5.5 0.1" pos="6 4.5 0" material="wood_floor"/>
    <geom name="kitchen_tiles" type="box" size="2.95 2.45 0.001" pos="9 2.5 0.001" material="tile_floor" contype="0" conaffinity="0"/>
    <geom name="living_rug" type="box" size="1.2 0.8 0.003" pos="2.6 2.6 0.003" material="rug" contype="0" conaffinity="0"/>

    <!-- outer walls -->
    <geom name="wall_south" class="wall" size="6.05 0.05 1.25" pos="6 0 1.25"/>
    <geom name="wall_north" class="wall" size="6.05 0.05 1.25" pos="6 9 1.25"/>
    <geom name="wall_west" class="wall" size="0.05 4.45 1.25" pos="0 4.5 1.25"/>
    <geom name="wall_east" class="wall" size="0.05 4.45 1.25" pos="12 4.5 1.25"/>
    <!-- y = 5 wall: doorway living-bedroom x 2.0-2.9 (0.9 m), kitchen-study x 9.0-9.85 (0.85 m) -->
    <geom name="wall_mid_a" class="wall" size="1.0 0.05 1.25" pos="1.0 5 1.25" material="wall_accent"/>
    <geom name="wall_mid_b" class="wall" size="3.05 0.05 1.25" pos="5.95 5 1.25" material="wall_accent"/>
    <geom name="wall_mid_c" class="wall" size="1.075 0.05 1.25" pos="10.925 5 1.25" material="wall_accent"/>
    <!-- x = 6 wall, south half: doorway living-kitchen y 2.0-2.9 (0.9 m) -->
    <geom name="wall_lk_a" class="wall" size="0.05 1.0 1.25" pos="6 1.0 1.25"/>
    <geom name="wall_lk_b" class="wall" size="0.05 1.05 1.25" pos="6 3.95 1.25"/>
    <!-- x = 6 wall, north half: doorway bedroom-study y 7.0-7.8 (0.8 m) -->
    <geom name="wall_bs_a" class="wall" size="0.05 1.0 1.25" pos="6 6.0 1.25"/>
    <geom name="wall_bs_b" class="wall" size="0.05 0.6 1.25" pos="6 8.4 1.25"/>

    <!-- living room -->
    <body name="sofa" pos="2.6 0.6 0">
      <geom name="sofa_seat" type="box" size="1.0 0.42 0.22" pos="0 0 0.22" material="fabric"/>
      <geom name="sofa_back" type="box" size="1.0 0.12 0.42" pos="0 -0.32 0.42" material="fabric"/>
      <geom name="sofa_arm_left" type="capsule" size="0.12 0.38" pos="-1.0 0 0.45" zaxis="0 1 0" material="fabric"/>
      <geom name="sofa_arm_right" type="capsule" size="0.12 0.38" pos="1.0 0 0.45" zaxis="0 1 0" material="fabric"/>
    </body>
    <body name="coffee_table" pos="2.6 2.4 0">
      <geom name="coffee_top" type="cylinder" size="0.45 0.02" pos="0 0 0.42" material="dark_wood"/>
      <geom name="coffee_leg" type="cylinder" size="0.05 0.2" pos="0 0 0.2" material="metal"/>
      <geom name="coffee_foot" type="cylinder" size="0.25 0.015" pos="0 0 0.015" material="metal"/>
    </body>
    <body name="armchair" pos="4.6 2.2 0" euler="0 0 -2.2">
      <geom name="armchair_seat" type="box" size="0.4 0.4 0.22" pos="0 0 0.22" material="fabric_red"/>
      <geom name="armchair_back" type="box" size="0.4 0.1 0.4" pos="0 0.32 0.5" material="fabric_red"/>
    </body>
    <body name="tv_stand" pos="4.4 4.7 0">
      <geom name="tv_cabinet" type="box" size="0.9 0.22 0.25" pos="0 0 0.25" material="dark_wood"/>
      <geom name="tv_screen" type="box" size="0.7 0.03 0.4" pos="0 0.05 0.95" rgba="0.05 0.05 0.06 1"/>
    </body>
    <body name="bookshelf" pos="0.55 3.6 0" euler="0 0 0.35">
      <geom name="bookshelf_body" type="box" size="0.2 0.5 0.9" pos="0 0 0.9" material="wood"/>
    </body>
    <body name="plant_living" pos="5.5 0.5 0">
      <geom name="plant_living_pot" type="mesh" mesh="pot" material="terracotta"/>
      <geom name="plant_living_leaves" type="ellipsoid" size="0.35 0.35 0.5" pos="0 0 0.95" material="plant"/>
    </body>
    <body name="floor_lamp" pos="0.4 0.4 0">
      <geom name="lamp_base" type="cylinder" size="0.15 0.02" pos="0 0 0.02" material="metal"/>
      <geom name="lamp_pole" type="capsule" size="0.015 0.8" pos="0 0 0.82" material="metal"/>
      <geom name="lamp_shade" type="cylinder" size="0.2 0.15" pos="0 0 1.7" material="white"/>
    </body>

    <!-- kitchen: an L-shaped counter on the east and south walls, a round dining table with chairs -->
    <geom name="counter_east" type="box" size="0.3 1.9 0.45" pos="11.65 2.4 0.45" material="white"/>
    <geom name="counter_east_top" type="box" size="0.32 1.92 0.02" pos="11.63 2.4 0.92" material="counter_top"/>
    <geom name="counter_south" type="box" size="1.6 0.3 0.45" pos="9.7 0.35 0.45" material="white"/>
    <geom name="counter_south_top" type="box" size="1.62 0.32 0.02" pos="9.7 0.37 0.92" material="counter_top"/>
    <geom name="fridge" type="box" size="0.35 0.35 0.95" pos="11.6 4.5 0.95" material="metal"/>
    <body name="round_table" pos="8.6 3.0 0">
      <geom name="round_table_top" type="cylinder" size="0.55 0.02" pos="0 0 0.75" material="wood"/>
      <geom name="round_table_post" type="cylinder" size="0.06 0.365" pos="0 0 0.365" material="dark_wood"/>
      <geom name="round_table_foot" type="cylinder" size="0.3 0.02" pos="0 0 0.02" material="dark_wood"/>
    </body>
    <body name="chair_north" pos="8.6 3.8 0" euler="0 0 3.1416">
      <geom name="chair_north_seat" type="box" size="0.22 0.22 0.025" pos="0 0 0.45" material="wood"/>
      <geom name="chair_north_back" type="box" size="0.22 0.02 0.25" pos="0 -0.2 0.72" material="wood"/>
      <geom name="chair_north_leg1" type="capsule" size="0.02 0.21" pos="0.19 0.19 0.22" material="dark_wood"/>
      <geom name="chair_north_leg2" type="capsule" size="0.02 0.21" pos="-0.19 0.19 0.22" material="dark_wood"/>
      <geom name="chair_north_leg3" type="capsule" size="0.02 0.21" pos="0.19 -0.19 0.22" material="dark_wood"/>
      <geom name="chair_north_leg4" type="capsule" size="0.02 0.21" pos="-0.19 -0.19 0.22" material="dark_wood"/>
    </body>
    <body name="chair_west" pos="7.8 3.0 0" euler="0 0 -1.5708">
      <geom name="chair_west_seat" type="box" size="0.22 0.22 0.025" pos="0 0 0.45" material="wood"/>
      <geom name="chair_west_back" type="box" size="0.22 0.02 0.25" pos="0 -0.2 0.72" material="wood"/>
      <geom name="chair_west_leg1" type="capsule" size="0.02 0.21" pos="0.19 0.19 0.22" material="dark_wood"/>
      <geom name="chair_west_leg2" type="capsule" size="0.02 0.21" pos="-0.19 0.19 0.22" material="dark_wood"/>
      <geom name="chair_west_leg3" type="capsule" size="0.02 0.21" pos="0.19 -0.19 0.22" material="dark_wood"/>
      <geom name="chair_west_leg4" type="capsule" size="0.02 0.21" pos="-0.19 -0.19 0.22" material="dark_wood"/>
    </body>
    <body name="chair_east" pos="9.45 3.1 0" euler="0 0 1.9">
      <geom name="chair_east_seat" type="box" size="0.22 0.22 0.025" pos="0 0 0.45" material="wood"/>
      <geom name="chair_east_back" type="box" size="0.22 0.02 0.25" pos="0 -0.2 0.72" material="wood"/>
      <geom name="chair_east_leg1" type="capsule" size="0.02 0.21" pos="0.19 0.19 0.22" material="dark_wood"/>
      <geom name="chair_east_leg2" type="capsule" size="0.02 0.21" pos="-0.19 0.19 0.22" material="dark_wood"/>
      <geom name="chair_east_leg3" type="capsule" size="0.02 0.21" pos="0.19 -0.19 0.22" material="dark_wood"/>
      <geom name="chair_east_leg4" type="capsule" size="0.02 0.21" pos="-0.19 -0.19 0.22" material="dark_wood"/>
    </body>

    <!-- bedroom: bed, wardrobe, nightstand; a desk with four legs that the robot fits under -->
    <body name="bed" pos="1.1 7.6 0">
      <geom name="bed_frame" type="box" size="1.0 0.8 0.22" pos="0 0 0.22" material="dark_wood"/>
      <geom name="bed_mattress" type="box" size="0.98 0.78 0.1" pos="0 0 0.52" material="white"/>
      <geom name="bed_headboard" type="box" size="0.05 0.82 0.5" pos="-1.0 0 0.5" material="dark_wood"/>
    </body>
    <geom name="nightstand" type="box" size="0.22 0.22 0.28" pos="0.35 6.45 0.28" material="wood"/>
    <geom name="wardrobe" type="box" size="0.9 0.3 1.0" pos="4.4 8.6 1.0" material="wood"/>
    <body name="bedroom_desk" pos="4.8 5.7 0">
      <geom name="bedroom_desk_top" type="box" size="0.7 0.35 0.02" pos="0 0 0.74" material="wood"/>
      <geom name="bedroom_desk_leg1" type="box" size="0.025 0.025 0.36" pos="0.65 0.3 0.36" material="metal"/>
      <geom name="bedroom_desk_leg2" type="box" size="0.025 0.025 0.36" pos="-0.65 0.3 0.36" material="metal"/>
      <geom name="bedroom_desk_leg3" type="box" size="0.025 0.025 0.36" pos="0.65 -0.3 0.36" material="metal"/>
      <geom name="bedroom_desk_leg4" type="box" size="0.025 0.025 0.36" pos="-0.65 -0.3 0.36" material="metal"/>
    </body>

    <!-- study: a dining-size table on four legs in the middle (a table to the planner), shelves, a plant -->
    <body name="study_table" pos="9.2 7.2 0">
      <geom name="study_table_top" type="box" size="0.9 0.5 0.02" pos="0 0 0.75" material="wood"/>
      <geom name="study_table_leg1" type="cylinder" size="0.03 0.365" pos="0.85 0.45 0.365" material="dark_wood"/>
      <geom name="study_table_leg2" type="cylinder" size="0.03 0.365" pos="-0.85 0.45 0.365" material="dark_wood"/>
      <geom name="study_table_leg3" type="cylinder" size="0.03 0.365" pos="0.85 -0.45 0.365" material="dark_wood"/>
      <geom name="study_table_leg4" type="cylinder" size="0.03 0.365" pos="-0.85 -0.45 0.365" material="dark_wood"/>
    </body>
    <geom name="study_shelf" type="box" size="1.2 0.2 1.0" pos="9.5 8.75 1.0" material="wood"/>
    <body name="plant_study" pos="11.5 5.5 0">
      <geom name="plant_study_pot" type="mesh" mesh="pot" material="terracotta"/>
      <geom name="plant_study_leaves" type="sphere" size="0.35" pos="0 0 0.85" material="plant"/>
    </body>
    <body name="study_chair" pos="11.2 8.2 0" euler="0 0 0.6">
      <geom name="study_chair_seat" type="box" size="0.35 0.35 0.22" pos="0 0 0.22" material="fabric"/>
      <geom name="study_chair_back" type="box" size="0.35 0.08 0.35" pos="0 0.28 0.55" material="fabric"/>
    </body>

    <camera name="overview" pos="6 -3.5 12" xyaxes="1 0 0 0 0.94 0.34" fovy="60"/>
  </worldbody>
</mujoco>
