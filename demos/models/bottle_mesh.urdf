<?xml version="1.0"?>
<!--
  bottle_mesh.urdf - the bottle of bottle.urdf (radius 0.03 m, length 0.2 m, 0.3 kg) as a mesh,
  to exercise mesh loading and URDF mesh scaling (ompl_manip demo object).
  meshes/bottle.obj is a closed unit cylinder (radius 1, z = -0.5 .. 0.5, 32 segments, generated
  by tools/make_meshes.py); the non-uniform scale "0.03 0.03 0.2" turns it into the bottle.
  The mesh path is relative to this file.
  Single root link; the floating (or planar) root joint is added by the loading program.
  Frame: origin at the cylinder centre, +z along the axis (standing at z = 0: origin at z = 0.1).
  Inertia: solid cylinder (same as bottle.urdf).
-->
<robot name="bottle_mesh">
  <material name="bottle_green"><color rgba="0.15 0.6 0.25 0.9"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0010675" ixy="0" ixz="0" iyy="0.0010675" iyz="0" izz="0.000135"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/bottle.obj" scale="0.03 0.03 0.2"/></geometry>
      <material name="bottle_green"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/bottle.obj" scale="0.03 0.03 0.2"/></geometry>
    </collision>
  </link>
</robot>
