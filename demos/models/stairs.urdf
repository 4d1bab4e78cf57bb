<?xml version="1.0"?>
<!--
  stairs.urdf - a static staircase of two steps rising along +x (ompl_manip demo environment).
  Single root link "base_link"; the program places it with a fixed pose (no joint here).
  Frame: on the floor (z = 0) at the foot of the first step, centred in y; +x up the stairs, +z up.
  Rise 0.10 m, tread (depth) 0.30 m, width 1.0 m (y in [-0.5, 0.5]); two solid boxes down to z = 0:
    step 1: x 0 .. 0.30, z 0 .. 0.10 (top at z = 0.10), box centred at (0.15, 0, 0.05);
    step 2: x 0.30 .. 0.60, z 0 .. 0.20 (top at z = 0.20), box centred at (0.45, 0, 0.10).
  Inertia: 45 kg (wood, 500 kg/m^3: 15 kg and 30 kg), the two solid boxes about their common
  centre of mass (0.35, 0, 0.083333) (parallel-axis theorem; ixz = -sum m dx dz = -0.15).
  Documentation (stairs.srdf): contacts "step1" and "step2" on the tops, inset 1 cm, normal +z.
-->
<robot name="stairs">
  <material name="wood"><color rgba="0.65 0.45 0.25 1.0"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0.35 0 0.0833333" rpy="0 0 0"/>
      <mass value="45"/>
      <inertia ixx="3.8875" ixy="0" ixz="-0.15" iyy="1.375" iyz="0" izz="4.9875"/>
    </inertial>
    <!-- step 1: x 0 .. 0.30, y +-0.5, z 0 .. 0.10 -->
    <visual>
      <origin xyz="0.15 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.3 1 0.1"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0.15 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.3 1 0.1"/></geometry>
    </collision>
    <!-- step 2: x 0.30 .. 0.60, y +-0.5, z 0 .. 0.20 -->
    <visual>
      <origin xyz="0.45 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.3 1 0.2"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0.45 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.3 1 0.2"/></geometry>
    </collision>
  </link>
</robot>
