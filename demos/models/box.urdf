<?xml version="1.0"?>
<!--
  box.urdf - a graspable cube, 0.06 x 0.06 x 0.06 m, 0.2 kg (ompl_manip demo object).
  Single root link; the floating (or planar) root joint is added by the loading program.
  Frame: origin at the cube centre, axes along the cube edges
         (resting on a surface at z = 0: place the origin at z = 0.03).
  Inertia: solid cube, I = m a^2 / 6.
-->
<robot name="box">
  <material name="box_red"><color rgba="0.85 0.15 0.15 1.0"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00012" ixy="0" ixz="0" iyy="0.00012" iyz="0" izz="0.00012"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
      <material name="box_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
    </collision>
  </link>
</robot>
