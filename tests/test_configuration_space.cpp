/* Tests of model/ConfigurationSpace.h on a space holding every component type:
 * Lie-group identities of integrate / difference / interpolate, the metric,
 * bounds handling, Jacobians against central finite differences and sampling. */
#include "ompl_manip/model/ConfigurationSpace.h"
#include "ompl_manip/model/LieGroup.h"

#include <ompl/util/RandomNumbers.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <functional>
#include <limits>

using namespace ompl_manip::model;
using testing::HasSubstr;

namespace
{
    constexpr double pi = boost::math::constants::pi<double>();
    constexpr int kPairs = 100;

    using Vec = Eigen::VectorXd;

    /* RealVector "r1" (1), RealVector "r3" (3), SO2 "so2", Planar "planar", SO3 "so3", SE3 "se3". */
    ConfigurationSpace makeSpace()
    {
        ConfigurationSpace s;
        s.addRealVector("r1", Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 2.0));
        s.addRealVector("r3", Eigen::Vector3d(-1.0, -2.0, 0.5), Eigen::Vector3d(1.0, 2.0, 3.0));
        s.addSO2("so2");
        s.addPlanar("planar", Eigen::Vector2d(-2.0, -1.0), Eigen::Vector2d(3.0, 1.0));
        s.addSO3("so3");
        s.addSE3("se3", Eigen::Vector3d(-1.0, -1.5, -0.5), Eigen::Vector3d(1.0, 0.5, 2.5));
        return s;
    }

    /* Indices of the rotation parts inside q, written out from the layout table of the header. */
    constexpr int kSO2 = 4, kPlanarRot = 8, kSO3 = 10, kSE3Trans = 14, kSE3Rot = 17;
    constexpr int kNq = 21, kNv = 17;

    Eigen::Quaterniond quat(const Vec &q, int i)
    {
        return Eigen::Quaterniond(q[i + 3], q[i], q[i + 1], q[i + 2]);
    }

    /* Whether a and b are the same point of the group (quaternions up to sign), by an
       independent comparison: translations and (cos, sin) coordinate-wise, rotations by matrix. */
    ::testing::AssertionResult sameConfiguration(const Vec &a, const Vec &b, double tol)
    {
        double err = 0.0;
        for (int i : {0, 1, 2, 3, kSO2, kSO2 + 1, 6, 7, kPlanarRot, kPlanarRot + 1, kSE3Trans, kSE3Trans + 1,
                      kSE3Trans + 2})
            err = std::max(err, std::abs(a[i] - b[i]));
        for (int i : {kSO3, kSE3Rot})
        {
            err = std::max(err, (quat(a, i).toRotationMatrix() - quat(b, i).toRotationMatrix()).cwiseAbs().maxCoeff());
            err = std::max(err, std::abs(std::abs(a.segment<4>(i).dot(b.segment<4>(i))) - 1.0));
        }
        if (err <= tol)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "configurations differ by " << err << "\n  " << a.transpose()
                                             << "\n  " << b.transpose();
    }

    /* A velocity whose rotational parts stay away from the cut locus (‖ω‖, |θ| ≤ maxAngle). */
    Vec randomVelocity(ompl::RNG &rng, double maxAngle, double translation = 1.0)
    {
        Vec v(kNv);
        for (int i = 0; i < kNv; ++i)
            v[i] = rng.uniformReal(-translation, translation);
        auto angle = [&]() { return rng.uniformReal(-maxAngle, maxAngle); };
        v[4] = angle();
        v[7] = angle();
        for (int i : {8, 14})
        {
            Eigen::Vector3d w(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
            v.segment<3>(i) = angle() * w.normalized();
        }
        return v;
    }

    Vec sample(const ConfigurationSpace &s, ompl::RNG &rng)
    {
        Vec q(s.nq());
        s.sampleUniform(rng, q);
        return q;
    }

    /* Angle of the rotation R (independent of the code under test). */
    double rotationAngle(const Eigen::Matrix3d &R)
    {
        return Eigen::AngleAxisd(R).angle();
    }

    double relativeError(const Eigen::MatrixXd &J, const Eigen::MatrixXd &Jfd)
    {
        return (J - Jfd).norm() / std::max(1.0, J.norm());
    }

    /* Central finite differences of f: R^nv → R^nv about 0 (f(hδ) measured in some tangent space). */
    Eigen::MatrixXd centralDifferences(const std::function<Vec(const Vec &)> &f, int n, double h)
    {
        Eigen::MatrixXd J(n, n);
        for (int k = 0; k < n; ++k)
        {
            Vec d = Vec::Zero(n);
            d[k] = h;
            J.col(k) = (f(d) - f(-d)) / (2.0 * h);
        }
        return J;
    }
}  // namespace

TEST(ConfigurationSpace, Layout)
{
    const ConfigurationSpace s = makeSpace();
    EXPECT_EQ(s.nq(), kNq);
    EXPECT_EQ(s.nv(), kNv);
    ASSERT_EQ(s.components().size(), 6u);
    const int iq[] = {0, 1, 4, 6, 10, 14}, iv[] = {0, 1, 4, 5, 8, 11}, nq[] = {1, 3, 2, 4, 4, 7},
              nv[] = {1, 3, 1, 3, 3, 6};
    for (int i = 0; i < 6; ++i)
    {
        EXPECT_EQ(s.component(i).iq, iq[i]) << i;
        EXPECT_EQ(s.component(i).iv, iv[i]) << i;
        EXPECT_EQ(s.component(i).nq, nq[i]) << i;
        EXPECT_EQ(s.component(i).nv, nv[i]) << i;
    }
    EXPECT_EQ(s.componentIndex("planar"), 3u);
    EXPECT_THROW(s.componentIndex("nope"), std::invalid_argument);
    EXPECT_FALSE(s.isVectorSpace());
    const Vec n = s.neutral();
    // Zero translation clamped into bounds (r3 z ∈ [0.5, 3]), identity rotations.
    Vec expected = Vec::Zero(kNq);
    expected[3] = 0.5;
    expected[kSO2] = 1.0;
    expected[kPlanarRot] = 1.0;
    expected[kSO3 + 3] = 1.0;
    expected[kSE3Rot + 3] = 1.0;
    EXPECT_EQ(n, expected);
    EXPECT_TRUE(s.satisfiesBounds(n));
    EXPECT_STREQ(componentTypeName(ComponentType::Planar), "Planar");
}

TEST(ConfigurationSpace, InvalidConstruction)
{
    ConfigurationSpace s;
    s.addSO2("a");
    EXPECT_THROW(s.addSO3("a"), std::invalid_argument);
    try
    {
        s.addRealVector("b", Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, 0.0));
        FAIL() << "lower > upper accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("'b'"));
    }
    EXPECT_THROW(s.addSE3("c", Eigen::Vector3d::Zero(), Eigen::Vector3d(1, std::nan(""), 1)), std::invalid_argument);
    EXPECT_THROW(s.addRealVector("d", Eigen::VectorXd(2), Eigen::VectorXd(3)), std::invalid_argument);
    // A failed add leaves the space as it was.
    EXPECT_EQ(s.nq(), 2);
    EXPECT_EQ(s.nv(), 1);
    EXPECT_EQ(s.components().size(), 1u);
}

TEST(ConfigurationSpace, IntegrateDifferenceRoundTrip)
{
    const ConfigurationSpace s = makeSpace();
    ompl::RNG rng(11);
    Vec v(kNv), q(kNq), v2(kNv);
    for (int i = 0; i < kPairs; ++i)
    {
        const Vec q0 = sample(s, rng), q1 = sample(s, rng);
        // q0 ⊕ (q1 ⊖ q0) = q1
        s.difference(q0, q1, v);
        s.integrate(q0, v, q);
        EXPECT_TRUE(sameConfiguration(q, q1, 1e-12));
        // The difference is the smallest one: |θ| ≤ π, ‖ω‖ ≤ π.
        EXPECT_LE(std::abs(v[4]), pi);
        EXPECT_LE(std::abs(v[7]), pi);
        EXPECT_LE(v.segment<3>(8).norm(), pi + 1e-12);
        EXPECT_LE(v.segment<3>(14).norm(), pi + 1e-12);
        // Translations: plain subtraction.
        EXPECT_DOUBLE_EQ(v[0], q1[0] - q0[0]);
        EXPECT_DOUBLE_EQ(v[12], q1[kSE3Trans + 1] - q0[kSE3Trans + 1]);

        // (q0 ⊕ w) ⊖ q0 = w for w within the injectivity radius.
        const Vec w = randomVelocity(rng, 3.0);
        s.integrate(q0, w, q);
        s.difference(q0, q, v2);
        EXPECT_LE((v2 - w).cwiseAbs().maxCoeff(), 1e-12);
        // integrate may alias: q ← q ⊕ -w gives back q0.
        s.integrate(q, -w, q);
        EXPECT_TRUE(sameConfiguration(q, q0, 1e-12));
    }
}

TEST(ConfigurationSpace, IntegrateMatchesGroupActions)
{
    // Each rotational component against an independent formula.
    const ConfigurationSpace s = makeSpace();
    ompl::RNG rng(12);
    Vec q(kNq);
    for (int i = 0; i < 20; ++i)
    {
        const Vec q0 = sample(s, rng);
        const Vec w = randomVelocity(rng, 5.0);
        s.integrate(q0, w, q);
        const double a0 = std::atan2(q0[kSO2 + 1], q0[kSO2]);
        EXPECT_NEAR(q[kSO2], std::cos(a0 + w[4]), 1e-14);
        EXPECT_NEAR(q[kSO2 + 1], std::sin(a0 + w[4]), 1e-14);
        const double b0 = std::atan2(q0[kPlanarRot + 1], q0[kPlanarRot]);
        EXPECT_NEAR(q[kPlanarRot], std::cos(b0 + w[7]), 1e-14);
        EXPECT_NEAR(q[kPlanarRot + 1], std::sin(b0 + w[7]), 1e-14);
        EXPECT_NEAR(q[6], q0[6] + w[5], 1e-15);
        EXPECT_NEAR(q[7], q0[7] + w[6], 1e-15);
        // Spatial angular velocity: R = exp([ω]×) R0.
        const Eigen::Vector3d w3 = w.segment<3>(8), w6 = w.segment<3>(14);
        const Eigen::Matrix3d R3 = Eigen::AngleAxisd(w3.norm(), w3.normalized()).toRotationMatrix();
        const Eigen::Matrix3d R6 = Eigen::AngleAxisd(w6.norm(), w6.normalized()).toRotationMatrix();
        EXPECT_LE((quat(q, kSO3).toRotationMatrix() - R3 * quat(q0, kSO3).toRotationMatrix()).norm(), 1e-13);
        EXPECT_LE((quat(q, kSE3Rot).toRotationMatrix() - R6 * quat(q0, kSE3Rot).toRotationMatrix()).norm(), 1e-13);
        // SE3 translation is integrated independently of the rotation.
        EXPECT_LE((q.segment<3>(kSE3Trans) - q0.segment<3>(kSE3Trans) - w.segment<3>(11)).norm(), 1e-15);
        EXPECT_NEAR(q.segment<2>(kSO2).norm(), 1.0, 1e-15);
        EXPECT_NEAR(q.segment<2>(kPlanarRot).norm(), 1.0, 1e-15);
        EXPECT_NEAR(q.segment<4>(kSO3).norm(), 1.0, 1e-15);
        EXPECT_NEAR(q.segment<4>(kSE3Rot).norm(), 1.0, 1e-15);
    }
}

TEST(ConfigurationSpace, QuaternionDoubleCover)
{
    const ConfigurationSpace s = makeSpace();
    ompl::RNG rng(13);
    Vec v(kNv);
    for (int i = 0; i < kPairs; ++i)
    {
        const Vec q = sample(s, rng);
        Vec qm = q;
        qm.segment<4>(kSO3) *= -1.0;
        s.difference(q, qm, v);
        EXPECT_LE(v.cwiseAbs().maxCoeff(), 1e-15);
        EXPECT_LE(s.distance(q, qm), 1e-15);
        qm.segment<4>(kSE3Rot) *= -1.0;
        s.difference(qm, q, v);
        EXPECT_LE(v.cwiseAbs().maxCoeff(), 1e-15);
        // And against another configuration the sign does not matter either.
        const Vec q1 = sample(s, rng);
        Vec va(kNv), vb(kNv);
        s.difference(q1, q, va);
        s.difference(q1, qm, vb);
        EXPECT_LE((va - vb).cwiseAbs().maxCoeff(), 1e-14);
        EXPECT_NEAR(s.distance(q1, q), s.distance(q1, qm), 1e-14);
    }
}

TEST(ConfigurationSpace, InterpolateEndsAndMidpoint)
{
    const ConfigurationSpace s = makeSpace();
    ompl::RNG rng(14);
    Vec q(kNq);
    for (int i = 0; i < kPairs; ++i)
    {
        const Vec q0 = sample(s, rng), q1 = sample(s, rng);
        s.interpolate(q0, q1, 0.0, q);
        EXPECT_TRUE(sameConfiguration(q, q0, 1e-14));
        s.interpolate(q0, q1, 1.0, q);
        EXPECT_TRUE(sameConfiguration(q, q1, 1e-12));
        s.interpolate(q0, q1, 0.5, q);
        const double d = s.distance(q0, q1), d0 = s.distance(q0, q), d1 = s.distance(q, q1);
        EXPECT_NEAR(d0, 0.5 * d, 1e-12);
        EXPECT_NEAR(d1, 0.5 * d, 1e-12);
        // Midpoint of the SO(2) part, independently: θ0 + wrap(θ1 - θ0) / 2.
        const double t0 = std::atan2(q0[kSO2 + 1], q0[kSO2]), t1 = std::atan2(q1[kSO2 + 1], q1[kSO2]);
        const double dt = std::remainder(t1 - t0, 2.0 * pi);
        EXPECT_NEAR(q[kSO2], std::cos(t0 + 0.5 * dt), 1e-13);
        EXPECT_NEAR(q[kSO2 + 1], std::sin(t0 + 0.5 * dt), 1e-13);
        // Midpoint of the SO(3) part: the rotation of half the angle of R1 R0ᵀ, same axis.
        const Eigen::Matrix3d R0 = quat(q0, kSO3).toRotationMatrix(), R1 = quat(q1, kSO3).toRotationMatrix();
        const Eigen::AngleAxisd aa(R1 * R0.transpose());
        const Eigen::Matrix3d Rm = Eigen::AngleAxisd(0.5 * aa.angle(), aa.axis()).toRotationMatrix() * R0;
        EXPECT_LE((quat(q, kSO3).toRotationMatrix() - Rm).norm(), 1e-10);
        // Any t: distance(q0, q(t)) = t distance(q0, q1).
        const double t = rng.uniform01();
        s.interpolate(q0, q1, t, q);
        EXPECT_NEAR(s.distance(q0, q), t * d, 1e-12);
        EXPECT_NEAR(s.distance(q, q1), (1.0 - t) * d, 1e-12);
        // Aliasing: out may be q0 or q1.
        Vec a = q0, b = q1;
        s.interpolate(a, b, t, a);
        EXPECT_TRUE(sameConfiguration(a, q, 1e-15));
        a = q0;
        s.interpolate(a, b, t, b);
        EXPECT_TRUE(sameConfiguration(b, q, 1e-15));
    }
}

TEST(ConfigurationSpace, DistanceIsAMetric)
{
    const ConfigurationSpace s = makeSpace();
    ompl::RNG rng(15);
    for (int i = 0; i < kPairs; ++i)
    {
        const Vec a = sample(s, rng), b = sample(s, rng), c = sample(s, rng);
        const double dab = s.distance(a, b);
        EXPECT_NEAR(dab, s.distance(b, a), 1e-13);
        EXPECT_LE(s.distance(a, a), 1e-15);
        EXPECT_GT(dab, 0.0);
        EXPECT_LE(dab, s.distance(a, c) + s.distance(c, b) + 1e-12);
        EXPECT_LE(dab, s.maximumExtent());

        // Against an independent computation: √(Σ translation² + Σ angle²).
        double sum = 0.0;
        for (int k : {0, 1, 2, 3, 6, 7, kSE3Trans, kSE3Trans + 1, kSE3Trans + 2})
            sum += (a[k] - b[k]) * (a[k] - b[k]);
        for (int k : {kSO2, kPlanarRot})
        {
            const double d = std::remainder(std::atan2(b[k + 1], b[k]) - std::atan2(a[k + 1], a[k]), 2.0 * pi);
            sum += d * d;
        }
        for (int k : {kSO3, kSE3Rot})
        {
            const double th =
                rotationAngle(quat(b, k).toRotationMatrix() * quat(a, k).toRotationMatrix().transpose());
            sum += th * th;
        }
        EXPECT_NEAR(dab, std::sqrt(sum), 1e-7);

        // The norm of the difference is the distance.
        Vec v(kNv);
        s.difference(a, b, v);
        EXPECT_NEAR(s.norm(v), dab, 1e-13);
    }
}

TEST(ConfigurationSpace, DistanceWeights)
{
    ConfigurationSpace s = makeSpace();
    ompl::RNG rng(16);
    Vec w(kNv);
    for (int i = 0; i < kNv; ++i)
        w[i] = 0.5 + i;
    const Vec a = sample(s, rng), b = sample(s, rng);
    Vec v(kNv);
    s.difference(a, b, v);
    s.setDistanceWeights(w);
    EXPECT_EQ(s.distanceWeights(), w);
    EXPECT_NEAR(s.distance(a, b), std::sqrt((w.array() * v.array().square()).sum()), 1e-13);
    EXPECT_NEAR(s.norm(v), s.distance(a, b), 1e-13);
    EXPECT_THROW(s.setDistanceWeights(Vec::Ones(kNv - 1)), std::invalid_argument);
    w[3] = -1.0;
    EXPECT_THROW(s.setDistanceWeights(w), std::invalid_argument);
}

TEST(ConfigurationSpace, NormalizeIsIdempotent)
{
    const ConfigurationSpace s = makeSpace();
    ompl::RNG rng(17);
    for (int i = 0; i < kPairs; ++i)
    {
        const Vec q0 = sample(s, rng);
        Vec q = q0;
        q.segment<2>(kSO2) *= 1.7;
        q.segment<2>(kPlanarRot) *= 0.2;
        q.segment<4>(kSO3) *= 3.0;
        q.segment<4>(kSE3Rot) *= 0.01;
        EXPECT_FALSE(s.satisfiesBounds(q));
        s.normalize(q);
        EXPECT_TRUE(sameConfiguration(q, q0, 1e-14));  // same rotations, same translations
        EXPECT_TRUE(s.satisfiesBounds(q, 1e-12));
        Vec q2 = q;
        s.normalize(q2);
        EXPECT_LE((q2 - q).cwiseAbs().maxCoeff(), 1e-15);  // up to rounding
    }
    // Degenerate rotations fall back to the identity.
    Vec q = s.neutral();
    q.segment<4>(kSO3).setZero();
    q[kSO2] = std::nan("");
    s.normalize(q);
    EXPECT_TRUE(sameConfiguration(q, s.neutral(), 0.0));
}

TEST(ConfigurationSpace, EnforceBounds)
{
    const ConfigurationSpace s = makeSpace();
    ompl::RNG rng(18);
    for (int i = 0; i < kPairs; ++i)
    {
        const Vec inside = sample(s, rng);
        Vec q = inside;
        // Push a few translations out, rescale the rotations.
        q[0] = 5.0;                   // r1 ∈ [-1, 2]
        q[3] = -7.0;                  // r3 z ∈ [0.5, 3]
        q[6] = -2.5;                  // planar x ∈ [-2, 3]
        q[kSE3Trans + 1] = 0.75;      // se3 y ∈ [-1.5, 0.5]
        q.segment<4>(kSO3) *= 2.0;
        ASSERT_FALSE(s.satisfiesBounds(q));
        s.enforceBounds(q);
        EXPECT_TRUE(s.satisfiesBounds(q)) << s.boundsViolation(q);
        // Clamped to the nearest bound; coordinates already inside are unchanged.
        EXPECT_EQ(q[0], 2.0);
        EXPECT_EQ(q[3], 0.5);
        EXPECT_EQ(q[6], -2.0);
        EXPECT_EQ(q[kSE3Trans + 1], 0.5);
        for (int k : {1, 2, 7, kSE3Trans, kSE3Trans + 2})
            EXPECT_EQ(q[k], inside[k]) << k;
        EXPECT_LE(std::abs(std::abs(q.segment<4>(kSO3).dot(inside.segment<4>(kSO3))) - 1.0), 1e-15);
        // Idempotent on a valid configuration.
        Vec q2 = q;
        s.enforceBounds(q2);
        EXPECT_LE((q2 - q).cwiseAbs().maxCoeff(), 1e-15);  // up to rounding
    }
    // NaN translations go to the middle of their range.
    Vec q = s.neutral();
    q[1] = std::nan("");
    s.enforceBounds(q);
    EXPECT_EQ(q[1], 0.0);
    EXPECT_TRUE(s.satisfiesBounds(q));
}

TEST(ConfigurationSpace, BoundsViolationMessages)
{
    const ConfigurationSpace s = makeSpace();
    ompl::RNG rng(19);
    const Vec good = sample(s, rng);
    EXPECT_TRUE(s.satisfiesBounds(good));
    EXPECT_EQ(s.boundsViolation(good), "");

    Vec q = good;
    q[kSE3Trans + 2] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(s.satisfiesBounds(q));
    EXPECT_THAT(s.boundsViolation(q), HasSubstr("coordinate 16"));
    EXPECT_THAT(s.boundsViolation(q), HasSubstr("nan"));

    q = good;
    q[kSO3 + 1] = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(s.satisfiesBounds(q));
    EXPECT_THAT(s.boundsViolation(q), HasSubstr("coordinate 11"));

    q = good;
    q.segment<4>(kSO3) *= 1.001;  // wrong norm
    EXPECT_FALSE(s.satisfiesBounds(q));
    EXPECT_THAT(s.boundsViolation(q), HasSubstr("'so3'"));
    EXPECT_THAT(s.boundsViolation(q), HasSubstr("norm"));

    q = good;
    q.segment<2>(kSO2) *= 0.99;
    EXPECT_THAT(s.boundsViolation(q), HasSubstr("'so2'"));

    q = good;
    q[2] = 2.01;  // r3 y ∈ [-2, 2]
    EXPECT_FALSE(s.satisfiesBounds(q));
    EXPECT_THAT(s.boundsViolation(q), HasSubstr("'r3'"));
    EXPECT_THAT(s.boundsViolation(q), HasSubstr("outside"));
    EXPECT_THAT(s.boundsViolation(q), HasSubstr("2.01"));
    // The tolerance is honoured.
    EXPECT_TRUE(s.satisfiesBounds(q, 0.02));

    q = good;
    q[kSE3Trans] = -1.0 - 1e-6;
    EXPECT_THAT(s.boundsViolation(q), HasSubstr("'se3'"));
    q[kSE3Trans] = -1.0 - 1e-12;  // within the default tolerance
    EXPECT_TRUE(s.satisfiesBounds(q));

    EXPECT_THAT(s.boundsViolation(Vec::Zero(5)), HasSubstr("5 coordinates"));
    EXPECT_FALSE(s.satisfiesBounds(Vec::Zero(5)));
}

TEST(ConfigurationSpace, SO2AcrossTheSeam)
{
    ConfigurationSpace s;
    s.addSO2("a");
    s.addPlanar("p", Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
    Vec q0(6), q1(6), v(4), m(6);
    q0 << std::cos(3.1), std::sin(3.1), 0, 0, std::cos(3.1), std::sin(3.1);
    q1 << std::cos(-3.1), std::sin(-3.1), 0, 0, std::cos(-3.1), std::sin(-3.1);
    s.difference(q0, q1, v);
    EXPECT_NEAR(v[0], 2.0 * pi - 6.2, 1e-14);  // ≈ +0.0832, not -6.2
    EXPECT_NEAR(v[0], 0.083185307179586, 1e-12);
    EXPECT_NEAR(v[3], 2.0 * pi - 6.2, 1e-14);
    s.difference(q1, q0, v);
    EXPECT_NEAR(v[0], -(2.0 * pi - 6.2), 1e-14);
    EXPECT_NEAR(s.distance(q0, q1), std::sqrt(2.0) * (2.0 * pi - 6.2), 1e-13);
    // The midpoint is θ = π, through the seam.
    s.interpolate(q0, q1, 0.5, m);
    EXPECT_NEAR(m[0], -1.0, 1e-14);
    EXPECT_NEAR(m[1], 0.0, 1e-14);
    EXPECT_NEAR(m[4], -1.0, 1e-14);
    // Exactly opposite angles: |difference| = π.
    q1 << 1, 0, 0, 0, 1, 0;
    q0 << -1, 0, 0, 0, -1, 0;
    s.difference(q0, q1, v);
    EXPECT_NEAR(std::abs(v[0]), pi, 1e-15);
}

TEST(ConfigurationSpace, JacobiansMatchFiniteDifferences)
{
    const ConfigurationSpace s = makeSpace();
    ompl::RNG rng(20);
    const double h = 1e-6;
    Eigen::MatrixXd J(kNv, kNv);
    for (int i = 0; i < kPairs; ++i)
    {
        const Vec q = sample(s, rng);
        // Rotations of the velocities: mostly generic, some tiny (small-angle branches), some near π.
        const double maxAngle = i < 10 ? 1e-5 : (i < 20 ? 1e-3 : 2.8);
        const Vec v = randomVelocity(rng, maxAngle);
        Vec qv(kNq);
        s.integrate(q, v, qv);

        // d(q ⊕ v)/dv, measured in the tangent space at q ⊕ v.
        s.dIntegrateDv(q, v, J);
        Eigen::MatrixXd Jfd = centralDifferences(
            [&](const Vec &d) {
                Vec a(kNq), r(kNv);
                s.integrate(q, v + d, a);
                s.difference(qv, a, r);
                return r;
            },
            kNv, h);
        EXPECT_LE(relativeError(J, Jfd), 1e-6) << "dIntegrateDv, case " << i << "\n" << J - Jfd;

        // d(q ⊕ v)/dq with q perturbed as q ⊕ δ.
        s.dIntegrateDq(q, v, J);
        Jfd = centralDifferences(
            [&](const Vec &d) {
                Vec a(kNq), b(kNq), r(kNv);
                s.integrate(q, d, a);
                s.integrate(a, v, b);
                s.difference(qv, b, r);
                return r;
            },
            kNv, h);
        EXPECT_LE(relativeError(J, Jfd), 1e-6) << "dIntegrateDq, case " << i << "\n" << J - Jfd;

        // d(q1 ⊖ q0)/dq0 and d(q1 ⊖ q0)/dq1 with q0 = q, q1 = q ⊕ v.
        const Vec &q0 = q, &q1 = qv;
        s.dDifferenceDq0(q0, q1, J);
        Jfd = centralDifferences(
            [&](const Vec &d) {
                Vec a(kNq), r(kNv);
                s.integrate(q0, d, a);
                s.difference(a, q1, r);
                return r;
            },
            kNv, h);
        EXPECT_LE(relativeError(J, Jfd), 1e-6) << "dDifferenceDq0, case " << i << "\n" << J - Jfd;

        s.dDifferenceDq1(q0, q1, J);
        Jfd = centralDifferences(
            [&](const Vec &d) {
                Vec a(kNq), r(kNv);
                s.integrate(q1, d, a);
                s.difference(q0, a, r);
                return r;
            },
            kNv, h);
        EXPECT_LE(relativeError(J, Jfd), 1e-6) << "dDifferenceDq1, case " << i << "\n" << J - Jfd;
    }
}

TEST(ConfigurationSpace, SampleUniformWithinBounds)
{
    const ConfigurationSpace s = makeSpace();
    ompl::RNG rng(21);
    Vec lo = Vec::Constant(kNq, std::numeric_limits<double>::infinity()), hi = -lo;
    for (int i = 0; i < 2000; ++i)
    {
        const Vec q = sample(s, rng);
        ASSERT_TRUE(s.satisfiesBounds(q, 0.0)) << s.boundsViolation(q, 0.0);
        EXPECT_NEAR(q.segment<2>(kSO2).norm(), 1.0, 1e-15);
        EXPECT_NEAR(q.segment<2>(kPlanarRot).norm(), 1.0, 1e-15);
        EXPECT_NEAR(q.segment<4>(kSO3).norm(), 1.0, 1e-14);
        EXPECT_NEAR(q.segment<4>(kSE3Rot).norm(), 1.0, 1e-14);
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    }
    // Every translation spans its whole interval (a sampler on [0, 1] or on half the range fails).
    const double lower[] = {-1.0, -1.0, -2.0, 0.5, -2.0, -1.0, -1.0, -1.5, -0.5};
    const double upper[] = {2.0, 1.0, 2.0, 3.0, 3.0, 1.0, 1.0, 0.5, 2.5};
    const int index[] = {0, 1, 2, 3, 6, 7, kSE3Trans, kSE3Trans + 1, kSE3Trans + 2};
    for (int k = 0; k < 9; ++k)
    {
        const double width = upper[k] - lower[k];
        EXPECT_GE(lo[index[k]], lower[k]);
        EXPECT_LE(hi[index[k]], upper[k]);
        EXPECT_LT(lo[index[k]], lower[k] + 0.01 * width) << "coordinate " << index[k];
        EXPECT_GT(hi[index[k]], upper[k] - 0.01 * width) << "coordinate " << index[k];
    }
    // SO(2) angles cover the whole circle.
    EXPECT_LT(lo[kSO2], -0.999);
    EXPECT_LT(lo[kSO2 + 1], -0.999);
    EXPECT_GT(hi[kSO2], 0.999);
}

TEST(ConfigurationSpace, SampledQuaternionsAreUniform)
{
    // For a Haar-uniform rotation the unit quaternion is uniform on S³, so every coordinate has
    // the density (2/π)√(1 - w²) on [-1, 1]: E|w| = 4/(3π) ≈ 0.4244 and E[w²] = 1/4.
    // (Equivalently the rotation angle θ has density (1 - cos θ)/π and |w| = cos(θ/2).)
    ConfigurationSpace s;
    s.addSO3("r");
    ompl::RNG rng(22);
    const int n = 10000;
    Eigen::Vector4d meanAbs = Eigen::Vector4d::Zero(), meanSq = Eigen::Vector4d::Zero();
    double meanAngle = 0.0;
    Vec q(4);
    for (int i = 0; i < n; ++i)
    {
        s.sampleUniform(rng, q);
        meanAbs += q.cwiseAbs();
        meanSq += q.cwiseAbs2();
        meanAngle += 2.0 * std::acos(std::min(1.0, std::abs(q[3])));
    }
    meanAbs /= n;
    meanSq /= n;
    meanAngle /= n;
    const double expectedAbs = 4.0 / (3.0 * pi);
    for (int k = 0; k < 4; ++k)
    {
        EXPECT_NEAR(meanAbs[k], expectedAbs, 0.01) << "coordinate " << k;
        EXPECT_NEAR(meanSq[k], 0.25, 0.01) << "coordinate " << k;
    }
    // E[θ] = ∫ θ (1 - cos θ)/π dθ over [0, π] = π/2 + 2/π.
    EXPECT_NEAR(meanAngle, 0.5 * pi + 2.0 / pi, 0.02);
}

TEST(ConfigurationSpace, SampleUniformNear)
{
    const ConfigurationSpace s = makeSpace();
    ompl::RNG rng(23);
    Vec q(kNq), v(kNv);
    for (int i = 0; i < kPairs; ++i)
    {
        const Vec near = sample(s, rng);
        const double r = 0.1;
        s.sampleUniformNear(rng, near, r, q);
        EXPECT_TRUE(s.satisfiesBounds(q, 1e-12)) << s.boundsViolation(q, 1e-12);
        s.difference(near, q, v);
        EXPECT_LE(v.cwiseAbs().maxCoeff(), r + 1e-12);
    }
}

TEST(ConfigurationSpace, BlockedDirections)
{
    // The layout of makeSpace(): velocity indices r1 0, r3 1..3, so2 4, planar 5..7 (x, y, θ),
    // so3 8..10, se3 11..13 (translation), 14..16; plus a revolute joint with less than a turn
    // (velocity 17) and one whose range holds a whole turn (velocity 18), both angular.
    ConfigurationSpace s = makeSpace();
    s.addRealVector("short", Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0), true);
    s.addRealVector("long", Eigen::VectorXd::Constant(1, -4.0), Eigen::VectorXd::Constant(1, 4.0), true);
    ASSERT_EQ(s.nv(), kNv + 2);
    std::vector<int> blocked{42};  // cleared first
    Vec q = s.neutral();
    // Inside every bound nothing is blocked, whatever the velocity.
    Vec v = Vec::Ones(s.nv());
    s.blockedDirections(q, v, blocked);
    EXPECT_TRUE(blocked.empty());
    // On bounds: r1 at its upper bound, r3 y at its lower, planar x at its upper, se3 z at its lower,
    // "short" at its lower and "long" at its upper bound.
    q[0] = 2.0;
    q[2] = -2.0;
    q[6] = 3.0;
    q[kSE3Trans + 2] = -0.5;
    q[kNq] = -1.0;
    q[kNq + 1] = 4.0;
    v = Vec::Zero(s.nv());
    v[0] = 0.3;    // out of r1's upper bound: blocked
    v[2] = -1e-6;  // out of r3 y's lower bound: blocked
    v[1] = 5.0;    // r3 x inside: free
    v[5] = 1.0;    // planar x out of its upper bound: blocked
    v[7] = 1.0;    // planar θ: unbounded
    v[4] = -1.0;   // SO(2): unbounded
    v[13] = -2.0;  // se3 z out of its lower bound: blocked
    v[17] = -0.1;  // "short" below its lower bound: blocked
    v[18] = 0.1;   // "long" past its upper bound: a whole turn fits, not blocked
    s.blockedDirections(q, v, blocked);
    EXPECT_EQ(blocked, (std::vector<int>{0, 2, 5, 13, 17}));
    // Pointing inwards from the same bounds: nothing blocked.
    s.blockedDirections(q, -v, blocked);
    EXPECT_TRUE(blocked.empty());
    // Within the tolerance of a bound counts as on it; further inside does not.
    q[0] = 2.0 - 1e-10;
    v = Vec::Zero(s.nv());
    v[0] = 1.0;
    s.blockedDirections(q, v, blocked);
    EXPECT_EQ(blocked, std::vector<int>{0});
    q[0] = 2.0 - 1e-6;
    s.blockedDirections(q, v, blocked);
    EXPECT_TRUE(blocked.empty());
    s.blockedDirections(q, v, blocked, 1e-5);
    EXPECT_EQ(blocked, std::vector<int>{0});
}
