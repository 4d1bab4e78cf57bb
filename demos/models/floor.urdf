<?xml version="1.0"?>
<!--
  floor.urdf - a static floor slab (ompl_manip demo environment) for the humanoid.
  Single root link "base_link"; the program places it with a fixed pose (no joint here).
  Frame: origin at the centre of the TOP SURFACE (z = 0 is the walking surface), +z up.
  Slab: 4 x 4 x 0.05 m, x, y in [-2, 2], z = -0.05 .. 0 (box centred at z = -0.025).
  Inertia: 400 kg (a 0.8 m^3 wooden platform, 500 kg/m^3), solid box about its centre.
  Documentation (floor.srdf): contact "surface", the whole top face, normal +z.
-->
<robot name="floor">
  <material name="floor_grey"><color rgba="0.55 0.55 0.50 1.0"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="400"/>
      <inertia ixx="533.417" ixy="0" ixz="0" iyy="533.417" iyz="0" izz="1066.67"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="4 4 0.05"/></geometry>
      <material name="floor_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="4 4 0.05"/></geometry>
    </collision>
  </link>
</robot>
