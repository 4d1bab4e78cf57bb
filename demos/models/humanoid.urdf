<?xml version="1.0"?>
<!--
  humanoid.urdf - a 1.5 m, 55 kg humanoid robot (two 6-DoF legs, a chest yaw joint, a 2-DoF neck,
  two 7-DoF arms each with a parallel-jaw gripper with fixed jaws), for ompl_manip demos.

  Written from scratch for ompl_manip. Proportions of the HRP-2 class of humanoids from their
  published data (height 1.54 m, about 55-58 kg, hip -> sole about 0.6-0.7 m, shoulder width
  about 0.4 m, upper arm and forearm about 0.25 m each); the split into primitive shapes, the
  masses of the links and the joint ranges are our choices. Every geometry is a box, cylinder or
  sphere (visual = collision). Links without geometry are joint housings between intersecting
  axes: they carry mass (solid-sphere inertia about their origin) and nothing to collide.

  ROOT: pelvis, no root joint here (a scenario gives it `root_joint: floating`). Pelvis frame at
  the midpoint between the two hip joint centres, +x forward, +y to the robot's left, +z up.
  Straight legs (q = 0): soles 0.68 m under the pelvis frame, head top 0.83 m above it (1.51 m).

  SIGN CONVENTIONS (all joints revolute; the link frames are parallel to the pelvis frame at q = 0,
  legs straight down, arms hanging straight down, hands pointing down)
    pitch joints (axis +y): negative swings the limb forward (hip_pitch < 0: hip flexion, thigh
      forward; shoulder_pitch < 0: arm forward/up); knee > 0 bends the knee (the shin swings
      backwards, knee flexion); elbow < 0 bends the elbow (the forearm swings forwards);
      ankle_pitch > 0 turns the toes down, < 0 lifts them (relative to the shin); the sole is
      horizontal when hip_pitch + knee + ankle_pitch = 0 (rolls 0); neck_pitch > 0 looks down.
    roll joints (axis +x): positive moves the limb to the robot's left (for the left leg and arm:
      outwards, abduction; for the right ones: inwards).
    yaw joints (axis +z): positive turns to the left (counter-clockwise seen from above).
    Mirror: the right limbs at (pitch, -roll, -yaw) are the left ones mirrored in y = 0.

  JOINTS (prefix * = left_ / right_; origin rpy 0; limits in rad, effort in Nm, velocity in rad/s;
  the +-y of an origin is + for the left side)
    joint            | parent -> child                               | origin xyz    | axis | lower .. upper               | effort | vel
    *_hip_yaw        | pelvis -> *_hip_yaw_link                      | 0 +-0.09 0    | z    | L -0.5 .. 0.8, R -0.8 .. 0.5 | 80     | 3.5
    *_hip_roll       | *_hip_yaw_link -> *_hip_roll_link             | 0 0 0         | x    | L -0.4 .. 0.8, R -0.8 .. 0.4 | 150    | 3.5
    *_hip_pitch      | *_hip_roll_link -> *_hip_pitch_link           | 0 0 0         | y    | -2.1 .. 0.7                  | 200    | 4
    *_knee           | *_hip_pitch_link -> *_knee_link               | 0 0 -0.30     | y    | 0 .. 2.4                     | 250    | 4
    *_ankle_pitch    | *_knee_link -> *_ankle_pitch_link             | 0 0 -0.30     | y    | -1.3 .. 0.7                  | 150    | 4
    *_ankle_roll     | *_ankle_pitch_link -> *_foot_link             | 0 0 0         | x    | -0.5 .. 0.5                  | 100    | 4
    chest_yaw        | pelvis -> chest                               | 0 0 0.18      | z    | -0.8 .. 0.8                  | 100    | 3
    neck_yaw         | chest -> neck_yaw_link                        | 0 0 0.39      | z    | -1.2 .. 1.2                  | 10     | 5
    neck_pitch       | neck_yaw_link -> head                         | 0 0 0.05      | y    | -0.5 .. 1.0                  | 10     | 5
    *_shoulder_pitch | chest -> *_shoulder_pitch_link                | 0 +-0.20 0.31 | y    | -3.1 .. 1.0                  | 100    | 3
    *_shoulder_roll  | *_shoulder_pitch_link -> *_shoulder_roll_link | 0 0 0         | x    | L -0.4 .. 2.8, R -2.8 .. 0.4 | 100    | 3
    *_shoulder_yaw   | *_shoulder_roll_link -> *_shoulder_yaw_link   | 0 0 0         | z    | -1.6 .. 1.6                  | 50     | 4
    *_elbow          | *_shoulder_yaw_link -> *_elbow_link           | 0 0 -0.25     | y    | -2.4 .. 0                    | 50     | 4
    *_wrist_yaw      | *_elbow_link -> *_wrist_yaw_link              | 0 0 -0.25     | z    | -1.8 .. 1.8                  | 20     | 5
    *_wrist_pitch    | *_wrist_yaw_link -> *_wrist_pitch_link        | 0 0 0         | y    | -1.4 .. 1.4                  | 15     | 5
    *_wrist_roll     | *_wrist_pitch_link -> *_wrist_roll_link       | 0 0 0         | x    | -1.2 .. 1.2                  | 15     | 5
    fixed: *_wrist_roll_link-gripper_fixed_joint (xyz 0 0 -0.06, rpy 0 pi/2 0),
           *_gripper_link-finger_1_fixed_joint, *_gripper_link-finger_2_fixed_joint (identity).
    29 revolute joints: with the floating root, nq = 36 and nv = 35.

  LINKS (masses in kg; total 55.0)
    pelvis 8.5, chest 12.5, neck_yaw_link 0.3, head 3.1;
    per leg: hip_yaw_link 0.6, hip_roll_link 1.0, hip_pitch_link (thigh) 4.0, knee_link (shin) 2.8,
      ankle_pitch_link 0.4, foot_link 1.4 (10.2);
    per arm: shoulder_pitch_link 0.5, shoulder_roll_link 0.6, shoulder_yaw_link (upper arm) 1.6,
      elbow_link (forearm) 1.1, wrist_yaw_link 0.3, wrist_pitch_link 0.25, wrist_roll_link 0.25,
      gripper_link 0.4, finger_1_link 0.05, finger_2_link 0.05 (5.1).
    Inertias: the link's shapes as solids, the mass shared by volume (parallel-axis theorem).
    Foot (*_foot_link): sole box X -0.09 .. 0.13, Y +-0.065, Z -0.08 .. -0.05 in the foot frame
      (the ankle axes), 0.22 x 0.13 x 0.03, its underside (z = -0.08) the contact "left_foot" /
      "right_foot" of humanoid.srdf. The link is not called *_foot: a contact's device frame is
      "humanoid/<contact name>", and every link is already a frame of its own name.

  GRIPPERS (as dual_arm.urdf's): gripper_link 0.06 below the wrist centre, rpy 0 pi/2 0 (its +X =
    wrist -z, the hand's axis; +Y = +y; +Z = +x); palm X 0 .. 0.04, Y +-0.025, Z +-0.055;
    fingers X 0.04 .. 0.10, Y +-0.01, Z +(0.045 .. 0.055) / -(0.045 .. 0.055); opening 0.09 m.
    Grasp frame (humanoid.srdf, left_gripper / right_gripper): xyz 0.07 0 0 in gripper_link
    (0.13 below the wrist centre), X = approach axis between the fingers, Z through both pads.

  STAND CONFIGURATION (collision-free; demos/models/README.md)
    legs: hip_yaw 0, hip_roll 0, hip_pitch -0.35, knee 0.7, ankle_pitch -0.35, ankle_roll 0
      (the ankle is then straight under the hip, the sole flat and horizontal);
    chest_yaw 0, neck_yaw 0, neck_pitch 0;
    arms: shoulder_pitch 0, left_shoulder_roll 0.15, right_shoulder_roll -0.15, shoulder_yaw 0,
      elbow -0.3, wrist_yaw 0, wrist_pitch 0, wrist_roll 0;
    pelvis at (0, 0, 0.6 cos(0.35) + 0.08) = (0, 0, 0.6436236277), identity orientation: both
      soles on z = 0, centred at (0.02, +-0.09); centre of mass at (0.0196, 0, 0.7306).
-->
<robot name="humanoid">
  <material name="dark"><color rgba="0.20 0.20 0.20 1.0"/></material>
  <material name="grey"><color rgba="0.75 0.75 0.75 1.0"/></material>
  <material name="red"><color rgba="0.70 0.10 0.10 1.0"/></material>

  <!-- ================================================================ pelvis: box X +-0.10, Y +-0.13, Z 0.085 .. 0.17 (hip joint centres at z = 0, y = +-0.09) -->
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="8.5"/>
      <inertia ixx="0.0617667" ixy="0" ixz="0" iyy="0.0422167" iyz="0" izz="0.0762167"/>
    </inertial>
    <!-- The box starts 8.5 cm above the hip axes: the top rim of a thigh is 7.8 cm from its hip
         centre, so the hips can flex and roll through their whole range without touching it. -->
    <visual>
      <origin xyz="0 0 0.1275" rpy="0 0 0"/>
      <geometry><box size="0.2 0.26 0.085"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1275" rpy="0 0 0"/>
      <geometry><box size="0.2 0.26 0.085"/></geometry>
    </collision>
  </link>

  <joint name="left_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="left_hip_yaw_link"/>
    <origin xyz="0 0.09 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.8" effort="80" velocity="3.5"/>
  </joint>

  <!-- ================================================================ left_hip_yaw_link: joint housing, no geometry (0.6 kg, solid sphere r 0.05) -->
  <link name="left_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/>
    </inertial>
  </link>

  <joint name="left_hip_roll" type="revolute">
    <parent link="left_hip_yaw_link"/>
    <child link="left_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.8" effort="150" velocity="3.5"/>
  </joint>

  <!-- ================================================================ left_hip_roll_link: joint housing, no geometry (1.0 kg, solid sphere r 0.05) -->
  <link name="left_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>

  <joint name="left_hip_pitch" type="revolute">
    <parent link="left_hip_roll_link"/>
    <child link="left_hip_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.1" upper="0.7" effort="200" velocity="4"/>
  </joint>

  <!-- ================================================================ left_hip_pitch_link (thigh): cylinder r 0.06, z -0.05 .. -0.26 (knee at z = -0.30) -->
  <link name="left_hip_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.0183" ixy="0" ixz="0" iyy="0.0183" iyz="0" izz="0.0072"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.21"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.21"/></geometry>
    </collision>
  </link>

  <joint name="left_knee" type="revolute">
    <parent link="left_hip_pitch_link"/>
    <child link="left_knee_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="250" velocity="4"/>
  </joint>

  <!-- ================================================================ left_knee_link (shin): cylinder r 0.05, z -0.03 .. -0.25 (ankle at z = -0.30) -->
  <link name="left_knee_link">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2.8"/>
      <inertia ixx="0.0130433" ixy="0" ixz="0" iyy="0.0130433" iyz="0" izz="0.0035"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
    </collision>
  </link>

  <joint name="left_ankle_pitch" type="revolute">
    <parent link="left_knee_link"/>
    <child link="left_ankle_pitch_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="0.7" effort="150" velocity="4"/>
  </joint>

  <!-- ================================================================ left_ankle_pitch_link: joint housing, no geometry (0.4 kg, solid sphere r 0.04) -->
  <link name="left_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000256" ixy="0" ixz="0" iyy="0.000256" iyz="0" izz="0.000256"/>
    </inertial>
  </link>

  <joint name="left_ankle_roll" type="revolute">
    <parent link="left_ankle_pitch_link"/>
    <child link="left_foot_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="100" velocity="4"/>
  </joint>

  <!-- ================================================================ left_foot_link: sole X -0.09 .. 0.13, Y +-0.065, Z -0.08 .. -0.05 (underside = contact); ankle block X +-0.04, Y +-0.04, Z -0.05 .. -0.01 -->
  <link name="left_foot_link">
    <inertial>
      <origin xyz="0.015404 0 -0.056957" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.00211747" ixy="0" ixz="0.000173453" iyy="0.00504706" iyz="0" izz="0.00630991"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.22 0.13 0.03"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.22 0.13 0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.04"/></geometry>
    </collision>
  </link>

  <joint name="right_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="right_hip_yaw_link"/>
    <origin xyz="0 -0.09 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.5" effort="80" velocity="3.5"/>
  </joint>

  <!-- ================================================================ right_hip_yaw_link: joint housing, no geometry (0.6 kg, solid sphere r 0.05) -->
  <link name="right_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/>
    </inertial>
  </link>

  <joint name="right_hip_roll" type="revolute">
    <parent link="right_hip_yaw_link"/>
    <child link="right_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.4" effort="150" velocity="3.5"/>
  </joint>

  <!-- ================================================================ right_hip_roll_link: joint housing, no geometry (1.0 kg, solid sphere r 0.05) -->
  <link name="right_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>

  <joint name="right_hip_pitch" type="revolute">
    <parent link="right_hip_roll_link"/>
    <child link="right_hip_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.1" upper="0.7" effort="200" velocity="4"/>
  </joint>

  <!-- ================================================================ right_hip_pitch_link (thigh): cylinder r 0.06, z -0.05 .. -0.26 (knee at z = -0.30) -->
  <link name="right_hip_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.0183" ixy="0" ixz="0" iyy="0.0183" iyz="0" izz="0.0072"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.21"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.21"/></geometry>
    </collision>
  </link>

  <joint name="right_knee" type="revolute">
    <parent link="right_hip_pitch_link"/>
    <child link="right_knee_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="250" velocity="4"/>
  </joint>

  <!-- ================================================================ right_knee_link (shin): cylinder r 0.05, z -0.03 .. -0.25 (ankle at z = -0.30) -->
  <link name="right_knee_link">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2.8"/>
      <inertia ixx="0.0130433" ixy="0" ixz="0" iyy="0.0130433" iyz="0" izz="0.0035"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
    </collision>
  </link>

  <joint name="right_ankle_pitch" type="revolute">
    <parent link="right_knee_link"/>
    <child link="right_ankle_pitch_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="0.7" effort="150" velocity="4"/>
  </joint>

  <!-- ================================================================ right_ankle_pitch_link: joint housing, no geometry (0.4 kg, solid sphere r 0.04) -->
  <link name="right_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000256" ixy="0" ixz="0" iyy="0.000256" iyz="0" izz="0.000256"/>
    </inertial>
  </link>

  <joint name="right_ankle_roll" type="revolute">
    <parent link="right_ankle_pitch_link"/>
    <child link="right_foot_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="100" velocity="4"/>
  </joint>

  <!-- ================================================================ right_foot_link: sole X -0.09 .. 0.13, Y +-0.065, Z -0.08 .. -0.05 (underside = contact); ankle block X +-0.04, Y +-0.04, Z -0.05 .. -0.01 -->
  <link name="right_foot_link">
    <inertial>
      <origin xyz="0.015404 0 -0.056957" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.00211747" ixy="0" ixz="0.000173453" iyy="0.00504706" iyz="0" izz="0.00630991"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.22 0.13 0.03"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.22 0.13 0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.04"/></geometry>
    </collision>
  </link>

  <joint name="chest_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="chest"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="100" velocity="3"/>
  </joint>

  <!-- ================================================================ chest: box X +-0.11, Y +-0.13, Z 0.01 .. 0.37 (shoulders at y = +-0.20, z = 0.31) -->
  <link name="chest">
    <inertial>
      <origin xyz="0 0 0.19" rpy="0 0 0"/>
      <mass value="12.5"/>
      <inertia ixx="0.205417" ixy="0" ixz="0" iyy="0.185417" iyz="0" izz="0.120833"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.19" rpy="0 0 0"/>
      <geometry><box size="0.22 0.26 0.36"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.19" rpy="0 0 0"/>
      <geometry><box size="0.22 0.26 0.36"/></geometry>
    </collision>
  </link>

  <joint name="neck_yaw" type="revolute">
    <parent link="chest"/>
    <child link="neck_yaw_link"/>
    <origin xyz="0 0 0.39" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="5"/>
  </joint>

  <!-- ================================================================ neck_yaw_link: joint housing, no geometry (0.3 kg, solid sphere r 0.03) -->
  <link name="neck_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/>
    </inertial>
  </link>

  <joint name="neck_pitch" type="revolute">
    <parent link="neck_yaw_link"/>
    <child link="head"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1" effort="10" velocity="5"/>
  </joint>

  <!-- ================================================================ head: sphere r 0.11 centred at z = 0.10 -->
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="3.1"/>
      <inertia ixx="0.015004" ixy="0" ixz="0" iyy="0.015004" iyz="0" izz="0.015004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><sphere radius="0.11"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><sphere radius="0.11"/></geometry>
    </collision>
  </link>

  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="chest"/>
    <child link="left_shoulder_pitch_link"/>
    <origin xyz="0 0.2 0.31" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="1" effort="100" velocity="3"/>
  </joint>

  <!-- ================================================================ left_shoulder_pitch_link: joint housing, no geometry (0.5 kg, solid sphere r 0.05) -->
  <link name="left_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
  </link>

  <joint name="left_shoulder_roll" type="revolute">
    <parent link="left_shoulder_pitch_link"/>
    <child link="left_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="2.8" effort="100" velocity="3"/>
  </joint>

  <!-- ================================================================ left_shoulder_roll_link: joint housing, no geometry (0.6 kg, solid sphere r 0.05) -->
  <link name="left_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/>
    </inertial>
  </link>

  <joint name="left_shoulder_yaw" type="revolute">
    <parent link="left_shoulder_roll_link"/>
    <child link="left_shoulder_yaw_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="50" velocity="4"/>
  </joint>

  <!-- ================================================================ left_shoulder_yaw_link (upper arm): sphere r 0.05 at the shoulder centre, cylinder r 0.045, z -0.04 .. -0.21 (elbow at z = -0.25) -->
  <link name="left_shoulder_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.084224" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00915898" ixy="0" ixz="0" iyy="0.00915898" iyz="0" izz="0.00161348"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
    </collision>
  </link>

  <joint name="left_elbow" type="revolute">
    <parent link="left_shoulder_yaw_link"/>
    <child link="left_elbow_link"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="0" effort="50" velocity="4"/>
  </joint>

  <!-- ================================================================ left_elbow_link (forearm): cylinder r 0.04, z -0.03 .. -0.21 (wrist at z = -0.25) -->
  <link name="left_elbow_link">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.00341" ixy="0" ixz="0" iyy="0.00341" iyz="0" izz="0.00088"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
    </collision>
  </link>

  <joint name="left_wrist_yaw" type="revolute">
    <parent link="left_elbow_link"/>
    <child link="left_wrist_yaw_link"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.8" upper="1.8" effort="20" velocity="5"/>
  </joint>

  <!-- ================================================================ left_wrist_yaw_link: joint housing, no geometry (0.3 kg, solid sphere r 0.04) -->
  <link name="left_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000192" ixy="0" ixz="0" iyy="0.000192" iyz="0" izz="0.000192"/>
    </inertial>
  </link>

  <joint name="left_wrist_pitch" type="revolute">
    <parent link="left_wrist_yaw_link"/>
    <child link="left_wrist_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.4" upper="1.4" effort="15" velocity="5"/>
  </joint>

  <!-- ================================================================ left_wrist_pitch_link: joint housing, no geometry (0.25 kg, solid sphere r 0.04) -->
  <link name="left_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00016" ixy="0" ixz="0" iyy="0.00016" iyz="0" izz="0.00016"/>
    </inertial>
  </link>

  <joint name="left_wrist_roll" type="revolute">
    <parent link="left_wrist_pitch_link"/>
    <child link="left_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.2" upper="1.2" effort="15" velocity="5"/>
  </joint>

  <!-- ================================================================ left_wrist_roll_link (flange): cylinder r 0.035, z -0.03 .. -0.06 -->
  <link name="left_wrist_roll_link">
    <inertial>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="9.53125e-05" ixy="0" ixz="0" iyy="9.53125e-05" iyz="0" izz="0.000153125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.03"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.03"/></geometry>
    </collision>
  </link>

  <joint name="left_wrist_roll_link-gripper_fixed_joint" type="fixed">
    <parent link="left_wrist_roll_link"/>
    <child link="left_gripper_link"/>
    <origin xyz="0 0 -0.06" rpy="0 1.5707963267948966 0"/>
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

  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="chest"/>
    <child link="right_shoulder_pitch_link"/>
    <origin xyz="0 -0.2 0.31" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="1" effort="100" velocity="3"/>
  </joint>

  <!-- ================================================================ right_shoulder_pitch_link: joint housing, no geometry (0.5 kg, solid sphere r 0.05) -->
  <link name="right_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
  </link>

  <joint name="right_shoulder_roll" type="revolute">
    <parent link="right_shoulder_pitch_link"/>
    <child link="right_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.8" upper="0.4" effort="100" velocity="3"/>
  </joint>

  <!-- ================================================================ right_shoulder_roll_link: joint housing, no geometry (0.6 kg, solid sphere r 0.05) -->
  <link name="right_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/>
    </inertial>
  </link>

  <joint name="right_shoulder_yaw" type="revolute">
    <parent link="right_shoulder_roll_link"/>
    <child link="right_shoulder_yaw_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="50" velocity="4"/>
  </joint>

  <!-- ================================================================ right_shoulder_yaw_link (upper arm): sphere r 0.05 at the shoulder centre, cylinder r 0.045, z -0.04 .. -0.21 (elbow at z = -0.25) -->
  <link name="right_shoulder_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.084224" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00915898" ixy="0" ixz="0" iyy="0.00915898" iyz="0" izz="0.00161348"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
    </collision>
  </link>

  <joint name="right_elbow" type="revolute">
    <parent link="right_shoulder_yaw_link"/>
    <child link="right_elbow_link"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="0" effort="50" velocity="4"/>
  </joint>

  <!-- ================================================================ right_elbow_link (forearm): cylinder r 0.04, z -0.03 .. -0.21 (wrist at z = -0.25) -->
  <link name="right_elbow_link">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.00341" ixy="0" ixz="0" iyy="0.00341" iyz="0" izz="0.00088"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
    </collision>
  </link>

  <joint name="right_wrist_yaw" type="revolute">
    <parent link="right_elbow_link"/>
    <child link="right_wrist_yaw_link"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.8" upper="1.8" effort="20" velocity="5"/>
  </joint>

  <!-- ================================================================ right_wrist_yaw_link: joint housing, no geometry (0.3 kg, solid sphere r 0.04) -->
  <link name="right_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000192" ixy="0" ixz="0" iyy="0.000192" iyz="0" izz="0.000192"/>
    </inertial>
  </link>

  <joint name="right_wrist_pitch" type="revolute">
    <parent link="right_wrist_yaw_link"/>
    <child link="right_wrist_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.4" upper="1.4" effort="15" velocity="5"/>
  </joint>

  <!-- ================================================================ right_wrist_pitch_link: joint housing, no geometry (0.25 kg, solid sphere r 0.04) -->
  <link name="right_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00016" ixy="0" ixz="0" iyy="0.00016" iyz="0" izz="0.00016"/>
    </inertial>
  </link>

  <joint name="right_wrist_roll" type="revolute">
    <parent link="right_wrist_pitch_link"/>
    <child link="right_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.2" upper="1.2" effort="15" velocity="5"/>
  </joint>

  <!-- ================================================================ right_wrist_roll_link (flange): cylinder r 0.035, z -0.03 .. -0.06 -->
  <link name="right_wrist_roll_link">
    <inertial>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="9.53125e-05" ixy="0" ixz="0" iyy="9.53125e-05" iyz="0" izz="0.000153125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.03"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.03"/></geometry>
    </collision>
  </link>

  <joint name="right_wrist_roll_link-gripper_fixed_joint" type="fixed">
    <parent link="right_wrist_roll_link"/>
    <child link="right_gripper_link"/>
    <origin xyz="0 0 -0.06" rpy="0 1.5707963267948966 0"/>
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
