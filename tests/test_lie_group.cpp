/* Tests of model/LieGroup.h: so(3) exponential and logarithm, the left Jacobian and
 * its inverse, quaternion integration / difference, and Transform. Values are checked
 * against independent computations (Eigen::AngleAxisd, finite differences, matrices
 * written out by hand). */
#include "ompl_manip/model/LieGroup.h"

#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <vector>

using namespace ompl_manip::model;

namespace
{
    constexpr double pi = boost::math::constants::pi<double>();

    /* Uniformly distributed unit vector. */
    Eigen::Vector3d randomAxis(ompl::RNG &rng)
    {
        Eigen::Vector3d u;
        do
            u = Eigen::Vector3d(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
        while (u.norm() < 1e-6);
        return u.normalized();
    }

    Eigen::Quaterniond randomQuaternion(ompl::RNG &rng)
    {
        double v[4];
        rng.quaternion(v);
        return Eigen::Quaterniond(v[3], v[0], v[1], v[2]);
    }

    /* Rotation matrix of angle-axis ω computed by Eigen, independent of so3Exp. */
    Eigen::Matrix3d referenceExp(const Eigen::Vector3d &omega)
    {
        const double t = omega.norm();
        if (t == 0.0)
            return Eigen::Matrix3d::Identity();
        return Eigen::AngleAxisd(t, omega / t).toRotationMatrix();
    }

    double maxAbs(const Eigen::MatrixXd &M)
    {
        return M.cwiseAbs().maxCoeff();
    }

    void expectRotation(const Eigen::Matrix3d &R, double tol = 1e-12)
    {
        EXPECT_LE(maxAbs(R * R.transpose() - Eigen::Matrix3d::Identity()), tol);
        EXPECT_NEAR(R.determinant(), 1.0, tol);
    }
}  // namespace

TEST(LieGroup, SkewIsCrossProduct)
{
    ompl::RNG rng(1);
    for (int i = 0; i < 20; ++i)
    {
        const Eigen::Vector3d v(rng.uniformReal(-2, 2), rng.uniformReal(-2, 2), rng.uniformReal(-2, 2));
        const Eigen::Vector3d x(rng.uniformReal(-2, 2), rng.uniformReal(-2, 2), rng.uniformReal(-2, 2));
        EXPECT_LE((skew(v) * x - v.cross(x)).norm(), 1e-15);
        EXPECT_LE(maxAbs(skew(v) + skew(v).transpose()), 0.0);
    }
}

TEST(LieGroup, ExpMatchesAngleAxis)
{
    ompl::RNG rng(2);
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::Vector3d omega = rng.uniformReal(0.0, 3.0 * pi) * randomAxis(rng);  // beyond π too
        const Eigen::Matrix3d R = so3Exp(omega);
        expectRotation(R);
        EXPECT_LE(maxAbs(R - referenceExp(omega)), 1e-14) << "omega = " << omega.transpose();
        // R rotates about ω: R ω = ω.
        EXPECT_LE((R * omega - omega).norm(), 1e-13);
    }
    EXPECT_LE(maxAbs(so3Exp(Eigen::Vector3d::Zero()) - Eigen::Matrix3d::Identity()), 0.0);
    // A quarter turn about z, written out.
    Eigen::Matrix3d Rz;
    Rz << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    EXPECT_LE(maxAbs(so3Exp(Eigen::Vector3d(0, 0, pi / 2)) - Rz), 1e-15);
}

TEST(LieGroup, ExpLogRoundTripRandom)
{
    ompl::RNG rng(3);
    for (int i = 0; i < 1000; ++i)
    {
        // ω with ‖ω‖ < π: log(exp(ω)) = ω.
        const Eigen::Vector3d omega = rng.uniformReal(0.0, pi - 1e-3) * randomAxis(rng);
        const Eigen::Vector3d back = so3Log(so3Exp(omega));
        EXPECT_LE((back - omega).norm(), 1e-13) << "omega = " << omega.transpose();

        // A random rotation R: exp(log(R)) = R and ‖log R‖ ≤ π.
        const Eigen::Matrix3d R = randomQuaternion(rng).toRotationMatrix();
        const Eigen::Vector3d w = so3Log(R);
        EXPECT_LE(w.norm(), pi + 1e-15);
        EXPECT_LE(maxAbs(so3Exp(w) - R), 1e-13);
        // Angle from the trace, an independent formula.
        EXPECT_NEAR(w.norm(), std::acos(std::min(1.0, std::max(-1.0, 0.5 * (R.trace() - 1.0)))), 1e-7);
    }
}

TEST(LieGroup, ExpLogNearIdentity)
{
    ompl::RNG rng(4);
    for (double t : {1e-8, 3e-9, 1e-10, 1e-12, 1e-15, 1e-300})
        for (int i = 0; i < 20; ++i)
        {
            const Eigen::Vector3d omega = t * randomAxis(rng);
            const Eigen::Matrix3d R = so3Exp(omega);
            expectRotation(R, 1e-15);
            // To first order exp(ω) = I + [ω]×.
            EXPECT_LE(maxAbs(R - Eigen::Matrix3d::Identity() - skew(omega)), 1e-15);
            const Eigen::Vector3d back = so3Log(R);
            EXPECT_LE((back - omega).norm(), 1e-10 * t) << "|omega| = " << t;
        }
    EXPECT_EQ(so3Log(Eigen::Matrix3d::Identity()), Eigen::Vector3d::Zero());
}

TEST(LieGroup, ExpLogNearPi)
{
    ompl::RNG rng(5);
    const std::vector<Eigen::Vector3d> axes = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                               Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 1, 1).normalized(),
                                               Eigen::Vector3d(-1, 2, 0.5).normalized()};
    std::vector<Eigen::Vector3d> allAxes = axes;
    for (int i = 0; i < 50; ++i)
        allAxes.push_back(randomAxis(rng));
    for (const auto &u : allAxes)
    {
        for (double eps : {1e-3, 1e-6, 1e-9})
        {
            // ‖ω‖ = π - ε: still the unique logarithm, and the sign of the axis matters.
            const Eigen::Vector3d omega = (pi - eps) * u;
            const Eigen::Matrix3d R = referenceExp(omega);
            const Eigen::Vector3d back = so3Log(R);
            EXPECT_LE((back - omega).norm(), 1e-12)
                << "eps = " << eps << " axis = " << u.transpose() << " log = " << back.transpose();
            EXPECT_LE(maxAbs(so3Exp(back) - R), 1e-14);
            EXPECT_LE((so3Log(so3Exp(omega)) - omega).norm(), 1e-12) << "eps = " << eps;
        }
        // Exactly π: both ±π u are logarithms.
        const Eigen::Vector3d omega = pi * u;
        const Eigen::Matrix3d R = so3Exp(omega);
        const Eigen::Vector3d back = so3Log(R);
        EXPECT_NEAR(back.norm(), pi, 1e-12);
        EXPECT_LE(std::min((back - omega).norm(), (back + omega).norm()), 1e-12) << "axis = " << u.transpose();
        EXPECT_LE(maxAbs(so3Exp(back) - R), 1e-14);
    }
    // Half turns written out: diag(1, -1, -1) is a rotation of π about x.
    const Eigen::Vector3d wx = so3Log(Eigen::Vector3d(1, -1, -1).asDiagonal());
    EXPECT_NEAR(std::abs(wx.x()), pi, 1e-15);
    EXPECT_NEAR(wx.y(), 0.0, 1e-15);
    EXPECT_NEAR(wx.z(), 0.0, 1e-15);
}

TEST(LieGroup, LeftJacobianMatchesFiniteDifferences)
{
    ompl::RNG rng(6);
    std::vector<Eigen::Vector3d> omegas;
    for (int i = 0; i < 100; ++i)
        omegas.push_back(rng.uniformReal(0.0, 3.0) * randomAxis(rng));
    for (double t : {1e-2, 1e-4, 1e-6, 0.0})
        omegas.push_back(t * randomAxis(rng));
    const double h = 1e-5;
    for (const auto &omega : omegas)
    {
        const Eigen::Matrix3d J = so3LeftJacobian(omega);
        const Eigen::Matrix3d R = so3Exp(omega);
        Eigen::Matrix3d Jfd;
        for (int k = 0; k < 3; ++k)
        {
            const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(k);
            // exp(ω + hδ) exp(ω)ᵀ = exp(h J δ): measure with log, central difference.
            Jfd.col(k) = (so3Log(referenceExp(omega + d) * R.transpose()) -
                          so3Log(referenceExp(omega - d) * R.transpose())) /
                         (2.0 * h);
        }
        EXPECT_LE((J - Jfd).norm(), 1e-8 * std::max(1.0, J.norm())) << "omega = " << omega.transpose();
    }
    // Closed form at a quarter turn about z: J = I + (1/θ²)(1-cosθ)W + (θ - sinθ)/θ³ W².
    const double th = pi / 2;
    Eigen::Matrix3d Jz;
    Jz << std::sin(th) / th, -(1 - std::cos(th)) / th, 0, (1 - std::cos(th)) / th, std::sin(th) / th, 0, 0, 0, 1;
    EXPECT_LE(maxAbs(so3LeftJacobian(Eigen::Vector3d(0, 0, th)) - Jz), 1e-15);
}

TEST(LieGroup, LeftJacobianInverseIsTheInverse)
{
    ompl::RNG rng(7);
    std::vector<Eigen::Vector3d> omegas;
    for (int i = 0; i < 200; ++i)
        omegas.push_back(rng.uniformReal(0.0, pi) * randomAxis(rng));
    // Small angles, where the closed forms cancel catastrophically if evaluated naively.
    for (double t : {3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 2e-5, 1.2e-5, 1e-5, 9e-6, 1e-6, 1e-8, 0.0})
        for (int i = 0; i < 5; ++i)
            omegas.push_back(t * randomAxis(rng));
    // A geometric sweep over the range where 1 - cos t loses digits (a few fixed values can be lucky).
    for (double t = 1e-6; t < 1e-2; t *= 1.03)
        omegas.push_back(t * randomAxis(rng));
    omegas.push_back(Eigen::Vector3d(pi, 0, 0));
    for (const auto &omega : omegas)
    {
        const Eigen::Matrix3d J = so3LeftJacobian(omega);
        const Eigen::Matrix3d Jinv = so3LeftJacobianInverse(omega);
        EXPECT_LE(maxAbs(Jinv * J - Eigen::Matrix3d::Identity()), 1e-13) << "|omega| = " << omega.norm();
        EXPECT_LE(maxAbs(J * Jinv - Eigen::Matrix3d::Identity()), 1e-13) << "|omega| = " << omega.norm();
        EXPECT_LE(maxAbs(Jinv - J.inverse()), 1e-13) << "|omega| = " << omega.norm();
    }
}

TEST(LieGroup, JacobiansMatchSmallAngleSeries)
{
    // Taylor series, independent of the closed forms (truncation error below 1e-17 for t ≤ 3e-3):
    // exp = I + (1 - t²/6 + t⁴/120) W + (1/2 - t²/24 + t⁴/720) W²,
    // J_l = I + (1/2 - t²/24 + t⁴/720) W + (1/6 - t²/120 + t⁴/5040) W²,
    // J_l⁻¹ = I - W/2 + (1/12 + t²/720 + t⁴/30240) W².
    ompl::RNG rng(11);
    for (double t = 1e-7; t < 3e-3; t *= 1.05)
    {
        const Eigen::Vector3d omega = t * randomAxis(rng);
        const Eigen::Matrix3d W = skew(omega), W2 = W * W, I = Eigen::Matrix3d::Identity();
        const double t2 = t * t, t4 = t2 * t2;
        const Eigen::Matrix3d E = I + (1.0 - t2 / 6.0 + t4 / 120.0) * W + (0.5 - t2 / 24.0 + t4 / 720.0) * W2;
        const Eigen::Matrix3d J =
            I + (0.5 - t2 / 24.0 + t4 / 720.0) * W + (1.0 / 6.0 - t2 / 120.0 + t4 / 5040.0) * W2;
        const Eigen::Matrix3d Jinv = I - 0.5 * W + (1.0 / 12.0 + t2 / 720.0 + t4 / 30240.0) * W2;
        EXPECT_LE(maxAbs(so3Exp(omega) - E), 1e-15) << "t = " << t;
        EXPECT_LE(maxAbs(so3LeftJacobian(omega) - J), 1e-15) << "t = " << t;
        EXPECT_LE(maxAbs(so3LeftJacobianInverse(omega) - Jinv), 1e-15) << "t = " << t;
    }
}

TEST(LieGroup, LeftJacobianInverseMatchesFiniteDifferencesOfLog)
{
    // log(exp(hδ) exp(ω)) = ω + h J⁻¹ δ.
    ompl::RNG rng(8);
    const double h = 1e-6;
    for (int i = 0; i < 100; ++i)
    {
        const Eigen::Vector3d omega = rng.uniformReal(0.0, 2.8) * randomAxis(rng);
        const Eigen::Matrix3d R = so3Exp(omega);
        Eigen::Matrix3d Jfd;
        for (int k = 0; k < 3; ++k)
        {
            const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(k);
            Jfd.col(k) = (so3Log(referenceExp(d) * R) - so3Log(referenceExp(-d) * R)) / (2.0 * h);
        }
        const Eigen::Matrix3d Jinv = so3LeftJacobianInverse(omega);
        EXPECT_LE((Jinv - Jfd).norm(), 1e-6 * std::max(1.0, Jinv.norm())) << "omega = " << omega.transpose();
    }
}

TEST(LieGroup, QuaternionIntegrateMatchesExp)
{
    ompl::RNG rng(9);
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::Quaterniond q = randomQuaternion(rng);
        const Eigen::Vector3d omega = rng.uniformReal(0.0, 3.0 * pi) * randomAxis(rng);
        const Eigen::Quaterniond r = quaternionIntegrate(q, omega);
        EXPECT_NEAR(r.norm(), 1.0, 1e-15);
        // Spatial convention: R(r) = exp([ω]×) R(q).
        EXPECT_LE(maxAbs(r.toRotationMatrix() - referenceExp(omega) * q.toRotationMatrix()), 1e-13);
    }
    // Tiny and zero increments.
    const Eigen::Quaterniond q = randomQuaternion(rng);
    EXPECT_LE((quaternionIntegrate(q, Eigen::Vector3d::Zero()).coeffs() - q.coeffs()).norm(), 1e-16);
    const Eigen::Vector3d tiny(1e-14, -2e-14, 3e-14);
    EXPECT_LE(maxAbs(quaternionIntegrate(q, tiny).toRotationMatrix() - (Eigen::Matrix3d::Identity() + skew(tiny)) *
                                                                            q.toRotationMatrix()),
              1e-15);
    // A quarter turn about x applied to the identity: (sin(π/4), 0, 0, cos(π/4)).
    const Eigen::Quaterniond e = quaternionIntegrate(Eigen::Quaterniond::Identity(), Eigen::Vector3d(pi / 2, 0, 0));
    EXPECT_NEAR(std::abs(e.w()), std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(e.x() * (e.w() > 0 ? 1 : -1), std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(e.y(), 0.0, 1e-15);
    EXPECT_NEAR(e.z(), 0.0, 1e-15);
}

TEST(LieGroup, QuaternionDifferenceIntegrateConsistency)
{
    ompl::RNG rng(10);
    for (int i = 0; i < 500; ++i)
    {
        const Eigen::Quaterniond q0 = randomQuaternion(rng);
        // (q0 ⊕ ω) ⊖ q0 = ω for ‖ω‖ < π, including near 0 and near π.
        const double angle = i < 20 ? 1e-9 * (i + 1) : (i < 40 ? pi - 1e-6 * (i - 19) : rng.uniformReal(0, pi));
        const Eigen::Vector3d omega = angle * randomAxis(rng);
        const Eigen::Quaterniond q1 = quaternionIntegrate(q0, omega);
        EXPECT_LE((quaternionDifference(q0, q1) - omega).norm(), 1e-12) << "angle = " << angle;

        // q0 ⊕ (q1 ⊖ q0) = q1 for random q1, and the double cover: -q1 is the same rotation.
        const Eigen::Quaterniond q2 = randomQuaternion(rng);
        const Eigen::Vector3d d = quaternionDifference(q0, q2);
        EXPECT_LE(d.norm(), pi + 1e-12);
        const Eigen::Quaterniond back = quaternionIntegrate(q0, d);
        EXPECT_NEAR(std::abs(back.coeffs().dot(q2.coeffs())), 1.0, 1e-12);
        Eigen::Quaterniond minus = q2;
        minus.coeffs() = -q2.coeffs();
        EXPECT_LE((quaternionDifference(q0, minus) - d).norm(), 1e-14);
        Eigen::Quaterniond minus0 = q0;
        minus0.coeffs() = -q0.coeffs();
        EXPECT_LE((quaternionDifference(minus0, q2) - d).norm(), 1e-14);
        // Same as the matrix logarithm of R2 R0ᵀ (away from π, where the axis sign is ambiguous).
        // Antisymmetry, also away from π only (there ±π u are both right).
        if (d.norm() < pi - 1e-6)
        {
            EXPECT_LE((so3Log(q2.toRotationMatrix() * q0.toRotationMatrix().transpose()) - d).norm(), 1e-11);
            EXPECT_LE((quaternionDifference(q2, q0) + d).norm(), 1e-12);
        }
    }
    // A quaternion minus itself, and minus its negation, is exactly zero.
    const Eigen::Quaterniond q = randomQuaternion(rng);
    Eigen::Quaterniond mq = q;
    mq.coeffs() = -q.coeffs();
    EXPECT_LE(quaternionDifference(q, q).norm(), 1e-15);
    EXPECT_LE(quaternionDifference(q, mq).norm(), 1e-15);
}

TEST(LieGroup, TransformFromXyzRpyHandWritten)
{
    const Eigen::Vector3d xyz(0.1, -0.2, 0.3);
    auto check = [&](const Eigen::Vector3d &rpy, const Eigen::Matrix3d &expected) {
        const Transform T = Transform::fromXyzRpy(xyz, rpy);
        EXPECT_LE(maxAbs(T.R - expected), 1e-15) << "rpy = " << rpy.transpose() << "\n" << T.R;
        EXPECT_EQ(T.p, xyz);
    };
    Eigen::Matrix3d M;
    M << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // roll = π/2: y → z, z → -y
    check(Eigen::Vector3d(pi / 2, 0, 0), M);
    M << 0, 0, 1, 0, 1, 0, -1, 0, 0;  // pitch = π/2: z → x, x → -z
    check(Eigen::Vector3d(0, pi / 2, 0), M);
    M << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // yaw = π/2: x → y
    check(Eigen::Vector3d(0, 0, pi / 2), M);
    // roll then pitch (fixed axes): Ry(π/2) Rx(π/2). The other order would give [[0,0,1],[1,0,0],[0,1,0]].
    M << 0, 1, 0, 0, 0, -1, -1, 0, 0;
    check(Eigen::Vector3d(pi / 2, pi / 2, 0), M);
    // yaw = π: diag(-1, -1, 1).
    M << -1, 0, 0, 0, -1, 0, 0, 0, 1;
    check(Eigen::Vector3d(0, 0, pi), M);
    // A general angle, from the closed form of Rz(y) Ry(p) Rx(r).
    const double r = 0.3, p = -0.7, y = 1.9;
    const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p), cy = std::cos(y),
                 sy = std::sin(y);
    M << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
        -sp, cp * sr, cp * cr;
    check(Eigen::Vector3d(r, p, y), M);
}

TEST(LieGroup, TransformAlgebra)
{
    const Transform A = Transform::fromXyzRpy(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, 0.2, 0.3));
    const Transform B = Transform::fromXyzRpy(Eigen::Vector3d(-0.5, 0.4, 0.0), Eigen::Vector3d(-1.0, 0.5, 2.0));
    const Eigen::Vector3d x(0.3, -0.1, 0.7);
    EXPECT_LE(((A * B).act(x) - A.act(B.act(x))).norm(), 1e-14);
    Transform C;
    A.composeInto(B, C);
    EXPECT_TRUE(C.isApprox(A * B, 1e-15));
    EXPECT_TRUE((A * A.inverse()).isApprox(Transform::Identity(), 1e-14));
    EXPECT_TRUE((A.inverse() * A).isApprox(Transform::Identity(), 1e-14));
    EXPECT_LE((A.inverse().act(A.act(x)) - x).norm(), 1e-14);
    EXPECT_TRUE(Transform::fromIsometry(A.toIsometry()).isApprox(A, 0.0));
    EXPECT_LE(((A.toIsometry() * x) - A.act(x)).norm(), 1e-15);
    EXPECT_FALSE(A.isApprox(B, 1e-3));
}
