<?xml version="1.0"?>
<!--
  cabinet.urdf - a static cabinet with one drawer (ompl_manip demo environment / articulated object).
  Root link "base_link", no root joint: the program fixes it (a fixed root joint at the floor).
  Frame: origin on the floor at the centre of the footprint, +z up, the drawer opens towards +x.
  Body (base_link), 0.4 (x) x 0.5 (y) x 0.62 (z), front face x = 0.2:
    plinth x -0.2..0.2, y +-0.25, z 0..0.4 (solid); side walls y +-(0.23..0.25), z 0.4..0.6;
    back wall x -0.2..-0.18, z 0.4..0.6; top panel z 0.6..0.62 (its top face z = 0.62).
    Drawer cavity: x -0.18..0.2, y +-0.23, z 0.4..0.6.
  Drawer (link "drawer", prismatic joint "drawer_joint" along +x, 0 = closed .. 0.3 = open):
    frame at the centre of the inside bottom surface, at (0.02, 0, 0.415) in base_link when closed.
    In the drawer frame: bottom x -0.19..0.185, y +-0.22, z -0.01..0; side walls y +-(0.21..0.22)
    and back wall x -0.19..-0.18, 0.12 high (z 0..0.12); inside x -0.18..0.185, y +-0.21.
    Front panel x 0.185..0.205, y +-0.245, z -0.01..0.18. Handle bar x 0.235..0.255,
    y +-0.06, z 0.08..0.10, on two posts x 0.205..0.235 at y +-(0.05..0.06).
  Gaps to the body when closed: 5 mm below the bottom, 1 cm at the sides and the back, 5 mm
  between the front panel and the body's front face, 0.065 m above the walls.
  Inertia: approximate (box envelopes), body 20 kg, drawer 2 kg.
-->
<robot name="cabinet">
  <material name="cabinet_wood"><color rgba="0.6 0.45 0.3 1.0"/></material>
  <material name="drawer_wood"><color rgba="0.7 0.55 0.35 1.0"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.31" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="1.0573" ixy="0" ixz="0" iyy="0.9073" iyz="0" izz="0.6833"/>
    </inertial>
    <!-- plinth (solid lower body) -->
    <visual><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><box size="0.4 0.5 0.4"/></geometry><material name="cabinet_wood"/></visual>
    <collision><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><box size="0.4 0.5 0.4"/></geometry></collision>
    <!-- +y side wall -->
    <visual><origin xyz="0 0.24 0.5" rpy="0 0 0"/><geometry><box size="0.4 0.02 0.2"/></geometry><material name="cabinet_wood"/></visual>
    <collision><origin xyz="0 0.24 0.5" rpy="0 0 0"/><geometry><box size="0.4 0.02 0.2"/></geometry></collision>
    <!-- -y side wall -->
    <visual><origin xyz="0 -0.24 0.5" rpy="0 0 0"/><geometry><box size="0.4 0.02 0.2"/></geometry><material name="cabinet_wood"/></visual>
    <collision><origin xyz="0 -0.24 0.5" rpy="0 0 0"/><geometry><box size="0.4 0.02 0.2"/></geometry></collision>
    <!-- back wall -->
    <visual><origin xyz="-0.19 0 0.5" rpy="0 0 0"/><geometry><box size="0.02 0.46 0.2"/></geometry><material name="cabinet_wood"/></visual>
    <collision><origin xyz="-0.19 0 0.5" rpy="0 0 0"/><geometry><box size="0.02 0.46 0.2"/></geometry></collision>
    <!-- top panel -->
    <visual><origin xyz="0 0 0.61" rpy="0 0 0"/><geometry><box size="0.4 0.5 0.02"/></geometry><material name="cabinet_wood"/></visual>
    <collision><origin xyz="0 0 0.61" rpy="0 0 0"/><geometry><box size="0.4 0.5 0.02"/></geometry></collision>
  </link>
  <link name="drawer">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.04603" ixy="0" ixz="0" iyy="0.03268" iyz="0" izz="0.06668"/>
    </inertial>
    <!-- bottom -->
    <visual><origin xyz="-0.0025 0 -0.005" rpy="0 0 0"/><geometry><box size="0.375 0.44 0.01"/></geometry><material name="drawer_wood"/></visual>
    <collision><origin xyz="-0.0025 0 -0.005" rpy="0 0 0"/><geometry><box size="0.375 0.44 0.01"/></geometry></collision>
    <!-- +y wall -->
    <visual><origin xyz="-0.0025 0.215 0.06" rpy="0 0 0"/><geometry><box size="0.375 0.01 0.12"/></geometry><material name="drawer_wood"/></visual>
    <collision><origin xyz="-0.0025 0.215 0.06" rpy="0 0 0"/><geometry><box size="0.375 0.01 0.12"/></geometry></collision>
    <!-- -y wall -->
    <visual><origin xyz="-0.0025 -0.215 0.06" rpy="0 0 0"/><geometry><box size="0.375 0.01 0.12"/></geometry><material name="drawer_wood"/></visual>
    <collision><origin xyz="-0.0025 -0.215 0.06" rpy="0 0 0"/><geometry><box size="0.375 0.01 0.12"/></geometry></collision>
    <!-- back wall -->
    <visual><origin xyz="-0.185 0 0.06" rpy="0 0 0"/><geometry><box size="0.01 0.42 0.12"/></geometry><material name="drawer_wood"/></visual>
    <collision><origin xyz="-0.185 0 0.06" rpy="0 0 0"/><geometry><box size="0.01 0.42 0.12"/></geometry></collision>
    <!-- front panel -->
    <visual><origin xyz="0.195 0 0.085" rpy="0 0 0"/><geometry><box size="0.02 0.49 0.19"/></geometry><material name="drawer_wood"/></visual>
    <collision><origin xyz="0.195 0 0.085" rpy="0 0 0"/><geometry><box size="0.02 0.49 0.19"/></geometry></collision>
    <!-- handle bar -->
    <visual><origin xyz="0.245 0 0.09" rpy="0 0 0"/><geometry><box size="0.02 0.12 0.02"/></geometry><material name="drawer_wood"/></visual>
    <collision><origin xyz="0.245 0 0.09" rpy="0 0 0"/><geometry><box size="0.02 0.12 0.02"/></geometry></collision>
    <!-- +y handle post -->
    <visual><origin xyz="0.22 0.055 0.09" rpy="0 0 0"/><geometry><box size="0.03 0.01 0.02"/></geometry><material name="drawer_wood"/></visual>
    <collision><origin xyz="0.22 0.055 0.09" rpy="0 0 0"/><geometry><box size="0.03 0.01 0.02"/></geometry></collision>
    <!-- -y handle post -->
    <visual><origin xyz="0.22 -0.055 0.09" rpy="0 0 0"/><geometry><box size="0.03 0.01 0.02"/></geometry><material name="drawer_wood"/></visual>
    <collision><origin xyz="0.22 -0.055 0.09" rpy="0 0 0"/><geometry><box size="0.03 0.01 0.02"/></geometry></collision>
  </link>
  <joint name="drawer_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="drawer"/>
    <origin xyz="0.02 0 0.415" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.3" effort="50" velocity="0.5"/>
  </joint>
</robot>
