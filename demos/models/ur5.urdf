<?xml version="1.0"?>
<!--
  ur5.urdf - a UR5-like 6-DoF arm with a simple parallel-jaw gripper, for ompl_manip demos.

  Written from scratch for ompl_manip from the published UR5 standard DH parameters
  (Universal Robots, "DH parameters for calculations of kinematics and dynamics"):

      i |  d_i [m]  |  a_i [m]  | alpha_i [rad] | mass [kg]
      1 | 0.089159  |  0        |  pi/2         | 3.7
      2 | 0         | -0.425    |  0            | 8.393
      3 | 0         | -0.39225  |  0            | 2.275
      4 | 0.10915   |  0        |  pi/2         | 1.219
      5 | 0.09465   |  0        | -pi/2         | 1.219
      6 | 0.0823    |  0        |  0            | 0.1879

  KINEMATIC CONSTRUCTION (exact DH equivalence)
    A_i(theta_i) = Rz(theta_i) * Tz(d_i) * Tx(a_i) * Rx(alpha_i)
    URDF joint transform = T(origin) * Rot(axis, q), with every axis = +z of its joint frame.
    * shoulder_pan_joint has the identity origin;
    * the origin of joint i+1 (i = 1..5) is  Tz(d_i) Tx(a_i) Rx(alpha_i)  of link i,
      i.e. xyz="a_i 0 d_i" rpy="alpha_i 0 0";
    * tool0 (fixed joint) gets the last one, Tz(d_6) = xyz="0 0 0.0823".
    Hence  T_base_link^tool0(theta) = A1(theta1) * ... * A6(theta6)  exactly
    (verified by tools/check_ur5_dh.py). The frame of link i is DH frame i-1 rotated by theta_i,
    so every link frame has its own joint axis as +z.
    At theta = 0 the arm is stretched along -X of base_link at shoulder height, with the
    wrist pointing down (-Z) and tool0's +z along -Y of base_link. A common "ready" pose is
    theta = (0, -pi/2, pi/2, -pi/2, -pi/2, 0): upper arm vertical, forearm horizontal,
    tool0 +z pointing down (-Z of base_link).

  FRAMES
    base_link : mounting plane at z = 0, +z up, joint 1 axis = +z.
    tool0     : the flange (ISO 9409 style): origin at the flange face, +z out of the flange.
    gripper_link (fixed to tool0, xyz="0 0 0" rpy="0 -pi/2 0"): its
      +X = tool0 +z (the approach direction, out of the palm, fingers extend along +X),
      +Y = tool0 +y,
      +Z = tool0 -x (the closing axis: the fingers sit at +Z and -Z).
      gripper_link holds the palm: X 0..0.04, Y +-0.025, Z +-0.055 (0.4 kg).
      left_finger_link / right_finger_link (fixed to gripper_link, identical frames, 0.05 kg each)
      hold the fingers: X 0.04..0.10, Y +-0.01, Z +(0.045..0.055) resp. -(0.045..0.055).
      Opening between the finger pads: 0.09 m (fixed, the jaws are not actuated).

  GRASP FRAME (not a link; thesis convention: X = approach axis, Z = possible rotation axis)
    Centre of the finger pads, between the fingers:
      relative to tool0       : xyz="0 0 0.07"  rpy="0 -1.5707963267948966 0"
      relative to gripper_link: xyz="0.07 0 0"  rpy="0 0 0"
    X points out of the palm between the fingers (= tool0 +z); Z is the axis through both
    finger pads (= tool0 -x), about which a grasped object may rotate; Y = Z x X (= tool0 +y).

  COLLISION / INERTIA
    Primitive shapes only (cylinders, boxes) of roughly UR5 size. The joint housings of
    non-adjacent links are kept apart at theta = 0 and at the ready pose (see
    tools/check_models.py); links connected by a joint may overlap. The palm is 2.3 mm
    clear of wrist_3_link (they are not directly adjacent: tool0 sits in between).
    Masses and centres of mass are the published UR5 values (COM transformed from DH frame i
    into the URDF frame of link i); inertia tensors are those of solid primitives enclosing
    each link (approximate). base_link: 4.0 kg (not in the DH table; it is fixed anyway);
    gripper 0.5 kg in all.
    Limits: +-2pi (elbow +-pi); effort 150 Nm (joints 1-3) / 28 Nm (wrists); velocity pi rad/s.
-->
<robot name="ur5">

  <material name="ur_grey"><color rgba="0.75 0.75 0.75 1.0"/></material>
  <material name="ur_blue"><color rgba="0.35 0.55 0.80 1.0"/></material>
  <material name="ur_dark"><color rgba="0.20 0.20 0.20 1.0"/></material>

  <!-- ================================================================ base_link -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0063" ixy="0" ixz="0" iyy="0.0063" iyz="0" izz="0.01125"/>
    </inertial>
    <!-- base disc: r 0.075, z 0 .. 0.045 -->
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.045"/></geometry>
      <material name="ur_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.045"/></geometry>
    </collision>
  </link>

  <!-- A1: Rz(theta1), identity origin -->
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.141592653589793"/>
  </joint>

  <!-- ================================================================ shoulder_link
       frame: base origin, +z = joint 1 axis; joint 2 sits at z = d1 with axis -y. -->
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 -0.00193 0.063549" rpy="0 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.00666493" ixy="0" ixz="0" iyy="0.00666493" iyz="0" izz="0.00666"/>
    </inertial>
    <!-- joint-1 housing: r 0.06, z 0.046 .. 0.150 -->
    <visual>
      <origin xyz="0 0 0.098" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.104"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.098" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.104"/></geometry>
    </collision>
  </link>

  <!-- origin = Tz(d1) Rx(pi/2) -->
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.141592653589793"/>
  </joint>

  <!-- ================================================================ upper_arm_link
       frame: on the shoulder axis (+z); the elbow is at x = a2 = -0.425.
       The tube is offset along +z by 0.13585 (the physical UR5 shoulder offset). -->
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 0 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.0151074" ixy="0" ixz="0" iyy="0.133886" iyz="0" izz="0.133886"/>
    </inertial>
    <!-- shoulder housing: along z, r 0.06, z 0.08 .. 0.19 -->
    <visual>
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.11"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.11"/></geometry>
    </collision>
    <!-- tube: along x, r 0.045, x -0.37 .. -0.06 -->
    <visual>
      <origin xyz="-0.215 0 0.13585" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.31"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <collision>
      <origin xyz="-0.215 0 0.13585" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.31"/></geometry>
    </collision>
    <!-- elbow housing (upper-arm side): along z, r 0.055, z 0.08 .. 0.19 -->
    <visual>
      <origin xyz="-0.425 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.11"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.425 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.11"/></geometry>
    </collision>
  </link>

  <!-- origin = Tx(a2) -->
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150.0" velocity="3.141592653589793"/>
  </joint>

  <!-- ================================================================ forearm_link
       frame: on the elbow axis (+z); wrist 1 is at x = a3 = -0.39225.
       The tube is offset along +z by 0.01615 (= 0.13585 - 0.1197). -->
  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.24225 0 0.0265" rpy="0 0 0"/>
      <mass value="2.275"/>
      <inertia ixx="0.00284375" ixy="0" ixz="0" iyy="0.0305912" iyz="0" izz="0.0305912"/>
    </inertial>
    <!-- elbow housing (forearm side): along z, r 0.05, z -0.03 .. 0.075 -->
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.105"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.105"/></geometry>
    </collision>
    <!-- tube: along x, r 0.038, x -0.345 .. -0.05 -->
    <visual>
      <origin xyz="-0.1975 0 0.01615" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.038" length="0.295"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <collision>
      <origin xyz="-0.1975 0 0.01615" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.038" length="0.295"/></geometry>
    </collision>
    <!-- wrist-1 housing: along z, r 0.045, z -0.03 .. 0.06 -->
    <visual>
      <origin xyz="-0.39225 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.39225 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
    </collision>
  </link>

  <!-- origin = Tx(a3) -->
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.141592653589793"/>
  </joint>

  <!-- ================================================================ wrist_1_link
       frame: on the wrist-1 axis (+z); wrist 2 sits at z = d4 with axis -y. -->
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 -0.01634 0.10735" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00143994" ixy="0" ixz="0" iyy="0.00123424" iyz="0" izz="0.00143994"/>
    </inertial>
    <!-- wrist-2 housing: along y (the wrist-2 axis), r 0.045, y -0.045 .. 0.045, at z = d4 -->
    <visual>
      <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
    </collision>
  </link>

  <!-- origin = Tz(d4) Rx(pi/2) -->
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.141592653589793"/>
  </joint>

  <!-- ================================================================ wrist_2_link
       frame: on the wrist-2 axis (+z); wrist 3 sits at z = d5 with axis +y. -->
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0.01634 0.09285" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00173708" ixy="0" ixz="0" iyy="0.00123424" iyz="0" izz="0.00173708"/>
    </inertial>
    <!-- wrist-3 housing: along y (the wrist-3 axis), r 0.045, y -0.045 .. 0.06, at z = d5 -->
    <visual>
      <origin xyz="0 0.0075 0.09465" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.105"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0.0075 0.09465" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.105"/></geometry>
    </collision>
  </link>

  <!-- origin = Tz(d5) Rx(-pi/2) -->
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.141592653589793"/>
  </joint>

  <!-- ================================================================ wrist_3_link
       frame: on the wrist-3 axis (+z); the flange (tool0) is at z = d6. -->
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 0.081141" rpy="0 0 0"/>
      <mass value="0.1879"/>
      <inertia ixx="7.11319e-05" ixy="0" ixz="0" iyy="7.11319e-05" iyz="0" izz="0.000132117"/>
    </inertial>
    <!-- flange disc: r 0.0375, z 0.062 .. 0.080 -->
    <visual>
      <origin xyz="0 0 0.071" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0375" length="0.018"/></geometry>
      <material name="ur_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.071" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0375" length="0.018"/></geometry>
    </collision>
  </link>

  <!-- origin = Tz(d6): after this joint, T_base^tool0 = A1...A6 -->
  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>

  <!-- ================================================================ tool0 (flange frame, no geometry) -->
  <link name="tool0"/>

  <!-- gripper frame: +X = tool0 +z (approach), +Y = tool0 +y, +Z = tool0 -x (closing axis) -->
  <joint name="tool0-gripper_fixed_joint" type="fixed">
    <parent link="tool0"/>
    <child link="gripper_link"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/>
  </joint>

  <!-- ================================================================ gripper_link (palm)
       Parallel-jaw gripper (static jaws, opening 0.09 m). Grasp frame = xyz="0.07 0 0" here. -->
  <link name="gripper_link">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000486667" ixy="0" ixz="0" iyy="0.000456667" iyz="0" izz="0.000136667"/>
    </inertial>
    <!-- palm: X 0 .. 0.04, Y +-0.025, Z +-0.055 -->
    <visual>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.05 0.11"/></geometry>
      <material name="ur_dark"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.05 0.11"/></geometry>
    </collision>
  </link>

  <!-- The fingers are separate links (frames identical to gripper_link) so that a planner can
       disable finger / held-object pairs; they are rigidly attached to the palm. -->
  <joint name="gripper_link-left_finger_fixed_joint" type="fixed">
    <parent link="gripper_link"/>
    <child link="left_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ================================================================ left_finger_link (+Z side)
       X 0.04 .. 0.10, Y +-0.01, Z 0.045 .. 0.055 (in gripper_link) -->
  <link name="left_finger_link">
    <inertial>
      <origin xyz="0.07 0 0.05" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.08333e-06" ixy="0" ixz="0" iyy="1.54167e-05" iyz="0" izz="1.66667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.07 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <collision>
      <origin xyz="0.07 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
    </collision>
  </link>

  <joint name="gripper_link-right_finger_fixed_joint" type="fixed">
    <parent link="gripper_link"/>
    <child link="right_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ================================================================ right_finger_link (-Z side)
       X 0.04 .. 0.10, Y +-0.01, Z -0.055 .. -0.045 (in gripper_link) -->
  <link name="right_finger_link">
    <inertial>
      <origin xyz="0.07 0 -0.05" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.08333e-06" ixy="0" ixz="0" iyy="1.54167e-05" iyz="0" izz="1.66667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.07 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <collision>
      <origin xyz="0.07 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.02 0.01"/></geometry>
    </collision>
  </link>

</robot>
