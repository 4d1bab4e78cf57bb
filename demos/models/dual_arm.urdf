<?xml version="1.0"?>
<!--
  dual_arm.urdf - a Baxter-like dual-arm robot (fixed pedestal and torso, two 7-DoF arms, a
  parallel-jaw gripper with fixed jaws on each arm), for ompl_manip demos.

  Written from scratch for ompl_manip. Proportions from the published Rethink Baxter data
  (shoulder-elbow ~0.37 m, elbow-wrist ~0.37 m, wrist-flange ~0.23 m; joint ranges, speeds and
  torques of the same order), joint layout of arm7.urdf (axes z, y, z, -y, z, y, z; all link
  frames parallel to the arm's mount at q = 0, the arm then pointing straight up). Baxter's
  0.069 m offsets at the shoulder and the elbow are left out, and the joint ranges are made
  symmetric about q = 0 (our choices).

  BASE (root link base_link, fixed; floor at z = 0, +x forward, +y to the robot's left, +z up)
    pedestal cylinder r 0.15, z 0 .. 0.75; torso box X +-0.12, Y +-0.17, Z 0.75 .. 1.10;
    shoulder brackets X +-0.075, Y +-(0.17 .. 0.325), Z 0.90 .. 0.95. 60 kg (box envelope inertia).

  ARMS (prefix left_ / right_; identical axes; the right arm is the left one mirrored in y = 0)
    joint  | parent -> child      | origin xyz (rpy 0)  | axis | limit [rad] | effort [Nm] | vel [rad/s]
    s0     | base_link -> link_1  | 0 +-0.25 0.95       | z    | +-1.7016    | 50          | 1.5
    s1     | link_1 -> link_2     | 0 0 0.10            | y    | +-2.147     | 50          | 1.5
    e0     | link_2 -> link_3     | 0 0 0.19            | z    | +-3.0541    | 50          | 1.5
    e1     | link_3 -> link_4     | 0 0 0.18            | -y   | +-2.618     | 50          | 1.5
    w0     | link_4 -> link_5     | 0 0 0.19            | z    | +-3.059     | 15          | 4.0
    w1     | link_5 -> link_6     | 0 0 0.18            | y    | +-2.094     | 15          | 4.0
    w2     | link_6 -> link_7     | 0 0 0.14            | z    | +-3.059     | 15          | 4.0
    link_7 -> tool0 fixed, xyz 0 0 0.09 (the flange face, +z out of the flange).
    Shoulder (s1 axis) at z = 1.05; s1 -> e1 0.37, e1 -> w1 0.37, w1 -> flange 0.23.
    Mirror: the right arm at (-q_s0, q_s1, -q_e0, q_e1, -q_w0, q_w1, -q_w2) is the left arm at
    q mirrored in y = 0 (rotations about z change sign under the mirror, those about y do not).
    One cylinder per link along its +z from its joint to the next: radii 0.075, 0.07, 0.065,
    0.06, 0.055, 0.05, 0.04 (link_7: z 0 .. 0.085, 5 mm short of the flange);
    masses 5.7, 3.2, 4.3, 2.1, 2.2, 1.6, 0.35 kg (Baxter's), solid-cylinder inertia.

  GRIPPERS (as ur5.urdf's): gripper_link fixed to tool0 at rpy 0 -pi/2 0 (its +X = tool0 +z,
    +Y = tool0 +y, +Z = tool0 -x); palm X 0 .. 0.04, Y +-0.025, Z +-0.055 (0.4 kg);
    finger_1_link / finger_2_link (frames = gripper_link, 0.05 kg each): X 0.04 .. 0.10,
    Y +-0.01, Z +(0.045 .. 0.055) / -(0.045 .. 0.055); opening 0.09 m (fixed jaws).
    Grasp frame (dual_arm.srdf, left_gripper / right_gripper): xyz 0.07 0 0 in gripper_link
    (= 0 0 0.07 in tool0), X = approach axis between the fingers, Z through both finger pads.
    At q = 0 the grasp frames are at (0, +-0.25, 2.09); with s1 = +pi/2 (others 0) the arm is
    horizontal along +x and its grasp frame is at (1.04, +-0.25, 1.05).
-->
<robot name="dual_arm">
  <material name="dark"><color rgba="0.20 0.20 0.20 1.0"/></material>
  <material name="grey"><color rgba="0.75 0.75 0.75 1.0"/></material>
  <material name="red"><color rgba="0.70 0.10 0.10 1.0"/></material>

  <!-- ================================================================ base_link (pedestal, torso, shoulder brackets) -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.55" rpy="0 0 0"/>
      <mass value="60"/>
      <inertia ixx="6.628" ixy="0" ixz="0" iyy="6.628" iyz="0" izz="1.156"/>
    </inertial>
    <!-- pedestal: r 0.15, z 0 .. 0.75 -->
    <visual>
      <origin xyz="0 0 0.375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.75"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.75"/></geometry>
    </collision>
    <!-- torso: X +-0.12, Y +-0.17, Z 0.75 .. 1.10 -->
    <visual>
      <origin xyz="0 0 0.925" rpy="0 0 0"/>
      <geometry><box size="0.24 0.34 0.35"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.925" rpy="0 0 0"/>
      <geometry><box size="0.24 0.34 0.35"/></geometry>
    </collision>
    <!-- left shoulder bracket: X +-0.075, Y (0.17 .. 0.325), Z 0.90 .. 0.95 -->
    <visual>
      <origin xyz="0 0.2475 0.925" rpy="0 0 0"/>
      <geometry><box size="0.15 0.155 0.05"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0.2475 0.925" rpy="0 0 0"/>
      <geometry><box size="0.15 0.155 0.05"/></geometry>
    </collision>
    <!-- right shoulder bracket: X +-0.075, Y -(0.17 .. 0.325), Z 0.90 .. 0.95 -->
    <visual>
      <origin xyz="0 -0.2475 0.925" rpy="0 0 0"/>
      <geometry><box size="0.15 0.155 0.05"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 -0.2475 0.925" rpy="0 0 0"/>
      <geometry><box size="0.15 0.155 0.05"/></geometry>
    </collision>
  </link>

  <joint name="left_s0" type="revolute">
    <parent link="base_link"/>
    <child link="left_link_1"/>
    <origin xyz="0 0.25 0.95" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7016" upper="1.7016" effort="50" velocity="1.5"/>
  </joint>

  <!-- ================================================================ left_link_1: cylinder r 0.075, z 0 .. 0.1 -->
  <link name="left_link_1">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="5.7"/>
      <inertia ixx="0.0127656" ixy="0" ixz="0" iyy="0.0127656" iyz="0" izz="0.0160313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.1"/></geometry>
    </collision>
  </link>

  <joint name="left_s1" type="revolute">
    <parent link="left_link_1"/>
    <child link="left_link_2"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.147" upper="2.147" effort="50" velocity="1.5"/>
  </joint>

  <!-- ================================================================ left_link_2: cylinder r 0.07, z 0 .. 0.19 -->
  <link name="left_link_2">
    <inertial>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.0135467" ixy="0" ixz="0" iyy="0.0135467" iyz="0" izz="0.00784"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19"/></geometry>
    </collision>
  </link>

  <joint name="left_e0" type="revolute">
    <parent link="left_link_2"/>
    <child link="left_link_3"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0541" upper="3.0541" effort="50" velocity="1.5"/>
  </joint>

  <!-- ================================================================ left_link_3: cylinder r 0.065, z 0 .. 0.18 -->
  <link name="left_link_3">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="4.3"/>
      <inertia ixx="0.0161519" ixy="0" ixz="0" iyy="0.0161519" iyz="0" izz="0.00908375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.18"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.18"/></geometry>
    </collision>
  </link>

  <joint name="left_e1" type="revolute">
    <parent link="left_link_3"/>
    <child link="left_link_4"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.618" upper="2.618" effort="50" velocity="1.5"/>
  </joint>

  <!-- ================================================================ left_link_4: cylinder r 0.06, z 0 .. 0.19 -->
  <link name="left_link_4">
    <inertial>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <mass value="2.1"/>
      <inertia ixx="0.0082075" ixy="0" ixz="0" iyy="0.0082075" iyz="0" izz="0.00378"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
    </collision>
  </link>

  <joint name="left_w0" type="revolute">
    <parent link="left_link_4"/>
    <child link="left_link_5"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4"/>
  </joint>

  <!-- ================================================================ left_link_5: cylinder r 0.055, z 0 .. 0.18 -->
  <link name="left_link_5">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.00760375" ixy="0" ixz="0" iyy="0.00760375" iyz="0" izz="0.0033275"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.18"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.18"/></geometry>
    </collision>
  </link>

  <joint name="left_w1" type="revolute">
    <parent link="left_link_5"/>
    <child link="left_link_6"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094" upper="2.094" effort="15" velocity="4"/>
  </joint>

  <!-- ================================================================ left_link_6: cylinder r 0.05, z 0 .. 0.14 -->
  <link name="left_link_6">
    <inertial>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00361333" ixy="0" ixz="0" iyy="0.00361333" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
    </collision>
  </link>

  <joint name="left_w2" type="revolute">
    <parent link="left_link_6"/>
    <child link="left_link_7"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4"/>
  </joint>

  <!-- ================================================================ left_link_7: cylinder r 0.04, z 0 .. 0.085 -->
  <link name="left_link_7">
    <inertial>
      <origin xyz="0 0 0.0425" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.000350729" ixy="0" ixz="0" iyy="0.000350729" iyz="0" izz="0.00028"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0425" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.085"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0425" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.085"/></geometry>
    </collision>
  </link>

  <joint name="left_link_7-tool0_fixed_joint" type="fixed">
    <parent link="left_link_7"/>
    <child link="left_tool0"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
  </joint>

  <!-- ================================================================ left_tool0 (flange frame, no geometry) -->
  <link name="left_tool0"/>

  <joint name="left_tool0-gripper_fixed_joint" type="fixed">
    <parent link="left_tool0"/>
    <child link="left_gripper_link"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/>
  </joint>

  <!-- ================================================================ left_gripper_link (palm): X 0 .. 0.04, Y +-0.025, Z +-0.055 -->
  <link name="left_gripper_link">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000486667" ixy="0" ixz="0" iyy="0.000456667" iyz="0" izz="0.000136667"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.05 0.11"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.05 0.11"/></geometry>
    </collision>
  </link>

  <joint name="left_gripper_link-finger_1_fixed_joint" type="fixed">
    <parent link="left_gripper_link"/>
    <child link="left_finger_1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ================================================================ left_finger_1_link: X 0.04 .. 0.10, Y +-0.01, Z +(0.045 .. 0.055) -->
  <link name="left_finger_1_link">
    <inertial>
      <origin xyz="0.07 0 0.05" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.08333e-06" ixy="0" ixz="0" iyy="1.54167e-05" iyz="0" izz="1.66667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.07 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.07 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
    </collision>
  </link>

  <joint name="left_gripper_link-finger_2_fixed_joint" type="fixed">
    <parent link="left_gripper_link"/>
    <child link="left_finger_2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ================================================================ left_finger_2_link: X 0.04 .. 0.10, Y +-0.01, Z -(0.045 .. 0.055) -->
  <link name="left_finger_2_link">
    <inertial>
      <origin xyz="0.07 0 -0.05" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.08333e-06" ixy="0" ixz="0" iyy="1.54167e-05" iyz="0" izz="1.66667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.07 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.07 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
    </collision>
  </link>

  <joint name="right_s0" type="revolute">
    <parent link="base_link"/>
    <child link="right_link_1"/>
    <origin xyz="0 -0.25 0.95" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7016" upper="1.7016" effort="50" velocity="1.5"/>
  </joint>

  <!-- ================================================================ right_link_1: cylinder r 0.075, z 0 .. 0.1 -->
  <link name="right_link_1">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="5.7"/>
      <inertia ixx="0.0127656" ixy="0" ixz="0" iyy="0.0127656" iyz="0" izz="0.0160313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.1"/></geometry>
    </collision>
  </link>

  <joint name="right_s1" type="revolute">
    <parent link="right_link_1"/>
    <child link="right_link_2"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.147" upper="2.147" effort="50" velocity="1.5"/>
  </joint>

  <!-- ================================================================ right_link_2: cylinder r 0.07, z 0 .. 0.19 -->
  <link name="right_link_2">
    <inertial>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.0135467" ixy="0" ixz="0" iyy="0.0135467" iyz="0" izz="0.00784"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19"/></geometry>
    </collision>
  </link>

  <joint name="right_e0" type="revolute">
    <parent link="right_link_2"/>
    <child link="right_link_3"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0541" upper="3.0541" effort="50" velocity="1.5"/>
  </joint>

  <!-- ================================================================ right_link_3: cylinder r 0.065, z 0 .. 0.18 -->
  <link name="right_link_3">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="4.3"/>
      <inertia ixx="0.0161519" ixy="0" ixz="0" iyy="0.0161519" iyz="0" izz="0.00908375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.18"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.18"/></geometry>
    </collision>
  </link>

  <joint name="right_e1" type="revolute">
    <parent link="right_link_3"/>
    <child link="right_link_4"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.618" upper="2.618" effort="50" velocity="1.5"/>
  </joint>

  <!-- ================================================================ right_link_4: cylinder r 0.06, z 0 .. 0.19 -->
  <link name="right_link_4">
    <inertial>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <mass value="2.1"/>
      <inertia ixx="0.0082075" ixy="0" ixz="0" iyy="0.0082075" iyz="0" izz="0.00378"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
    </collision>
  </link>

  <joint name="right_w0" type="revolute">
    <parent link="right_link_4"/>
    <child link="right_link_5"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4"/>
  </joint>

  <!-- ================================================================ right_link_5: cylinder r 0.055, z 0 .. 0.18 -->
  <link name="right_link_5">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.00760375" ixy="0" ixz="0" iyy="0.00760375" iyz="0" izz="0.0033275"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.18"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.18"/></geometry>
    </collision>
  </link>

  <joint name="right_w1" type="revolute">
    <parent link="right_link_5"/>
    <child link="right_link_6"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094" upper="2.094" effort="15" velocity="4"/>
  </joint>

  <!-- ================================================================ right_link_6: cylinder r 0.05, z 0 .. 0.14 -->
  <link name="right_link_6">
    <inertial>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00361333" ixy="0" ixz="0" iyy="0.00361333" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
    </collision>
  </link>

  <joint name="right_w2" type="revolute">
    <parent link="right_link_6"/>
    <child link="right_link_7"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4"/>
  </joint>

  <!-- ================================================================ right_link_7: cylinder r 0.04, z 0 .. 0.085 -->
  <link name="right_link_7">
    <inertial>
      <origin xyz="0 0 0.0425" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.000350729" ixy="0" ixz="0" iyy="0.000350729" iyz="0" izz="0.00028"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0425" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.085"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0425" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.085"/></geometry>
    </collision>
  </link>

  <joint name="right_link_7-tool0_fixed_joint" type="fixed">
    <parent link="right_link_7"/>
    <child link="right_tool0"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
  </joint>

  <!-- ================================================================ right_tool0 (flange frame, no geometry) -->
  <link name="right_tool0"/>

  <joint name="right_tool0-gripper_fixed_joint" type="fixed">
    <parent link="right_tool0"/>
    <child link="right_gripper_link"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/>
  </joint>

  <!-- ================================================================ right_gripper_link (palm): X 0 .. 0.04, Y +-0.025, Z +-0.055 -->
  <link name="right_gripper_link">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000486667" ixy="0" ixz="0" iyy="0.000456667" iyz="0" izz="0.000136667"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.05 0.11"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.05 0.11"/></geometry>
    </collision>
  </link>

  <joint name="right_gripper_link-finger_1_fixed_joint" type="fixed">
    <parent link="right_gripper_link"/>
    <child link="right_finger_1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ================================================================ right_finger_1_link: X 0.04 .. 0.10, Y +-0.01, Z +(0.045 .. 0.055) -->
  <link name="right_finger_1_link">
    <inertial>
      <origin xyz="0.07 0 0.05" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.08333e-06" ixy="0" ixz="0" iyy="1.54167e-05" iyz="0" izz="1.66667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.07 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.07 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
    </collision>
  </link>

  <joint name="right_gripper_link-finger_2_fixed_joint" type="fixed">
    <parent link="right_gripper_link"/>
    <child link="right_finger_2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ================================================================ right_finger_2_link: X 0.04 .. 0.10, Y +-0.01, Z -(0.045 .. 0.055) -->
  <link name="right_finger_2_link">
    <inertial>
      <origin xyz="0.07 0 -0.05" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.08333e-06" ixy="0" ixz="0" iyy="1.54167e-05" iyz="0" izz="1.66667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.07 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.07 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
    </collision>
  </link>

</robot>
