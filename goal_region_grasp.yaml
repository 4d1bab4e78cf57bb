# Pick and place: the UR5-like arm moves the ball 0.6 m across the table, from (0.3, -0.3) to
# (0.3, 0.3), and returns to its arm configuration (graph generated from the documentation).
# ompl-manip plan|benchmark|graph benchmarks/scenarios/ur5_ball_pick_and_place.yaml
name: ur5_ball_pick_and_place
models:
  - name: table
    urdf: /work/main/demos/models/table.urdf
    documentation: /work/main/demos/models/table.srdf
    root_joint: fixed
    pose: {xyz: [0.2, 0, 0.75], rpy: [0, 0, 0]}
  - name: ur5
    urdf: /work/main/demos/models/ur5.urdf
    documentation: /work/main/demos/models/ur5.srdf
    root_joint: fixed
    pose: {xyz: [-0.25, 0, 0.75], rpy: [0, 0, 3.14159265]}
  - name: ball
    urdf: /work/main/demos/models/ball.urdf
    documentation: /work/main/demos/models/ball.srdf
    root_joint: floating
    bounds: {lower: [-0.6, -0.8, 0.7], upper: [0.9, 0.8, 1.6]}
rules:
  - {gripper: "ur5/gripper", handle: "ball/handle", allow: true}
start:
  joints: {ur5/shoulder_pan_joint: 0, ur5/shoulder_lift_joint: -1.7, ur5/elbow_joint: 1.7,
           ur5/wrist_1_joint: -1.57, ur5/wrist_2_joint: -1.57, ur5/wrist_3_joint: 0}
  objects:
    ball: {xyz: [0.3, -0.3, 0.792], rpy: [0, 0, 0]}   # resting on the table top (z 0.75 + r 0.04 + 0.002)
goal:
  objects: {ball: {grasp: "ur5/gripper > ball/handle"}}

planners:
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {local_targets: 1, range: 0.35}}
  - {name: RRTConnect_none, type: RRTConnect, graph: none}
time_limit: 10
runs: 20
seed: 1
output: results/ur5_ball_pick_and_place
