<?xml version="1.0"?>
<!-- checker_tree.urdf - a branching kinematic tree for test_path_checker's FK consistency test:
     every joint type with degrees of freedom a URDF can hold here (prismatic, continuous,
     revolute), tilted origins and non-unit, non-axis-aligned axes, and child joints whose file
     order differs from their alphabetical order (the configuration order must match the library's). -->
<robot name="tree">
  <link name="base">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="z_slide" type="prismatic">
    <parent link="base"/>
    <child link="slider"/>
    <origin xyz="0.1 0 0" rpy="0.3 0 0"/>
    <axis xyz="0 1 1"/>
    <limit lower="-0.2" upper="0.3" effort="1" velocity="1"/>
  </joint>
  <link name="slider">
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="b_fixed" type="fixed">
    <parent link="slider"/>
    <child link="tip"/>
    <origin xyz="0 0 0.1" rpy="0.1 0.2 0.3"/>
  </joint>
  <link name="tip"/>
  <joint name="c_hinge" type="revolute">
    <parent link="tip"/>
    <child link="finger"/>
    <origin xyz="0.05 0.02 0" rpy="0 0 0.4"/>
    <axis xyz="0.3 -0.4 0.9"/>
    <limit lower="-2" upper="2.5" effort="1" velocity="1"/>
  </joint>
  <link name="finger">
    <collision><origin xyz="0.05 0 0" rpy="0 0.2 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry></collision>
  </link>
  <joint name="a_spin" type="continuous">
    <parent link="base"/>
    <child link="spinner"/>
    <origin xyz="0 0.1 0.05" rpy="0 0.5 0.2"/>
    <axis xyz="2 0 0"/>
  </joint>
  <link name="spinner"/>
  <joint name="m_hinge" type="revolute">
    <parent link="spinner"/>
    <child link="arm"/>
    <origin xyz="0.2 0 0" rpy="-0.7 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="arm">
    <collision><geometry><box size="0.2 0.02 0.02"/></geometry></collision>
  </link>
</robot>
