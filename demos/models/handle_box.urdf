<?xml version="1.0"?>
<!--
  handle_box.urdf - a graspable box, 0.06 (x) x 0.06 (y) x 0.10 (z) m, 0.2 kg (ompl_manip demo
  object for rearrangement and the drawer); its handles and contacts are in handle_box.srdf.
  Single root link; the floating (or planar) root joint is added by the loading program.
  Frame: origin at the box centre, axes along the edges (standing upright on a surface at z = 0:
  place the origin at z = 0.05).
  Inertia: solid box, Ixx = Iyy = m (0.06^2 + 0.10^2) / 12, Izz = m (0.06^2 + 0.06^2) / 12.
-->
<robot name="handle_box">
  <material name="handle_box_blue"><color rgba="0.15 0.3 0.85 1.0"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.000226667" ixy="0" ixz="0" iyy="0.000226667" iyz="0" izz="0.00012"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.1"/></geometry>
      <material name="handle_box_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.1"/></geometry>
    </collision>
  </link>
</robot>
