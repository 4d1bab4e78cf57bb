<?xml version="1.0"?>
<!--
  pillar.urdf - a static obstacle: a box pillar 0.12 x 0.12 x 0.5 m standing on z = 0 of its
  root frame (ompl_manip demo environment). Attach it with a fixed root joint.
-->
<robot name="pillar">
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.12 0.12 0.5"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.12 0.12 0.5"/></geometry>
    </collision>
  </link>
</robot>
