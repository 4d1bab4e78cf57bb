/* Tests of demos/models/dual_arm.urdf and dual_arm.srdf (issue 14, part 1): the model loads with
 * its documentation (14 arm joints, two gripper frames); forward kinematics of both grasp frames
 * against the chain of transforms written here from the URDF's numbers; left/right mirror
 * symmetry; the neutral pose is collision-free alone and with a table in front; both grippers
 * reach a point 5 cm above the table top in a configuration computed here in closed form. */
#include "ompl_manip/affordance/Documentation.h"
#include "ompl_manip/affordance/DocumentationFrames.h"
#include "ompl_manip/collision/CollisionChecker.h"
#include "ompl_manip/model/Device.h"
#include "ompl_manip/model/UrdfLoader.h"

#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

using namespace ompl_manip;
using model::Transform;

namespace
{
    constexpr double pi = boost::math::constants::pi<double>();
    const std::string models = std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models";
    const char *const kJoints[7] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};
    using Arm = std::array<double, 7>;
    // The joint ranges of dual_arm.urdf (symmetric): s0, s1, e0, e1, w0, w1, w2.
    const Arm kLimit = {1.7016, 2.147, 3.0541, 2.618, 3.059, 2.094, 3.059};

    Transform rot(const Eigen::Vector3d &axis, double a)
    {
        return Transform(Eigen::AngleAxisd(a, axis).toRotationMatrix(), Eigen::Vector3d::Zero());
    }
    Transform trans(double x, double y, double z)
    {
        return Transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, y, z));
    }

    /* The grasp frame of one arm in base_link, from the numbers of dual_arm.urdf / .srdf:
       mount xyz (0, ±0.25, 0.95), then joint origins along +z 0.10, 0.19, 0.18, 0.19, 0.18, 0.14,
       axes z, y, z, −y, z, y, z; flange 0.09; gripper_link rpy (0, −π/2, 0); grasp xyz (0.07, 0, 0). */
    Transform handGrasp(double side, const Arm &q)
    {
        const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), y = Eigen::Vector3d::UnitY();
        const std::array<Eigen::Vector3d, 7> axes = {z, y, z, -y, z, y, z};
        const std::array<double, 7> offsets = {0.0, 0.10, 0.19, 0.18, 0.19, 0.18, 0.14};
        Transform T = trans(0.0, side * 0.25, 0.95);
        for (int i = 0; i < 7; ++i)
            T = T * trans(0, 0, offsets[i]) * rot(axes[i], q[i]);
        return T * trans(0, 0, 0.09) * rot(y, -pi / 2) * trans(0.07, 0, 0);
    }

    struct World
    {
        model::DeviceConstPtr device;
        collision::CollisionScenePtr scene;
    };

    /* The robot with its documentation at the world origin; with the table (yawed by π/2, so that
       its 0.8 m side points away from the robot) centred at x = 0.75, top at z = 0.75. */
    World makeWorld(bool withTable)
    {
        model::DeviceBuilder builder;
        builder.addUrdfModel("dual_arm", models + "/dual_arm.urdf");
        if (withTable)
            builder.addUrdfModel("table", models + "/table.urdf",
                                 model::RootJoint::fixed(Transform(rot(Eigen::Vector3d::UnitZ(), pi / 2).R,
                                                                   Eigen::Vector3d(0.75, 0.0, 0.75))));
        std::set<std::string> links;
        for (const auto &link : builder.device().links())
            if (link.model == "dual_arm")
                links.insert(link.name.substr(std::string("dual_arm/").size()));
        const auto doc = affordance::parseDocumentationFile(models + "/dual_arm.srdf", links,
                                                            model::urdfRobotName(models + "/dual_arm.urdf"));
        affordance::addDocumentationFrames(builder, "dual_arm", doc);
        World w;
        w.device = builder.build();
        w.scene = std::make_shared<collision::CollisionScene>(w.device);
        w.scene->loadDisabledCollisions(models + "/dual_arm.srdf", "dual_arm");
        return w;
    }

    Eigen::VectorXd configuration(const model::Device &d, const Arm &left, const Arm &right)
    {
        std::map<std::string, double> values;
        for (int i = 0; i < 7; ++i)
        {
            values[std::string("dual_arm/left_") + kJoints[i]] = left[i];
            values[std::string("dual_arm/right_") + kJoints[i]] = right[i];
        }
        return d.configuration(values);
    }

    /* The grasp frames (left, right) computed by the library. */
    std::array<Transform, 2> libraryGrasps(const model::Device &d, const Eigen::VectorXd &q)
    {
        model::DeviceData data(d);
        d.forwardKinematics(q, data);
        return {data.framePoses[d.frameIndex("dual_arm/left_gripper")],
                data.framePoses[d.frameIndex("dual_arm/right_gripper")]};
    }

    ::testing::AssertionResult samePose(const Transform &a, const Transform &b, double tol)
    {
        const double e = std::max((a.R - b.R).cwiseAbs().maxCoeff(), (a.p - b.p).cwiseAbs().maxCoeff());
        if (e <= tol)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "poses differ by " << e << "\np = " << a.p.transpose()
                                             << "\nexpected p = " << b.p.transpose();
    }

    /* Mirror in y = 0 of a left-arm configuration: rotations about z change sign, about y not. */
    Arm mirror(const Arm &q)
    {
        return {-q[0], q[1], -q[2], q[3], -q[4], q[5], -q[6]};
    }

    /* Grasp point at (x, 0.25·side, zTarget), fingers pointing down (approach −z), with s0 = e0 =
       w0 = w2 = 0: the arm moves in its vertical plane y = ±0.25. The wrist (w1 axis) is then
       0.30 m (w1 → flange 0.23 + grasp 0.07) above the target; shoulder (s1 axis) at z = 1.05;
       two 0.37 m links: elbow-up triangle. The link direction after a y-rotation by a is
       (sin a, 0, cos a); e1 turns about −y, so the forearm is at s1 − e1 and the hand at
       s1 − e1 + w1 = π (pointing down). */
    Arm reachDown(double x, double zTarget)
    {
        const double dx = x, dz = zTarget + 0.30 - 1.05;
        const double d = std::hypot(dx, dz), phi = std::atan2(dx, dz), alpha = std::acos(d / 2.0 / 0.37);
        const double upper = phi - alpha, fore = phi + alpha;
        return {0.0, upper, 0.0, upper - fore, 0.0, pi - fore, 0.0};
    }
}  // namespace

TEST(DualArmModel, LoadsWithFourteenArmJointsAndTwoGrippers)
{
    const World w = makeWorld(false);
    const model::Device &d = *w.device;
    EXPECT_EQ(d.nq(), 14);
    EXPECT_EQ(d.nv(), 14);
    for (const char *side : {"left_", "right_"})
        for (const char *j : kJoints)
        {
            const std::string name = std::string("dual_arm/") + side + j;
            EXPECT_EQ(d.joints()[d.jointIndex(name)].type, model::JointType::Revolute) << name;
        }
    EXPECT_GE(d.frameIndex("dual_arm/left_gripper"), 0);
    EXPECT_GE(d.frameIndex("dual_arm/right_gripper"), 0);
    // Masses from the URDF: base 60, per arm 5.7 + 3.2 + 4.3 + 2.1 + 2.2 + 1.6 + 0.35 and 0.5 of gripper.
    EXPECT_NEAR(d.totalMass(), 60.0 + 2 * (19.45 + 0.5), 1e-9);
    // The neutral configuration is q = 0 (symmetric ranges).
    EXPECT_LT(d.configurationSpace().neutral().cwiseAbs().maxCoeff(), 1e-15);
}

TEST(DualArmModel, ForwardKinematicsMatchesHandChain)
{
    const World w = makeWorld(false);
    const model::Device &d = *w.device;
    const Arm zero{};
    // Neutral: both arms straight up, grasp frames at (0, ±0.25, 0.95 + 0.10 + 0.37 + 0.37 + 0.23 + 0.07).
    {
        const auto g = libraryGrasps(d, configuration(d, zero, zero));
        EXPECT_TRUE(samePose(g[0], handGrasp(+1, zero), 1e-12));
        EXPECT_TRUE(samePose(g[1], handGrasp(-1, zero), 1e-12));
        EXPECT_NEAR((g[0].p - Eigen::Vector3d(0, 0.25, 2.09)).norm(), 0.0, 1e-12);
        EXPECT_NEAR((g[1].p - Eigen::Vector3d(0, -0.25, 2.09)).norm(), 0.0, 1e-12);
        // Approach axis X up, Z (through the pads) = tool0 −x = −x of the base.
        EXPECT_NEAR((g[0].R.col(0) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
        EXPECT_NEAR((g[0].R.col(2) + Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
    }
    // s1 = +π/2 on the left arm only: left arm horizontal along +x at the shoulder height 1.05.
    {
        Arm q = zero;
        q[1] = pi / 2;
        const auto g = libraryGrasps(d, configuration(d, q, zero));
        EXPECT_TRUE(samePose(g[0], handGrasp(+1, q), 1e-12));
        EXPECT_NEAR((g[0].p - Eigen::Vector3d(1.04, 0.25, 1.05)).norm(), 0.0, 1e-12);
        EXPECT_NEAR((g[0].R.col(0) - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
        EXPECT_NEAR((g[1].p - Eigen::Vector3d(0, -0.25, 2.09)).norm(), 0.0, 1e-12);
    }
    // Random configurations within the limits, both arms.
    ompl::RNG rng(14);
    for (int k = 0; k < 30; ++k)
    {
        Arm left, right;
        for (int i = 0; i < 7; ++i)
        {
            left[i] = rng.uniformReal(-kLimit[i], kLimit[i]);
            right[i] = rng.uniformReal(-kLimit[i], kLimit[i]);
        }
        const auto g = libraryGrasps(d, configuration(d, left, right));
        EXPECT_TRUE(samePose(g[0], handGrasp(+1, left), 1e-12)) << "sample " << k;
        EXPECT_TRUE(samePose(g[1], handGrasp(-1, right), 1e-12)) << "sample " << k;
    }
}

TEST(DualArmModel, MirroredConfigurationsGiveMirroredGrasps)
{
    const World w = makeWorld(false);
    const model::Device &d = *w.device;
    const Eigen::Matrix3d S = Eigen::Vector3d(1, -1, 1).asDiagonal();
    ompl::RNG rng(41);
    for (int k = 0; k < 30; ++k)
    {
        Arm left;
        for (int i = 0; i < 7; ++i)
            left[i] = rng.uniformReal(-1.5, 1.5);
        const auto g = libraryGrasps(d, configuration(d, left, mirror(left)));
        EXPECT_NEAR((g[1].p - S * g[0].p).norm(), 0.0, 1e-12) << "sample " << k;
        // The mirrored frame, made right-handed again: R_right = S R_left S.
        EXPECT_NEAR((g[1].R - S * g[0].R * S).norm(), 0.0, 1e-12) << "sample " << k;
    }
}

TEST(DualArmModel, NeutralPoseIsCollisionFreeAloneAndWithTable)
{
    for (bool withTable : {false, true})
    {
        const World w = makeWorld(withTable);
        collision::CollisionChecker checker(w.scene);
        collision::CollisionReport report;
        EXPECT_TRUE(checker.isValid(w.device->configurationSpace().neutral(), &report))
            << (withTable ? "with the table: " : "alone: ") << report.message;
    }
    // The checker does see the robot: the left arm swung down through the torso (s1 = π/2,
    // s0 = −π/2: the arm points along −y, across the body) collides.
    const World w = makeWorld(false);
    collision::CollisionChecker checker(w.scene);
    Arm q{};
    q[0] = -pi / 2;
    q[1] = pi / 2;
    EXPECT_FALSE(checker.isValid(configuration(*w.device, q, Arm{})));
}

TEST(DualArmModel, BothGrippersReachAboveTheTable)
{
    // Target 5 cm above the table top (z = 0.75) at x = 0.6, in each arm's plane y = ±0.25
    // (the table spans x 0.35 .. 1.15, y ±0.6). Closed-form configuration: see reachDown.
    const World w = makeWorld(true);
    const model::Device &d = *w.device;
    const Arm left = reachDown(0.6, 0.80), right = mirror(left);
    for (int i = 0; i < 7; ++i)
        EXPECT_LE(std::abs(left[i]), kLimit[i]) << kJoints[i];
    const Eigen::VectorXd q = configuration(d, left, right);
    const auto g = libraryGrasps(d, q);
    EXPECT_NEAR((g[0].p - Eigen::Vector3d(0.6, 0.25, 0.80)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((g[1].p - Eigen::Vector3d(0.6, -0.25, 0.80)).norm(), 0.0, 1e-12);
    // Fingers pointing down (approach axis −z).
    EXPECT_NEAR((g[0].R.col(0) + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((g[1].R.col(0) + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
    collision::CollisionChecker checker(w.scene);
    collision::CollisionReport report;
    EXPECT_TRUE(checker.isValid(q, &report)) << report.message;
    // 4 cm lower the finger tips (3 cm ahead of the grasp frame) are in the table top.
    const Eigen::VectorXd low = configuration(d, reachDown(0.6, 0.76), mirror(reachDown(0.6, 0.76)));
    EXPECT_FALSE(checker.isValid(low));
}
