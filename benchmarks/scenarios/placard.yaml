# Holding a placard (thesis Sec. 5.3.2, Fig. 5.9, Table 5.4), with the fixed dual-arm robot instead
# of the humanoid: the robot holds a placard by its pole (right hand on the upper handle) and must
# turn it by 180 degrees about the vertical axis. It keeps the placard in the air: there is no
# support its foot could rest on, so "free" has no valid configuration and every path goes through
# single-hand and two-hand grasp states (right > upper, both hands, left > lower, ...).
# Start: the right grasp frame at (0.55, 0.05, 1.0) pointing +y with the pole vertical, the plate
# facing -y (placard yaw -pi/2). Goal: the mirror image in y = 0 of the right arm for the left arm,
# turned by pi about its approach axis (w2 - pi) so that the pole stays upright, holding the lower
# handle: the placard at yaw +pi/2, turned by 180 degrees (its pole at (0.55, -0.05), 0.15 m higher).
# The upper/lower pair is needed: the hand that lets go can only grasp again the handle left free,
# so from "right > upper" the reachable one-hand states are "right > upper" and "left > lower".
# ompl-manip plan|benchmark|graph benchmarks/scenarios/placard.yaml
name: placard
models:
  - name: dual_arm
    urdf: ../../demos/models/dual_arm.urdf
    documentation: ../../demos/models/dual_arm.srdf
    root_joint: fixed
    pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  - name: table                        # the placard's only support, 2.5 m away: out of reach and
    urdf: ../../demos/models/table.urdf  # outside the placard's bounds (the graph factory needs one)
    documentation: ../../demos/models/table.srdf
    root_joint: fixed
    pose: {xyz: [3.0, 0, 0.75], rpy: [0, 0, 0]}
  - name: placard
    urdf: ../../demos/models/placard.urdf
    documentation: ../../demos/models/placard.srdf
    root_joint: floating
    bounds: {lower: [-0.4, -1.0, 0.2], upper: [1.2, 1.0, 2.0]}
graph: {max_points_per_unit_length: 100}   # path projection of 7-DoF arm motions (measured: 20 fails most transport paths)
rules:
  - {gripper: "dual_arm/(left|right)_gripper", handle: "placard/(upper|lower)", allow: true}
start:
  joints: {dual_arm/right_s0: 0, dual_arm/right_s1: 0.9331579769662859, dual_arm/right_e0: 0,
           dual_arm/right_e1: -1.4565964740587118, dual_arm/right_w0: 1.5707963267948966,
           dual_arm/right_w1: 1.5707963267948966, dual_arm/right_w2: -0.8189581242301012}
  objects:
    placard: {grasp: "dual_arm/right_gripper > placard/upper"}
goal:
  # the placard turned by 180 degrees about the vertical axis through its pole (start: yaw -90
  # degrees), held by the left hand at the lower handle; the robot's joints are free (a goal region)
  objects:
    placard: {xyz: [0.55, 0.05, 0.925], rpy: [0, 0, 1.5707963267948966], grasp: "dual_arm/left_gripper > placard/lower"}
planners:
  # transition_weights: the releases onto the (unreachable) table are never tried: the placard is
  # kept in hand, as in the thesis.
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint,
     parameters: {local_targets: 1, range: 0.5, state_bias: 1,
                  transition_weights: "dual_arm/right_gripper < placard/upper=0;dual_arm/right_gripper < placard/upper (cf)=0;dual_arm/left_gripper < placard/lower=0;dual_arm/left_gripper < placard/lower (cf)=0;dual_arm/right_gripper < placard/lower=0;dual_arm/right_gripper < placard/lower (cf)=0;dual_arm/left_gripper < placard/upper=0;dual_arm/left_gripper < placard/upper (cf)=0"}}
  - {name: MRRT_states, type: MRRT, graph: states,
     parameters: {local_targets: 1, range: 0.5, state_bias: 1,
                  transition_weights: "dual_arm/right_gripper < placard/upper | 43=0;dual_arm/right_gripper < placard/upper | 43 (cf)=0;dual_arm/left_gripper < placard/lower | 43=0;dual_arm/left_gripper < placard/lower | 43 (cf)=0;dual_arm/right_gripper < placard/lower | 43=0;dual_arm/right_gripper < placard/lower | 43 (cf)=0;dual_arm/left_gripper < placard/upper | 43=0;dual_arm/left_gripper < placard/upper | 43 (cf)=0"}}
  - {name: MRRT_none, type: MRRT, graph: none,
     parameters: {local_targets: 1, range: 0.5, state_bias: 1,
                  transition_weights: "dual_arm/right_gripper < placard/upper=0;dual_arm/right_gripper < placard/upper (cf)=0;dual_arm/left_gripper < placard/lower=0;dual_arm/left_gripper < placard/lower (cf)=0;dual_arm/right_gripper < placard/lower=0;dual_arm/right_gripper < placard/lower (cf)=0;dual_arm/left_gripper < placard/upper=0;dual_arm/left_gripper < placard/upper (cf)=0"}}
  - {name: RRTConnect_none, type: RRTConnect, graph: none}
time_limit: 60
runs: 20
seed: 1
output: results/placard
