#include "DemoScenes.h"

#include <ompl_manip/spaces/CollisionValidityChecker.h>
#include <ompl_manip/spaces/ConfigurationStateSpace.h>

#include <boost/math/constants/constants.hpp>

namespace ompl_manip
{
    namespace demos
    {
        namespace
        {
            constexpr double pi = boost::math::constants::pi<double>();
            constexpr double tableHeight = 0.75;
        }  // namespace

        std::string modelDirectory()
        {
            return std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models";
        }

        model::Transform ur5GripperPlacement()
        {
            // Between the finger pads (the centre of the finger pads, demos/models/ur5.urdf).
            return model::Transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.07, 0.0, 0.0));
        }

        Ur5TableScene makeUr5TableScene(bool withHeldBox)
        {
            const std::string dir = modelDirectory();
            Ur5TableScene s;
            model::DeviceBuilder b;
            b.addUrdfModel("table", dir + "/table.urdf",
                           model::RootJoint::fixed(model::Transform::fromXyzRpy({0.2, 0.0, tableHeight}, {0, 0, 0})));
            // Base on the table top near its -x edge, yawed by π so that the DH "stretched" pose points to +x.
            b.addUrdfModel("ur5", dir + "/ur5.urdf",
                           model::RootJoint::fixed(model::Transform::fromXyzRpy({-0.25, 0.0, tableHeight}, {0, 0, pi})));
            b.addUrdfModel("pillar", dir + "/pillar.urdf",
                           model::RootJoint::fixed(model::Transform::fromXyzRpy({0.3, 0.0, tableHeight}, {0, 0, 0})));
            if (withHeldBox)
                b.addUrdfModel("box", dir + "/box.urdf",
                               model::RootJoint::floating({-1.0, -1.0, 0.0}, {1.5, 1.0, 2.0}));
            s.gripperFrame = b.addFrame("ur5/gripper", "ur5/gripper_link", ur5GripperPlacement());
            s.device = b.build();
            const model::Device &d = *s.device;
            s.collision = std::make_shared<collision::CollisionScene>(s.device);
            if (withHeldBox)
                for (const auto &link : d.links())
                    if (link.model == "ur5" && link.name.find("finger") != std::string::npos)
                        s.collision->disableCollision(link.name, "box/base_link");

            // Reaching over the table on either side of the pillar.
            const std::vector<std::string> joints = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                                     "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
            // Tool pointing down (θ2 + θ3 + θ4 = -π/2), gripper 9 cm above the table top.
            const double startValues[6] = {0.7, -1.3, 2.0, -2.2708, -1.5708, 0.0};
            const double goalValues[6] = {-0.7, -1.3, 2.0, -2.2708, -1.5708, 0.0};
            std::map<std::string, double> start, goal;
            for (int i = 0; i < 6; ++i)
            {
                start["ur5/" + joints[i]] = startValues[i];
                goal["ur5/" + joints[i]] = goalValues[i];
            }
            s.start = d.configuration(start);
            s.goal = d.configuration(goal);
            if (withHeldBox)
            {
                placeBoxInGripper(s, s.start);
                placeBoxInGripper(s, s.goal);
            }
            return s;
        }

        ompl::geometric::SimpleSetupPtr makeSimpleSetup(const Ur5TableScene &scene)
        {
            auto cs = std::shared_ptr<const model::ConfigurationSpace>(scene.device, &scene.device->configurationSpace());
            auto space = std::make_shared<spaces::ConfigurationStateSpace>(cs);
            auto ss = std::make_shared<ompl::geometric::SimpleSetup>(space);
            ss->setStateValidityChecker(
                std::make_shared<spaces::CollisionValidityChecker>(ss->getSpaceInformation(), scene.collision));
            ss->getSpaceInformation()->setStateValidityCheckingResolution(0.005);
            ompl::base::ScopedState<> start(space), goal(space);
            space->setConfiguration(start.get(), scene.start);
            space->setConfiguration(goal.get(), scene.goal);
            ss->setStartAndGoalStates(start, goal);
            return ss;
        }

        void placeBoxInGripper(const Ur5TableScene &scene, Eigen::Ref<Eigen::VectorXd> q)
        {
            const auto &d = *scene.device;
            const int j = d.jointIndex("box/root_joint");
            model::DeviceData data(d);
            d.forwardKinematics(q, data);
            const model::Transform &G = data.framePoses[scene.gripperFrame];
            const auto &joint = d.joints()[j];
            q.segment<3>(joint.iq) = G.p;
            q.segment<4>(joint.iq + 3) = Eigen::Quaterniond(G.R).coeffs();
        }
    }  // namespace demos
}  // namespace ompl_manip
