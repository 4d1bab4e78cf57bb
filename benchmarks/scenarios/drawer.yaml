# Tool use inference (thesis Sec. 5.2.2, Fig. 5.4-5.5) with the fixed dual-arm robot: a box lies in
# the closed drawer of a cabinet standing in front of the robot's right arm; the robot must open
# the drawer (right hand) to take the box out (left hand, from above) and put it on the table at
# its left.
# Rules as in the thesis: the left hand may grasp the box (its "top" handle: the drawer's walls
# leave no room for a side grasp), the right hand the drawer, nothing else. The drawer (fixed
# root) is always "placed": it stays still when not held; the box placed on the drawer's bottom
# moves with the drawer. The cabinet is turned by pi, so that the drawer opens towards the robot,
# and mounted 0.26 m above the floor (its stand is not modelled). A first layout (the cabinet at
# the robot's front left, the right hand crossing over to its handle) never grasped the handle in
# 3077 attempts, nor did one centred in front (the forearm then meets the torso: of 300 random
# grasps of the handle, 73 converge, 1 collision-free); in front of the right shoulder, 90 converge
# and 15 are collision-free. The arms start in a ready pose (grasp frames 25 cm above the table
# height, fingers down), as in the rearrangement scenarios.
# Closed, the box is under the top panel (out of reach from above); it clears the cabinet's front
# face (x = 0.565) for the gripper from an opening of about 0.13 m on.
# Goal (object poses only): the box on the table.
# ompl-manip plan|benchmark|graph benchmarks/scenarios/drawer.yaml
name: drawer
models:
  - name: dual_arm
    urdf: ../../demos/models/dual_arm.urdf
    documentation: ../../demos/models/dual_arm.srdf
    root_joint: fixed
    pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  - name: cabinet
    urdf: ../../demos/models/cabinet.urdf
    documentation: ../../demos/models/cabinet.srdf
    root_joint: fixed
    # body x 0.565..0.965, y -0.5..0, z 0.26..0.88; handle (closed) at (0.5, -0.25, 0.765), +x into it
    pose: {xyz: [0.765, -0.25, 0.26], rpy: [0, 0, 3.141592653589793]}
  - name: table
    urdf: ../../demos/models/table.urdf
    documentation: ../../demos/models/table.srdf
    root_joint: fixed
    pose: {xyz: [0.45, 0.75, 0.6], rpy: [0, 0, 0]}   # top: x -0.15..1.05, y 0.35..1.15, z 0.6
  - name: handle_box
    urdf: ../../demos/models/handle_box.urdf
    documentation: ../../demos/models/handle_box.srdf
    root_joint: floating
    bounds: {lower: [-0.2, -0.6, 0.6], upper: [1.0, 1.2, 1.6]}
graph: {max_points_per_unit_length: 100}   # path projection of 7-DoF arm motions (measured: 20 fails most transport paths)
rules:
  - {gripper: "dual_arm/left_gripper", handle: "handle_box/top", allow: true}
  - {gripper: "dual_arm/right_gripper", handle: "cabinet/drawer_handle", allow: true}
  - {gripper: ".*", handle: ".*", allow: false}
start:
  joints: {cabinet/drawer_joint: 0,
           dual_arm/left_s1: 0.3927, dual_arm/left_e1: -1.4290, dual_arm/left_w1: 1.3200,
           dual_arm/right_s1: 0.3927, dual_arm/right_e1: -1.4290, dual_arm/right_w1: 1.3200}
  objects:
    # on the closed drawer's bottom, 0.125 m behind the front and 0.13 m left of its middle, + margin
    handle_box: {xyz: [0.64, -0.12, 0.727], rpy: [0, 0, 0]}
goal:
  # objects only: the robot's joints are free (a goal region)
  objects:
    handle_box: {xyz: [0.45, 0.45, 0.652], rpy: [0, 0, 0]}   # on the table
planners:
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {local_targets: 1, range: 0.5}}
  - {name: MRRT_states, type: MRRT, graph: states, parameters: {local_targets: 1, range: 0.5}}
  - {name: MRRT_none, type: MRRT, graph: none, parameters: {local_targets: 1, range: 0.5}}
  - {name: RRTConnect_none, type: RRTConnect, graph: none}
time_limit: 60
runs: 20
seed: 1
output: results/drawer
