<?xml version="1.0"?>
<!--
  bottle.urdf - a bottle as a primitive cylinder, radius 0.03 m, length 0.2 m, 0.3 kg
  (ompl_manip demo object; bottle_mesh.urdf is the same object as a scaled OBJ mesh).
  Single root link; the floating (or planar) root joint is added by the loading program.
  Frame: origin at the cylinder centre, +z along the cylinder axis
         (standing on a surface at z = 0: place the origin at z = 0.1).
  Inertia: solid cylinder, Ixx = Iyy = m (3 r^2 + h^2) / 12, Izz = m r^2 / 2.
-->
<robot name="bottle">
  <material name="bottle_green"><color rgba="0.15 0.6 0.25 0.9"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0010675" ixy="0" ixz="0" iyy="0.0010675" iyz="0" izz="0.000135"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.2"/></geometry>
      <material name="bottle_green"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.2"/></geometry>
    </collision>
  </link>
</robot>
