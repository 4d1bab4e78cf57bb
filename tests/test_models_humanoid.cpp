/* Tests of demos/models/humanoid.urdf / .srdf, floor.urdf / .srdf and stairs.urdf / .srdf: the
 * humanoid loads with a floating root and its documentation (29 revolute joints, nq 36, nv 35, two
 * grippers, two sole contacts); its total mass is the sum of the masses written here; the stand
 * configuration of demos/models/README.md puts both soles flat on z = 0 at the documented pelvis
 * height, with the centre of mass over the support polygon; it is collision-free on the floor
 * (the documentation's disabled pairs applied); the grasp frames against a chain of transforms
 * written here from the URDF's numbers, and the left/right mirror; the step contacts of the
 * stairs; the stand raised onto step 1 and a step-up configuration (one sole on step 1, the other
 * on the floor, 0.1 m lower) computed here in closed form, within the joint limits and
 * collision-free. Every expected value is worked out from the numbers in the files' comments,
 * not read back from the library. */
#include "ompl_manip/affordance/Documentation.h"
#include "ompl_manip/affordance/DocumentationFrames.h"
#include "ompl_manip/affordance/GraphFactory.h"
#include "ompl_manip/collision/CollisionChecker.h"
#include "ompl_manip/model/Device.h"
#include "ompl_manip/model/UrdfLoader.h"

#include <gtest/gtest.h>

#include "PlanarHull.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

using namespace ompl_manip;
using model::Transform;

namespace
{
    const std::string models = std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/";
    const double pi = std::acos(-1.0);

    // humanoid.urdf: hip centres at y = ±0.09 of the pelvis frame, thigh 0.30, shin 0.30, ankle axes
    // 0.08 above the sole's underside; sole X −0.09 .. 0.13, Y ±0.065 in the foot frame.
    constexpr double kHipY = 0.09, kThigh = 0.30, kShin = 0.30, kAnkleHeight = 0.08;
    constexpr double kSoleFront = 0.13, kSoleBack = -0.09, kSoleHalfWidth = 0.065;
    // The stand of demos/models/README.md: knees bent by 0.7, pelvis height 0.6 cos(0.35) + 0.08.
    constexpr double kStandPelvisHeight = 0.6436236277;
    // Placed bodies rest this far above their support (GraphFactoryOptions::placementMargin's
    // default): touching faces are a collision for FCL.
    constexpr double kMargin = 0.002;

    const char *const kLegJoints[6] = {"hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"};
    const char *const kArmJoints[7] = {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",
                                       "wrist_yaw",      "wrist_pitch",   "wrist_roll"};

    Transform rot(const Eigen::Vector3d &axis, double a)
    {
        return Transform(Eigen::AngleAxisd(a, axis).toRotationMatrix(), Eigen::Vector3d::Zero());
    }
    Transform trans(double x, double y, double z)
    {
        return Transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, y, z));
    }
    const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY(), ez = Eigen::Vector3d::UnitZ();

    struct Placed
    {
        std::string name;  ///< model name and file name (without extension)
        model::RootJoint root;
    };

    struct World
    {
        model::DeviceConstPtr device;
        collision::CollisionScenePtr scene;
        std::map<std::string, affordance::Documentation> docs;
        std::size_t disabledPairs{0};
    };

    /* The models with their documentation, parsed against the URDF's links and robot name, their
       frames added; the collision scene with the humanoid's disabled pairs. */
    World makeWorld(const std::vector<Placed> &placed)
    {
        model::DeviceBuilder builder;
        for (const auto &p : placed)
            builder.addUrdfModel(p.name, models + p.name + ".urdf", p.root);
        World w;
        for (const auto &p : placed)
        {
            std::set<std::string> links;
            const std::string prefix = p.name + "/";
            for (const auto &link : builder.device().links())
                if (link.model == p.name)
                    links.insert(link.name.substr(prefix.size()));
            w.docs[p.name] = affordance::parseDocumentationFile(models + p.name + ".srdf", links,
                                                                model::urdfRobotName(models + p.name + ".urdf"));
            affordance::addDocumentationFrames(builder, p.name, w.docs[p.name]);
        }
        w.device = builder.build();
        w.scene = std::make_shared<collision::CollisionScene>(w.device);
        for (const auto &p : placed)
            w.disabledPairs += w.scene->loadDisabledCollisions(models + p.name + ".srdf", p.name);
        return w;
    }

    model::RootJoint floatingRoot()
    {
        return model::RootJoint::floating(Eigen::Vector3d(-2.0, -2.0, -1.0), Eigen::Vector3d(2.0, 2.0, 2.0));
    }

    using Leg = std::array<double, 6>;  // hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll
    using Arm = std::array<double, 7>;

    /* Stand: hip_pitch −0.35, knee 0.7, ankle_pitch −0.35; arms 0.15 away from the body, elbows
       bent by 0.3. The right roll mirrors the left one. */
    const Leg kStandLeg = {0, 0, -0.35, 0.7, -0.35, 0};
    Arm standArm(double side)
    {
        return {0.0, side * 0.15, 0.0, -0.3, 0.0, 0.0, 0.0};
    }

    struct Pose
    {
        Leg left{}, right{};
        Arm leftArm{}, rightArm{};
        double chestYaw{0.0}, neckYaw{0.0}, neckPitch{0.0};
        Eigen::Vector3d pelvis{Eigen::Vector3d::Zero()};
    };

    Pose stand(const Eigen::Vector3d &pelvis)
    {
        Pose p;
        p.left = p.right = kStandLeg;
        p.leftArm = standArm(+1);
        p.rightArm = standArm(-1);
        p.pelvis = pelvis;
        return p;
    }

    Eigen::VectorXd configuration(const model::Device &d, const Pose &p)
    {
        std::map<std::string, double> values;
        for (int i = 0; i < 6; ++i)
        {
            values[std::string("humanoid/left_") + kLegJoints[i]] = p.left[static_cast<std::size_t>(i)];
            values[std::string("humanoid/right_") + kLegJoints[i]] = p.right[static_cast<std::size_t>(i)];
        }
        for (int i = 0; i < 7; ++i)
        {
            values[std::string("humanoid/left_") + kArmJoints[i]] = p.leftArm[static_cast<std::size_t>(i)];
            values[std::string("humanoid/right_") + kArmJoints[i]] = p.rightArm[static_cast<std::size_t>(i)];
        }
        values["humanoid/chest_yaw"] = p.chestYaw;
        values["humanoid/neck_yaw"] = p.neckYaw;
        values["humanoid/neck_pitch"] = p.neckPitch;
        Eigen::VectorXd q = d.configuration(values);
        const auto &root = d.joints()[static_cast<std::size_t>(d.jointIndex("humanoid/root_joint"))];
        q.segment<3>(root.iq) = p.pelvis;
        q.segment<4>(root.iq + 3) = Eigen::Quaterniond::Identity().coeffs();
        return q;
    }

    /* Sagittal-plane leg for a flat foot whose ankle is (dx, dz) from the hip (yaw = roll = 0):
       two 0.30 m links, knee flexion k with |ankle − hip| = 2 L cos(k / 2); the thigh points
       φ + k/2 forward of straight down, φ the direction of the ankle; hip_pitch < 0 swings it
       forward; the sole is level when hip_pitch + knee + ankle_pitch = 0. */
    Leg flatFootLeg(double dx, double dz)
    {
        const double d = std::hypot(dx, dz), half = std::acos(d / (kThigh + kShin)), phi = std::atan2(dx, -dz);
        const double hip = -(phi + half), knee = 2.0 * half;
        return {0.0, 0.0, hip, knee, -(hip + knee), 0.0};
    }

    /* The world corners of one sole, from the documentation's vertices on the library's foot pose. */
    std::vector<Eigen::Vector3d> soleCorners(const World &w, const model::DeviceData &data, const std::string &contact)
    {
        const auto &doc = w.docs.at("humanoid");
        for (const auto &c : doc.contacts)
            if (c.name == contact)
            {
                const Transform &foot = data.linkPoses[static_cast<std::size_t>(w.device->linkIndex("humanoid/" + c.link))];
                std::vector<Eigen::Vector3d> out;
                for (const auto &v : c.vertices)
                    out.push_back(foot.R * v + foot.p);
                return out;
            }
        ADD_FAILURE() << "no contact " << contact;
        return {};
    }

    Eigen::Vector3d worldNormal(const World &w, const model::DeviceData &data, const std::string &model,
                                const std::string &contact)
    {
        for (const auto &c : w.docs.at(model).contacts)
            if (c.name == contact)
                return data.linkPoses[static_cast<std::size_t>(w.device->linkIndex(model + "/" + c.link))].R * c.normal();
        ADD_FAILURE() << "no contact " << model << "/" << contact;
        return Eigen::Vector3d::Zero();
    }

    /* The support polygon (the hull of the sole corners, projected on z = 0). */
    std::vector<Eigen::Vector2d> supportPolygon(const std::vector<Eigen::Vector3d> &a,
                                                const std::vector<Eigen::Vector3d> &b)
    {
        std::vector<Eigen::Vector2d> points;
        for (const auto *corners : {&a, &b})
            for (const auto &v : *corners)
                points.push_back(v.head<2>());
        return ompl_manip_tests::convexHull(points);
    }

    /* The grasp frame of one arm in the pelvis frame, from the numbers of humanoid.urdf / .srdf:
       chest_yaw 0.18 up, shoulder (0, ±0.20, 0.31) in the chest; axes y, x, z; elbow 0.25 down (y),
       wrist 0.25 down, axes z, y, x; gripper_link 0.06 down, rpy (0, π/2, 0); grasp (0.07, 0, 0). */
    Transform handGrasp(double side, const Arm &q, double chestYaw)
    {
        const std::array<Eigen::Vector3d, 7> axes = {ey, ex, ez, ey, ez, ey, ex};
        const std::array<double, 7> down = {0.0, 0.0, 0.0, 0.25, 0.25, 0.0, 0.0};
        Transform T = trans(0, 0, 0.18) * rot(ez, chestYaw) * trans(0, side * 0.20, 0.31);
        for (std::size_t i = 0; i < 7; ++i)
            T = T * trans(0, 0, -down[i]) * rot(axes[i], q[i]);
        return T * trans(0, 0, -0.06) * rot(ey, pi / 2) * trans(0.07, 0, 0);
    }

    ::testing::AssertionResult samePose(const Transform &a, const Transform &b, double tol)
    {
        const double e = std::max((a.R - b.R).cwiseAbs().maxCoeff(), (a.p - b.p).cwiseAbs().maxCoeff());
        if (e <= tol)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "poses differ by " << e << "\np = " << a.p.transpose()
                                             << "\nexpected p = " << b.p.transpose();
    }
}  // namespace

TEST(HumanoidModel, LoadsWithDocumentation)
{
    const World w = makeWorld({{"humanoid", floatingRoot()}});
    const model::Device &d = *w.device;
    // 6 (floating) + 12 (legs) + 1 (chest) + 2 (neck) + 14 (arms) velocity coordinates; the
    // floating root has 7 configuration coordinates (xyz, quaternion).
    EXPECT_EQ(d.nv(), 6 + 12 + 1 + 2 + 14);
    EXPECT_EQ(d.nq(), 7 + 12 + 1 + 2 + 14);
    std::set<std::string> expected = {"humanoid/chest_yaw", "humanoid/neck_yaw", "humanoid/neck_pitch"};
    for (const char *side : {"left_", "right_"})
    {
        for (const char *j : kLegJoints)
            expected.insert(std::string("humanoid/") + side + j);
        for (const char *j : kArmJoints)
            expected.insert(std::string("humanoid/") + side + j);
    }
    std::set<std::string> revolute;
    int fixed = 0;
    for (const auto &j : d.joints())
    {
        if (j.model != "humanoid")
            continue;
        if (j.type == model::JointType::Revolute)
            revolute.insert(j.name);
        else if (j.type == model::JointType::Fixed)
            ++fixed;
        else
            EXPECT_EQ(j.name, "humanoid/root_joint");
    }
    EXPECT_EQ(revolute, expected);
    EXPECT_EQ(fixed, 6);  // per hand: gripper_link and two fingers
    EXPECT_EQ(d.joints()[static_cast<std::size_t>(d.jointIndex("humanoid/root_joint"))].type,
              model::JointType::Floating);
    // The root link is the pelvis.
    EXPECT_EQ(d.links()[static_cast<std::size_t>(d.joints()[static_cast<std::size_t>(d.jointIndex("humanoid/root_joint"))].childLink)].name,
              "humanoid/pelvis");

    const auto &doc = w.docs.at("humanoid");
    EXPECT_EQ(doc.robot, "humanoid");
    ASSERT_EQ(doc.grippers.size(), 2u);
    ASSERT_EQ(doc.contacts.size(), 2u);
    for (const auto &g : doc.grippers)
    {
        EXPECT_DOUBLE_EQ(g.clearance, 0.04) << g.name;
        EXPECT_GE(d.frameIndex("humanoid/" + g.name), 0);
    }
    for (const auto &c : doc.contacts)
    {
        EXPECT_DOUBLE_EQ(c.clearance, 0.03) << c.name;
        EXPECT_EQ(c.vertices.size(), 4u) << c.name;
        EXPECT_GE(d.frameIndex("humanoid/" + c.name), 0);
        // Outward normal −z of the foot (right-hand rule on the vertex order).
        EXPECT_LT((c.normal() + ez).norm(), 1e-12) << c.name;
    }
    // Every parent/child pair of the URDF is disabled (35 joints), nothing else.
    EXPECT_EQ(doc.disabledCollisions.size(), 35u);
    EXPECT_EQ(w.disabledPairs, 35u);
    // The documentation names its robot: it is refused for another URDF.
    EXPECT_THROW(affordance::parseDocumentationFile(models + "humanoid.srdf", {}, "dual_arm"),
                 affordance::DocumentationError);

    // The joint ranges in the configuration space: the knee bends 0 .. 2.4, the elbow −2.4 .. 0.
    const auto &space = d.configurationSpace();
    Eigen::VectorXd q = configuration(d, stand(Eigen::Vector3d(0, 0, kStandPelvisHeight)));
    EXPECT_TRUE(space.satisfiesBounds(q));
    for (const auto &[joint, value, inside] :
         std::vector<std::tuple<std::string, double, bool>>{{"humanoid/left_knee", 2.39, true},
                                                            {"humanoid/left_knee", 2.41, false},
                                                            {"humanoid/right_knee", -0.01, false},
                                                            {"humanoid/left_elbow", 0.01, false},
                                                            {"humanoid/right_elbow", -2.39, true},
                                                            {"humanoid/right_elbow", -2.41, false}})
    {
        Eigen::VectorXd qj = q;
        qj[d.joints()[static_cast<std::size_t>(d.jointIndex(joint))].iq] = value;
        EXPECT_EQ(space.satisfiesBounds(qj), inside) << joint << " = " << value;
    }
}

TEST(HumanoidModel, TotalMassIsTheSumOfTheLinkMasses)
{
    const World w = makeWorld({{"humanoid", floatingRoot()}});
    // humanoid.urdf: pelvis, chest, neck_yaw_link, head; per leg hip_yaw_link, hip_roll_link,
    // thigh, shin, ankle_pitch_link, foot; per arm shoulder_pitch_link, shoulder_roll_link, upper
    // arm, forearm, wrist_yaw_link, wrist_pitch_link, wrist_roll_link, palm, two fingers.
    const double leg = 0.6 + 1.0 + 4.0 + 2.8 + 0.4 + 1.4;
    const double arm = 0.5 + 0.6 + 1.6 + 1.1 + 0.3 + 0.25 + 0.25 + 0.4 + 0.05 + 0.05;
    EXPECT_NEAR(w.device->totalMass(), 8.5 + 12.5 + 0.3 + 3.1 + 2 * leg + 2 * arm, 1e-9);
    EXPECT_NEAR(w.device->totalMass(), 55.0, 1e-9);
    // The environments: floor 400 kg, stairs 15 + 30 kg.
    const World env = makeWorld({{"floor", model::RootJoint::fixed()}, {"stairs", model::RootJoint::fixed()}});
    EXPECT_NEAR(env.device->totalMass(), 400.0 + 45.0, 1e-9);
}

TEST(HumanoidModel, StandPoseSolesFlatOnTheFloorAndComOverTheSupport)
{
    // The documented pelvis height is the one the leg geometry gives.
    EXPECT_NEAR(kStandPelvisHeight, kThigh * std::cos(0.35) + kShin * std::cos(0.35) + kAnkleHeight, 1e-10);

    const World w = makeWorld({{"humanoid", floatingRoot()}});
    const model::Device &d = *w.device;
    model::DeviceData data(d);
    d.forwardKinematics(configuration(d, stand(Eigen::Vector3d(0, 0, kStandPelvisHeight))), data);
    std::map<std::string, std::vector<Eigen::Vector3d>> corners;
    for (const auto &[contact, side] : std::vector<std::pair<std::string, double>>{{"left_foot", 1.0}, {"right_foot", -1.0}})
    {
        corners[contact] = soleCorners(w, data, contact);
        ASSERT_EQ(corners[contact].size(), 4u);
        for (const auto &v : corners[contact])
        {
            EXPECT_NEAR(v.z(), 0.0, 1e-6) << contact << " vertex " << v.transpose();
            // The ankle is straight under the hip: the corners are at x 0.13 / −0.09 and
            // y ±0.09 ± 0.065 (exactly, up to rounding).
            EXPECT_TRUE(std::abs(v.x() - kSoleFront) < 1e-12 || std::abs(v.x() - kSoleBack) < 1e-12) << v.transpose();
            EXPECT_NEAR(std::abs(v.y() - side * kHipY), kSoleHalfWidth, 1e-12) << v.transpose();
        }
        EXPECT_LT((worldNormal(w, data, "humanoid", contact) + ez).norm(), 1e-12) << contact;
        // The contact frame's X is the outward normal.
        EXPECT_LT((data.framePoses[static_cast<std::size_t>(d.frameIndex("humanoid/" + contact))].R.col(0) + ez).norm(), 1e-12)
            << contact;
    }

    // Centre of mass: the library's against the mass-weighted link centres on its link poses.
    d.centerOfMass(data, false);
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    double mass = 0.0;
    for (std::size_t l = 0; l < d.links().size(); ++l)
    {
        const auto &link = d.links()[l];
        moment += link.mass * (data.linkPoses[l].R * link.com + data.linkPoses[l].p);
        mass += link.mass;
    }
    EXPECT_LT((data.com - moment / mass).norm(), 1e-12);
    // Symmetric robot: y = 0; over the middle of the support polygon (x −0.09 .. 0.13,
    // y ±0.155), at least 5 cm inside; at a plausible height (between the hips and the chest).
    const auto hull = supportPolygon(corners["left_foot"], corners["right_foot"]);
    EXPECT_EQ(hull.size(), 4u);
    EXPECT_NEAR(data.com.y(), 0.0, 1e-12);
    EXPECT_GT(ompl_manip_tests::insideMargin(hull, data.com.head<2>()), 0.05) << "COM " << data.com.transpose();
    EXPECT_GT(data.com.z(), kStandPelvisHeight);
    EXPECT_LT(data.com.z(), kStandPelvisHeight + 0.18);
}

TEST(HumanoidModel, StandPoseIsCollisionFreeOnTheFloor)
{
    const World w = makeWorld({{"floor", model::RootJoint::fixed()}, {"humanoid", floatingRoot()}});
    const model::Device &d = *w.device;
    collision::CollisionChecker checker(w.scene);
    collision::CollisionReport report;
    // The floor's surface is z = 0 of its frame: the soles rest kMargin above it.
    EXPECT_TRUE(checker.isValid(configuration(d, stand(Eigen::Vector3d(0, 0, kStandPelvisHeight + kMargin))), &report))
        << report.message;
    // q = 0 (straight legs, arms hanging straight down): soles 0.68 under the pelvis.
    {
        Pose zero;
        zero.pelvis = Eigen::Vector3d(0.5, -0.3, kThigh + kShin + kAnkleHeight + kMargin);
        EXPECT_TRUE(checker.isValid(configuration(d, zero), &report)) << report.message;
    }
    // Controls: 5 mm lower, the soles are in the floor.
    EXPECT_FALSE(checker.isValid(configuration(d, stand(Eigen::Vector3d(0, 0, kStandPelvisHeight - 0.005))), &report));
    EXPECT_TRUE(report.firstLink == "floor/base_link" || report.secondLink == "floor/base_link") << report.message;
    // The left arm rolled inwards to its limit (−0.4): the arm is in the torso (the upper arm in
    // the chest, the forearm in the pelvis).
    Pose inwards = stand(Eigen::Vector3d(0, 0, kStandPelvisHeight + kMargin));
    inwards.leftArm[1] = -0.4;
    EXPECT_FALSE(checker.isValid(configuration(d, inwards), &report));
    const std::set<std::string> torso = {"humanoid/chest", "humanoid/pelvis"},
                                arm = {"humanoid/left_shoulder_yaw_link", "humanoid/left_elbow_link"};
    EXPECT_TRUE((torso.count(report.firstLink) && arm.count(report.secondLink)) ||
                (torso.count(report.secondLink) && arm.count(report.firstLink)))
        << report.message;
    // Toes turned inwards to the hip yaw limits (left −0.5, right +0.5): the feet (and the knees)
    // cross the middle and collide.
    Pose pigeon = stand(Eigen::Vector3d(0, 0, kStandPelvisHeight + kMargin));
    pigeon.left[0] = -0.5;
    pigeon.right[0] = 0.5;
    EXPECT_FALSE(checker.isValid(configuration(d, pigeon), &report));
}

TEST(HumanoidModel, GraspFramesMatchHandChainAndMirror)
{
    const World w = makeWorld({{"humanoid", floatingRoot()}});
    const model::Device &d = *w.device;
    model::DeviceData data(d);
    auto grasps = [&](const Pose &p) {
        d.forwardKinematics(configuration(d, p), data);
        return std::array<Transform, 2>{data.framePoses[static_cast<std::size_t>(d.frameIndex("humanoid/left_gripper"))],
                                        data.framePoses[static_cast<std::size_t>(d.frameIndex("humanoid/right_gripper"))]};
    };
    // q = 0, pelvis at the origin: hands straight down, grasp frames 0.18 + 0.31 − 0.25 − 0.25 −
    // 0.06 − 0.07 = −0.14 below the pelvis frame at y = ±0.20; X (approach) = −z, Z (pads) = +x.
    {
        const auto g = grasps(Pose());
        EXPECT_LT((g[0].p - Eigen::Vector3d(0, 0.20, -0.14)).norm(), 1e-12) << g[0].p.transpose();
        EXPECT_LT((g[1].p - Eigen::Vector3d(0, -0.20, -0.14)).norm(), 1e-12) << g[1].p.transpose();
        EXPECT_LT((g[0].R.col(0) + ez).norm(), 1e-12);
        EXPECT_LT((g[0].R.col(2) - ex).norm(), 1e-12);
    }
    // Left arm forward (shoulder_pitch −π/2): horizontal along +x at the shoulder height 0.49,
    // grasp frame 0.63 ahead of the shoulder, approach +x.
    {
        Pose p;
        p.leftArm[0] = -pi / 2;
        const auto g = grasps(p);
        EXPECT_LT((g[0].p - Eigen::Vector3d(0.63, 0.20, 0.49)).norm(), 1e-12) << g[0].p.transpose();
        EXPECT_LT((g[0].R.col(0) - ex).norm(), 1e-12);
    }
    // Arbitrary joint values within the limits, both arms and the chest, against the hand chain;
    // the right arm at (pitch, −roll, −yaw, elbow, −yaw, pitch, −roll) mirrors the left one.
    const Eigen::Matrix3d S = Eigen::Vector3d(1, -1, 1).asDiagonal();
    const std::vector<Arm> samples = {{-0.7, 0.3, 0.4, -1.2, 0.5, -0.6, 0.3},
                                      {0.5, 1.2, -1.0, -0.4, -1.5, 1.1, -0.9},
                                      {-2.5, 0.1, 1.3, -2.0, 1.0, 0.2, 1.1}};
    for (std::size_t k = 0; k < samples.size(); ++k)
    {
        Pose p;
        p.leftArm = samples[k];
        const Arm &a = samples[k];
        p.rightArm = {a[0], -a[1], -a[2], a[3], -a[4], a[5], -a[6]};
        p.chestYaw = 0.0;
        const auto g = grasps(p);
        EXPECT_TRUE(samePose(g[0], handGrasp(+1, p.leftArm, 0.0), 1e-12)) << "sample " << k;
        EXPECT_TRUE(samePose(g[1], handGrasp(-1, p.rightArm, 0.0), 1e-12)) << "sample " << k;
        EXPECT_LT((g[1].p - S * g[0].p).norm(), 1e-12) << "sample " << k;
        EXPECT_LT((g[1].R - S * g[0].R * S).norm(), 1e-12) << "sample " << k;
        p.chestYaw = 0.4;
        const auto turned = grasps(p);
        EXPECT_TRUE(samePose(turned[0], handGrasp(+1, p.leftArm, 0.4), 1e-12)) << "sample " << k;
    }
}

TEST(HumanoidModel, FloorAndStairsContacts)
{
    const World w = makeWorld({{"floor", model::RootJoint::fixed()},
                               {"stairs", model::RootJoint::fixed(trans(0.25, 0.0, 0.0))}});
    model::DeviceData data(*w.device);
    w.device->forwardKinematics(w.device->configurationSpace().neutral(), data);
    const auto &floor = w.docs.at("floor");
    ASSERT_EQ(floor.contacts.size(), 1u);
    EXPECT_EQ(floor.contacts[0].name, "surface");
    EXPECT_LT((worldNormal(w, data, "floor", "surface") - ez).norm(), 1e-12);
    for (const auto &v : floor.contacts[0].vertices)
    {
        EXPECT_EQ(v.z(), 0.0);
        EXPECT_EQ(std::abs(v.x()), 2.0);
        EXPECT_EQ(std::abs(v.y()), 2.0);
    }
    const auto &stairs = w.docs.at("stairs");
    ASSERT_EQ(stairs.contacts.size(), 2u);
    // step1: x 0.01 .. 0.29 at z 0.10; step2: x 0.31 .. 0.59 at z 0.20; y ±0.49 (stairs frame at
    // x = 0.25 in the world).
    const std::map<std::string, std::array<double, 3>> steps = {{"step1", {0.01, 0.29, 0.10}}, {"step2", {0.31, 0.59, 0.20}}};
    for (const auto &c : stairs.contacts)
    {
        ASSERT_TRUE(steps.count(c.name)) << c.name;
        const auto &s = steps.at(c.name);
        EXPECT_LT((worldNormal(w, data, "stairs", c.name) - ez).norm(), 1e-12) << c.name;
        const Eigen::Vector3d frameX =
            data.framePoses[static_cast<std::size_t>(w.device->frameIndex("stairs/" + c.name))].R.col(0);
        EXPECT_LT((frameX - ez).norm(), 1e-12) << c.name;
        ASSERT_EQ(c.vertices.size(), 4u);
        for (const auto &v : c.vertices)
        {
            const Eigen::Vector3d world = data.linkPoses[static_cast<std::size_t>(w.device->linkIndex("stairs/base_link"))].R * v +
                                          data.linkPoses[static_cast<std::size_t>(w.device->linkIndex("stairs/base_link"))].p;
            EXPECT_NEAR(world.z(), s[2], 1e-12) << c.name;
            EXPECT_TRUE(std::abs(v.x() - s[0]) < 1e-12 || std::abs(v.x() - s[1]) < 1e-12) << c.name << " " << v.transpose();
            EXPECT_NEAR(std::abs(v.y()), 0.49, 1e-12) << c.name;
            EXPECT_NEAR(world.x() - v.x(), 0.25, 1e-12);
        }
    }
}

TEST(HumanoidModel, GraphFactoryAcceptsTheDocumentations)
{
    // The frames addDocumentationFrames added are the documented ones (documentationFrames
    // checks them again), for the three models in one device.
    const World w = makeWorld({{"floor", model::RootJoint::fixed()},
                               {"stairs", model::RootJoint::fixed(trans(0.25, 0.0, 0.0))},
                               {"humanoid", floatingRoot()}});
    affordance::GraphFactory factory(w.device);
    for (const char *m : {"floor", "stairs", "humanoid"})
        EXPECT_NO_THROW(factory.addDocumentation(m, w.docs.at(m))) << m;
    const auto frames = affordance::documentationFrames(*w.device, "humanoid", w.docs.at("humanoid"));
    EXPECT_EQ(frames.grippers.size(), 2u);
    EXPECT_EQ(frames.contacts.size(), 2u);
}

TEST(HumanoidModel, StandsOnStepOneAndStepsUpFromTheFloor)
{
    // Stairs at x = 0.25 (step 1 top x 0.25 .. 0.55 at z 0.10, step 2 from x 0.55), floor at z = 0.
    const double stairsX = 0.25;
    const World w = makeWorld({{"floor", model::RootJoint::fixed()},
                               {"stairs", model::RootJoint::fixed(trans(stairsX, 0.0, 0.0))},
                               {"humanoid", floatingRoot()}});
    const model::Device &d = *w.device;
    collision::CollisionChecker checker(w.scene);
    collision::CollisionReport report;
    model::DeviceData data(d);
    // Step 1's polygon (inset 1 cm) in the world.
    auto onStep1 = [&](const Eigen::Vector3d &v) {
        return v.x() >= stairsX + 0.01 - 1e-12 && v.x() <= stairsX + 0.29 + 1e-12 && std::abs(v.y()) <= 0.49 + 1e-12;
    };

    // 1. The stand raised by the rise (0.10) onto step 1, soles x −0.09 .. 0.13 around the pelvis
    //    at x = 0.25 + 0.11 (1 cm inside the inset polygon at the back, 5 cm at the front).
    {
        const Eigen::VectorXd q = configuration(d, stand(Eigen::Vector3d(stairsX + 0.11, 0.0, kStandPelvisHeight + 0.10 + kMargin)));
        d.forwardKinematics(q, data);
        for (const char *contact : {"left_foot", "right_foot"})
            for (const auto &v : soleCorners(w, data, contact))
            {
                EXPECT_NEAR(v.z(), 0.10 + kMargin, 1e-9) << contact;
                EXPECT_TRUE(onStep1(v)) << contact << " " << v.transpose();
            }
        EXPECT_TRUE(checker.isValid(q, &report)) << report.message;
    }

    // 2. Step-up: the left sole on step 1, the right one on the floor 0.3 m behind (its toe 5 cm
    //    before the riser). Pelvis at x 0.22, z 0.64; ankles 0.15 ahead / behind the hips, 0.18 and
    //    0.08 above the floor (plus the margin): legs in closed form (flatFootLeg).
    const double px = 0.22, pz = 0.64 + kMargin;
    Pose p = stand(Eigen::Vector3d(px, 0.0, pz));
    p.left = flatFootLeg(0.15, (0.10 + kAnkleHeight + kMargin) - pz);
    p.right = flatFootLeg(-0.15, (kAnkleHeight + kMargin) - pz);
    // Knees within their range (0 .. 2.4 rad), bent: the front one more.
    EXPECT_GT(p.left[3], p.right[3]);
    EXPECT_GT(p.right[3], 0.3);
    EXPECT_LT(p.left[3], 2.0);
    const Eigen::VectorXd q = configuration(d, p);
    EXPECT_TRUE(d.configurationSpace().satisfiesBounds(q)) << d.configurationSpace().boundsViolation(q);
    d.forwardKinematics(q, data);
    // The library's feet where the closed form put them: level, ankles at the targets.
    for (const auto &[foot, ankle] : std::vector<std::pair<std::string, Eigen::Vector3d>>{
             {"humanoid/left_foot_link", Eigen::Vector3d(px + 0.15, kHipY, 0.10 + kAnkleHeight + kMargin)},
             {"humanoid/right_foot_link", Eigen::Vector3d(px - 0.15, -kHipY, kAnkleHeight + kMargin)}})
    {
        const Transform &T = data.linkPoses[static_cast<std::size_t>(d.linkIndex(foot))];
        EXPECT_LT((T.R - Eigen::Matrix3d::Identity()).norm(), 1e-12) << foot;
        EXPECT_LT((T.p - ankle).norm(), 1e-12) << foot << " at " << T.p.transpose();
    }
    const auto left = soleCorners(w, data, "left_foot"), right = soleCorners(w, data, "right_foot");
    for (std::size_t i = 0; i < 4; ++i)
    {
        EXPECT_NEAR(left[i].z() - right[i].z(), 0.10, 1e-12);  // the rise, between the two soles
        EXPECT_NEAR(right[i].z(), kMargin, 1e-12);
        EXPECT_TRUE(onStep1(left[i])) << left[i].transpose();
        EXPECT_LT(right[i].x(), stairsX - 0.02) << right[i].transpose();  // on the floor before the stairs
    }
    EXPECT_LT((worldNormal(w, data, "humanoid", "left_foot") + ez).norm(), 1e-12);
    EXPECT_LT((worldNormal(w, data, "humanoid", "right_foot") + ez).norm(), 1e-12);
    EXPECT_TRUE(checker.isValid(q, &report)) << report.message;
    // The centre of mass of the humanoid alone (the floor and the stairs weigh too) over the hull
    // of both soles.
    const World alone = makeWorld({{"humanoid", floatingRoot()}});
    model::DeviceData robot(*alone.device);
    alone.device->forwardKinematics(configuration(*alone.device, p), robot);
    alone.device->centerOfMass(robot, false);
    EXPECT_GT(ompl_manip_tests::insideMargin(supportPolygon(left, right), robot.com.head<2>()), 0.05) << "COM " << robot.com.transpose();

    // Control: the pelvis 2 cm lower, the right leg recomputed to stay on the floor: the left
    // sole is 2 cm into step 1.
    Pose low = p;
    low.pelvis.z() -= 0.02;
    low.right = flatFootLeg(-0.15, (kAnkleHeight + kMargin) - low.pelvis.z());
    EXPECT_FALSE(checker.isValid(configuration(d, low), &report));
    EXPECT_TRUE(report.firstLink == "stairs/base_link" || report.secondLink == "stairs/base_link") << report.message;
}
