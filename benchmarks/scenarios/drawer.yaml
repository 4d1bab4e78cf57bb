# Tool use inference (thesis Sec. 5.2.2, Fig. 5.4-5.5) with the fixed dual-arm robot: a box lies in
# the closed drawer of a cabinet standing at the robot's front left; the robot must open the drawer
# (right hand) to take the box out (left hand, from above) and put it down on the cabinet's top.
# Rules as in the thesis: the left hand may grasp the box (its "top" handle: the drawer's walls
# leave no room for a side grasp), the right hand the drawer, nothing else. The drawer (fixed
# root) is always "placed": it stays still when not held; the box placed on the drawer's bottom
# moves with the drawer. The cabinet is yawed by -pi/2, so that the drawer opens towards -y (towards
# the robot's middle), and mounted 0.26 m above the floor (its stand is not modelled): the handle
# and the box are then within reach of the 0.74 m arms over the whole stroke.
# Closed, the box is under the top panel (out of reach from above); it clears the cabinet's front
# face (y = 0.5) for the gripper from an opening of about 0.13 m on.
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
    # body x 0.2..0.7, y 0.5..0.9, z 0.26..0.88; handle (closed) at (0.45, 0.435, 0.765), +y into it
    pose: {xyz: [0.45, 0.7, 0.26], rpy: [0, 0, -1.5707963267948966]}
  - name: handle_box
    urdf: ../../demos/models/handle_box.urdf
    documentation: ../../demos/models/handle_box.srdf
    root_joint: floating
    bounds: {lower: [-0.2, -0.6, 0.6], upper: [1.0, 1.2, 1.6]}
rules:
  - {gripper: "dual_arm/left_gripper", handle: "handle_box/top", allow: true}
  - {gripper: "dual_arm/right_gripper", handle: "cabinet/drawer_handle", allow: true}
  - {gripper: ".*", handle: ".*", allow: false}
start:
  joints: {cabinet/drawer_joint: 0}
  objects:
    # on the closed drawer's bottom at drawer (0.105, -0.1): drawer frame (0.45, 0.68, 0.675) + margin
    handle_box: {xyz: [0.35, 0.575, 0.727], rpy: [0, 0, 0]}
goal:
  # robot joints listed only until object-pose goals land
  joints: {dual_arm/left_s0: 0, dual_arm/left_s1: 0, dual_arm/left_e0: 0, dual_arm/left_e1: 0,
           dual_arm/left_w0: 0, dual_arm/left_w1: 0, dual_arm/left_w2: 0,
           dual_arm/right_s0: 0, dual_arm/right_s1: 0, dual_arm/right_e0: 0, dual_arm/right_e1: 0,
           dual_arm/right_w0: 0, dual_arm/right_w1: 0, dual_arm/right_w2: 0,
           cabinet/drawer_joint: 0.2}
  objects:
    handle_box: {xyz: [0.35, 0.65, 0.932], rpy: [0, 0, 0]}   # on the cabinet's top (z 0.88)
planners:
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {local_targets: 1, range: 0.5}}
  - {name: MRRT_states, type: MRRT, graph: states, parameters: {local_targets: 1, range: 0.5}}
  - {name: MRRT_none, type: MRRT, graph: none, parameters: {local_targets: 1, range: 0.5}}
  - {name: RRTConnect_none, type: RRTConnect, graph: none}
time_limit: 60
runs: 20
seed: 1
output: results/drawer
