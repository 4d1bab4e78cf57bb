/* ompl_manip demos — the hand-built scenes shared by demos, tests and benchmarks.
 * (Scenario files replace these for users; these stay as fixed references.) */
#ifndef OMPL_MANIP_DEMOS_DEMO_SCENES_
#define OMPL_MANIP_DEMOS_DEMO_SCENES_

#include <ompl_manip/collision/CollisionScene.h>
#include <ompl_manip/model/Device.h>

#include <ompl/geometric/SimpleSetup.h>

#include <string>

namespace ompl_manip
{
    namespace demos
    {
        /** \brief demos/models, from the source tree. */
        std::string modelDirectory();

        /** \brief Grasp frame of the UR5-like arm's gripper, in ur5/gripper_link (X approach, Z free). */
        model::Transform ur5GripperPlacement();

        /** \brief The UR5-like arm on a table (its base on the table top, facing +x), a pillar on
            the table in front of it; optionally a free-floating box (model "box"). The arm's
            gripper frame is "ur5/gripper". */
        struct Ur5TableScene
        {
            model::DeviceConstPtr device;
            collision::CollisionScenePtr collision;
            int gripperFrame{-1};
            Eigen::VectorXd start;  ///< arm left of the pillar (box, if any, held in the gripper)
            Eigen::VectorXd goal;   ///< arm right of the pillar
        };
        Ur5TableScene makeUr5TableScene(bool withHeldBox = false);

        /** \brief An ompl::geometric::SimpleSetup on the scene's ConfigurationStateSpace with the
            collision validity checker (resolution 0.005 of the extent) and the scene's start and goal. */
        ompl::geometric::SimpleSetupPtr makeSimpleSetup(const Ur5TableScene &scene);

        /** \brief Set the floating box of the scene into the gripper (its centre at the grasp frame)
            for the arm joints already in q. */
        void placeBoxInGripper(const Ur5TableScene &scene, Eigen::Ref<Eigen::VectorXd> q);
    }  // namespace demos
}  // namespace ompl_manip

#endif
