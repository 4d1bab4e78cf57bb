/* ompl_manip demos — the humanoid in front of a staircase (thesis Sec. 2.3, Fig. 2.9, Table 2.3):
 * demos/models/humanoid.urdf (free-floating pelvis), floor.urdf and stairs.urdf, with their
 * documentation; the feet contacts, the supports and the stability criteria of the benchmark
 * of Table 2.3, shared by bench_stability and the tests. */
#ifndef OMPL_MANIP_DEMOS_HUMANOID_SCENES_
#define OMPL_MANIP_DEMOS_HUMANOID_SCENES_

#include <ompl_manip/affordance/Documentation.h>
#include <ompl_manip/affordance/ManipulationConstraints.h>
#include <ompl_manip/model/Device.h>
#include <ompl_manip/stability/StabilityFunctions.h>

#include <Eigen/Core>

#include <vector>

namespace ompl_manip
{
    namespace demos
    {
        struct HumanoidStairsScene
        {
            model::DeviceConstPtr device;
            affordance::Documentation humanoid, floor, stairs;
            int pelvis{-1};  ///< the robot's root link ("humanoid/pelvis")
            /** The soles (documented contacts "left_foot", "right_foot") as polygons and as point contacts. */
            affordance::ContactPolygon leftSole, rightSole;
            std::vector<stability::ContactPoint> leftPoints, rightPoints;
            /** The supports: the floor's top and the two steps. */
            affordance::ContactPolygon floorTop, step1, step2;
            /** The stairs' frame in the world (the foot of the first step). */
            Eigen::Vector3d stairsOrigin{0.3, 0.0, 0.0};
            /** Both feet flat on the floor in front of the stairs, knees bent (the model's stand pose). */
            Eigen::VectorXd stand;
        };
        /** \brief The scene; the humanoid's pelvis is free in x ∈ [−0.6, 1.2], y ∈ [−0.6, 0.6],
            z ∈ [0.3, 1.3]. Throws what the loaders throw on a bad model file. */
        HumanoidStairsScene makeHumanoidStairsScene();

        /** \brief The placement constraints of one sole on a set of supports (margin 0.002 m, as the
            graph factory's default). */
        affordance::PlacementConstraints solePlacement(const HumanoidStairsScene &scene,
                                                       const affordance::ContactPolygon &sole,
                                                       const std::vector<affordance::ContactPolygon> &supports);
    }  // namespace demos
}  // namespace ompl_manip

#endif
