# Pick and place with the 7-DoF arm (arm7.urdf, gripper frame from arm7.srdf): the arm stands on
# the table's near end and moves the ball 0.4 m across the table, from (0.3, -0.2) to (0.3, 0.2),
# and returns to its rest configuration (graph generated from the documentation).
# Rest configuration: joint_2 0.2, joint_4 -1.8, joint_6 1.1416 (= pi - 2.0), the others 0: upper
# arm 0.2 rad forward, forearm pointing forward and down, flange straight down; grasp frame at
# (0.19, 0, 1.12), 37 cm above the top. Both ball places are 0.585 m from the base axis.
# ompl-manip plan|benchmark|graph benchmarks/scenarios/arm7_pick_and_place.yaml
name: arm7_pick_and_place
models:
  - name: table
    urdf: ../../demos/models/table.urdf
    documentation: ../../demos/models/table.srdf
    root_joint: fixed
    pose: {xyz: [0.2, 0, 0.75], rpy: [0, 0, 0]}        # top: x -0.4..0.8, y -0.4..0.4, z 0.75
  - name: arm7
    urdf: ../../demos/models/arm7.urdf
    documentation: ../../demos/models/arm7.srdf
    root_joint: fixed
    pose: {xyz: [-0.25, 0, 0.75], rpy: [0, 0, 0]}      # base on the top, facing +x
  - name: ball
    urdf: ../../demos/models/ball.urdf
    documentation: ../../demos/models/ball.srdf
    root_joint: floating
    bounds: {lower: [-0.4, -0.6, 0.7], upper: [0.8, 0.6, 1.6]}
rules:
  - {gripper: "arm7/gripper", handle: "ball/handle", allow: true}
start:
  joints: {arm7/joint_1: 0, arm7/joint_2: 0.2, arm7/joint_3: 0, arm7/joint_4: -1.8,
           arm7/joint_5: 0, arm7/joint_6: 1.1416, arm7/joint_7: 0}
  objects:
    ball: {xyz: [0.3, -0.2, 0.792], rpy: [0, 0, 0]}   # resting on the table top (z 0.75 + r 0.04 + 0.002)
goal:
  joints: {arm7/joint_1: 0, arm7/joint_2: 0.2, arm7/joint_3: 0, arm7/joint_4: -1.8,
           arm7/joint_5: 0, arm7/joint_6: 1.1416, arm7/joint_7: 0}
  objects:
    ball: {xyz: [0.3, 0.2, 0.792], rpy: [0, 0, 0]}
planners:
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {local_targets: 1, range: 0.35}}
  - {name: RRTConnect_none, type: RRTConnect, graph: none}
time_limit: 10
runs: 20
seed: 1
output: results/arm7_pick_and_place
