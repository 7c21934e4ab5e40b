<!-- Office floor, 16 m x 10 m: a 2 m wide east-west corridor (y 4-6) lined with round
     columns; four offices with desks to the south and north of it, an open-plan area and
     a meeting room with a long table at the east end. Walls 2.8 m high, doors 0.9 m.
     Floor at z = 0, x east, y north. -->
<mujoco model="office">
  <include file="common.xml"/>
  <worldbody>
    <light name="sun" pos="8 5 9" dir="0 0 -1" directional="true" diffuse="0.5 0.5 0.5" castshadow="true"/>
    <light name="corridor_light" pos="8 5 2.7" dir="0 0 -1" diffuse="0.3 0.3 0.3" attenuation="1 0.05 0.01" castshadow="false"/>
    <geom name="floor" type="plane" size="9 6 0.1" pos="8 5 0" material="carpet_floor"/>
    <geom name="corridor_floor" type="box" size="7.95 0.95 0.001" pos="8 5 0.001" material="tile_floor" contype="0" conaffinity="0"/>

    <!-- outer walls -->
    <geom name="wall_south" class="wall" size="8.05 0.05 1.4" pos="8 0 1.4"/>
    <geom name="wall_north" class="wall" size="8.05 0.05 1.4" pos="8 10 1.4"/>
    <geom name="wall_west" class="wall" size="0.05 4.95 1.4" pos="0 5 1.4"/>
    <geom name="wall_east" class="wall" size="0.05 4.95 1.4" pos="16 5 1.4"/>
    <!-- corridor south wall y = 4: doors x 2.0-2.9 and 6.0-6.9; open-plan area x 8-12 has no wall -->
    <geom name="wall_cs_a" class="wall" size="1.0 0.05 1.4" pos="1.0 4 1.4"/>
    <geom name="wall_cs_b" class="wall" size="1.55 0.05 1.4" pos="4.45 4 1.4"/>
    <geom name="wall_cs_c" class="wall" size="0.55 0.05 1.4" pos="7.45 4 1.4"/>
    <!-- corridor north wall y = 6: doors x 3.0-3.9 and 9.0-9.9 -->
    <geom name="wall_cn_a" class="wall" size="1.5 0.05 1.4" pos="1.5 6 1.4"/>
    <geom name="wall_cn_b" class="wall" size="2.55 0.05 1.4" pos="6.45 6 1.4"/>
    <geom name="wall_cn_c" class="wall" size="1.05 0.05 1.4" pos="10.95 6 1.4"/>
    <!-- office partitions -->
    <geom name="wall_south_offices" class="wall" size="0.05 2.0 1.4" pos="4 2.0 1.4"/>
    <geom name="wall_south_open" class="wall" size="0.05 2.0 1.4" pos="8 2.0 1.4"/>
    <geom name="wall_north_offices" class="wall" size="0.05 2.0 1.4" pos="6 8.0 1.4"/>
    <!-- meeting room x 12-16 north of the corridor, glass wall with a 0.9 m door at x 13.0-13.9 -->
    <geom name="wall_meeting_west" class="wall" size="0.05 2.0 1.4" pos="12 8.0 1.4"/>
    <geom name="wall_meeting_south_a" type="box" size="0.5 0.05 1.4" pos="12.5 6 1.4" material="glass"/>
    <geom name="wall_meeting_south_b" type="box" size="1.05 0.05 1.4" pos="14.95 6 1.4" material="glass"/>
    <!-- a locked server closet in the south-east corner: walls all round, no door -->
    <geom name="closet_west" class="wall" size="0.05 0.85 1.4" pos="14.4 3.2 1.4" material="wall_accent"/>
    <geom name="closet_south" class="wall" size="0.75 0.05 1.4" pos="15.2 2.4 1.4" material="wall_accent"/>
    <geom name="closet_north" class="wall" size="0.75 0.05 1.4" pos="15.2 4.0 1.4" material="wall_accent"/>
    <!-- kitchenette x 12-16 south of the corridor, open to it -->
    <geom name="kitchenette_counter" type="box" size="1.8 0.3 0.45" pos="14 0.35 0.45" material="white"/>
    <geom name="server_rack" type="box" size="0.3 0.3 1.0" pos="15.6 3.55 1.0" rgba="0.1 0.1 0.12 1"/>

    <!-- round columns along the corridor -->
    <geom name="column_1" type="cylinder" size="0.2 1.4" pos="4 5 1.4" material="white"/>
    <geom name="column_2" type="cylinder" size="0.2 1.4" pos="8 5 1.4" material="white"/>
    <geom name="column_3" type="cylinder" size="0.2 1.4" pos="12 4.5 1.4" material="white"/>

    <!-- south-west office: desk on four legs, a cabinet -->
    <body name="desk_sw" pos="1.8 1.2 0">
      <geom name="desk_sw_top" type="box" size="0.8 0.4 0.02" pos="0 0 0.74" material="wood"/>
      <geom name="desk_sw_leg1" type="box" size="0.025 0.025 0.36" pos="0.75 0.35 0.36" material="metal"/>
      <geom name="desk_sw_leg2" type="box" size="0.025 0.025 0.36" pos="-0.75 0.35 0.36" material="metal"/>
      <geom name="desk_sw_leg3" type="box" size="0.025 0.025 0.36" pos="0.75 -0.35 0.36" material="metal"/>
      <geom name="desk_sw_leg4" type="box" size="0.025 0.025 0.36" pos="-0.75 -0.35 0.36" material="metal"/>
    </body>
    <geom name="cabinet_sw" type="box" size="0.25 0.3 0.6" pos="0.35 3.3 0.6" material="metal"/>
    <body name="office_chair_sw" pos="1.8 2.1 0">
      <geom name="chair_sw_base" type="cylinder" size="0.3 0.03" pos="0 0 0.05" material="metal"/>
      <geom name="chair_sw_post" type="cylinder" size="0.03 0.2" pos="0 0 0.25" material="metal"/>
      <geom name="chair_sw_seat" type="cylinder" size="0.25 0.04" pos="0 0 0.48" material="fabric"/>
    </body>

    <!-- south-middle office: a desk turned to the window -->
    <body name="desk_sm" pos="6 1.5 0" euler="0 0 0.5">
      <geom name="desk_sm_top" type="box" size="0.8 0.4 0.02" pos="0 0 0.74" material="wood"/>
      <geom name="desk_sm_leg1" type="box" size="0.025 0.025 0.36" pos="0.75 0.35 0.36" material="metal"/>
      <geom name="desk_sm_leg2" type="box" size="0.025 0.025 0.36" pos="-0.75 0.35 0.36" material="metal"/>
      <geom name="desk_sm_leg3" type="box" size="0.025 0.025 0.36" pos="0.75 -0.35 0.36" material="metal"/>
      <geom name="desk_sm_leg4" type="box" size="0.025 0.025 0.36" pos="-0.75 -0.35 0.36" material="metal"/>
    </body>
    <body name="plant_office" pos="7.5 3.4 0">
      <geom name="plant_office_pot" type="mesh" mesh="pot" material="terracotta"/>
      <geom name="plant_office_leaves" type="ellipsoid" size="0.3 0.3 0.55" pos="0 0 1.0" material="plant"/>
    </body>

    <!-- open-plan area x 8-12: two rows of desks as solid desk blocks (drawers to the floor) -->
    <geom name="desk_block_1" type="box" size="1.4 0.4 0.37" pos="10 1.0 0.37" material="white"/>
    <geom name="desk_block_2" type="box" size="1.4 0.4 0.37" pos="10 2.6 0.37" material="white"/>
    <geom name="screen_1" type="box" size="0.3 0.02 0.2" pos="9.3 1.2 0.95" rgba="0.05 0.05 0.06 1"/>
    <geom name="screen_2" type="box" size="0.3 0.02 0.2" pos="10.7 2.4 0.95" rgba="0.05 0.05 0.06 1"/>

    <!-- north-west office -->
    <body name="desk_nw" pos="2.5 8.8 0">
      <geom name="desk_nw_top" type="box" size="1.0 0.45 0.02" pos="0 0 0.74" material="dark_wood"/>
      <geom name="desk_nw_leg1" type="box" size="0.025 0.025 0.36" pos="0.95 0.4 0.36" material="metal"/>
      <geom name="desk_nw_leg2" type="box" size="0.025 0.025 0.36" pos="-0.95 0.4 0.36" material="metal"/>
      <geom name="desk_nw_leg3" type="box" size="0.025 0.025 0.36" pos="0.95 -0.4 0.36" material="metal"/>
      <geom name="desk_nw_leg4" type="box" size="0.025 0.025 0.36" pos="-0.95 -0.4 0.36" material="metal"/>
    </body>
    <geom name="bookcase_nw" type="box" size="0.2 0.9 1.0" pos="0.3 7.6 1.0" material="wood"/>
    <geom name="sofa_nw" type="box" size="0.9 0.4 0.4" pos="4.6 6.6 0.4" material="fabric_red"/>

    <!-- north-middle office -->
    <body name="desk_nm" pos="9.0 8.6 0" euler="0 0 -0.3">
      <geom name="desk_nm_top" type="box" size="0.8 0.4 0.02" pos="0 0 0.74" material="wood"/>
      <geom name="desk_nm_leg1" type="box" size="0.025 0.025 0.36" pos="0.75 0.35 0.36" material="metal"/>
      <geom name="desk_nm_leg2" type="box" size="0.025 0.025 0.36" pos="-0.75 0.35 0.36" material="metal"/>
      <geom name="desk_nm_leg3" type="box" size="0.025 0.025 0.36" pos="0.75 -0.35 0.36" material="metal"/>
      <geom name="desk_nm_leg4" type="box" size="0.025 0.025 0.36" pos="-0.75 -0.35 0.36" material="metal"/>
    </body>
    <geom name="printer" type="box" size="0.3 0.25 0.45" pos="11.5 6.5 0.45" material="white"/>

    <!-- meeting room: a long table on two pedestals and chairs as capsule-legged stools -->
    <body name="meeting_table" pos="14 8.2 0">
      <geom name="meeting_top" type="box" size="1.3 0.6 0.025" pos="0 0 0.75" material="dark_wood"/>
      <geom name="meeting_pedestal_w" type="box" size="0.08 0.3 0.36" pos="-0.9 0 0.36" material="metal"/>
      <geom name="meeting_pedestal_e" type="box" size="0.08 0.3 0.36" pos="0.9 0 0.36" material="metal"/>
    </body>
    <geom name="meeting_chair_1" type="cylinder" size="0.25 0.25" pos="13.2 7.1 0.25" material="fabric"/>
    <geom name="meeting_chair_2" type="cylinder" size="0.25 0.25" pos="14.8 7.1 0.25" material="fabric"/>
    <geom name="meeting_chair_3" type="cylinder" size="0.25 0.25" pos="13.2 9.3 0.25" material="fabric"/>
    <geom name="meeting_chair_4" type="cylinder" size="0.25 0.25" pos="14.8 9.3 0.25" material="fabric"/>
    <geom name="whiteboard" type="box" size="0.03 1.0 0.6" pos="15.9 8.2 1.4" material="white"/>

    <camera name="overview" pos="8 -4.5 14" xyaxes="1 0 0 0 0.94 0.34" fovy="60"/>
  </worldbody>
</mujoco>
