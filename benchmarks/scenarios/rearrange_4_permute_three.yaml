# Rearrangement, case 4 (thesis Sec. 5.2.1, Table 5.3, Fig. 5.2): both arms permute three boxes
# cyclically (box_a goes where box_b was, box_b where box_c was, box_c where box_a was). Not
# monotone.
# Pruning (rules): only the top handles may be grasped. Graph sizes (states / transitions;
# `ompl-manip graph ... --guidance all`): none 13 / 85, states 67 / 193, waypoint 67 / 265. Allowing
# top, px, mx: 91 / 739, 505 / 1567, 505 / 2215; all five handles: 241 / 2041, 1351 / 4261,
# 1351 / 6061. Even top only, the three MRRT planners together write 2116 distinct per-transition
# columns (7 per transition), above SQLite's 2000: `benchmark` writes the log but no database.
# Both arms reach every start and goal place (x 0.42..0.56, |y| <= 0.12, 20 cm or more apart).
# ompl-manip plan|benchmark|graph benchmarks/scenarios/rearrange_4_permute_three.yaml
name: rearrange_4_permute_three
models:
  - name: table
    urdf: ../../demos/models/table.urdf
    documentation: ../../demos/models/table.srdf
    root_joint: fixed
    pose: {xyz: [0.75, 0, 0.75], rpy: [0, 0, 1.5707963267948966]}   # top: x 0.35..1.15, y -0.6..0.6, z 0.75
  - name: dual_arm
    urdf: ../../demos/models/dual_arm.urdf
    documentation: ../../demos/models/dual_arm.srdf
    root_joint: fixed
    pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  - name: box_a
    urdf: ../../demos/models/handle_box.urdf
    documentation: ../../demos/models/handle_box.srdf
    root_joint: floating
    bounds: {lower: [0.25, -0.55, 0.75], upper: [0.9, 0.55, 1.4]}
  - name: box_b
    urdf: ../../demos/models/handle_box.urdf
    documentation: ../../demos/models/handle_box.srdf
    root_joint: floating
    bounds: {lower: [0.25, -0.55, 0.75], upper: [0.9, 0.55, 1.4]}
  - name: box_c
    urdf: ../../demos/models/handle_box.urdf
    documentation: ../../demos/models/handle_box.srdf
    root_joint: floating
    bounds: {lower: [0.25, -0.55, 0.75], upper: [0.9, 0.55, 1.4]}
graph: {max_points_per_unit_length: 100}   # path projection of 7-DoF arm motions (measured: 20 fails most transport paths)
rules:
  - {gripper: ".*", handle: "box_./top", allow: true}
  - {gripper: ".*", handle: ".*", allow: false}
start:
  # both grasp frames 25 cm above the table, fingers down, at (0.5, +-0.25, 1.0)
  joints: {dual_arm/left_s1: 0.3927, dual_arm/left_e1: -1.4290, dual_arm/left_w1: 1.3200,
           dual_arm/right_s1: 0.3927, dual_arm/right_e1: -1.4290, dual_arm/right_w1: 1.3200}
  objects:   # resting on the table: z = 0.75 + 0.05 (half height) + 0.002 (margin)
    box_a: {xyz: [0.42, -0.12, 0.802], rpy: [0, 0, 0]}
    box_b: {xyz: [0.42, 0.12, 0.802], rpy: [0, 0, 0]}
    box_c: {xyz: [0.56, 0.0, 0.802], rpy: [0, 0, 0]}
goal:
  # objects only: the robot's joints are free (a goal region)
  objects:
    box_a: {xyz: [0.42, 0.12, 0.802], rpy: [0, 0, 0]}
    box_b: {xyz: [0.56, 0.0, 0.802], rpy: [0, 0, 0]}
    box_c: {xyz: [0.42, -0.12, 0.802], rpy: [0, 0, 0]}
planners:
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {local_targets: 1, range: 0.35, state_bias: 1}}
  - {name: MRRT_states, type: MRRT, graph: states, parameters: {local_targets: 1, range: 0.35, state_bias: 1}}
  - {name: MRRT_none, type: MRRT, graph: none, parameters: {local_targets: 1, range: 0.35, state_bias: 1}}
  - {name: RRTConnect_none, type: RRTConnect, graph: none}
time_limit: 60
runs: 20
seed: 1
output: results/rearrange_4_permute_three
