<?xml version="1.0"?>
<!--
  arm7.urdf - a 7-DoF redundant arm similar to a KUKA LBR iiwa 7 R800, for ompl_manip demos.

  Written from scratch for ompl_manip from the published iiwa 7 R800 data-sheet geometry:
    base -> shoulder (joint 2 axis)  0.340 m
    shoulder -> elbow (joint 4 axis) 0.400 m
    elbow -> wrist (joint 6 axis)    0.400 m
    wrist -> flange                  0.126 m
  Joint axes (all link frames are parallel to link_0 at q = 0, the arm then points
  straight up along +z):  z, y, z, -y, z, y, z.
  Split of the segments between the joints (a choice, the data sheet only fixes the sums):
    link_0 -> joint_1 0.150, joint_1 -> joint_2 0.190   (0.340)
    joint_2 -> joint_3 0.210, joint_3 -> joint_4 0.190  (0.400)
    joint_4 -> joint_5 0.210, joint_5 -> joint_6 0.190  (0.400)
    joint_6 -> joint_7 0.081, joint_7 -> tool0   0.045  (0.126)
  Limits (data sheet): +-170, +-120, +-170, +-120, +-170, +-120, +-175 deg;
  max torque 176, 176, 110, 110, 110, 40, 40 Nm; max speed 98, 98, 100, 130, 140, 180, 180 deg/s.

  FRAMES
    link_0 : base, mounting plane at z = 0, +z up.
    link_i : origin on joint i (i = 1..7), parallel to link_0 at q = 0.
    tool0  : the flange, origin on the flange face, +z out of the flange
             (at q = 0: xyz = 0 0 1.266 in link_0).
  COLLISION: one cylinder per link along its +z, from its joint to the next joint (adjacent
  links touch at the joints, non-adjacent links are a full segment apart at q = 0).
  INERTIA: masses 5 (base), 4, 4, 3, 2.7, 1.7, 1.8, 0.3 kg; COM at the cylinder centre,
  inertia of the solid cylinder (approximate).
-->
<robot name="arm7">

  <material name="kuka_grey"><color rgba="0.85 0.85 0.85 1.0"/></material>
  <material name="kuka_orange"><color rgba="1.00 0.42 0.04 1.0"/></material>
  <material name="kuka_dark"><color rgba="0.25 0.25 0.25 1.0"/></material>

  <!-- ================================================================ link_0 (base)
       cylinder r 0.09, z 0 .. 0.14 -->
  <link name="link_0">
    <inertial>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.0182917" ixy="0" ixz="0" iyy="0.0182917" iyz="0" izz="0.02025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.14"/></geometry>
      <material name="kuka_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.14"/></geometry>
    </collision>
  </link>

  <joint name="joint_1" type="revolute">
    <parent link="link_0"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176.0" velocity="1.7104226669544429"/>
  </joint>

  <!-- ================================================================ link_1
       cylinder r 0.07, z 0 .. 0.19 (joint_1 -> joint_2) -->
  <link name="link_1">
    <inertial>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0169333" ixy="0" ixz="0" iyy="0.0169333" iyz="0" izz="0.0098"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19"/></geometry>
    </collision>
  </link>

  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176.0" velocity="1.7104226669544429"/>
  </joint>

  <!-- ================================================================ link_2
       cylinder r 0.07, z 0 .. 0.21 (joint_2 -> joint_3) -->
  <link name="link_2">
    <inertial>
      <origin xyz="0 0 0.105" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0196" ixy="0" ixz="0" iyy="0.0196" iyz="0" izz="0.0098"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.105" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.21"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.105" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.21"/></geometry>
    </collision>
  </link>

  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0 0.21" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110.0" velocity="1.7453292519943295"/>
  </joint>

  <!-- ================================================================ link_3
       cylinder r 0.065, z 0 .. 0.19 (joint_3 -> joint_4) -->
  <link name="link_3">
    <inertial>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.0121937" ixy="0" ixz="0" iyy="0.0121937" iyz="0" izz="0.0063375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.19"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.19"/></geometry>
    </collision>
  </link>

  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="110.0" velocity="2.2689280275926285"/>
  </joint>

  <!-- ================================================================ link_4
       cylinder r 0.065, z 0 .. 0.21 (joint_4 -> joint_5) -->
  <link name="link_4">
    <inertial>
      <origin xyz="0 0 0.105" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0127744" ixy="0" ixz="0" iyy="0.0127744" iyz="0" izz="0.00570375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.105" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.21"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.105" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.21"/></geometry>
    </collision>
  </link>

  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0.21" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110.0" velocity="2.443460952792061"/>
  </joint>

  <!-- ================================================================ link_5
       cylinder r 0.06, z 0 .. 0.19 (joint_5 -> joint_6) -->
  <link name="link_5">
    <inertial>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.00664417" ixy="0" ixz="0" iyy="0.00664417" iyz="0" izz="0.00306"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
    </collision>
  </link>

  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40.0" velocity="3.141592653589793"/>
  </joint>

  <!-- ================================================================ link_6
       cylinder r 0.055, z 0 .. 0.081 (joint_6 -> joint_7) -->
  <link name="link_6">
    <inertial>
      <origin xyz="0 0 0.0405" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.0023454" ixy="0" ixz="0" iyy="0.0023454" iyz="0" izz="0.0027225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0405" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.081"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0405" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.081"/></geometry>
    </collision>
  </link>

  <joint name="joint_7" type="revolute">
    <parent link="link_6"/>
    <child link="link_7"/>
    <origin xyz="0 0 0.081" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900767" upper="3.0543261909900767" effort="40.0" velocity="3.141592653589793"/>
  </joint>

  <!-- ================================================================ link_7 (flange body)
       cylinder r 0.04, z 0 .. 0.045 (joint_7 -> flange) -->
  <link name="link_7">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000170625" ixy="0" ixz="0" iyy="0.000170625" iyz="0" izz="0.00024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.045"/></geometry>
      <material name="kuka_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.045"/></geometry>
    </collision>
  </link>

  <joint name="link_7-tool0_fixed_joint" type="fixed">
    <parent link="link_7"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>

  <!-- ================================================================ tool0 (flange frame, no geometry) -->
  <link name="tool0"/>

</robot>
