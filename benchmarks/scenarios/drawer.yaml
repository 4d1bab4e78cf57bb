# Tool use inference (thesis Sec. 5.2.2, Fig. 5.4-5.5) with the fixed dual-arm robot: a box lies in
# the closed drawer of a cabinet standing in front of the robot; the robot must open the drawer
# (right hand) to take the box out (left hand, from above) and put it on the table at its left.
# Rules as in the thesis: the left hand may grasp the box (its "top" handle: the drawer's walls
# leave no room for a side grasp), the right hand the drawer, nothing else. The drawer (fixed
# root) is always "placed": it stays still when not held; the box placed on the drawer's bottom
# moves with the drawer. The cabinet is turned by pi, so that the drawer opens towards the robot.
# Layout (measured by sampling each grasp with everything else locked, 150 attempts, drawer
# opening d): the drawer handle is grasped horizontally (approach +x), so the right wrist is
# 0.3 m behind it and comes to the torso as the drawer opens; the box is grasped from above, so
# the left wrist is 0.3 m above it and it must lie within the left arm's reach. With the cabinet
# 0.265 m in front of the right shoulder's line at table height (a first layout), no grasp of the
# handle was collision-free beyond d = 0.13, where the box only starts to clear the cabinet's
# front. Here the cabinet stands 0.4 m higher (its stand is not modelled) and 0.2 m further, near
# the robot's middle (y = -0.05): collision-free handle grasps 19, 15, 25, 17 of 150 at
# d = 0, 0.1, 0.15, 0.2, box grasps 31 of 150 at d = 0.15. The box lies 7.5 cm behind the
# drawer's front panel (the edge of the bottom's contact polygon) and 0.13 m to the left of its
# middle, turned by pi/2 so that the pads close across the drawer (along y): it and the fingers
# clear the cabinet's front face from an opening of about 0.1 m on.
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
    # body x 0.765..1.165, y -0.3..0.2, z 0.4..1.02; handle (closed) at (0.7, -0.05, 0.905), +x into it
    pose: {xyz: [0.965, -0.05, 0.4], rpy: [0, 0, 3.141592653589793]}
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
    # on the closed drawer's bottom (z 0.815), its centre 0.075 m behind the front panel's inside face, 0.13 m
    # left of the middle, turned by pi/2, + 2 mm margin
    handle_box: {xyz: [0.835, 0.08, 0.867], rpy: [0, 0, 1.5707963267948966]}
goal:
  # objects only: the robot's joints are free (a goal region)
  objects:
    handle_box: {xyz: [0.45, 0.45, 0.652], rpy: [0, 0, 0]}   # on the table
planners:
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {local_targets: 1, range: 0.5, state_bias: 1}}
  - {name: MRRT_states, type: MRRT, graph: states, parameters: {local_targets: 1, range: 0.5, state_bias: 1}}
  - {name: MRRT_none, type: MRRT, graph: none, parameters: {local_targets: 1, range: 0.5, state_bias: 1}}
  - {name: RRTConnect_none, type: RRTConnect, graph: none}
time_limit: 60
runs: 20
seed: 1
output: results/drawer
