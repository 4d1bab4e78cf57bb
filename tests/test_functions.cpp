/* Tests of constraints/DifferentiableFunction.h, Functions.h and Constraint.h:
 *  (a) the Jacobian of every function against central finite differences taken through
 *      ConfigurationSpace::integrate on the input and the output space's difference on the
 *      value, at 100 random configurations: frame functions in world and relative form (same
 *      model, two models one of them free-floating), near the identity and near a rotation of
 *      π; centre of mass; locked revolute, continuous (SO2) and floating joints; a stack;
 *  (b) values by hand (planar arm, rigidly attached frames, locked joints, centre of mass);
 *  (c) Constraint errors: masks, right-hand sides from a configuration, inequality rows, and
 *      the error Jacobian (with the dDifferenceDq1 factor of a non-identity SO(3) rhs)
 *      against finite differences of the error;
 *  (d) ConstraintSet bookkeeping: leaf round trip, levels and rows, describe();
 *  (e) Appendix A: the analytic Lipschitz constant of the UR5 and 7-DoF arm tool frames
 *      bounds the Hessian norm measured by finite differences (the ratio is printed). */
#include "DemoScenes.h"

#include <ompl_manip/constraints/Constraint.h>
#include <ompl_manip/constraints/Functions.h>

#include <ompl/util/RandomNumbers.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

using namespace ompl_manip;
using namespace ompl_manip::constraints;
using model::ConfigurationSpace;
using model::Device;
using model::DeviceBuilder;
using model::DeviceConstPtr;
using model::RootJoint;
using model::Transform;
using testing::HasSubstr;

namespace
{
    constexpr double pi = boost::math::constants::pi<double>();
    constexpr double kStep = 1e-6;    // finite-difference step
    constexpr double kRelTol = 1e-6;  // ‖J - J_fd‖_F ≤ kRelTol · max(1, ‖J‖_F)
    constexpr int kSamples = 100;

    using Vec = Eigen::VectorXd;
    using Mat = Eigen::MatrixXd;

    std::string modelDir()
    {
        return std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models";
    }

    Eigen::Matrix3d Raxis(const Eigen::Vector3d &axis, double a)
    {
        return Eigen::AngleAxisd(a, axis.normalized()).toRotationMatrix();
    }
    Eigen::Matrix3d Rz(double a)
    {
        return Raxis(Eigen::Vector3d::UnitZ(), a);
    }

    Vec randomUnit(ompl::RNG &rng, int n)
    {
        Vec u(n);
        for (int i = 0; i < n; ++i)
            u[i] = rng.gaussian01();
        return u.normalized();
    }

    /* The rotation of a quaternion stored x y z w. */
    Eigen::Matrix3d rotationOf(const Eigen::Ref<const Vec> &xyzw)
    {
        return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).normalized().toRotationMatrix();
    }
    /* log(R) by Eigen's AngleAxis (independent of model::so3Log). */
    Eigen::Vector3d rotationVector(const Eigen::Matrix3d &R)
    {
        const Eigen::AngleAxisd aa(R);
        return aa.angle() * aa.axis();
    }

    Vec valueAt(const DifferentiableFunction &f, FunctionWorkspace &ws, const Vec &q)
    {
        Vec v(f.outputSize());
        f.compute(q, ws, v, nullptr);
        return v;
    }
    Mat jacobianAt(const DifferentiableFunction &f, FunctionWorkspace &ws, const Vec &q)
    {
        Vec v(f.outputSize());
        Mat J(f.outputDerivativeSize(), f.inputDerivativeSize());
        Eigen::Ref<Mat> r(J);
        f.compute(q, ws, v, &r);
        return J;
    }

    /* Column k: outputSpace().difference(f(q ⊕ −h e_k), f(q ⊕ h e_k)) / 2h. */
    Mat fdJacobian(const DifferentiableFunction &f, const ConfigurationSpace &space, const Vec &q)
    {
        FunctionWorkspace ws;
        Mat J(f.outputDerivativeSize(), space.nv());
        Vec dq = Vec::Zero(space.nv()), qp(space.nq()), qm(space.nq()), d(f.outputDerivativeSize());
        for (int k = 0; k < space.nv(); ++k)
        {
            dq.setZero();
            dq[k] = kStep;
            space.integrate(q, dq, qp);
            dq[k] = -kStep;
            space.integrate(q, dq, qm);
            f.outputSpace().difference(valueAt(f, ws, qm), valueAt(f, ws, qp), d);
            J.col(k) = d / (2.0 * kStep);
        }
        return J;
    }

    /* The analytic Jacobian matches finite differences at every configuration of `qs`. */
    ::testing::AssertionResult jacobianMatches(const DifferentiableFunction &f, const ConfigurationSpace &space,
                                               const std::vector<Vec> &qs)
    {
        FunctionWorkspace ws;  // shared across configurations: exercises the kinematics cache too
        double worst = 0.0;
        for (std::size_t i = 0; i < qs.size(); ++i)
        {
            const Mat J = jacobianAt(f, ws, qs[i]);
            const Mat Jfd = fdJacobian(f, space, qs[i]);
            const double err = (J - Jfd).norm() / std::max(1.0, J.norm());
            worst = std::max(worst, err);
            if (!(err <= kRelTol))
                return ::testing::AssertionFailure()
                       << f.name() << ": relative Jacobian error " << err << " at configuration " << i << " q = "
                       << qs[i].transpose() << "\nJ =\n"
                       << J << "\nJ_fd =\n"
                       << Jfd;
        }
        return ::testing::AssertionSuccess() << f.name() << ": worst relative error " << worst;
    }

    std::vector<Vec> randomConfigurations(const ConfigurationSpace &space, unsigned long seed, int n = kSamples)
    {
        ompl::RNG rng(seed);
        std::vector<Vec> qs(n, Vec(space.nq()));
        for (auto &q : qs)
            space.sampleUniform(rng, q);
        return qs;
    }

    /* q0 itself and configurations q0 ⊕ s u (u a random unit direction, s log-uniform in [1e-8, 1e-2]). */
    std::vector<Vec> configurationsNear(const ConfigurationSpace &space, const Vec &q0, unsigned long seed,
                                        int n = kSamples)
    {
        ompl::RNG rng(seed);
        std::vector<Vec> qs(n, Vec(space.nq()));
        qs[0] = q0;
        for (int i = 1; i < n; ++i)
        {
            const double s = std::pow(10.0, rng.uniformReal(-8.0, -2.0));
            space.integrate(q0, s * randomUnit(rng, space.nv()), qs[i]);
        }
        return qs;
    }

    /* ------------------------------------------------------------------ the mixed device
       The UR5 (fixed, placed off the origin), a free-floating box and the planar arm (its
       first joint continuous), plus frames added at a reference configuration kQ0 so that
       some relative rotations are the identity or a rotation of π − 1e-6 there. */
    struct Mixed
    {
        DeviceConstPtr device;
        Vec q0;
        int gripper, forearm, wrist1, shoulder, box, boxHandle;
        int nearIdentity, nearPi;            // on ur5/wrist_2_link, relative to ur5/forearm_link
        int worldNearIdentity, worldNearPi;  // on ur5/wrist_3_link, relative to the world
        int boxNearPi;                       // on ur5/gripper_link, relative to box/base_link
    };

    const Mixed &mixed()
    {
        static const Mixed m = [] {
            Mixed m;
            DeviceBuilder b;
            const Device *d = &b.device();  // look-ups while building
            b.addUrdfModel("ur5", modelDir() + "/ur5.urdf",
                           RootJoint::fixed(Transform::fromXyzRpy({0.1, -0.2, 0.7}, {0.1, -0.2, 0.3})));
            b.addUrdfModel("box", modelDir() + "/box.urdf",
                           RootJoint::floating(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1.5, 1, 2),
                                               Transform::fromXyzRpy({0.2, 0.3, 0.1}, {0.3, 0.2, -0.4})));
            b.addUrdfModel("planar3", modelDir() + "/planar3.urdf",
                           RootJoint::fixed(Transform::fromXyzRpy({-0.5, 0.4, 0.2}, {0.2, 0.0, 0.5})));
            m.gripper = b.addFrame("ur5/gripper", "ur5/gripper_link", demos::ur5GripperPlacement());
            m.boxHandle = b.addFrame("box/handle", "box/base_link",
                                     Transform::fromXyzRpy({0.03, 0.0, 0.01}, {0.5, -0.3, 1.0}));

            ompl::RNG rng(7);
            m.q0.resize(d->nq());
            d->configurationSpace().sampleUniform(rng, m.q0);
            model::DeviceData data(*d);
            d->forwardKinematics(m.q0, data);
            const auto pose = [&](const std::string &name) { return data.framePoses[d->frameIndex(name)]; };
            const Transform w2 = pose("ur5/wrist_2_link"), w3 = pose("ur5/wrist_3_link"),
                            fa = pose("ur5/forearm_link"), gl = pose("ur5/gripper_link"), bx = pose("box/base_link");
            const auto rot = [](const Eigen::Matrix3d &R) { return Transform(R, Eigen::Vector3d::Zero()); };
            const double a = pi - 1e-6;
            m.nearIdentity = b.addFrame("near_identity", "ur5/wrist_2_link",
                                        w2.inverse() * fa * Transform(Eigen::Matrix3d::Identity(), {0.01, 0.02, 0.03}));
            m.nearPi = b.addFrame("near_pi", "ur5/wrist_2_link", w2.inverse() * fa * rot(Raxis({1, 2, 3}, a)));
            m.worldNearIdentity = b.addFrame("world_near_identity", "ur5/wrist_3_link", w3.inverse());
            m.worldNearPi = b.addFrame("world_near_pi", "ur5/wrist_3_link", w3.inverse() * rot(Raxis({-1, 0.5, 2}, a)));
            m.boxNearPi = b.addFrame("box_near_pi", "ur5/gripper_link", gl.inverse() * bx * rot(Raxis({0.3, -1, 0.2}, a)));
            m.forearm = d->frameIndex("ur5/forearm_link");
            m.wrist1 = d->frameIndex("ur5/wrist_1_link");
            m.shoulder = d->frameIndex("ur5/shoulder_link");
            m.box = d->frameIndex("box/base_link");
            m.device = b.build();
            return m;
        }();
        return m;
    }

    const ConfigurationSpace &mixedSpace()
    {
        return mixed().device->configurationSpace();
    }

    /* The rotation angle of a relative orientation value. */
    double angleOf(const Eigen::Ref<const Vec> &xyzw)
    {
        return Eigen::AngleAxisd(rotationOf(xyzw)).angle();
    }
}  // namespace

// ==================================================================== (a) Jacobians

TEST(FunctionJacobian, RelativeTransformationWorldAndRelative)
{
    const Mixed &m = mixed();
    const auto qs = randomConfigurations(mixedSpace(), 11);
    const std::vector<std::pair<int, int>> pairs = {{-1, m.gripper},       {-1, m.boxHandle},  {m.forearm, m.gripper},
                                                    {m.wrist1, m.shoulder}, {m.box, m.gripper}, {m.gripper, m.boxHandle}};
    for (const auto &p : pairs)
    {
        const std::string name = "T(" + std::to_string(p.first) + "," + std::to_string(p.second) + ")";
        EXPECT_TRUE(jacobianMatches(RelativeTransformation(name, m.device, p.first, p.second), mixedSpace(), qs));
        EXPECT_TRUE(jacobianMatches(RelativePosition("P" + name, m.device, p.first, p.second), mixedSpace(), qs));
        EXPECT_TRUE(jacobianMatches(RelativeOrientation("R" + name, m.device, p.first, p.second), mixedSpace(), qs));
    }
}

TEST(FunctionJacobian, NearIdentityAndNearPi)
{
    const Mixed &m = mixed();
    FunctionWorkspace ws;
    // The set-up is what it claims at q0.
    EXPECT_NEAR(angleOf(valueAt(RelativeOrientation("id", m.device, m.forearm, m.nearIdentity), ws, m.q0)), 0.0, 1e-9);
    EXPECT_NEAR(angleOf(valueAt(RelativeOrientation("pi", m.device, m.forearm, m.nearPi), ws, m.q0)), pi - 1e-6, 1e-9);
    EXPECT_NEAR(angleOf(valueAt(RelativeOrientation("wid", m.device, -1, m.worldNearIdentity), ws, m.q0)), 0.0, 1e-9);
    EXPECT_NEAR(angleOf(valueAt(RelativeOrientation("wpi", m.device, -1, m.worldNearPi), ws, m.q0)), pi - 1e-6, 1e-9);
    EXPECT_NEAR(angleOf(valueAt(RelativeOrientation("bpi", m.device, m.box, m.boxNearPi), ws, m.q0)), pi - 1e-6, 1e-9);

    const auto qs = configurationsNear(mixedSpace(), m.q0, 12);
    const std::vector<std::pair<int, int>> pairs = {{m.forearm, m.nearIdentity},
                                                    {m.forearm, m.nearPi},
                                                    {m.nearPi, m.forearm},
                                                    {-1, m.worldNearIdentity},
                                                    {-1, m.worldNearPi},
                                                    {m.box, m.boxNearPi}};
    for (const auto &p : pairs)
    {
        const std::string name = "(" + std::to_string(p.first) + "," + std::to_string(p.second) + ")";
        EXPECT_TRUE(jacobianMatches(RelativeTransformation("T" + name, m.device, p.first, p.second), mixedSpace(), qs));
        EXPECT_TRUE(jacobianMatches(RelativeOrientation("R" + name, m.device, p.first, p.second), mixedSpace(), qs));
    }
}

TEST(FunctionJacobian, CenterOfMass)
{
    const auto qs = randomConfigurations(mixedSpace(), 13);
    EXPECT_TRUE(jacobianMatches(CenterOfMass("com", mixed().device), mixedSpace(), qs));
}

TEST(FunctionJacobian, LockedJoints)
{
    const Mixed &m = mixed();
    const auto qs = randomConfigurations(mixedSpace(), 14);
    const std::map<std::string, model::ComponentType> joints = {{"ur5/elbow_joint", model::ComponentType::RealVector},
                                                                {"planar3/j1", model::ComponentType::SO2},
                                                                {"box/root_joint", model::ComponentType::SE3}};
    for (const auto &j : joints)
    {
        LockedJoint f("locked " + j.first, m.device, m.device->jointIndex(j.first));
        ASSERT_EQ(f.outputSpace().components().size(), 1u);
        EXPECT_EQ(f.outputSpace().component(0).type, j.second) << j.first;
        EXPECT_TRUE(jacobianMatches(f, mixedSpace(), qs));
    }
    EXPECT_THROW(LockedJoint("fixed", m.device, m.device->jointIndex("ur5/tool0-gripper_fixed_joint")),
                 std::invalid_argument);
}

TEST(FunctionJacobian, FunctionStack)
{
    const Mixed &m = mixed();
    const auto &d = m.device;
    std::vector<DifferentiableFunctionConstPtr> fs = {
        std::make_shared<RelativeTransformation>("grasp", d, m.box, m.gripper),
        std::make_shared<CenterOfMass>("com", d),
        std::make_shared<LockedJoint>("j1", d, d->jointIndex("planar3/j1")),
        std::make_shared<RelativePosition>("pos", d, m.forearm, m.boxHandle),
        std::make_shared<LockedJoint>("box", d, d->jointIndex("box/root_joint")),
        std::make_shared<RelativeOrientation>("ori", d, -1, m.gripper)};
    FunctionStack stack("stack", fs);
    EXPECT_EQ(stack.outputSize(), 7 + 3 + 2 + 3 + 7 + 4);
    EXPECT_EQ(stack.outputDerivativeSize(), 6 + 3 + 1 + 3 + 6 + 3);
    const auto qs = randomConfigurations(mixedSpace(), 15);
    EXPECT_TRUE(jacobianMatches(stack, mixedSpace(), qs));

    // The stacked value and Jacobian are the pieces', in order.
    FunctionWorkspace ws;
    const Vec v = valueAt(stack, ws, qs[3]);
    const Mat J = jacobianAt(stack, ws, qs[3]);
    int iq = 0, iv = 0;
    for (const auto &f : fs)
    {
        FunctionWorkspace own;
        EXPECT_EQ((v.segment(iq, f->outputSize()) - valueAt(*f, own, qs[3])).norm(), 0.0) << f->name();
        EXPECT_EQ((J.middleRows(iv, f->outputDerivativeSize()) - jacobianAt(*f, own, qs[3])).norm(), 0.0) << f->name();
        iq += f->outputSize();
        iv += f->outputDerivativeSize();
    }
}

TEST(FunctionJacobian, ConvenienceFormsMatchWorkspaceForms)
{
    // value()/jacobian() allocate a fresh workspace at every call.
    const Mixed &m = mixed();
    const auto qs = randomConfigurations(mixedSpace(), 16, 10);
    RelativeTransformation f("T", m.device, m.box, m.gripper);
    FunctionWorkspace ws;
    for (const auto &q : qs)
    {
        EXPECT_EQ((f.value(q) - valueAt(f, ws, q)).norm(), 0.0);
        EXPECT_EQ((f.jacobian(q) - jacobianAt(f, ws, q)).norm(), 0.0);
    }
}

TEST(FunctionLipschitz, UserValueOverridesAndZeroIsAValue)
{
    const Mixed &m = mixed();
    RelativeTransformation f("T", m.device, -1, m.gripper);
    const double analytic = f.lipschitzConstant();
    EXPECT_GT(analytic, 0.0);
    f.setLipschitzConstant(0.5);
    EXPECT_EQ(f.lipschitzConstant(), 0.5);
    VectorFunction linear(
        "linear", 2, 1, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x[0] + x[1]; },
        [](const Eigen::Ref<const Vec> &, Eigen::Ref<Mat> J) { J << 1, 1; });
    EXPECT_LT(linear.lipschitzConstant(), 0.0);  // unknown
    linear.setLipschitzConstant(0.0);             // a constant Jacobian: K = 0 is exact
    EXPECT_EQ(linear.lipschitzConstant(), 0.0);
    EXPECT_THROW(f.setLipschitzConstant(-1.0), std::invalid_argument);
    EXPECT_THROW(f.setLipschitzConstant(std::nan("")), std::invalid_argument);
    EXPECT_THROW(f.setLipschitzConstant(std::numeric_limits<double>::infinity()), std::invalid_argument);
    EXPECT_EQ(f.lipschitzConstant(), 0.5);
    // Stacks combine the pieces' constants: √(0.5² + 0²).
    auto g = std::make_shared<RelativeTransformation>("T", m.device, -1, m.gripper);
    g->setLipschitzConstant(0.5);
    auto l = std::make_shared<LockedJoint>("j1", m.device, m.device->jointIndex("planar3/j1"));
    EXPECT_EQ(FunctionStack("s", {g, l}).lipschitzConstant(), 0.5);
}

// ==================================================================== (b) values by hand

TEST(FunctionValue, PlanarArmByHand)
{
    DeviceBuilder b;
    b.addUrdfModel("p", modelDir() + "/planar3.urdf");
    const DeviceConstPtr d = b.build();
    const int hand = d->frameIndex("p/hand"), link1 = d->frameIndex("p/link1");
    RelativePosition world("world", d, -1, hand), inLink1("inLink1", d, link1, hand);
    RelativeOrientation ori("ori", d, link1, hand);
    RelativeTransformation tr("tr", d, link1, hand);
    ompl::RNG rng(21);
    FunctionWorkspace ws;
    for (int i = 0; i < 20; ++i)
    {
        const double t1 = rng.uniformReal(-pi, pi), t2 = rng.uniformReal(-3, 3), t3 = rng.uniformReal(-3, 3);
        const Vec q = d->configuration({{"p/j1", t1}, {"p/j2", t2}, {"p/j3", t3}});
        const Eigen::Vector3d pw(0.5 * std::cos(t1) + 0.4 * std::cos(t1 + t2) + 0.3 * std::cos(t1 + t2 + t3),
                                 0.5 * std::sin(t1) + 0.4 * std::sin(t1 + t2) + 0.3 * std::sin(t1 + t2 + t3), 0.0);
        const Eigen::Vector3d p1(0.5 + 0.4 * std::cos(t2) + 0.3 * std::cos(t2 + t3),
                                 0.4 * std::sin(t2) + 0.3 * std::sin(t2 + t3), 0.0);
        EXPECT_LE((valueAt(world, ws, q) - pw).norm(), 1e-12);
        EXPECT_LE((valueAt(inLink1, ws, q) - p1).norm(), 1e-12);
        EXPECT_LE((rotationOf(valueAt(ori, ws, q)) - Rz(t2 + t3)).norm(), 1e-12);
        const Vec T = valueAt(tr, ws, q);
        EXPECT_LE((T.head<3>() - p1).norm(), 1e-12);
        EXPECT_LE((rotationOf(T.tail<4>()) - Rz(t2 + t3)).norm(), 1e-12);
        EXPECT_NEAR(T.tail<4>().norm(), 1.0, 1e-12);
        // Planar Jacobian of the hand in link1 (column of j2, j3; j1 does not move it in link1).
        const Mat J = jacobianAt(tr, ws, q);
        const int iv2 = d->joints()[d->jointIndex("p/j2")].iv, iv1 = d->joints()[d->jointIndex("p/j1")].iv;
        EXPECT_LE(J.col(iv1).norm(), 1e-12);
        const Eigen::Vector3d expected(-(0.4 * std::sin(t2) + 0.3 * std::sin(t2 + t3)),
                                       0.4 * std::cos(t2) + 0.3 * std::cos(t2 + t3), 0.0);
        EXPECT_LE((J.col(iv2).head<3>() - expected).norm(), 1e-12);
        EXPECT_LE((J.col(iv2).tail<3>() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
    }
}

TEST(FunctionValue, RigidlyAttachedFramesOnTheUr5)
{
    // The gripper frame is xyz 0.07 0 0 in gripper_link, and gripper_link is tool0 rotated by −π/2
    // about y (its +X = tool0 +z). So the gripper frame is at (0, 0, 0.07) in tool0, and tool0 at
    // (−0.07, 0, 0) in the gripper frame: the value is R_Aᵀ (p_B − p_A), in A's axes.
    const Mixed &m = mixed();
    const int tool0 = m.device->frameIndex("ur5/tool0"), gl = m.device->frameIndex("ur5/gripper_link");
    RelativePosition gInTool("gInTool", m.device, tool0, m.gripper), tInGrip("tInGrip", m.device, m.gripper, tool0),
        gInLink("gInLink", m.device, gl, m.gripper);
    RelativeOrientation linkInTool("linkInTool", m.device, tool0, gl);
    const Eigen::Matrix3d Ry = Raxis(Eigen::Vector3d::UnitY(), -pi / 2);
    FunctionWorkspace ws;
    for (const auto &q : randomConfigurations(mixedSpace(), 22, 20))
    {
        EXPECT_LE((valueAt(gInTool, ws, q) - Eigen::Vector3d(0, 0, 0.07)).norm(), 1e-12);
        EXPECT_LE((valueAt(tInGrip, ws, q) - Eigen::Vector3d(-0.07, 0, 0)).norm(), 1e-12);
        EXPECT_LE((valueAt(gInLink, ws, q) - Eigen::Vector3d(0.07, 0, 0)).norm(), 1e-12);
        EXPECT_LE((rotationOf(valueAt(linkInTool, ws, q)) - Ry).norm(), 1e-12);
        EXPECT_LE(jacobianAt(gInTool, ws, q).norm(), 1e-12);  // rigidly attached: constant
        EXPECT_LE(jacobianAt(linkInTool, ws, q).norm(), 1e-12);
    }
}

TEST(FunctionValue, LockedJointIsTheConfigurationSegment)
{
    const Mixed &m = mixed();
    const auto &d = *m.device;
    FunctionWorkspace ws;
    for (const auto &q : randomConfigurations(mixedSpace(), 23, 10))
        for (const std::string name : {"ur5/elbow_joint", "planar3/j1", "box/root_joint"})
        {
            const auto &j = d.joints()[d.jointIndex(name)];
            LockedJoint f(name, m.device, d.jointIndex(name));
            EXPECT_EQ(f.outputSize(), j.nq) << name;
            EXPECT_EQ(f.outputDerivativeSize(), j.nv) << name;
            EXPECT_EQ((valueAt(f, ws, q) - q.segment(j.iq, j.nq)).norm(), 0.0) << name;
            Mat expected = Mat::Zero(j.nv, d.nv());
            expected.middleCols(j.iv, j.nv).setIdentity();
            EXPECT_EQ((jacobianAt(f, ws, q) - expected).norm(), 0.0) << name;
        }
}

TEST(FunctionValue, CenterOfMassIsTheMassWeightedMean)
{
    const Mixed &m = mixed();
    const auto &d = *m.device;
    CenterOfMass f("com", m.device);
    FunctionWorkspace ws;
    model::DeviceData data(d);
    for (const auto &q : randomConfigurations(mixedSpace(), 24, 10))
    {
        d.forwardKinematics(q, data);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        double mass = 0.0;
        for (std::size_t l = 0; l < d.links().size(); ++l)
        {
            sum += d.links()[l].mass * data.linkPoses[l].act(d.links()[l].com);
            mass += d.links()[l].mass;
        }
        EXPECT_LE((valueAt(f, ws, q) - sum / mass).norm(), 1e-12);
    }
}

TEST(FunctionValue, BadFramesAndSizesAreRejected)
{
    const Mixed &m = mixed();
    const int n = static_cast<int>(m.device->frames().size());
    EXPECT_THROW(RelativeTransformation("t", m.device, -1, -1), std::invalid_argument);  // B may not be the world
    EXPECT_THROW(RelativePosition("p", m.device, n, m.gripper), std::invalid_argument);
    EXPECT_THROW(RelativeOrientation("o", m.device, -2, m.gripper), std::invalid_argument);
    auto other = std::make_shared<VectorFunction>(
        "other", 2, 1, [](const Eigen::Ref<const Vec> &, Eigen::Ref<Vec> v) { v.setZero(); },
        [](const Eigen::Ref<const Vec> &, Eigen::Ref<Mat> J) { J.setZero(); });
    EXPECT_THROW(FunctionStack("s", {std::make_shared<CenterOfMass>("com", m.device), other}), std::invalid_argument);
    EXPECT_THROW(FunctionStack("s", {}), std::invalid_argument);
}

// ==================================================================== (c) constraint errors

namespace
{
    /* The error of one constraint at q with right-hand side rhs. */
    Vec errorAt(const Constraint &c, const Vec &rhs, FunctionWorkspace &ws, const Vec &q, Mat *J = nullptr)
    {
        Vec e(c.size());
        if (J)
        {
            J->resize(c.size(), c.function()->inputDerivativeSize());
            Eigen::Ref<Mat> r(*J);
            c.error(q, rhs, ws, e, &r);
        }
        else
            c.error(q, rhs, ws, e, nullptr);
        return e;
    }

    /* Finite differences of the error through integrate (the error is a plain vector). */
    Mat fdErrorJacobian(const Constraint &c, const Vec &rhs, const ConfigurationSpace &space, const Vec &q)
    {
        FunctionWorkspace ws;
        Mat J(c.size(), space.nv());
        Vec dq = Vec::Zero(space.nv()), qp(space.nq()), qm(space.nq());
        for (int k = 0; k < space.nv(); ++k)
        {
            dq.setZero();
            dq[k] = kStep;
            space.integrate(q, dq, qp);
            dq[k] = -kStep;
            space.integrate(q, dq, qm);
            J.col(k) = (errorAt(c, rhs, ws, qp) - errorAt(c, rhs, ws, qm)) / (2.0 * kStep);
        }
        return J;
    }

    /* A VectorFunction f(x) = x on R^n (for exact error values). */
    std::shared_ptr<VectorFunction> identityFunction(int n, const std::string &name = "identity")
    {
        return std::make_shared<VectorFunction>(
            name, n, n, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v = x; },
            [](const Eigen::Ref<const Vec> &, Eigen::Ref<Mat> J) { J.setIdentity(); }, 0.0);
    }
}  // namespace

TEST(ConstraintError, MaskedRowsOfAnSE3Difference)
{
    const Mixed &m = mixed();
    auto f = std::make_shared<RelativeTransformation>("grasp", m.device, m.box, m.gripper);
    const std::vector<bool> mask = {false, true, true, true, false, true};
    Constraint c(f, mask);
    ASSERT_EQ(c.size(), 4);
    EXPECT_EQ(c.rows(), (std::vector<int>{1, 2, 3, 5}));
    EXPECT_FALSE(c.hasInequality());
    // Default rhs: the neutral element (0, identity).
    EXPECT_EQ((c.defaultRightHandSide() - (Vec(7) << 0, 0, 0, 0, 0, 0, 1).finished()).norm(), 0.0);

    const auto qs = randomConfigurations(mixedSpace(), 31, 20);
    const Vec rhs = f->value(qs[0]);
    const Eigen::Matrix3d Rb = rotationOf(rhs.tail<4>());
    FunctionWorkspace ws;
    for (std::size_t i = 1; i < qs.size(); ++i)
    {
        const Vec v = f->value(qs[i]);
        const Eigen::Vector3d dp = v.head<3>() - rhs.head<3>();
        const Eigen::Vector3d w = rotationVector(rotationOf(v.tail<4>()) * Rb.transpose());
        const Vec expected = (Vec(4) << dp[1], dp[2], w[0], w[2]).finished();
        EXPECT_LE((errorAt(c, rhs, ws, qs[i]) - expected).norm(), 1e-9) << i;
    }
}

TEST(ConstraintError, RightHandSideFromConfiguration)
{
    const Mixed &m = mixed();
    auto grasp = std::make_shared<RelativeTransformation>("grasp", m.device, m.box, m.gripper);
    auto com = std::make_shared<CenterOfMass>("com", m.device);
    auto j1 = std::make_shared<LockedJoint>("j1", m.device, m.device->jointIndex("planar3/j1"));
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(grasp));
    set.add(std::make_shared<Constraint>(com, std::vector<bool>{true, true, false}));
    set.add(std::make_shared<Constraint>(j1), 1);

    const auto qs = randomConfigurations(mixedSpace(), 32, 10);
    FunctionWorkspace ws;
    set.rightHandSideFromConfiguration(qs[0], ws);
    Vec e(set.rows());
    set.error(qs[0], ws, e, nullptr);
    EXPECT_LE(e.norm(), 1e-12);
    EXPECT_TRUE(set.isSatisfied(qs[0], ws, 1e-12));

    const Vec g0 = grasp->value(qs[0]), c0 = com->value(qs[0]);
    const auto &jt = m.device->joints()[m.device->jointIndex("planar3/j1")];
    const double th0 = std::atan2(qs[0][jt.iq + 1], qs[0][jt.iq]);
    for (std::size_t i = 1; i < qs.size(); ++i)
    {
        const Vec g = grasp->value(qs[i]), c = com->value(qs[i]);
        const double th = std::atan2(qs[i][jt.iq + 1], qs[i][jt.iq]);
        Vec expected(6 + 2 + 1);
        expected.head<3>() = g.head<3>() - g0.head<3>();
        expected.segment<3>(3) = rotationVector(rotationOf(g.tail<4>()) * rotationOf(g0.tail<4>()).transpose());
        expected.segment<2>(6) = (c - c0).head<2>();
        expected[8] = std::remainder(th - th0, 2 * pi);
        set.error(qs[i], ws, e, nullptr);
        EXPECT_LE((e - expected).norm(), 1e-9) << i << ": " << e.transpose() << " vs " << expected.transpose();
        EXPECT_FALSE(set.isSatisfied(qs[i], ws, 1e-6));
    }
    // A copy is another leaf: changing its rhs leaves the original alone.
    ConstraintSet other = set;
    other.rightHandSideFromConfiguration(qs[1]);
    EXPECT_NE((other.leaf() - set.leaf()).norm(), 0.0);
    EXPECT_TRUE(other.isSatisfied(qs[1], ws, 1e-12));
    EXPECT_TRUE(set.isSatisfied(qs[0], ws, 1e-12));
}

TEST(ConstraintError, InequalityRowsOnAVector)
{
    // f(x) = x on R³, rows x ≤ 1 (row 0), z ≥ -2 (row 2), y masked out.
    Constraint c(identityFunction(3), {true, false, true},
                 std::vector<ComparisonType>{ComparisonType::LessOrEqual, ComparisonType::GreaterOrEqual});
    EXPECT_TRUE(c.hasInequality());
    const Vec rhs = (Vec(3) << 1.0, 5.0, -2.0).finished();
    FunctionWorkspace ws;
    Mat J;
    struct Case
    {
        Vec x;
        Vec e;
        Mat J;
    };
    const std::vector<Case> cases = {
        {(Vec(3) << 0.5, 9, -1).finished(), Vec::Zero(2), Mat::Zero(2, 3)},               // both satisfied
        {(Vec(3) << 1.0, 9, -2).finished(), Vec::Zero(2), Mat::Zero(2, 3)},               // both on the boundary
        {(Vec(3) << 1.5, 0, -1).finished(), (Vec(2) << 0.5, 0).finished(), (Mat(2, 3) << 1, 0, 0, 0, 0, 0).finished()},
        {(Vec(3) << 0.0, 0, -2.25).finished(), (Vec(2) << 0, -0.25).finished(), (Mat(2, 3) << 0, 0, 0, 0, 0, 1).finished()},
        {(Vec(3) << 3.0, 0, -5).finished(), (Vec(2) << 2, -3).finished(), (Mat(2, 3) << 1, 0, 0, 0, 0, 1).finished()}};
    for (const auto &k : cases)
    {
        EXPECT_EQ((errorAt(c, rhs, ws, k.x, &J) - k.e).norm(), 0.0) << k.x.transpose();
        EXPECT_EQ((J - k.J).norm(), 0.0) << k.x.transpose();
        EXPECT_EQ((errorAt(c, rhs, ws, k.x) - k.e).norm(), 0.0) << k.x.transpose();
    }
    // One comparison per kept row.
    EXPECT_THROW(Constraint(identityFunction(3), {true, false, true}, std::vector<ComparisonType>{ComparisonType::Equal}),
                 std::invalid_argument);
}

TEST(ConstraintError, InequalityRowsOnTheGripperPosition)
{
    const Mixed &m = mixed();
    auto f = std::make_shared<RelativePosition>("gripper position", m.device, -1, m.gripper);
    Constraint c(f, {true, false, true},
                 std::vector<ComparisonType>{ComparisonType::LessOrEqual, ComparisonType::GreaterOrEqual});
    const Vec rhs = (Vec(3) << 0.3, 0.0, 0.8).finished();
    FunctionWorkspace ws;
    int active[2] = {0, 0}, inactive[2] = {0, 0};
    Mat J;
    for (const auto &q : randomConfigurations(mixedSpace(), 33))
    {
        const Vec p = f->value(q);
        const Mat Jp = f->jacobian(q);
        const Vec e = errorAt(c, rhs, ws, q, &J);
        const double x = p[0] - rhs[0], z = p[2] - rhs[2];
        if (x <= 0)
        {
            ++inactive[0];
            EXPECT_EQ(e[0], 0.0);
            EXPECT_EQ(J.row(0).norm(), 0.0);
        }
        else
        {
            ++active[0];
            EXPECT_NEAR(e[0], x, 1e-12);
            EXPECT_LE((J.row(0) - Jp.row(0)).norm(), 1e-12);
        }
        if (z >= 0)
        {
            ++inactive[1];
            EXPECT_EQ(e[1], 0.0);
            EXPECT_EQ(J.row(1).norm(), 0.0);
        }
        else
        {
            ++active[1];
            EXPECT_NEAR(e[1], z, 1e-12);
            EXPECT_LE((J.row(1) - Jp.row(2)).norm(), 1e-12);
        }
    }
    for (int r = 0; r < 2; ++r)
    {
        EXPECT_GT(active[r], 5) << "row " << r;
        EXPECT_GT(inactive[r], 5) << "row " << r;
    }
}

TEST(ConstraintError, JacobianMatchesFiniteDifferencesWithNonIdentityRhs)
{
    const Mixed &m = mixed();
    const auto &d = m.device;
    const auto qs = randomConfigurations(mixedSpace(), 34);
    const Vec qref = randomConfigurations(mixedSpace(), 35, 1)[0];
    struct Item
    {
        std::shared_ptr<Constraint> c;
        const char *what;
    };
    auto grasp = std::make_shared<RelativeTransformation>("grasp", d, m.box, m.gripper);
    auto world = std::make_shared<RelativeTransformation>("world", d, -1, m.gripper);
    auto ori = std::make_shared<RelativeOrientation>("ori", d, m.forearm, m.boxHandle);
    const std::vector<Item> items = {
        {std::make_shared<Constraint>(grasp), "SE3 relative"},
        {std::make_shared<Constraint>(world, std::vector<bool>{false, true, true, true, true, true}), "SE3 masked"},
        {std::make_shared<Constraint>(ori), "SO3"},
        {std::make_shared<Constraint>(ori, std::vector<bool>{true, false, true}), "SO3 masked"},
        {std::make_shared<Constraint>(std::make_shared<LockedJoint>("box", d, d->jointIndex("box/root_joint"))),
         "locked floating"},
        {std::make_shared<Constraint>(std::make_shared<LockedJoint>("j1", d, d->jointIndex("planar3/j1"))),
         "locked SO2"},
        {std::make_shared<Constraint>(std::make_shared<CenterOfMass>("com", d)), "com"}};
    for (const auto &item : items)
    {
        const Vec rhs = item.c->function()->value(qref);
        FunctionWorkspace ws;
        int tested = 0;
        double worst = 0.0;
        for (const auto &q : qs)
        {
            const Vec v = item.c->function()->value(q);
            // Stay away from the cut locus of the logarithm (rotation of π from the rhs).
            const auto &out = item.c->function()->outputSpace();
            Vec diff(out.nv());
            out.difference(rhs, v, diff);
            if (out.component(0).type == model::ComponentType::SO3 && diff.norm() > 3.0)
                continue;
            if (out.component(0).type == model::ComponentType::SE3 && diff.tail<3>().norm() > 3.0)
                continue;
            Mat J;
            errorAt(*item.c, rhs, ws, q, &J);
            const Mat Jfd = fdErrorJacobian(*item.c, rhs, mixedSpace(), q);
            const double err = (J - Jfd).norm() / std::max(1.0, J.norm());
            worst = std::max(worst, err);
            EXPECT_LE(err, kRelTol) << item.what << "\nJ =\n" << J << "\nJ_fd =\n" << Jfd;
            ++tested;
        }
        EXPECT_GE(tested, 60) << item.what;
    }
}

TEST(ConstraintError, RejectsBadMasksAndRhs)
{
    auto f = identityFunction(3);
    EXPECT_THROW(Constraint(f, {true, false}), std::invalid_argument);
    EXPECT_THROW(Constraint(f, {false, false, false}), std::invalid_argument);
    EXPECT_THROW(Constraint(nullptr), std::invalid_argument);
    Constraint c(f);
    EXPECT_THROW(c.setDefaultRightHandSide(Vec::Zero(2)), std::invalid_argument);
    EXPECT_THROW(c.setDefaultRightHandSide(Vec::Constant(3, std::nan(""))), std::invalid_argument);
    c.setDefaultRightHandSide(Vec::Ones(3));
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(c));
    EXPECT_EQ((set.rightHandSide(0) - Vec::Ones(3)).norm(), 0.0);
    EXPECT_THROW(set.setRightHandSide(0, Vec::Zero(4)), std::invalid_argument);
    EXPECT_THROW(set.add(std::make_shared<Constraint>(identityFunction(2))), std::invalid_argument);
    EXPECT_THROW(set.add(nullptr), std::invalid_argument);
}

// ==================================================================== (d) ConstraintSet

TEST(ConstraintSet, LevelsRowsAndDescribe)
{
    ConstraintSet set;
    EXPECT_TRUE(set.empty());
    EXPECT_EQ(set.levels(), 0u);
    EXPECT_EQ(set.describe(), "");
    set.add(std::make_shared<Constraint>(identityFunction(4, "a"), std::vector<bool>{true, true, false, true}), 0);
    set.add(std::make_shared<Constraint>(identityFunction(4, "b")), 1);
    set.add(std::make_shared<Constraint>(identityFunction(4, "c"), std::vector<bool>{false, true, false, false}), 0);
    EXPECT_EQ(set.size(), 3u);
    EXPECT_EQ(set.levels(), 2u);
    EXPECT_EQ(set.rows(0), 4);
    EXPECT_EQ(set.rows(1), 4);
    EXPECT_EQ(set.rows(), 8);
    EXPECT_EQ(set.level(0), 0u);
    EXPECT_EQ(set.level(1), 1u);
    EXPECT_EQ(set.level(2), 0u);
    EXPECT_EQ(set.nq(), 4);
    EXPECT_EQ(set.nv(), 4);
    EXPECT_EQ(set.describe(), "a, c | b");

    // Stacked error: level 0 (a then c), then level 1, each minus its rhs.
    set.setRightHandSide(1, (Vec(4) << 1, 2, 3, 4).finished());
    const Vec x = (Vec(4) << 10, 20, 30, 40).finished();
    FunctionWorkspace ws;
    Vec e(8);
    Mat J(8, 4);
    Eigen::Ref<Mat> Jr(J);
    set.error(x, ws, e, &Jr);
    EXPECT_EQ((e - (Vec(8) << 10, 20, 40, 20, 9, 18, 27, 36).finished()).norm(), 0.0);
    Mat expectedJ = Mat::Zero(8, 4);
    expectedJ(0, 0) = expectedJ(1, 1) = expectedJ(2, 3) = expectedJ(3, 1) = 1;
    expectedJ.bottomRows<4>().setIdentity();
    EXPECT_EQ((J - expectedJ).norm(), 0.0);
    Vec e1(4);
    set.error(1, x, ws, e1, nullptr);
    EXPECT_EQ((e1 - e.tail<4>()).norm(), 0.0);
    EXPECT_FALSE(set.isSatisfied(x, ws, 1.0));

    // Lipschitz constant: √(Σ Kᵢ²) = 0 here, unknown as soon as one function has no bound.
    EXPECT_EQ(set.lipschitzConstant(), 0.0);
    set.add(std::make_shared<Constraint>(std::make_shared<VectorFunction>(
                "d", 4, 1, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x.squaredNorm(); },
                [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) { J = 2 * x.transpose(); })),
            3);
    EXPECT_LT(set.lipschitzConstant(), 0.0);
    EXPECT_EQ(set.levels(), 4u);
    EXPECT_EQ(set.rows(2), 0);
    EXPECT_EQ(set.describe(), "a, c | b |  | d");
}

TEST(ConstraintSet, LeafRoundTrip)
{
    const Mixed &m = mixed();
    const auto &d = m.device;
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(std::make_shared<RelativeTransformation>("grasp", d, m.box, m.gripper)));
    set.add(std::make_shared<Constraint>(std::make_shared<CenterOfMass>("com", d)), 1);
    set.add(std::make_shared<Constraint>(std::make_shared<LockedJoint>("j1", d, d->jointIndex("planar3/j1"))));
    EXPECT_EQ(set.leafSize(), 7 + 3 + 2);
    // Default leaf: the neutral elements.
    EXPECT_EQ((set.leaf() - (Vec(12) << 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0).finished()).norm(), 0.0);

    const auto qs = randomConfigurations(mixedSpace(), 41, 3);
    set.rightHandSideFromConfiguration(qs[0]);
    const Vec l0 = set.leaf();
    Vec expected(12);
    expected << set.constraint(0)->function()->value(qs[0]), set.constraint(1)->function()->value(qs[0]),
        set.constraint(2)->function()->value(qs[0]);
    EXPECT_EQ((l0 - expected).norm(), 0.0);

    ConstraintSet other = set;
    other.rightHandSideFromConfiguration(qs[1]);
    const Vec l1 = other.leaf();
    set.setLeaf(l1);
    EXPECT_EQ((set.leaf() - l1).norm(), 0.0);
    EXPECT_EQ((set.rightHandSide(1) - l1.segment<3>(7)).norm(), 0.0);
    FunctionWorkspace ws;
    EXPECT_TRUE(set.isSatisfied(qs[1], ws, 1e-12));
    EXPECT_FALSE(set.isSatisfied(qs[0], ws, 1e-6));
    set.setLeaf(l0);
    EXPECT_TRUE(set.isSatisfied(qs[0], ws, 1e-12));
    EXPECT_THROW(set.setLeaf(Vec::Zero(11)), std::invalid_argument);
}

// ==================================================================== (e) Appendix A

TEST(AppendixA, BoundFormula)
{
    // Eq. A.4 with the SO(3) diagonal: (R² + 6RS + 4S²) L² + 6TR + 6TS + R(R−1)/2 + RS.
    EXPECT_NEAR(appendixABound(6, 0, 0, 1.5), std::sqrt(36 * 2.25 + 15.0), 1e-12);
    EXPECT_NEAR(appendixABound(1, 1, 1, 2.0), std::sqrt((1 + 6 + 4) * 4.0 + 6 + 6 + 0 + 1), 1e-12);
    EXPECT_NEAR(appendixABound(0, 3, 2, 0.5), std::sqrt(16 * 0.25 + 0 + 36 + 0 + 0), 1e-12);
    EXPECT_NEAR(appendixABound(0, 3, 1, 2.5), std::sqrt(4 * 6.25 + 18), 1e-12);  // ≥ 2L: a frame at L from a ball joint
    EXPECT_EQ(appendixABound(0, 2, 0, 3.0), 0.0);
}

namespace
{
    struct HessianMeasure
    {
        double sumOfSquares{0.0};  // max over q of √(Σ_k ‖∂J/∂q_k‖²_F)
        double directional{0.0};   // max over q and unit δ of ‖∂J/∂δ‖_F
    };

    Mat jacobianDerivative(const DifferentiableFunction &f, const ConfigurationSpace &space, FunctionWorkspace &ws,
                           const Vec &q, const Vec &delta, double h)
    {
        Vec qp(space.nq()), qm(space.nq());
        space.integrate(q, h * delta, qp);
        space.integrate(q, -h * delta, qm);
        return (jacobianAt(f, ws, qp) - jacobianAt(f, ws, qm)) / (2 * h);
    }

    HessianMeasure measureHessian(const DifferentiableFunction &f, const ConfigurationSpace &space, unsigned long seed)
    {
        const double h = 1e-5;
        ompl::RNG rng(seed);
        FunctionWorkspace ws;
        HessianMeasure m;
        Vec q(space.nq());
        for (int i = 0; i < kSamples; ++i)
        {
            space.sampleUniform(rng, q);
            double s = 0.0;
            for (int k = 0; k < space.nv(); ++k)
            {
                const double n = jacobianDerivative(f, space, ws, q, Vec::Unit(space.nv(), k), h).norm();
                s += n * n;
                m.directional = std::max(m.directional, n);
            }
            m.sumOfSquares = std::max(m.sumOfSquares, std::sqrt(s));
            for (int r = 0; r < 10; ++r)
                m.directional =
                    std::max(m.directional, jacobianDerivative(f, space, ws, q, randomUnit(rng, space.nv()), h).norm());
        }
        return m;
    }

    void checkBound(const DifferentiableFunction &f, const ConfigurationSpace &space, const std::string &what,
                    unsigned long seed)
    {
        const double K = f.lipschitzConstant();
        const HessianMeasure h = measureHessian(f, space, seed);
        std::printf("[ Appendix A ] %s: bound K = %.4f, max ||H||_F = %.4f (ratio %.3f), max ||dJ/dd||_F = %.4f "
                    "(ratio %.3f)\n",
                    what.c_str(), K, h.sumOfSquares, K / h.sumOfSquares, h.directional, K / h.directional);
        ::testing::Test::RecordProperty(what + " ratio", std::to_string(K / h.sumOfSquares));
        EXPECT_GT(h.sumOfSquares, 0.1) << what;  // the measure measures something
        EXPECT_GE(K, h.sumOfSquares) << what;
        EXPECT_GE(K, h.directional) << what;
        EXPECT_LE(h.directional, h.sumOfSquares * (1 + 1e-6)) << what;  // Cauchy-Schwarz
    }
}  // namespace

TEST(AppendixA, Ur5GripperWorldForm)
{
    DeviceBuilder b;
    b.addUrdfModel("ur5", modelDir() + "/ur5.urdf");
    const int g = b.addFrame("ur5/gripper", "ur5/gripper_link", demos::ur5GripperPlacement());
    const DeviceConstPtr d = b.build();
    checkBound(RelativeTransformation("ur5 gripper", d, -1, g), d->configurationSpace(), "UR5 gripper", 51);
}

TEST(AppendixA, Arm7ToolWorldForm)
{
    DeviceBuilder b;
    b.addUrdfModel("arm7", modelDir() + "/arm7.urdf");
    const DeviceConstPtr d = b.build();
    checkBound(RelativeTransformation("arm7 tool0", d, -1, d->frameIndex("arm7/tool0")), d->configurationSpace(),
               "arm7 tool0", 52);
}

TEST(AppendixA, RelativeFormsAndCenterOfMass)
{
    // Beyond the world form: relative frames (the joints of frame A's chain act on the relative
    // pose as an inverted chain), a free-floating box 10 m from the arm's base (the static distance
    // between the two chains belongs to L: without it K = 17.2 < ‖H‖_F = 23.0), and the COM.
    DeviceBuilder b;
    b.addUrdfModel("ur5", modelDir() + "/ur5.urdf");
    b.addUrdfModel("box", modelDir() + "/box.urdf",
                   RootJoint::floating(Eigen::Vector3d::Constant(-0.1), Eigen::Vector3d::Constant(0.1),
                                       Transform::fromXyzRpy({10.0, 0.0, 0.0}, {0, 0, 0})));
    const int g = b.addFrame("ur5/gripper", "ur5/gripper_link", demos::ur5GripperPlacement());
    const DeviceConstPtr d = b.build();
    const auto &space = d->configurationSpace();
    checkBound(RelativeTransformation("gripper in forearm", d, d->frameIndex("ur5/forearm_link"), g), space,
               "UR5 gripper in forearm", 53);
    checkBound(RelativeTransformation("shoulder in gripper", d, g, d->frameIndex("ur5/shoulder_link")), space,
               "UR5 shoulder in gripper", 54);
    checkBound(RelativeTransformation("gripper in box", d, d->frameIndex("box/base_link"), g), space,
               "UR5 gripper in far box", 55);
    checkBound(CenterOfMass("com", d), space, "UR5 + box centre of mass", 56);
}

TEST(AppendixA, FloatingObjectWithAFarFrame)
{
    // The end of a long object (a 5 m beam, frame 2.5 m from the origin of its floating joint):
    // the frame velocity ω × r depends on the rotation, ‖H‖_F = 2‖r‖ (the SO(3)-SO(3) diagonal).
    DeviceBuilder b;
    b.addUrdfModel("box", modelDir() + "/box.urdf",
                   RootJoint::floating(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1)));
    const int end = b.addFrame("box/end", "box/base_link", Transform(Eigen::Matrix3d::Identity(), {2.5, 0, 0}));
    const int fixed = b.addFrame("fixed", "world", Transform());
    const DeviceConstPtr d = b.build();
    checkBound(RelativeTransformation("beam end", d, -1, end), d->configurationSpace(), "floating beam end", 57);
    RelativeTransformation rigid("beam end in box", d, d->frameIndex("box/base_link"), end);
    EXPECT_EQ(rigid.lipschitzConstant(), 0.0);  // rigidly attached: no joint between the frames
    checkBound(RelativeTransformation("world in beam end", d, end, fixed),
               d->configurationSpace(), "world origin in the beam end frame", 59);
}
