# A humanoid climbs two steps quasi-statically (thesis Sec. 5.3.1, Fig. 2.9): locomotion as
# manipulation planning. The robot (demos/models/humanoid.urdf, free-floating pelvis) stands on its
# soles, documented as contacts; the graph factory makes a state per stance (both feet, left foot,
# right foot), feet placed on the floor or a step (a foot may slide on its surface: where it
# stands is the leaf parameter), the frictionless multi-contact criterion at the lower priority
# (Sec. 2.3.2). Transitions lift a foot (weight shifted onto the other one first, then lifted 3 cm
# straight up) and land it (crossed foliation: on a place another component has reached).
# Start: standing on the floor 0.3 m before the first step (the stand pose of the model's README).
# Goal: standing on the second step, the pelvis 0.2 m higher and 0.73 m further (joints free).
# ompl-manip plan|benchmark|graph benchmarks/scenarios/humanoid_stairs.yaml
name: humanoid_stairs
models:
  - name: humanoid
    urdf: ../../demos/models/humanoid.urdf
    documentation: ../../demos/models/humanoid.srdf
    root_joint: floating
    bounds: {lower: [-0.5, -0.5, 0.4], upper: [1.2, 0.5, 1.1]}
    # Arms and head held in the stand pose (climbing is the legs' work): 20 coordinates planned, not 36.
    locked_joints: {neck_yaw: 0, neck_pitch: 0,
                    left_shoulder_pitch: 0, left_shoulder_roll: 0.15, left_shoulder_yaw: 0, left_elbow: -0.3,
                    left_wrist_yaw: 0, left_wrist_pitch: 0, left_wrist_roll: 0,
                    right_shoulder_pitch: 0, right_shoulder_roll: -0.15, right_shoulder_yaw: 0, right_elbow: -0.3,
                    right_wrist_yaw: 0, right_wrist_pitch: 0, right_wrist_roll: 0}
  - name: floor
    urdf: ../../demos/models/floor.urdf
    documentation: ../../demos/models/floor.srdf
    root_joint: fixed
  - name: stairs
    urdf: ../../demos/models/stairs.urdf
    documentation: ../../demos/models/stairs.srdf
    root_joint: fixed
    pose: {xyz: [0.3, 0, 0], rpy: [0, 0, 0]}
graph: {stability: static_equilibrium, max_points_per_unit_length: 200}   # feet placements through 6-joint legs: 60 to 90 certified IPs per unit length (measured)
start:
  joints: {humanoid/left_hip_pitch: -0.35, humanoid/left_knee: 0.7, humanoid/left_ankle_pitch: -0.35,
           humanoid/right_hip_pitch: -0.35, humanoid/right_knee: 0.7, humanoid/right_ankle_pitch: -0.35}
  objects:
    humanoid: {xyz: [0.0, 0, 0.6456236277], rpy: [0, 0, 0]}   # soles 2 mm (the placement margin) above the floor
goal:
  stance: [humanoid/left_foot, humanoid/right_foot]
  objects:
    humanoid: {xyz: [0.73, 0, 0.8456236277], rpy: [0, 0, 0]}  # both soles on the second step
planners:
  - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {state_bias: 1, range: 0.5, local_targets: 1}}
  - {name: MRRT_states, type: MRRT, graph: states, parameters: {state_bias: 1}}
  - {name: MRRT_none, type: MRRT, graph: none, parameters: {state_bias: 1}}
  - {name: RRTConnect_none, type: RRTConnect, graph: none}
time_limit: 120
runs: 20
seed: 1
output: results/humanoid_stairs
