<?xml version="1.0"?>
<!--
  ball.urdf - a ball, radius 0.04 m, 0.1 kg (ompl_manip demo object).
  Single root link; the floating (or planar) root joint is added by the loading program.
  Frame: origin at the centre (resting on a surface at z = 0: origin at z = 0.04).
  Inertia: solid sphere, I = 2 m r^2 / 5.
-->
<robot name="ball">
  <material name="ball_yellow"><color rgba="0.95 0.8 0.1 1.0"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.4e-05" ixy="0" ixz="0" iyy="6.4e-05" iyz="0" izz="6.4e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
      <material name="ball_yellow"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
</robot>
