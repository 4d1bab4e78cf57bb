#include "ManipulationProblems.h"

#include "DemoScenes.h"

#include <ompl_manip/constraints/Functions.h>

#include <boost/math/constants/constants.hpp>

#include <stdexcept>

namespace ompl_manip
{
    namespace demos
    {
        namespace
        {
            constexpr double pi = boost::math::constants::pi<double>();
            constexpr double tableHeight = 0.75;
            constexpr double contactGap = 0.002;  // objects rest this far above their support (no touching contact)

            using constraints::Constraint;
            using constraints::ConstraintSet;

            std::shared_ptr<const model::ConfigurationSpace> spaceOf(const model::DeviceConstPtr &device)
            {
                return std::shared_ptr<const model::ConfigurationSpace>(device, &device->configurationSpace());
            }

            ConstraintSet setOf(std::initializer_list<constraints::ConstraintConstPtr> list)
            {
                ConstraintSet s;
                for (const auto &c : list)
                    s.add(c, 0);
                return s;
            }

            /** A constraint on some velocity rows of a function; the right-hand side of a validation
                constraint is given (in the function's output group). */
            constraints::ConstraintPtr rows(const constraints::DifferentiableFunctionConstPtr &f, std::vector<bool> mask,
                                            const Eigen::VectorXd *rhs = nullptr)
            {
                auto c = std::make_shared<Constraint>(f, std::move(mask));
                if (rhs)
                    c->setDefaultRightHandSide(*rhs);
                return c;
            }

            /** The pick-and-place graph of the header comment, on given grasp / placement constraints. */
            graph::ConstraintGraphPtr pickAndPlaceGraph(const model::DeviceConstPtr &device, const ConstraintSet &grasp,
                                                        const ConstraintSet &graspParam, const ConstraintSet &placement,
                                                        const ConstraintSet &placementParam, bool crossedFoliation)
            {
                auto g = std::make_shared<graph::ConstraintGraph>(spaceOf(device));
                const int G = g->addState("grasp", grasp);
                const int P = g->addState("placement", placement);
                const int transit = g->addTransition("transit", P, P, P, placementParam);
                const int approach = g->addTransition("approach", P, G, P, placementParam);
                const int transfer = g->addTransition("transfer", G, G, G, graspParam);
                const int release = g->addTransition("release", G, P, G, graspParam);
                g->addTransition("retreat", G, P, P, placementParam);
                if (crossedFoliation)
                {
                    g->addCrossedFoliationTransition("approach (cf)", approach, transfer);
                    g->addCrossedFoliationTransition("release (cf)", release, transit);
                }
                g->validate();
                return g;
            }
        }  // namespace

        // ---------------------------------------------------------------------------------- (a)
        ManipulationProblem makePlanarDiscProblem(bool crossedFoliation)
        {
            const std::string dir = modelDirectory();
            ManipulationProblem p;
            p.name = "planar";
            model::DeviceBuilder b;
            const double radius = 0.05, clearance = 0.01;
            const double line = -0.45;  // the disc's centre stays on y = line when placed
            b.addUrdfModel("arm", dir + "/planar3.urdf");
            // The table seen edge-on: its top face at y = line - radius - gap, under the whole workspace.
            const double top = line - radius - contactGap;
            b.addUrdfModelFromString("table",
                                     "<robot name='planar_table'><link name='base_link'><collision><origin xyz='0 " +
                                         std::to_string(top - 0.05) +
                                         " 0'/><geometry><box size='2.4 0.1 0.1'/></geometry></collision></link></robot>");
            b.addUrdfModel("disc", dir + "/disc.urdf", model::RootJoint::planar({-1.3, -1.3}, {1.3, 1.3}));
            const int hand = b.addFrame("arm/grasp", "arm/hand", model::Transform());
            const int disc = b.addFrame("disc/centre", "disc/base_link", model::Transform());
            const int lineFrame = b.addFrame("table/line", "table/base_link",
                                             model::Transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, line, 0)));
            p.device = b.build();
            const model::DeviceConstPtr &dev = p.device;
            const model::Device &d = *dev;
            p.collision = std::make_shared<collision::CollisionScene>(p.device);
            // The disc rests on the table line: the pair is a contact, not a collision.
            p.collision->disableCollision("disc/base_link", "table/base_link");

            // Grasp: the disc's centre at (radius + clearance, 0) in the hand frame; its angle free.
            auto inHand = std::make_shared<constraints::RelativePosition>("disc in hand", dev, hand, disc);
            Eigen::VectorXd graspRhs(3);
            graspRhs << radius + clearance, 0.0, 0.0;
            auto handToDisc = std::make_shared<constraints::RelativeTransformation>("hand-disc", dev, hand, disc);
            const ConstraintSet grasp = setOf({rows(inHand, {true, true, false}, &graspRhs)});
            const ConstraintSet graspParam = setOf({rows(handToDisc, {false, false, false, false, false, true})});
            // Placement: the centre on the line; position along it and angle free.
            auto onLine = std::make_shared<constraints::RelativeTransformation>("disc on line", dev, lineFrame, disc);
            const ConstraintSet placement = setOf({rows(onLine, {false, true, false, false, false, false})});
            const ConstraintSet placementParam = setOf({rows(onLine, {true, false, false, false, false, true})});
            p.graph = pickAndPlaceGraph(p.device, grasp, graspParam, placement, placementParam, crossedFoliation);

            // Start: disc on the right, arm folded up; goal: disc on the left, arm folded the other way.
            auto config = [&](double j1, double j2, double j3, double x) {
                Eigen::VectorXd q = d.configuration({{"arm/j1", j1}, {"arm/j2", j2}, {"arm/j3", j3}});
                // The disc's planar root joint: x, y, cos θ, sin θ after the arm's coordinates.
                const int j = d.findJoint("disc/root_joint");
                if (j < 0)
                    throw std::logic_error("planar problem: no disc root joint");
                const int iq = d.joints()[static_cast<std::size_t>(j)].iq;
                q[iq] = x;
                q[iq + 1] = line;
                q[iq + 2] = 1.0;
                q[iq + 3] = 0.0;
                return q;
            };
            p.start = config(1.2, 0.8, 0.6, 0.55);
            p.goals = {config(1.9, -0.8, -0.6, -0.55)};
            return p;
        }

        // ---------------------------------------------------------------------------------- (b)
        ManipulationProblem makeUr5BottleProblem(bool crossedFoliation)
        {
            const std::string dir = modelDirectory();
            ManipulationProblem p;
            p.name = "bottle";
            model::DeviceBuilder b;
            const double halfLength = 0.1, handleHeight = 0.05;  // handle 5 cm above the bottle's centre
            // The bottle's axis lies this far beyond the gripper frame (centre of the finger pads):
            // the 6 cm bottle then clears the palm face, 4 cm behind the pads' centre, by 5 mm.
            const double graspClearance = 0.005;
            b.addUrdfModel("table", dir + "/table.urdf",
                           model::RootJoint::fixed(model::Transform::fromXyzRpy({0.2, 0.0, tableHeight}, {0, 0, 0})));
            b.addUrdfModel("ur5", dir + "/ur5.urdf",
                           model::RootJoint::fixed(model::Transform::fromXyzRpy({-0.25, 0.0, tableHeight}, {0, 0, pi})));
            b.addUrdfModel("bottle", dir + "/bottle.urdf",
                           model::RootJoint::floating({-0.6, -0.8, tableHeight + halfLength}, {0.9, 0.8, tableHeight + 0.8}));
            const int gripper = b.addFrame("ur5/gripper", "ur5/gripper_link", ur5GripperPlacement());
            // Axial handle near the axis, 5 cm above the centre. At the grasp the gripper frame coincides
            // with it: X (approach) horizontal, Z (the axis through both finger pads) horizontal, so
            // the fingers close across the bottle, and Y along the bottle's axis — the free rotation.
            Eigen::Matrix3d handleAxes;
            handleAxes << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // columns X, Y, Z in the bottle frame
            const int handle = b.addFrame("bottle/handle", "bottle/base_link",
                                          model::Transform(handleAxes, Eigen::Vector3d(-graspClearance, 0, handleHeight)));
            const int bottle = b.addFrame("bottle/centre", "bottle/base_link", model::Transform());
            const int top = b.addFrame("table/top", "table/base_link", model::Transform());
            p.device = b.build();
            const model::DeviceConstPtr &dev = p.device;
            const model::Device &d = *dev;
            p.collision = std::make_shared<collision::CollisionScene>(p.device);
            for (const auto &link : d.links())
                if (link.model == "ur5" && link.name.find("finger") != std::string::npos)
                    p.collision->disableCollision(link.name, "bottle/base_link");
            p.collision->disableCollision("bottle/base_link", "table/base_link");

            auto gripperToHandle = std::make_shared<constraints::RelativeTransformation>("gripper-handle", dev, gripper, handle);
            const ConstraintSet grasp = setOf({rows(gripperToHandle, {true, true, true, true, false, true})});
            const ConstraintSet graspParam = setOf({rows(gripperToHandle, {false, false, false, false, true, false})});
            auto onTable = std::make_shared<constraints::RelativeTransformation>("bottle on table", dev, top, bottle);
            Eigen::VectorXd standing(7);
            standing << 0.0, 0.0, halfLength + contactGap, 0.0, 0.0, 0.0, 1.0;
            const ConstraintSet placement = setOf({rows(onTable, {false, false, true, true, true, false}, &standing)});
            auto placementParamC = rows(onTable, {true, true, false, false, false, true});
            const ConstraintSet placementParam = setOf({placementParamC});
            p.graph = pickAndPlaceGraph(p.device, grasp, graspParam, placement, placementParam, crossedFoliation);

            // The table frame is at the table top centre (0.2, 0, 0.75); the bottle moves from
            // the right of the arm to its left.
            auto config = [&](const std::vector<double> &arm, double x, double y) {
                const std::vector<std::string> joints = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                                         "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
                std::map<std::string, double> values;
                for (std::size_t i = 0; i < joints.size(); ++i)
                    values["ur5/" + joints[i]] = arm[i];
                Eigen::VectorXd q = d.configuration(values);
                const int j = d.findJoint("bottle/root_joint");
                if (j < 0)
                    throw std::logic_error("bottle problem: no bottle root joint");
                const int iq = d.joints()[static_cast<std::size_t>(j)].iq;
                q.segment(iq, 7) << x, y, tableHeight + halfLength + contactGap, 0.0, 0.0, 0.0, 1.0;
                return q;
            };
            // With the Appendix-A Lipschitz bound of the gripper-handle function (both chains), the
            // continuity radius σ/K is a few centimetres: carrying the bottle across the table takes
            // 50-70 IPs per unit length, more than the thesis's N_max = 20 (measured, see issue 5's note).
            p.projectorSettings.maxPointsPerUnitLength = 100.0;
            p.start = config({0.0, -1.7, 1.7, -1.57, -1.57, 0.0}, 0.25, -0.3);
            p.goals = {config({0.0, -1.7, 1.7, -1.57, -1.57, 0.0}, 0.25, 0.3)};
            return p;
        }

        // ---------------------------------------------------------------------------------- (c)
        ManipulationProblem makeUr5TrivialProblem()
        {
            Ur5TableScene scene = makeUr5TableScene(false);
            ManipulationProblem p;
            p.name = "trivial";
            p.device = scene.device;
            p.collision = scene.collision;
            p.graph = std::make_shared<graph::ConstraintGraph>(spaceOf(p.device));
            const int free = p.graph->addState("free");
            p.graph->addTransition("move", free, free, free);
            p.graph->validate();
            p.start = scene.start;
            p.goals = {scene.goal};
            return p;
        }

    }  // namespace demos
}  // namespace ompl_manip
