/* Tests of stability/StabilityFunctions.h and Device::subtreeCenterOfMass.
 *
 * The test robot ("walker") is a free-floating box 0.4 × 0.4 × 0.2 (10 kg, COM at its centre)
 * with an arm on a hinge about y at (0, 0, 0.1) (2 kg, COM 0.3 m along the arm): its centre of
 * mass moves with the hinge, G_x = 2 · 0.3 cos θ / 12 in the box frame. A 5 kg ball lives in the
 * same device as a separate free object: it must not count in the robot's centre of mass.
 *  (a) values by hand: the subtree COM, G − centre, Appendix B's three rows, and the frictionless
 *      criterion's residual a / √(1 + a²) for a support whose edge lies a metres inside G;
 *  (b) the frictionless criterion against an independent computation: every subset of contacts
 *      solved by least squares (SVD), the best one with non-negative forces — at random
 *      configurations with coplanar and non-coplanar contact sets;
 *  (c) every Jacobian against central finite differences through ConfigurationSpace::integrate
 *      (the frictionless one where strict complementarity holds at q and at q ± h);
 *  (d) the two-level hierarchy of Sec. 2.3.2: the contacts at level 0, stability at level 1,
 *      solved by the Newton-Raphson solver from unstable configurations, the result checked by
 *      hand (G above the support) and by the enumeration of (b). */
#include "FunctionFiniteDifferences.h"

#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/constraints/NewtonRaphsonSolver.h>
#include <ompl_manip/model/Device.h>
#include <ompl_manip/projection/PathProjector.h>
#include <ompl_manip/stability/StabilityFunctions.h>

#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

using namespace ompl_manip;
using stability::ComAboveCenter;
using stability::ComAboveLine;
using stability::ContactPoint;
using stability::StaticEquilibrium;
using ompl_manip_tests::finiteDifferences;

namespace
{
    const char *kWalker = R"(<robot name="walker">
  <link name="base_link">
    <inertial><origin xyz="0 0 0"/><mass value="10"/><inertia ixx="0.17" iyy="0.17" izz="0.27" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.4 0.4 0.2"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial><origin xyz="0.3 0 0"/><mass value="2"/><inertia ixx="0.001" iyy="0.06" izz="0.06" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base_link"/><child link="arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="1"/>
  </joint>
</robot>)";
    const char *kBall = R"(<robot name="ball">
  <link name="base_link">
    <inertial><origin xyz="0 0 0"/><mass value="5"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
</robot>)";

    struct Scene
    {
        model::DeviceConstPtr device;
        int base{-1}, arm{-1}, ball{-1};
    };

    Scene makeScene()
    {
        model::DeviceBuilder b;
        b.addUrdfModelFromString("walker", kWalker,
                                 model::RootJoint::floating(Eigen::Vector3d(-2, -2, -1), Eigen::Vector3d(2, 2, 2)));
        b.addUrdfModelFromString("ball", kBall,
                                 model::RootJoint::floating(Eigen::Vector3d(-2, -2, -1), Eigen::Vector3d(2, 2, 2)));
        Scene s;
        s.device = b.build();
        s.base = s.device->linkIndex("walker/base_link");
        s.arm = s.device->linkIndex("walker/arm");
        s.ball = s.device->linkIndex("ball/base_link");
        return s;
    }

    /** The configuration: box at `xyz` turned by `R`, hinge θ, the ball at (1, 1, 1). */
    Eigen::VectorXd configuration(const Scene &s, const Eigen::Vector3d &xyz, const Eigen::Matrix3d &R, double theta)
    {
        const model::Device &d = *s.device;
        Eigen::VectorXd q = d.configurationSpace().neutral();
        const model::Joint &root = d.joints()[static_cast<std::size_t>(d.jointIndex("walker/root_joint"))];
        const Eigen::Quaterniond quat(R);
        q.segment<3>(root.iq) = xyz;
        q.segment<4>(root.iq + 3) << quat.x(), quat.y(), quat.z(), quat.w();
        q[d.joints()[static_cast<std::size_t>(d.jointIndex("walker/hinge"))].iq] = theta;
        const model::Joint &ball = d.joints()[static_cast<std::size_t>(d.jointIndex("ball/root_joint"))];
        q.segment<3>(ball.iq) = Eigen::Vector3d(1, 1, 1);
        return q;
    }

    /** Four points under the box at x ∈ {x0, x1}, y = ±0.2, normal +z (the floor pushes up). */
    std::vector<ContactPoint> bottom(const Scene &s, double x0 = -0.2, double x1 = 0.2)
    {
        std::vector<ContactPoint> c;
        for (double x : {x0, x1})
            for (double y : {-0.2, 0.2})
                c.push_back({s.base, Eigen::Vector3d(x, y, -0.1), Eigen::Vector3d::UnitZ()});
        return c;
    }

    /** World position of a point of a link, from forward kinematics. */
    Eigen::Vector3d worldPoint(const model::Device &d, const Eigen::VectorXd &q, int link, const Eigen::Vector3d &p)
    {
        model::DeviceData data(d);
        d.forwardKinematics(q, data);
        return data.linkPoses[static_cast<std::size_t>(link)].act(p);
    }

    /** The walker's COM by hand: the box's centre and the arm's COM 0.3 m along the turned arm. */
    Eigen::Vector3d walkerCom(const Eigen::Vector3d &xyz, const Eigen::Matrix3d &R, double theta)
    {
        const Eigen::Vector3d armCom =
            Eigen::Vector3d(0, 0, 0.1) + Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) * Eigen::Vector3d(0.3, 0, 0);
        return xyz + R * ((10.0 * Eigen::Vector3d::Zero() + 2.0 * armCom) / 12.0);
    }

    /** Independent frictionless check: min over f ≥ 0 of ‖φ f − b‖, by solving the least squares
        problem on every subset of columns (JacobiSVD) and keeping the best with f ≥ 0. */
    double enumerationResidual(const Eigen::MatrixXd &phi)
    {
        Eigen::VectorXd b = Eigen::VectorXd::Zero(6);
        b[2] = 1.0;
        const int n = static_cast<int>(phi.cols());
        double best = b.norm();  // f = 0
        for (unsigned int mask = 1; mask < (1u << n); ++mask)
        {
            std::vector<int> cols;
            for (int i = 0; i < n; ++i)
                if (mask & (1u << i))
                    cols.push_back(i);
            Eigen::MatrixXd A(6, static_cast<int>(cols.size()));
            for (std::size_t k = 0; k < cols.size(); ++k)
                A.col(static_cast<Eigen::Index>(k)) = phi.col(cols[k]);
            Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
            svd.setThreshold(1e-12);
            const Eigen::VectorXd x = svd.solve(b);
            if (x.minCoeff() < -1e-12)
                continue;
            best = std::min(best, (A * x - b).norm());
        }
        return best;
    }

    /** φ computed here from forward kinematics, independently of the function (Eq. 2.4). */
    Eigen::MatrixXd wrenchByHand(const model::Device &d, const Eigen::VectorXd &q, const std::vector<ContactPoint> &c,
                                 const Eigen::Vector3d &G)
    {
        model::DeviceData data(d);
        d.forwardKinematics(q, data);
        Eigen::MatrixXd phi(6, static_cast<int>(c.size()));
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            const model::Transform &T = data.linkPoses[static_cast<std::size_t>(c[i].link)];
            const Eigen::Vector3d n = T.R * c[i].normal, P = T.act(c[i].point);
            phi.col(static_cast<Eigen::Index>(i)) << n, (G - P).cross(n);
        }
        return phi;
    }

    Eigen::Matrix3d randomRotation(ompl::RNG &rng, double maxAngle)
    {
        const Eigen::Vector3d axis =
            Eigen::Vector3d(rng.gaussian01(), rng.gaussian01(), rng.gaussian01()).normalized();
        return Eigen::AngleAxisd(rng.uniformReal(-maxAngle, maxAngle), axis).toRotationMatrix();
    }
}  // namespace

TEST(SubtreeCenterOfMass, ValueByHandAndJacobianByFiniteDifferences)
{
    const Scene s = makeScene();
    const model::Device &d = *s.device;
    EXPECT_DOUBLE_EQ(d.subtreeMass(s.base), 12.0);
    EXPECT_DOUBLE_EQ(d.subtreeMass(s.ball), 5.0);
    EXPECT_DOUBLE_EQ(d.subtreeMass(0), 17.0);
    ompl::RNG rng;
    rng.setLocalSeed(5);
    model::DeviceData data(d);
    for (int trial = 0; trial < 20; ++trial)
    {
        const Eigen::Vector3d xyz(rng.uniformReal(-1, 1), rng.uniformReal(-1, 1), rng.uniformReal(0, 1));
        const Eigen::Matrix3d R = randomRotation(rng, M_PI);
        const double theta = rng.uniformReal(-3, 3);
        const Eigen::VectorXd q = configuration(s, xyz, R, theta);
        d.forwardKinematics(q, data);
        Eigen::MatrixXd J(3, d.nv());
        Eigen::Ref<Eigen::MatrixXd> Jr(J);
        const Eigen::Vector3d G = d.subtreeCenterOfMass(data, s.base, &Jr);
        EXPECT_LE((G - walkerCom(xyz, R, theta)).norm(), 1e-12);
        // The whole device's COM (the world's subtree) includes the ball.
        d.centerOfMass(data, false);
        EXPECT_LE((data.com - (12.0 * G + 5.0 * Eigen::Vector3d(1, 1, 1)) / 17.0).norm(), 1e-12);
        Eigen::MatrixXd Jfd(3, d.nv());
        Eigen::VectorXd qp(q.size()), qm(q.size());
        for (int k = 0; k < d.nv(); ++k)
        {
            Eigen::VectorXd v = Eigen::VectorXd::Zero(d.nv());
            v[k] = 1e-6;
            d.configurationSpace().integrate(q, v, qp);
            d.configurationSpace().integrate(q, -v, qm);
            model::DeviceData a(d), b(d);
            d.forwardKinematics(qp, a);
            d.forwardKinematics(qm, b);
            Jfd.col(k) = (d.subtreeCenterOfMass(a, s.base, nullptr) - d.subtreeCenterOfMass(b, s.base, nullptr)) / 2e-6;
        }
        EXPECT_LE((J - Jfd).norm(), 1e-6 * (1.0 + Jfd.norm())) << "J =\n" << J << "\nfd =\n" << Jfd;
        // The ball's coordinates do not move the walker's COM.
        const model::Joint &ball = d.joints()[static_cast<std::size_t>(d.jointIndex("ball/root_joint"))];
        EXPECT_EQ(J.middleCols(ball.iv, 6).norm(), 0.0);
    }
}

TEST(ComAboveCenter, ValueByHandAndJacobian)
{
    const Scene s = makeScene();
    const auto f = std::make_shared<ComAboveCenter>("com-centre", s.device, s.base, bottom(s));
    EXPECT_EQ(f->outputSize(), 2);
    EXPECT_DOUBLE_EQ(f->mass(), 12.0);
    // Upright at (0.5, -0.3, 0.1), hinge 0: G_x = 0.6 / 12 = 0.05 ahead of the centre.
    Eigen::VectorXd v = f->value(configuration(s, Eigen::Vector3d(0.5, -0.3, 0.1), Eigen::Matrix3d::Identity(), 0.0));
    EXPECT_NEAR(v[0], 0.05, 1e-12);
    EXPECT_NEAR(v[1], 0.0, 1e-12);
    // Hinge π/2 (the arm points down... or up): x of the arm COM is 0.3 cos θ = 0.
    v = f->value(configuration(s, Eigen::Vector3d(0.5, -0.3, 0.1), Eigen::Matrix3d::Identity(), M_PI / 2));
    EXPECT_NEAR(v[0], 0.0, 1e-12);
    // Turned by 90° about z: the offset is along world y.
    v = f->value(configuration(s, Eigen::Vector3d::Zero(), Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 0.0));
    EXPECT_NEAR(v[0], 0.0, 1e-12);
    EXPECT_NEAR(v[1], 0.05, 1e-12);
    // Contacts on two links: the centre is the mean of the points, here the box's two rear corners
    // and the arm's tip (0.5, 0, 0 in the arm frame).
    std::vector<ContactPoint> mixed = {{s.base, Eigen::Vector3d(-0.2, 0.2, -0.1), Eigen::Vector3d::UnitZ()},
                                       {s.base, Eigen::Vector3d(-0.2, -0.2, -0.1), Eigen::Vector3d::UnitZ()},
                                       {s.arm, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d::UnitZ()}};
    const auto g = std::make_shared<ComAboveCenter>("com-centre-mixed", s.device, s.base, mixed);
    const Eigen::VectorXd q = configuration(s, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0.4);
    const Eigen::Vector3d c = (worldPoint(*s.device, q, s.base, mixed[0].point) +
                               worldPoint(*s.device, q, s.base, mixed[1].point) +
                               worldPoint(*s.device, q, s.arm, mixed[2].point)) / 3.0;
    const Eigen::Vector3d G = walkerCom(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0.4);
    EXPECT_LE((g->value(q) - (G - c).head<2>()).norm(), 1e-12);

    ompl::RNG rng;
    rng.setLocalSeed(7);
    for (int trial = 0; trial < 30; ++trial)
    {
        const Eigen::VectorXd qr = configuration(s, Eigen::Vector3d(rng.uniformReal(-1, 1), 0.2, 0.3),
                                                 randomRotation(rng, M_PI), rng.uniformReal(-3, 3));
        for (const auto *fn : {static_cast<const constraints::DifferentiableFunction *>(f.get()),
                               static_cast<const constraints::DifferentiableFunction *>(g.get())})
        {
            const Eigen::MatrixXd J = fn->jacobian(qr), Jfd = finiteDifferences(*fn, s.device->configurationSpace(), qr);
            EXPECT_LE((J - Jfd).norm(), 1e-6 * (1.0 + Jfd.norm())) << fn->name() << "\nJ =\n" << J << "\nfd =\n" << Jfd;
        }
    }
}

TEST(ComAboveLine, ValueByHandAndJacobian)
{
    const Scene s = makeScene();
    // Left "foot": the box's two corners at y = +0.2; right "foot": the arm's tip.
    std::vector<ContactPoint> left = {{s.base, Eigen::Vector3d(-0.2, 0.2, -0.1), Eigen::Vector3d::UnitZ()},
                                      {s.base, Eigen::Vector3d(0.2, 0.2, -0.1), Eigen::Vector3d::UnitZ()}};
    std::vector<ContactPoint> right = {{s.arm, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d::UnitZ()}};
    const auto f = std::make_shared<ComAboveLine>("com-line", s.device, s.base, left, right);
    ASSERT_EQ(f->outputSize(), 3);
    const auto cmp = stability::comAboveLineComparisons();
    ASSERT_EQ(cmp.size(), 3u);
    EXPECT_EQ(cmp[0], constraints::ComparisonType::Equal);
    EXPECT_EQ(cmp[1], constraints::ComparisonType::GreaterOrEqual);
    EXPECT_EQ(cmp[2], constraints::ComparisonType::GreaterOrEqual);
    // Upright at the origin, hinge 0: r_l = (0, 0.2, -0.1), r_r = (0.5, 0, 0.1), G = (0.05, 0, 0.01667).
    const Eigen::VectorXd q = configuration(s, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0.0);
    const Eigen::Vector3d rl(0, 0.2, -0.1), rr(0.5, 0, 0.1), G(0.05, 0, 0.2 / 12.0);
    const Eigen::Vector3d u = rr - rl, e = G - 0.5 * (rl + rr);
    const Eigen::VectorXd v = f->value(q);
    EXPECT_NEAR(v[0], e.x() * u.y() - e.y() * u.x(), 1e-12);  // (−0.2)(−0.2) − (−0.1)(0.5) = 0.09
    EXPECT_NEAR(v[0], 0.09, 1e-12);
    EXPECT_NEAR(v[1], (G - rl).dot(u), 1e-12);
    EXPECT_NEAR(v[2], (rr - G).dot(u), 1e-12);
    EXPECT_GT(v[1], 0.0);
    EXPECT_GT(v[2], 0.0);

    ompl::RNG rng;
    rng.setLocalSeed(9);
    for (int trial = 0; trial < 30; ++trial)
    {
        const Eigen::VectorXd qr = configuration(s, Eigen::Vector3d(rng.uniformReal(-1, 1), 0.2, 0.3),
                                                 randomRotation(rng, M_PI), rng.uniformReal(-3, 3));
        const Eigen::MatrixXd J = f->jacobian(qr), Jfd = finiteDifferences(*f, s.device->configurationSpace(), qr);
        EXPECT_LE((J - Jfd).norm(), 1e-6 * (1.0 + Jfd.norm())) << "J =\n" << J << "\nfd =\n" << Jfd;
    }
}

TEST(StaticEquilibrium, BoxOnFourContactsByHand)
{
    const Scene s = makeScene();
    constraints::FunctionWorkspace ws;
    // COM inside the support (G_x = 0.05 in [−0.2, 0.2]): stable, value and Jacobian zero, forces
    // (in units of m g) summing to 1 and balancing the moment.
    for (auto output : {StaticEquilibrium::Output::Residual, StaticEquilibrium::Output::Cost})
    {
        const StaticEquilibrium inside("qp", s.device, s.base, bottom(s), output);
        const Eigen::VectorXd q = configuration(s, Eigen::Vector3d(0.3, 0.1, 0.1), Eigen::Matrix3d::Identity(), 0.0);
        EXPECT_EQ(inside.value(q)[0], 0.0);
        EXPECT_EQ(inside.jacobian(q).norm(), 0.0);
        const StaticEquilibrium::Forces F = inside.forces(q, ws);
        EXPECT_TRUE(F.stable);
        EXPECT_TRUE(F.optimal);
        EXPECT_GE(F.f.minCoeff(), 0.0);
        EXPECT_NEAR(F.f.sum(), 1.0, 1e-12);
        // Moment about y: Σ f_i (G_x − x_i) = 0 with G_x = 0.05 in the box frame.
        const double xs[4] = {-0.2, -0.2, 0.2, 0.2};
        double moment = 0.0;
        for (int i = 0; i < 4; ++i)
            moment += F.f[i] * (0.05 - xs[i]);
        EXPECT_NEAR(moment, 0.0, 1e-12);
    }
    // Support x ∈ [−0.2, a'] with G_x − a' = a: the best forces all sit on the front edge, Σ f = F
    // minimizing (F − 1)² + (a F)², so F = 1 / (1 + a²) and ‖r‖² = a² / (1 + a²).
    for (double front : {0.0, -0.1, 0.04})
    {
        const double a = 0.05 - front;
        const StaticEquilibrium res("qp", s.device, s.base, bottom(s, -0.2, front), StaticEquilibrium::Output::Residual);
        const StaticEquilibrium cost("qp", s.device, s.base, bottom(s, -0.2, front), StaticEquilibrium::Output::Cost);
        for (const Eigen::Matrix3d &R : {Eigen::Matrix3d(Eigen::Matrix3d::Identity()),
                                          Eigen::Matrix3d(Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix())})
        {
            const Eigen::VectorXd q = configuration(s, Eigen::Vector3d(-0.4, 0.7, 0.2), R, 0.0);
            EXPECT_NEAR(res.value(q)[0], a / std::sqrt(1.0 + a * a), 1e-12) << "front " << front;
            EXPECT_NEAR(cost.value(q)[0], 0.5 * a * a / (1.0 + a * a), 1e-12) << "front " << front;
            const StaticEquilibrium::Forces F = res.forces(q, ws);
            EXPECT_NEAR(F.f.sum(), 1.0 / (1.0 + a * a), 1e-12);
            EXPECT_EQ(F.f[0] + F.f[1], 0.0);  // nothing on the rear edge
        }
    }
}

TEST(StaticEquilibrium, AgainstEnumerationOfActiveSets)
{
    const Scene s = makeScene();
    const model::Device &d = *s.device;
    // Coplanar (the four corners), and non-coplanar: two corners, a side contact pushing along −x
    // on the box's front face, one pushing +x on its back face and the arm's tip pushing along the
    // arm's z.
    std::vector<ContactPoint> nonCoplanar = {
        {s.base, Eigen::Vector3d(-0.2, 0.2, -0.1), Eigen::Vector3d::UnitZ()},
        {s.base, Eigen::Vector3d(-0.2, -0.2, -0.1), Eigen::Vector3d::UnitZ()},
        {s.base, Eigen::Vector3d(0.2, 0.0, 0.05), -Eigen::Vector3d::UnitX()},
        {s.base, Eigen::Vector3d(-0.2, 0.1, 0.08), Eigen::Vector3d::UnitX()},
        {s.arm, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(0.6, 0.0, 0.8)}};
    ompl::RNG rng;
    rng.setLocalSeed(11);
    constraints::FunctionWorkspace ws;
    int stable = 0, unstable = 0;
    for (const auto &contacts : {bottom(s), bottom(s, -0.2, -0.05), nonCoplanar})
    {
        const StaticEquilibrium f("qp", s.device, s.base, contacts);
        for (int trial = 0; trial < 150; ++trial)
        {
            // Half of the poses upright (turned about z only): there floor contacts can hold the
            // robot; tilted ones need the non-coplanar contacts.
            const Eigen::Matrix3d R =
                trial % 2 == 0 ? Eigen::Matrix3d(Eigen::AngleAxisd(rng.uniformReal(-M_PI, M_PI), Eigen::Vector3d::UnitZ()))
                               : randomRotation(rng, trial % 3 == 0 ? M_PI : 0.5);
            const double theta = rng.uniformReal(-3, 3);
            const Eigen::VectorXd q = configuration(s, Eigen::Vector3d(0.1, -0.2, 0.3), R, theta);
            const Eigen::Vector3d G = walkerCom(Eigen::Vector3d(0.1, -0.2, 0.3), R, theta);
            const Eigen::MatrixXd phi = wrenchByHand(d, q, contacts, G);
            EXPECT_LE((f.wrenchMatrix(q, ws) - phi).norm(), 1e-12);
            const double expected = enumerationResidual(phi);
            const double value = f.value(q)[0];
            EXPECT_NEAR(value, expected, 1e-9) << "trial " << trial;
            (expected < 1e-9 ? stable : unstable)++;
            const StaticEquilibrium::Forces F = f.forces(q, ws);
            EXPECT_TRUE(F.optimal);
            EXPECT_GE(F.f.minCoeff(), 0.0);
        }
    }
    // Both kinds occurred (the test covers the zero and the positive branch).
    EXPECT_GT(stable, 20);
    EXPECT_GT(unstable, 20);
}

TEST(StaticEquilibrium, JacobianWhereStrictComplementarityHolds)
{
    const Scene s = makeScene();
    const model::Device &d = *s.device;
    std::vector<ContactPoint> contacts = bottom(s, -0.2, -0.05);
    contacts.push_back({s.arm, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(0.0, 0.6, 0.8)});
    contacts.push_back({s.base, Eigen::Vector3d(0.2, 0.0, 0.05), -Eigen::Vector3d::UnitX()});
    ompl::RNG rng;
    rng.setLocalSeed(13);
    constraints::FunctionWorkspace ws;
    int checked = 0;
    for (auto output : {StaticEquilibrium::Output::Residual, StaticEquilibrium::Output::Cost})
    {
        const StaticEquilibrium f("qp", s.device, s.base, contacts, output);
        for (int trial = 0; trial < 200 && checked < (output == StaticEquilibrium::Output::Residual ? 40 : 80); ++trial)
        {
            const Eigen::VectorXd q = configuration(s, Eigen::Vector3d(0.1, -0.2, 0.3), randomRotation(rng, 0.6),
                                                    rng.uniformReal(-3, 3));
            const StaticEquilibrium::Forces F = f.forces(q, ws);
            if (F.stable)
                continue;
            bool strict = true;
            for (Eigen::Index i = 0; i < F.f.size(); ++i)
                strict = strict && (F.f[i] > 1e-4 || F.dual[i] < -1e-4);
            if (!strict)
                continue;
            // The same active set at every point of the difference stencil.
            const int piece = f.piece(q, ws);
            bool same = true;
            Eigen::VectorXd qp(q.size());
            for (int k = 0; k < d.nv() && same; ++k)
                for (double sgn : {-1.0, 1.0})
                {
                    Eigen::VectorXd v = Eigen::VectorXd::Zero(d.nv());
                    v[k] = sgn * 1e-6;
                    d.configurationSpace().integrate(q, v, qp);
                    same = same && f.piece(qp, ws) == piece;
                }
            if (!same)
                continue;
            const Eigen::MatrixXd J = f.jacobian(q), Jfd = finiteDifferences(f, d.configurationSpace(), q);
            EXPECT_LE((J - Jfd).norm(), 1e-6 * (1.0 + Jfd.norm())) << "J =\n" << J << "\nfd =\n" << Jfd;
            EXPECT_GT(J.norm(), 0.0);
            ++checked;
        }
    }
    EXPECT_GE(checked, 60);
}

TEST(StaticEquilibrium, RejectsBadContacts)
{
    const Scene s = makeScene();
    EXPECT_THROW(StaticEquilibrium("qp", s.device, s.base, {}), std::invalid_argument);
    EXPECT_THROW(StaticEquilibrium("qp", s.device, s.base, {{s.base, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2)}}),
                 std::invalid_argument);
    EXPECT_THROW(StaticEquilibrium("qp", s.device, s.base, {{99, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()}}),
                 std::invalid_argument);
    EXPECT_THROW(
        StaticEquilibrium("qp", s.device, s.base,
                          {{s.base, Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d::UnitZ()}}),
        std::invalid_argument);
    EXPECT_THROW(ComAboveLine("line", s.device, s.base, {}, bottom(s)), std::invalid_argument);
    try
    {
        StaticEquilibrium("feet", s.device, s.base, {{s.base, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2)}});
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("'feet'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("norm 2"), std::string::npos) << e.what();
    }
}

TEST(StabilityHierarchy, ContactsFirstThenStability)
{
    // Level 0: the box rests flat on the floor at height 0.1 (z, roll, pitch of its pose); level 1:
    // stability on the half support x ∈ [−0.2, 0] of its frame. From hinge 0 (G_x = 0.05: unstable)
    // the solver must turn the arm back until G_x ≤ 0.
    const Scene s = makeScene();
    const model::Device &d = *s.device;
    const int baseFrame = d.frameIndex("walker/base_link");
    const auto pose = std::make_shared<constraints::RelativeTransformation>("base pose", s.device, -1, baseFrame);
    auto contact = std::make_shared<constraints::Constraint>(
        pose, std::vector<bool>{false, false, true, true, true, false});
    Eigen::VectorXd rhs(7);
    rhs << 0, 0, 0.1, 0, 0, 0, 1;
    contact->setDefaultRightHandSide(rhs);
    const std::vector<ContactPoint> support = bottom(s, -0.2, 0.0);
    const auto criterion = std::make_shared<StaticEquilibrium>("stability", s.device, s.base, support);
    constraints::ConstraintSet set;
    set.add(contact, 0);
    set.add(std::make_shared<constraints::Constraint>(criterion), 1);
    ASSERT_EQ(set.levels(), 2u);
    auto space = std::make_shared<model::ConfigurationSpace>(d.configurationSpace());
    constraints::SolverSettings settings;
    settings.tolerance = 1e-9;
    settings.maxIterations = 100;
    constraints::NewtonRaphsonSolver solver(space, set, settings);
    ompl::RNG rng;
    rng.setLocalSeed(17);
    int solved = 0;
    for (int trial = 0; trial < 20; ++trial)
    {
        Eigen::VectorXd q = configuration(s, Eigen::Vector3d(rng.uniformReal(-1, 1), rng.uniformReal(-1, 1), 0.4),
                                          randomRotation(rng, 0.4), rng.uniformReal(-0.5, 0.5));
        const constraints::SolverStatus status = solver.solve(q);
        if (status != constraints::SolverStatus::Success)
            continue;
        ++solved;
        // By hand: the box flat at height 0.1, G above the half support (x ≤ 0 in the box frame).
        model::DeviceData data(d);
        d.forwardKinematics(q, data);
        const model::Transform &T = data.linkPoses[static_cast<std::size_t>(s.base)];
        EXPECT_NEAR(T.p.z(), 0.1, 1e-8);
        EXPECT_NEAR((T.R * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-8);
        const double theta = q[d.joints()[static_cast<std::size_t>(d.jointIndex("walker/hinge"))].iq];
        const double gx = 2.0 * 0.3 * std::cos(theta) / 12.0;
        EXPECT_LE(gx, 1e-8) << "theta " << theta;
        // And by the independent enumeration.
        const Eigen::Vector3d G = d.subtreeCenterOfMass(data, s.base, nullptr);
        EXPECT_LE(enumerationResidual(wrenchByHand(d, q, support, G)), 1e-8);
    }
    EXPECT_GE(solved, 15);
}

TEST(StabilityLipschitz, ComAboveCenterBoundHoldsTheOthersAreEstimates)
{
    // The proven constant of ComAboveCenter bounds the measured change of its Jacobian; the other
    // two carry estimates, marked as such (the projectors then check the Jacobians a posteriori).
    const Scene s = makeScene();
    const model::Device &d = *s.device;
    std::vector<ContactPoint> mixed = bottom(s);
    mixed.push_back({s.arm, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d::UnitZ()});
    const ComAboveCenter f("centre", s.device, s.base, mixed);
    ASSERT_TRUE(f.lipschitzIsBound());
    const double K = f.lipschitzConstant();
    ASSERT_GT(K, 0.0);
    ompl::RNG rng;
    rng.setLocalSeed(19);
    double worst = 0.0;
    Eigen::VectorXd q(d.nq()), q2(d.nq());
    for (int trial = 0; trial < 300; ++trial)
    {
        d.configurationSpace().sampleUniform(rng, q);
        Eigen::VectorXd v(d.nv());
        for (int k = 0; k < d.nv(); ++k)
            v[k] = rng.gaussian01();
        v *= 0.05 / v.norm();
        d.configurationSpace().integrate(q, v, q2);
        worst = std::max(worst, (f.jacobian(q2) - f.jacobian(q)).norm() / v.norm());
    }
    EXPECT_LE(worst, K);
    EXPECT_GT(worst, 0.0);
    std::printf("ComAboveCenter: measured %.3f <= bound %.3f\n", worst, K);
    const StaticEquilibrium qp("qp", s.device, s.base, bottom(s));
    const ComAboveLine line("line", s.device, s.base, bottom(s), mixed);
    EXPECT_FALSE(qp.lipschitzIsBound());
    EXPECT_FALSE(line.lipschitzIsBound());
    EXPECT_GT(qp.lipschitzConstant(), 0.0);
    EXPECT_GT(line.lipschitzConstant(), 0.0);
}

TEST(StabilityRegion, PathProjectionsStopWhereTheRobotWouldFall)
{
    // The walker flat on the floor (a manifold constraint) and stable on the half support x ≤ 0 (a
    // region: StaticEquilibrium::isRegion). Turning the arm from θ = 3 (G_x = 0.6 cos θ / 12 < 0)
    // to θ = 0.5 leaves the region at θ = π/2: the projected path keeps the IPs inside, ends
    // before π/2, and interpolation beyond fails; a path that stays inside succeeds.
    const Scene s = makeScene();
    const model::Device &d = *s.device;
    const auto pose = std::make_shared<constraints::RelativeTransformation>("base pose", s.device, -1,
                                                                            d.frameIndex("walker/base_link"));
    auto flat = std::make_shared<constraints::Constraint>(pose, std::vector<bool>{false, false, true, true, true, false});
    Eigen::VectorXd rhs(7);
    rhs << 0, 0, 0.1, 0, 0, 0, 1;
    flat->setDefaultRightHandSide(rhs);
    const auto criterion = std::make_shared<StaticEquilibrium>("stability", s.device, s.base, bottom(s, -0.2, 0.0));
    ASSERT_TRUE(criterion->isRegion());
    constraints::ConstraintSet manifold, regions;
    manifold.add(flat, 0);
    regions.add(std::make_shared<constraints::Constraint>(criterion), 0);
    auto space = std::make_shared<model::ConfigurationSpace>(d.configurationSpace());
    projection::ProjectorSettings settings;
    settings.maxPointsPerUnitLength = 1000;
    for (auto type : {projection::ProjectorType::Progressive, projection::ProjectorType::Global})
    {
        auto projector = projection::makeProjector(type, space, manifold, settings);
        projector->setRegions(regions);
        const int hinge = d.joints()[static_cast<std::size_t>(d.jointIndex("walker/hinge"))].iq;
        const Eigen::VectorXd q0 = configuration(s, Eigen::Vector3d(0.2, 0.1, 0.1), Eigen::Matrix3d::Identity(), 3.0);
        const Eigen::VectorXd q1 = configuration(s, Eigen::Vector3d(0.2, 0.1, 0.1), Eigen::Matrix3d::Identity(), 0.5);
        const Eigen::VectorXd q2 = configuration(s, Eigen::Vector3d(0.4, -0.1, 0.1), Eigen::Matrix3d::Identity(), 2.0);
        EXPECT_TRUE(projector->inRegions(q0));
        EXPECT_FALSE(projector->inRegions(q1));
        projection::PathProjection path;
        EXPECT_FALSE(projector->project(q0, q1, path)) << projection::projectorTypeName(type);
        ASSERT_GE(path.points.size(), 2u);
        EXPECT_FALSE(projector->inRegions(path.points.back()));  // the IP where the path leaves
        // The walk along the curve stops at the edge of the region: its valid prefix.
        model::PathWalker walker(d.configurationSpace());
        model::WalkSettings ws;
        ws.step = 0.01;
        const model::WalkResult r = walker.walk(
            path.points, projector->validatingCurve(path.points), [](const Eigen::Ref<const Eigen::VectorXd> &) { return true; },
            model::WalkOrder::Prefix, ws, [] { return false; });
        EXPECT_FALSE(r.valid());
        EXPECT_GE(r.lastValid[hinge], M_PI / 2 - 1e-3);
        EXPECT_LE(r.lastValid[hinge], M_PI / 2 + 0.02);  // within a walk step of the edge
        // Beyond the edge the validating curve fails; the plain curve (densifying a validated path)
        // only projects.
        Eigen::VectorXd out(d.nq());
        const model::PathWalker::Curve validating = projector->validatingCurve(path.points);
        const model::PathWalker::Curve plain = projector->curve(path.points);
        EXPECT_FALSE(validating(path.points.size() - 2, 1.0, out));
        EXPECT_TRUE(plain(path.points.size() - 2, 1.0, out));
        path.points.pop_back();
        path.points.push_back(r.lastValid);
        for (const auto &p : path.points)
        {
            EXPECT_GE(p[hinge], M_PI / 2 - 1e-3);  // by hand: G_x ≤ 0 iff cos θ ≤ 0
            model::DeviceData data(d);
            d.forwardKinematics(p, data);
            EXPECT_LE(enumerationResidual(wrenchByHand(d, p, bottom(s, -0.2, 0.0),
                                                       d.subtreeCenterOfMass(data, s.base, nullptr))),
                      1e-4);
        }
        // Inside the region all the way: success.
        EXPECT_TRUE(projector->project(q0, q2, path)) << projection::projectorTypeName(type);
    }
}
