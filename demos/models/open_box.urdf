<?xml version="1.0"?>
<!--
  open_box.urdf - an open-top container (ompl_manip demo environment / placement target).
  Single root link "base_link"; the program places it (fixed or free root joint, not here).
  Frame: origin at the centre of the FLOOR'S TOP SURFACE (z = 0 is where contents rest), +z up.
  Floor: 0.3 x 0.3 x 0.01 m, z = -0.01 .. 0 (centred at z = -0.005).
  Walls: 0.01 m thick, 0.15 m high, standing on the floor's edge (z = 0 .. 0.15):
         +-Y walls 0.30 x 0.01, centred at y = +-0.145;
         +-X walls 0.01 x 0.28 (between the Y walls), centred at x = +-0.145.
  Inside (free) volume: 0.28 x 0.28 x 0.15 m, open at the top (z = 0.15).
  Inertia: 0.5 kg, approximate (box envelope).
-->
<robot name="open_box">
  <material name="cardboard"><color rgba="0.75 0.6 0.4 1.0"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00481667" ixy="0" ixz="0" iyy="0.00481667" iyz="0" izz="0.0075"/>
    </inertial>

    <!-- floor -->
    <visual>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.01"/></geometry>
      <material name="cardboard"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.01"/></geometry>
    </collision>

    <!-- wall +Y -->
    <visual>
      <origin xyz="0 0.145 0.075" rpy="0 0 0"/>
      <geometry><box size="0.3 0.01 0.15"/></geometry>
      <material name="cardboard"/>
    </visual>
    <collision>
      <origin xyz="0 0.145 0.075" rpy="0 0 0"/>
      <geometry><box size="0.3 0.01 0.15"/></geometry>
    </collision>
    <!-- wall -Y -->
    <visual>
      <origin xyz="0 -0.145 0.075" rpy="0 0 0"/>
      <geometry><box size="0.3 0.01 0.15"/></geometry>
      <material name="cardboard"/>
    </visual>
    <collision>
      <origin xyz="0 -0.145 0.075" rpy="0 0 0"/>
      <geometry><box size="0.3 0.01 0.15"/></geometry>
    </collision>
    <!-- wall +X -->
    <visual>
      <origin xyz="0.145 0 0.075" rpy="0 0 0"/>
      <geometry><box size="0.01 0.28 0.15"/></geometry>
      <material name="cardboard"/>
    </visual>
    <collision>
      <origin xyz="0.145 0 0.075" rpy="0 0 0"/>
      <geometry><box size="0.01 0.28 0.15"/></geometry>
    </collision>
    <!-- wall -X -->
    <visual>
      <origin xyz="-0.145 0 0.075" rpy="0 0 0"/>
      <geometry><box size="0.01 0.28 0.15"/></geometry>
      <material name="cardboard"/>
    </visual>
    <collision>
      <origin xyz="-0.145 0 0.075" rpy="0 0 0"/>
      <geometry><box size="0.01 0.28 0.15"/></geometry>
    </collision>
  </link>
</robot>
