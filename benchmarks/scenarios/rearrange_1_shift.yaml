# Rearrangement, case 1 (thesis Sec. 5.2.1, Table 5.3): the dual-arm robot shifts two boxes on the
# table with its right arm only; each box goes 10 cm further from the robot, to a place that is
# free from the start, so the problem is monotone (each box can be moved once, directly, in
# either order).
# Pruning (rules): the left gripper is forbidden and only the top handles may be grasped. Graph
# sizes (states / transitions; `ompl-manip graph ... --guidance all`): none 3 / 11, states 9 / 23,
# waypoint 9 / 31. Allowing top, px, mx: 7 / 31, 25 / 67, 25 / 91; all five handles: 11 / 51,
# 41 / 111, 41 / 151.
# Both arms reach every start and goal place (x 0.42..0.56, |y| <= 0.12, 20 cm or more apart).
# ompl-manip plan|benchmark|graph benchmarks/scenarios/rearrange_1_shift.yaml
name: rearrange_1_shift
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
graph: {max_points_per_unit_length: 100}   # path projection of 7-DoF arm motions (measured: 20 fails most transport paths)
rules:
  - {gripper: "dual_arm/left_gripper", handle: ".*", allow: false}
  - {gripper: ".*", handle: "box_./top", allow: true}
  - {gripper: ".*", handle: ".*", allow: false}
start:
  # both grasp frames 25 cm above the table, fingers down, at (0.5, +-0.25, 1.0)
  joints: {dual_arm/left_s1: 0.3927, dual_arm/left_e1: -1.4290, dual_arm/left_w1: 1.3200,
           dual_arm/right_s1: 0.3927, dual_arm/right_e1: -1.4290, dual_arm/right_w1: 1.3200}
  objects:   # resting on the table: z = 0.75 + 0.05 (half height) + 0.002 (margin)
    box_a: {xyz: [0.42, -0.1, 0.802], rpy: [0, 0, 0]}
    box_b: {xyz: [0.42, 0.1, 0.802], rpy: [0, 0, 0]}
goal:
  # objects only: the robot's joints are free (a goal region)
  objects:
    box_a: {xyz: [0.52, -0.1, 0.802], rpy: [0, 0, 0]}
    box_b: {xyz: [0.52, 0.1, 0.802], rpy: [0, 0, 0]}
planners:
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {local_targets: 1, range: 0.35, state_bias: 0}}
  - {name: MRRT_states, type: MRRT, graph: states, parameters: {local_targets: 1, range: 0.35, state_bias: 0}}
  - {name: MRRT_none, type: MRRT, graph: none, parameters: {local_targets: 1, range: 0.35, state_bias: 0}}
  - {name: RRTConnect_none, type: RRTConnect, graph: none}
time_limit: 60
runs: 20
seed: 1
output: results/rearrange_1_shift
