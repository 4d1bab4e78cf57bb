# The humanoid turns a placard (thesis Sec. 5.3.2, Fig. 5.9, Table 5.4): standing on both feet on
# the floor, stable at every point (the frictionless multi-contact criterion), it holds the placard
# (demos/models/placard.urdf) by its pole in the right hand (upper handle) and must turn it by 180
# degrees about the vertical axis, ending in the left hand (lower handle): right-hand, left-hand
# and two-hand grasp states in turn. The placard stays in the air: its releases onto the floor and
# every foot lift are weighted 0 (both feet stay on the floor), as in the thesis.
# Start: the right grasp frame at (0.45, 0, 1.0), approach axis +y, the pole vertical (placard yaw
# -pi/2); the arm's joints from a Newton-Raphson solve of that pose with the rest of the stand pose
# held. Goal: the mirror image for the left hand at the lower handle: placard yaw +pi/2, 0.15 m
# higher (a goal region: the robot's joints free).
# ompl-manip plan|benchmark|graph benchmarks/scenarios/humanoid_placard.yaml
name: humanoid_placard
models:
  - name: humanoid
    urdf: ../../demos/models/humanoid.urdf
    documentation: ../../demos/models/humanoid.srdf
    root_joint: floating
    bounds: {lower: [-0.5, -0.5, 0.4], upper: [0.5, 0.5, 1.0]}
  - name: floor
    urdf: ../../demos/models/floor.urdf
    documentation: ../../demos/models/floor.srdf
    root_joint: fixed
  - name: placard
    urdf: ../../demos/models/placard.urdf
    documentation: ../../demos/models/placard.srdf
    root_joint: floating
    bounds: {lower: [-0.5, -1.0, 0.3], upper: [1.2, 1.0, 2.0]}
graph: {stability: static_equilibrium, max_points_per_unit_length: 200}
rules:
  - {gripper: "humanoid/(left|right)_gripper", handle: "placard/(upper|lower)", allow: true}
start:
  joints: {humanoid/left_hip_pitch: -0.35, humanoid/left_knee: 0.7, humanoid/left_ankle_pitch: -0.35,
           humanoid/right_hip_pitch: -0.35, humanoid/right_knee: 0.7, humanoid/right_ankle_pitch: -0.35,
           humanoid/left_shoulder_roll: 0.15, humanoid/left_elbow: -0.3,
           humanoid/right_shoulder_pitch: -0.9618, humanoid/right_shoulder_roll: 0.106251,
           humanoid/right_shoulder_yaw: 0.150946, humanoid/right_elbow: -0.632842,
           humanoid/right_wrist_yaw: -1.78211, humanoid/right_wrist_pitch: 1.39395,
           humanoid/right_wrist_roll: -0.150192}
  objects:
    humanoid: {xyz: [0.0, 0, 0.6456236277], rpy: [0, 0, 0]}   # soles 2 mm above the floor
    placard: {grasp: "humanoid/right_gripper > placard/upper"}
goal:
  stance: [humanoid/left_foot, humanoid/right_foot]
  objects:
    placard: {xyz: [0.45, 0, 1.075], rpy: [0, 0, 1.5707963267948966], grasp: "humanoid/left_gripper > placard/lower"}
planners:
  # transition_weights: every foot lift and every release onto the floor weighted 0 (generated from
  # the graph's transition names).
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint,
     parameters: {state_bias: 1, range: 0.5, local_targets: 1,
                  transition_weights: "humanoid/left_gripper < placard/upper : free @ humanoid/left_foot, humanoid/right_foot=0;humanoid/left_gripper < placard/upper : free @ humanoid/left_foot, humanoid/right_foot (cf)=0;humanoid/left_gripper < placard/upper : free @ humanoid/left_foot=0;humanoid/left_gripper < placard/upper : free @ humanoid/left_foot (cf)=0;humanoid/left_gripper < placard/upper : free @ humanoid/right_foot=0;humanoid/left_gripper < placard/upper : free @ humanoid/right_foot (cf)=0;humanoid/left_gripper < placard/lower : free @ humanoid/left_foot, humanoid/right_foot=0;humanoid/left_gripper < placard/lower : free @ humanoid/left_foot, humanoid/right_foot (cf)=0;humanoid/left_gripper < placard/lower : free @ humanoid/left_foot=0;humanoid/left_gripper < placard/lower : free @ humanoid/left_foot (cf)=0;humanoid/left_gripper < placard/lower : free @ humanoid/right_foot=0;humanoid/left_gripper < placard/lower : free @ humanoid/right_foot (cf)=0;humanoid/right_gripper < placard/upper : free @ humanoid/left_foot, humanoid/right_foot=0;humanoid/right_gripper < placard/upper : free @ humanoid/left_foot=0;humanoid/right_gripper < placard/upper : free @ humanoid/left_foot (cf)=0;humanoid/right_gripper < placard/upper : free @ humanoid/right_foot=0;humanoid/right_gripper < placard/upper : free @ humanoid/right_foot (cf)=0;humanoid/right_gripper < placard/lower : free @ humanoid/left_foot, humanoid/right_foot=0;humanoid/right_gripper < placard/lower : free @ humanoid/left_foot, humanoid/right_foot (cf)=0;humanoid/right_gripper < placard/lower : free @ humanoid/left_foot=0;humanoid/right_gripper < placard/lower : free @ humanoid/left_foot (cf)=0;humanoid/right_gripper < placard/lower : free @ humanoid/right_foot=0;humanoid/right_gripper < placard/lower : free @ humanoid/right_foot (cf)=0;humanoid/left_foot lift : free @ humanoid/right_foot=0;humanoid/right_foot lift : free @ humanoid/left_foot=0;humanoid/left_foot lift : humanoid/left_gripper > placard/upper @ humanoid/right_foot=0;humanoid/right_foot lift : humanoid/left_gripper > placard/upper @ humanoid/left_foot=0;humanoid/left_foot lift : humanoid/left_gripper > placard/lower @ humanoid/right_foot=0;humanoid/right_foot lift : humanoid/left_gripper > placard/lower @ humanoid/left_foot=0;humanoid/left_foot lift : humanoid/right_gripper > placard/upper @ humanoid/right_foot=0;humanoid/right_foot lift : humanoid/right_gripper > placard/upper @ humanoid/left_foot=0;humanoid/left_foot lift : humanoid/right_gripper > placard/lower @ humanoid/right_foot=0;humanoid/right_foot lift : humanoid/right_gripper > placard/lower @ humanoid/left_foot=0;humanoid/left_foot lift : humanoid/left_gripper > placard/upper, humanoid/right_gripper > placard/lower @ humanoid/right_foot=0;humanoid/right_foot lift : humanoid/left_gripper > placard/upper, humanoid/right_gripper > placard/lower @ humanoid/left_foot=0;humanoid/left_foot lift : humanoid/left_gripper > placard/lower, humanoid/right_gripper > placard/upper @ humanoid/right_foot=0;humanoid/right_foot lift : humanoid/left_gripper > placard/lower, humanoid/right_gripper > placard/upper @ humanoid/left_foot=0"}}
time_limit: 120
runs: 20
seed: 1
output: results/humanoid_placard
