# The main job (thesis Sec. 3.4.3, Table 3.1, Fig. 3.16): the UR5-like arm takes a ball out of an
# open box standing on a table and holds it in its gripper. The same problem is planned on the
# three graphs of Table 3.1, generated from the models' documentation (affordance::GraphFactory):
#   none      no guidance: the states "free" and "ur5/gripper > ball/handle" only
#   states    the way-point states of Table 4.1 (pre-grasp, grasp-and-placement, pre-placement)
#             as plain states and transitions
#   waypoint  the same, chained in way-point transitions
# with Manipulation-RRT, and RRT-Connect on the whole-graph space of the unguided graph as the
# baseline. `ompl-manip benchmark benchmarks/scenarios/ur5_ball_in_box.yaml` (or ./run bench).
name: ur5_ball_in_box
models:
  - name: table
    urdf: ../../demos/models/table.urdf
    documentation: ../../demos/models/table.srdf
    pose: {xyz: [0.2, 0.0, 0.75]}
  - name: ur5
    urdf: ../../demos/models/ur5.urdf
    documentation: ../../demos/models/ur5.srdf
    pose: {xyz: [-0.25, 0.0, 0.75], rpy: [0, 0, 3.141592653589793]}
  - name: open_box
    urdf: ../../demos/models/open_box.urdf
    documentation: ../../demos/models/open_box.srdf
    pose: {xyz: [0.35, 0.0, 0.76]}      # the floor's top face, 1 cm above the table top
  - name: ball
    urdf: ../../demos/models/ball.urdf
    documentation: ../../demos/models/ball.srdf
    root_joint: floating
    bounds: {lower: [-0.6, -0.8, 0.75], upper: [0.9, 0.8, 1.6]}
rules:
  - {gripper: "ur5/gripper", handle: "ball/handle", allow: true}
graph:
  crossed_foliation: true
  placement_margin: 0.002
  collision_step: 0.02
  max_points_per_unit_length: 100
  lipschitz: estimate
start:
  joints:
    ur5/shoulder_pan_joint: -0.6
    ur5/shoulder_lift_joint: -1.9
    ur5/elbow_joint: 1.9
    ur5/wrist_1_joint: -1.57
    ur5/wrist_2_joint: -1.57
    ur5/wrist_3_joint: 0.0
  objects:
    ball: {xyz: [0.35, 0.0, 0.802]}     # resting on the box floor (0.76 + radius 0.04 + margin)
goal:
  joints:
    ur5/shoulder_pan_joint: 0.0
    ur5/shoulder_lift_joint: -1.7
    ur5/elbow_joint: 1.7
    ur5/wrist_1_joint: -1.57
    ur5/wrist_2_joint: -1.57
    ur5/wrist_3_joint: 0.0
  objects:
    ball: {grasp: "ur5/gripper > ball/handle"}
planners:
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {local_targets: 1, range: 0.35}}
  - {name: MRRT_states, type: MRRT, graph: states, parameters: {local_targets: 1, range: 0.35}}
  - {name: MRRT_none, type: MRRT, graph: none, parameters: {local_targets: 1, range: 0.35}}
time_limit: 20
runs: 30
seed: 1
output: /tmp/mainjob_base
