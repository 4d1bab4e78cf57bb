<?xml version="1.0"?>
<!--
  planar3.urdf - a planar 3-link arm moving in the XY plane of base_link, for ompl_manip demos.

  All joint axes are +z; at q = 0 the arm is stretched along +X of base_link.
    j1 : continuous (unbounded, SO(2)), base_link -> link1, at the origin
    j2 : revolute [-pi, pi],            link1 -> link2, at x = 0.5 of link1
    j3 : revolute [-pi, pi],            link2 -> link3, at x = 0.4 of link2
    hand_fixed_joint : fixed,           link3 -> hand,  at x = 0.3 of link3
  Link lengths 0.5, 0.4, 0.3 m; each link is a box of cross-section 0.05 x 0.05 m spanning
  x = 0 .. length of its own frame, centred on the plane z = 0 (z = -0.025 .. 0.025).

  FRAMES
    base_link : the plane of motion is z = 0; a pedestal cylinder (r 0.06) lies below it,
                z = -0.08 .. -0.03, so it never meets the moving links.
    linkN     : origin on joint jN, +X along the link.
    hand      : the tip of link3 (x = 0.3), +X pointing out of the tip along the link,
                +Z = the plane normal. No collision geometry (a grasped object can be attached
                in front of the tip, e.g. a disc of radius r at xyz = "r 0 0" of hand).
  Inertia: link masses 1.0, 0.8, 0.6 kg (solid boxes), hand 0.05 kg, base 1.0 kg.
-->
<robot name="planar3">

  <material name="p_grey"><color rgba="0.6 0.6 0.6 1.0"/></material>
  <material name="p_red"><color rgba="0.8 0.2 0.2 1.0"/></material>
  <material name="p_green"><color rgba="0.2 0.7 0.3 1.0"/></material>
  <material name="p_blue"><color rgba="0.2 0.3 0.8 1.0"/></material>

  <!-- ================================================================ base_link -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 -0.055" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.00110833" ixy="0" ixz="0" iyy="0.00110833" iyz="0" izz="0.0018"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
      <material name="p_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
    </collision>
  </link>

  <joint name="j1" type="continuous">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="50.0" velocity="2.0"/>
  </joint>

  <!-- ================================================================ link1: 0.5 m -->
  <link name="link1">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.000416667" ixy="0" ixz="0" iyy="0.0210417" iyz="0" izz="0.0210417"/>
    </inertial>
    <visual>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry><box size="0.5 0.05 0.05"/></geometry>
      <material name="p_red"/>
    </visual>
    <collision>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry><box size="0.5 0.05 0.05"/></geometry>
    </collision>
  </link>

  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="30.0" velocity="2.0"/>
  </joint>

  <!-- ================================================================ link2: 0.4 m -->
  <link name="link2">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.000333333" ixy="0" ixz="0" iyy="0.0108333" iyz="0" izz="0.0108333"/>
    </inertial>
    <visual>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.05 0.05"/></geometry>
      <material name="p_green"/>
    </visual>
    <collision>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.05 0.05"/></geometry>
    </collision>
  </link>

  <joint name="j3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="15.0" velocity="2.0"/>
  </joint>

  <!-- ================================================================ link3: 0.3 m -->
  <link name="link3">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00025" ixy="0" ixz="0" iyy="0.004625" iyz="0" izz="0.004625"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.05 0.05"/></geometry>
      <material name="p_blue"/>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.05 0.05"/></geometry>
    </collision>
  </link>

  <joint name="hand_fixed_joint" type="fixed">
    <parent link="link3"/>
    <child link="hand"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ================================================================ hand (tip frame, visual marker only) -->
  <link name="hand">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="p_grey"/>
    </visual>
  </link>

</robot>
