# Rearrangement, case 3 (thesis Sec. 5.2.1, Table 5.3): both arms swap two boxes (box_a goes where
# box_b was and vice versa). Not monotone: an intermediate placement, or holding one box while the
# other moves.
# Pruning (rules): only the top handles may be grasped. Graph sizes (states / transitions;
# `ompl-manip graph ... --guidance all`): none 7 / 35, states 31 / 83, waypoint 31 / 111. Allowing
# top, px, mx: 43 / 295, 211 / 631, 211 / 883; all five handles: 111 / 811, 551 / 1691, 551 / 2391
# (more than ~280 transitions per MRRT graph overflow SQLite's 2000 columns in the benchmark database).
# Both arms reach every start and goal place (x 0.42..0.56, |y| <= 0.12, 20 cm or more apart).
# ompl-manip plan|benchmark|graph benchmarks/scenarios/rearrange_3_swap_two_arms.yaml
name: rearrange_3_swap_two_arms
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
  - {gripper: ".*", handle: "box_./top", allow: true}
  - {gripper: ".*", handle: ".*", allow: false}
start:
  # both grasp frames 25 cm above the table, fingers down, at (0.5, +-0.25, 1.0)
  joints: {dual_arm/left_s1: 0.3927, dual_arm/left_e1: -1.4290, dual_arm/left_w1: 1.3200,
           dual_arm/right_s1: 0.3927, dual_arm/right_e1: -1.4290, dual_arm/right_w1: 1.3200}
  objects:   # resting on the table: z = 0.75 + 0.05 (half height) + 0.002 (margin)
    box_a: {xyz: [0.48, -0.1, 0.802], rpy: [0, 0, 0]}
    box_b: {xyz: [0.48, 0.1, 0.802], rpy: [0, 0, 0]}
goal:
  # objects only: the robot's joints are free (a goal region)
  objects:
    box_a: {xyz: [0.48, 0.1, 0.802], rpy: [0, 0, 0]}
    box_b: {xyz: [0.48, -0.1, 0.802], rpy: [0, 0, 0]}
planners:
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {local_targets: 1, range: 0.35, state_bias: 1}}
  - {name: MRRT_states, type: MRRT, graph: states, parameters: {local_targets: 1, range: 0.35, state_bias: 1}}
  - {name: MRRT_none, type: MRRT, graph: none, parameters: {local_targets: 1, range: 0.35, state_bias: 1}}
  - {name: RRTConnect_none, type: RRTConnect, graph: none}
time_limit: 60
runs: 20
seed: 1
output: results/rearrange_3_swap_two_arms
