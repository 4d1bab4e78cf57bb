# test_path_checker's FK consistency world (models only): a fixed table, the planar3 arm (a
# continuous joint) on a tilted mount, the branching tree of checker_tree.urdf on a floating
# root, and the disc on a planar root turned about z.
name: checker_kinematics
models:
  - name: table
    urdf: ../../demos/models/table.urdf
    pose: {xyz: [0.2, 0.0, 0.75]}
  - name: planar3
    urdf: ../../demos/models/planar3.urdf
    pose: {xyz: [0.0, 0.3, 1.0], rpy: [0.2, -0.1, 0.5]}
  - name: tree
    urdf: checker_tree.urdf
    root_joint: floating
    pose: {xyz: [0.1, -0.2, 0.9], rpy: [0.0, 0.3, -1.0]}
    bounds: {lower: [-0.5, -0.6, -0.2], upper: [0.7, 0.4, 0.8]}
  - name: disc
    urdf: ../../demos/models/disc.urdf
    root_joint: planar
    pose: {xyz: [0.0, 0.0, 0.76], rpy: [0.0, 0.0, 0.3]}
    bounds: {lower: [-0.5, -0.4], upper: [0.5, 0.4]}
