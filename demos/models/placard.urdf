<?xml version="1.0"?>
<!--
  placard.urdf - a plate on a pole, with a small foot so that it can stand (ompl_manip demo
  object for two-hand regrasps); its handles and contact are in placard.srdf.
  Single root link; the floating root joint is added by the loading program.
  Frame: origin on the pole's axis at the middle of the pole, +z along the pole towards the plate.
  Pole: cylinder r 0.015, length 0.5, z -0.25..0.25.
  Plate: 0.01 (x) x 0.4 (y) x 0.3 (z), above the pole: x +-0.005, y +-0.2, z 0.25..0.55.
  Foot: 0.12 x 0.12 x 0.01 under the pole, z -0.26..-0.25 (standing on a surface at z = 0:
        place the origin at z = 0.26).
  Inertia: plate 0.5 + pole 0.3 + foot 0.2 = 1.0 kg, COM z = (0.5 * 0.4 - 0.2 * 0.255) / 1.0
           = 0.149; tensor of the enclosing solid box 0.12 x 0.4 x 0.81 (approximation).
-->
<robot name="placard">
  <material name="placard_white"><color rgba="0.95 0.95 0.9 1.0"/></material>
  <material name="placard_pole"><color rgba="0.4 0.3 0.2 1.0"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.149" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.068008" ixy="0" ixz="0" iyy="0.055876" iyz="0" izz="0.014533"/>
    </inertial>
    <!-- pole -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.5"/></geometry>
      <material name="placard_pole"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.5"/></geometry>
    </collision>
    <!-- plate -->
    <visual>
      <origin xyz="0 0 0.4" rpy="0 0 0"/>
      <geometry><box size="0.01 0.4 0.3"/></geometry>
      <material name="placard_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.4" rpy="0 0 0"/>
      <geometry><box size="0.01 0.4 0.3"/></geometry>
    </collision>
    <!-- foot -->
    <visual>
      <origin xyz="0 0 -0.255" rpy="0 0 0"/>
      <geometry><box size="0.12 0.12 0.01"/></geometry>
      <material name="placard_pole"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.255" rpy="0 0 0"/>
      <geometry><box size="0.12 0.12 0.01"/></geometry>
    </collision>
  </link>
</robot>
