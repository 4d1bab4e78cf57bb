<?xml version="1.0"?>
<!--
  disc.urdf - a flat disc (short cylinder) for planar problems: radius 0.05 m, thickness
  0.02 m, 0.1 kg (ompl_manip demo object, e.g. pushed/carried by planar3 in the XY plane).
  Single root link; the planar (or floating) root joint is added by the loading program.
  Frame: origin at the disc centre, +z along the disc axis (= the plane normal of a planar
  problem; in the plane of planar3 the origin stays at z = 0).
  Inertia: solid cylinder, Ixx = Iyy = m (3 r^2 + h^2) / 12, Izz = m r^2 / 2.
-->
<robot name="disc">
  <material name="disc_orange"><color rgba="0.95 0.5 0.1 1.0"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.58333e-05" ixy="0" ixz="0" iyy="6.58333e-05" iyz="0" izz="0.000125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.02"/></geometry>
      <material name="disc_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.02"/></geometry>
    </collision>
  </link>
</robot>
