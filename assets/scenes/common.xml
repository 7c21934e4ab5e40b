<!-- Shared look of the indoor scenes: sky, floor textures, lights' defaults, materials.
     Included by every scene file. Angles in radians. -->
<mujoco>
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast"/>
  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05"/>
    <quality shadowsize="2048"/>
    <map znear="0.01" zfar="200"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.75 0.82 0.9" rgb2="0.25 0.3 0.4" width="256" height="256"/>
    <texture name="parquet" type="2d" builtin="checker" rgb1="0.62 0.45 0.3" rgb2="0.55 0.39 0.25" width="256" height="256" mark="edge" markrgb="0.45 0.32 0.2"/>
    <texture name="tiles" type="2d" builtin="checker" rgb1="0.85 0.85 0.82" rgb2="0.75 0.76 0.74" width="256" height="256" mark="edge" markrgb="0.6 0.6 0.6"/>
    <texture name="concrete" type="2d" builtin="flat" rgb1="0.58 0.58 0.56" rgb2="0.5 0.5 0.5" width="512" height="512" mark="random" random="0.05" markrgb="0.45 0.45 0.45"/>
    <texture name="carpet" type="2d" builtin="flat" rgb1="0.35 0.4 0.48" width="256" height="256" mark="random" random="0.2" markrgb="0.3 0.34 0.42"/>
    <material name="wood_floor" texture="parquet" texrepeat="8 8" reflectance="0.08"/>
    <material name="tile_floor" texture="tiles" texrepeat="12 12" reflectance="0.1"/>
    <material name="concrete_floor" texture="concrete" texrepeat="6 6" reflectance="0.05"/>
    <material name="carpet_floor" texture="carpet" texrepeat="10 10"/>
    <material name="wall" rgba="0.93 0.91 0.86 1"/>
    <material name="wall_accent" rgba="0.7 0.78 0.82 1"/>
    <material name="wood" rgba="0.55 0.36 0.2 1" specular="0.3"/>
    <material name="dark_wood" rgba="0.33 0.21 0.12 1" specular="0.3"/>
    <material name="fabric" rgba="0.3 0.42 0.55 1"/>
    <material name="fabric_red" rgba="0.62 0.2 0.18 1"/>
    <material name="metal" rgba="0.7 0.72 0.75 1" specular="0.8" shininess="0.8"/>
    <material name="steel_blue" rgba="0.15 0.3 0.6 1" specular="0.5"/>
    <material name="rack_orange" rgba="0.9 0.45 0.1 1" specular="0.4"/>
    <material name="white" rgba="0.95 0.95 0.95 1"/>
    <material name="counter_top" rgba="0.25 0.25 0.27 1" specular="0.6"/>
    <material name="plant" rgba="0.2 0.5 0.22 1"/>
    <material name="terracotta" rgba="0.72 0.38 0.24 1"/>
    <material name="cardboard" rgba="0.75 0.6 0.4 1"/>
    <material name="pallet_wood" rgba="0.78 0.66 0.45 1"/>
    <material name="glass" rgba="0.6 0.8 0.9 0.35"/>
    <material name="hazard" rgba="0.95 0.8 0.1 1"/>
    <material name="rug" rgba="0.6 0.25 0.3 1"/>
    <material name="hidden_obstacle" rgba="1.0 0.35 0.0 1" emission="0.3"/>
    <!-- a flower pot: an octagonal frustum, given by its vertices (MuJoCo builds the convex hull) -->
    <mesh name="pot" vertex="0.2 0 0  0.141 0.141 0  0 0.2 0  -0.141 0.141 0  -0.2 0 0  -0.141 -0.141 0  0 -0.2 0  0.141 -0.141 0
                             0.26 0 0.45  0.184 0.184 0.45  0 0.26 0.45  -0.184 0.184 0.45  -0.26 0 0.45  -0.184 -0.184 0.45  0 -0.26 0.45  0.184 -0.184 0.45"/>
    <!-- a traffic cone: a square-based pyramid frustum -->
    <mesh name="cone" vertex="-0.2 -0.2 0  0.2 -0.2 0  0.2 0.2 0  -0.2 0.2 0  -0.04 -0.04 0.7  0.04 -0.04 0.7  0.04 0.04 0.7  -0.04 0.04 0.7"/>
  </asset>
  <default>
    <default class="wall">
      <geom type="box" material="wall"/>
    </default>
    <default class="furniture">
      <geom material="wood"/>
    </default>
  </default>
</mujoco>
