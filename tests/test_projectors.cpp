/* Tests of projection/PathProjector.h on the quadratic problems of thesis Sec. 2.2.4.2 and two
 * constraints with two branches. Every expected value is computed here by hand from the
 * geometry (f, its Jacobian, σ), not by the code under test:
 *  (a) Circle x² + y² = 1 on [-1, 1]², K = 2√2: Progressive, Global and Recursive Hermite
 *      project (1, 0) → (cos θ, sin θ), θ ∈ [π/2, π); the IPs satisfy f within ε, start at q0,
 *      end at the target, move monotonically along the short arc, and carry their certificate
 *      (Progressive K‖Δ‖ < σ(p_i), Global K‖Δ‖ < σ(p_i) + σ(p_{i+1}), σ(p) = 2‖p‖); Progressive's
 *      IPs are those of Alg. 2.1 worked out in closed form; a target off the circle ends the
 *      path at its projection;
 *  (b) the path of a successful Progressive projection, evaluated at 1001 parameters along its
 *      IP chain through PathProjector::interpolate, satisfies f and has no gap above a bound
 *      derived from the geometry of the circle;
 *  (c) Parabola y² = 1 on [-2, 2]², K = 2: (0, 1) → (τ, −1) joins two disjoint branches; every
 *      continuous projector refuses and returns a prefix on y = 1 (Progressive after its N_max
 *      budget, RHP at its first stretched middle); Pointwise "succeeds" with a jump of 2 in y
 *      unless one of its samples lands exactly on the singular line y = 0;
 *  (d) refusals partway return the longest validated prefix (x·y = 0, the parabola, the
 *      hyperbola x² − y² = 0.04); Progressive and RHP refuse to cross between the hyperbola's
 *      branches, and so does Global with the one-ball condition (Alg. 2.2's overlap accepted jumps);
 *  (e) names of the projector types, a start off the constraints.
 * Deterministic: no randomness, no timing. */
#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/projection/PathProjector.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

using namespace ompl_manip;
using projection::PathProjection;
using projection::ProjectorType;

namespace
{
    using Vec = Eigen::VectorXd;
    using Mat = Eigen::MatrixXd;

    constexpr double kEps = 1e-4;  // SolverSettings().tolerance: the ε of every check below
    const double kCircleK = 2.0 * std::sqrt(2.0);

    const ProjectorType kAll[] = {ProjectorType::Pointwise, ProjectorType::Progressive, ProjectorType::Global,
                                  ProjectorType::RecursiveHermite};
    const ProjectorType kContinuous[] = {ProjectorType::Progressive, ProjectorType::Global,
                                         ProjectorType::RecursiveHermite};

    std::shared_ptr<model::ConfigurationSpace> box(double lo, double hi)
    {
        auto s = std::make_shared<model::ConfigurationSpace>();
        s->addRealVector("xy", Eigen::Vector2d::Constant(lo), Eigen::Vector2d::Constant(hi));
        return s;
    }

    constraints::ConstraintSet single(const std::string &name, constraints::VectorFunction::Value value,
                                      constraints::VectorFunction::Jacobian jacobian, double K)
    {
        constraints::ConstraintSet set;
        set.add(std::make_shared<constraints::Constraint>(
            std::make_shared<constraints::VectorFunction>(name, 2, 1, std::move(value), std::move(jacobian), K)));
        return set;
    }

    double circleF(const Vec &q)
    {
        return q.squaredNorm() - 1.0;
    }
    /* J = (2x, 2y): its only singular value is 2‖q‖. */
    double circleSigma(const Vec &q)
    {
        return 2.0 * q.norm();
    }
    constraints::ConstraintSet circleSet()
    {
        return single(
            "circle", [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x.squaredNorm() - 1.0; },
            [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) { J = 2.0 * x.transpose(); }, kCircleK);
    }

    constraints::ConstraintSet parabolaSet()
    {
        return single(
            "parabola", [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x[1] * x[1] - 1.0; },
            [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) {
                J(0, 0) = 0.0;
                J(0, 1) = 2.0 * x[1];
            },
            2.0);
    }

    /* x·y = 0: the two axes, crossing at the singular point (0, 0); J = (y, x), σ = ‖q‖, K = 1. */
    constraints::ConstraintSet axesSet()
    {
        return single(
            "axes", [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x[0] * x[1]; },
            [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) {
                J(0, 0) = x[1];
                J(0, 1) = x[0];
            },
            1.0);
    }

    /* x² − y² = c: two disjoint branches x = ±√(y² + c); J = (2x, −2y), σ = 2‖q‖, K = 2. */
    constexpr double kHyperbolaC = 0.04;
    constraints::ConstraintSet hyperbolaSet()
    {
        return single(
            "hyperbola",
            [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x[0] * x[0] - x[1] * x[1] - kHyperbolaC; },
            [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) {
                J(0, 0) = 2.0 * x[0];
                J(0, 1) = -2.0 * x[1];
            },
            2.0);
    }

    Vec xy(double x, double y)
    {
        return Eigen::Vector2d(x, y);
    }

    projection::PathProjectorPtr make(ProjectorType type, const std::shared_ptr<model::ConfigurationSpace> &space,
                                      const constraints::ConstraintSet &set)
    {
        return projection::makeProjector(type, space, set);
    }

    /* The circle targets of the benchmark (θ = π/2 + kπ/40, k = 0..19) and one close to the
       singular case θ = π, where the chord passes 5 mm from the origin. */
    std::vector<double> circleAngles()
    {
        std::vector<double> a;
        for (int k = 0; k < 20; ++k)
            a.push_back(M_PI / 2.0 + k * M_PI / 40.0);
        a.push_back(M_PI - 0.01);
        return a;
    }

    /* Distance from the origin to the segment [a, b]. */
    double distanceToOrigin(const Vec &a, const Vec &b)
    {
        const Vec d = b - a;
        const double t = std::clamp(-a.dot(d) / d.squaredNorm(), 0.0, 1.0);
        return (a + t * d).norm();
    }
}  // namespace

// ---------------------------------------------------------------------------------------- names
TEST(ProjectorNames, RoundTripAndAliases)
{
    auto space = box(-1.0, 1.0);
    for (ProjectorType t : kAll)
    {
        EXPECT_EQ(projection::projectorTypeFromName(projection::projectorTypeName(t)), t);
        const auto p = make(t, space, circleSet());
        EXPECT_EQ(p->type(), t);
        EXPECT_STREQ(p->name(), projection::projectorTypeName(t));
        EXPECT_EQ(p->isContinuous(), t != ProjectorType::Pointwise);
    }
    EXPECT_STREQ(projection::projectorTypeName(ProjectorType::Pointwise), "pointwise");
    EXPECT_STREQ(projection::projectorTypeName(ProjectorType::Progressive), "progressive");
    EXPECT_STREQ(projection::projectorTypeName(ProjectorType::Global), "global");
    EXPECT_STREQ(projection::projectorTypeName(ProjectorType::RecursiveHermite), "hermite");
    EXPECT_EQ(projection::projectorTypeFromName("rhp"), ProjectorType::RecursiveHermite);
    EXPECT_EQ(projection::projectorTypeFromName("recursive-hermite"), ProjectorType::RecursiveHermite);
}

TEST(ProjectorNames, UnknownNameThrowsAndNamesIt)
{
    for (const std::string bad : {"bogus-projector", "", "Progressive"})
    {
        try
        {
            projection::projectorTypeFromName(bad);
            ADD_FAILURE() << "'" << bad << "' was accepted";
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_THAT(e.what(), testing::HasSubstr("'" + bad + "'"));
        }
    }
}

TEST(Projectors, StartOffTheConstraintGivesFailureWithNoPoint)
{
    auto space = box(-1.0, 1.0);
    for (ProjectorType t : kAll)
    {
        auto p = make(t, space, circleSet());
        PathProjection result;
        result.success = true;  // a stale result must be cleared
        result.points.assign(3, xy(1.0, 0.0));
        EXPECT_FALSE(p->project(xy(0.5, 0.5), xy(0.0, 1.0), result)) << p->name();
        EXPECT_FALSE(result.success) << p->name();
        EXPECT_TRUE(result.points.empty()) << p->name();
        // ε is the boundary: ‖q0‖² = 1.00004 is on the circle within ε, 1.0002 is not.
        EXPECT_TRUE(p->project(std::sqrt(1.00004) * xy(std::cos(0.3), std::sin(0.3)), xy(0.0, 1.0), result))
            << p->name();
        EXPECT_FALSE(p->project(std::sqrt(1.0002) * xy(std::cos(0.3), std::sin(0.3)), xy(0.0, 1.0), result))
            << p->name();
        EXPECT_TRUE(result.points.empty()) << p->name();
    }
}

// ---------------------------------------------------------------------------------------- circle
TEST(ProjectorCircle, ContinuousProjectorsSucceedWithTheirCertificate)
{
    auto space = box(-1.0, 1.0);
    for (ProjectorType t : kContinuous)
    {
        auto p = make(t, space, circleSet());
        ASSERT_DOUBLE_EQ(p->lipschitzConstant(), kCircleK);
        for (double theta : circleAngles())
        {
            SCOPED_TRACE(std::string(p->name()) + " theta = " + std::to_string(theta));
            const Vec q0 = xy(1.0, 0.0), qe = xy(std::cos(theta), std::sin(theta));
            PathProjection r;
            ASSERT_TRUE(p->project(q0, qe, r));
            ASSERT_TRUE(r.success);
            ASSERT_GE(r.points.size(), 2u);
            EXPECT_EQ(r.points.front(), q0);  // q0 itself, not a copy that moved
            EXPECT_EQ(r.points.back(), qe);   // qe is on the circle: kept as it is
            double previousAngle = -1e-12;
            for (std::size_t i = 0; i < r.points.size(); ++i)
            {
                const Vec &q = r.points[i];
                EXPECT_LE(std::abs(circleF(q)), kEps) << "IP " << i;
                EXPECT_TRUE(space->satisfiesBounds(q)) << "IP " << i;
                // Along the short arc from 0 to θ, never back: a jump would break monotonicity.
                const double angle = std::atan2(q[1], q[0]);
                EXPECT_GE(angle, previousAngle - 1e-12) << "IP " << i;
                EXPECT_LE(angle, theta + 1e-12) << "IP " << i;
                previousAngle = angle;
                EXPECT_NEAR(p->sigma(q), circleSigma(q), 1e-12);
            }
            for (std::size_t i = 0; i + 1 < r.points.size(); ++i)
            {
                const Vec &a = r.points[i], &b = r.points[i + 1];
                const double d = (b - a).norm();
                if (t == ProjectorType::Progressive)
                    EXPECT_LT(kCircleK * d, circleSigma(a)) << "IPs " << i << ", " << i + 1;
                else if (t == ProjectorType::Global)
                    EXPECT_LT(kCircleK * d, circleSigma(a) + circleSigma(b)) << "IPs " << i << ", " << i + 1;
                else  // RHP stops subdividing below its step β
                    EXPECT_LE(d, p->settings().hermiteStep) << "IPs " << i << ", " << i + 1;
            }
        }
    }
}

/* Alg. 2.1 on the circle in closed form, where the projection is radial (q ↦ q/‖q‖) and σ = 2 on
   the circle: from the current IP c, try λ = σ/K = 1/√2, then λ/2, λ/4, … along the straight
   segment c → qe until the projected point is within σ/K of c; stop when K‖qe − c‖ < σ. The
   projector's IPs must be these, up to the solver's tolerance. `margin` is the smallest distance
   of any of these decisions to its threshold (in units of K·distance − σ); the comparison is only
   meaningful if it is well above the ε-sized differences. */
namespace
{
    std::vector<Vec> referenceProgressiveOnCircle(double theta, double &margin)
    {
        const Vec qe = xy(std::cos(theta), std::sin(theta));
        std::vector<Vec> points{xy(1.0, 0.0)};
        margin = std::numeric_limits<double>::infinity();
        for (int depth = 0; depth < 100; ++depth)
        {
            const Vec c = points.back();
            const double d = (qe - c).norm(), sigma = 2.0;
            margin = std::min(margin, std::abs(kCircleK * d - sigma));
            if (kCircleK * d < sigma)
            {
                points.push_back(qe);
                return points;
            }
            for (double lambda = sigma / kCircleK; lambda >= 0.001; lambda *= 0.5)
            {
                const Vec x = c + std::min(1.0, lambda / d) * (qe - c), q = x.normalized();
                margin = std::min(margin, std::abs(kCircleK * (q - c).norm() - sigma));
                if (kCircleK * (q - c).norm() < sigma)
                {
                    points.push_back(q);
                    break;
                }
            }
        }
        return {};
    }
}  // namespace

TEST(ProjectorCircle, ProgressiveFollowsAlgorithm2_1)
{
    auto space = box(-1.0, 1.0);
    auto p = make(ProjectorType::Progressive, space, circleSet());
    for (double theta : circleAngles())
    {
        SCOPED_TRACE("theta = " + std::to_string(theta));
        double margin = 0.0;
        const std::vector<Vec> expected = referenceProgressiveOnCircle(theta, margin);
        ASSERT_FALSE(expected.empty());
        ASSERT_GT(margin, 1e-3);
        PathProjection r;
        ASSERT_TRUE(p->project(xy(1.0, 0.0), xy(std::cos(theta), std::sin(theta)), r));
        ASSERT_EQ(r.points.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i)
            EXPECT_LT((r.points[i] - expected[i]).norm(), 2.0 * kEps) << "IP " << i;
    }
}

/* A target off the constraint is projected first: the path ends at the projection of qe, here
   the radial one, (cos θ, sin θ) within ε (the solver's Newton step on ‖q‖² − 1 is radial). */
TEST(ProjectorCircle, TargetOffTheCircleEndsAtItsProjection)
{
    auto space = box(-1.0, 1.0);
    for (ProjectorType t : kAll)
    {
        auto p = make(t, space, circleSet());
        for (double theta : {M_PI / 2.0, 0.8 * M_PI})
        {
            const Vec u = xy(std::cos(theta), std::sin(theta));
            PathProjection r;
            ASSERT_TRUE(p->project(xy(1.0, 0.0), 0.8 * u, r)) << p->name() << " theta = " << theta;
            const Vec &end = r.points.back();
            EXPECT_LE(std::abs(circleF(end)), kEps) << p->name();
            EXPECT_NEAR((end - u).norm(), 0.0, kEps) << p->name() << " theta = " << theta;
        }
    }
}

/* The path of a successful Progressive projection, evaluated at 1001 evenly spaced parameters
   along its IP chain (parameter = chord length along the chain; the point at chord length s in
   [S_i, S_{i+1}] is interpolate(p_i, p_{i+1}, (s − S_i)/‖p_{i+1} − p_i‖)).

   Bound on the gap between consecutive evaluations, h = L/1000 apart along the chain (L its
   length). For f = ‖q‖² − 1 the solver's least-norm Newton step −J⁺f = −q f/(2‖q‖²) is radial,
   and neither the line search nor the bound handling changes its direction, so the projection
   of a point p ≠ 0 is ρ p/‖p‖ with |ρ − 1| ≤ ε/2 (|ρ² − 1| ≤ ε). The map p ↦ p/‖p‖ has
   derivative norm 1/‖p‖, so along chord i, whose points are at least r_i from the origin, it
   moves at most h/r_i; across an IP the two pieces add up to h. Hence
       gap ≤ h / min_i r_i + ε     (+ 1e-12 for rounding).
   Progressive's certificate ‖Δ‖ < σ/K = 1/√2 keeps every chord at r_i > √(1 − 1/8) ≈ 0.935,
   which the test checks too: the bound is then below 1.07 h + ε, whereas a jump to the wrong
   side of the circle would be of the order of 1. */
TEST(ProjectorCircle, ProgressivePathIsContinuous)
{
    auto space = box(-1.0, 1.0);
    auto p = make(ProjectorType::Progressive, space, circleSet());
    for (double theta : {M_PI / 2.0, 0.75 * M_PI, 0.95 * M_PI, M_PI - 0.01})
    {
        SCOPED_TRACE("theta = " + std::to_string(theta));
        PathProjection r;
        ASSERT_TRUE(p->project(xy(1.0, 0.0), xy(std::cos(theta), std::sin(theta)), r));
        const auto &P = r.points;
        std::vector<double> S{0.0};
        double rMin = 1.0;
        for (std::size_t i = 0; i + 1 < P.size(); ++i)
        {
            S.push_back(S.back() + (P[i + 1] - P[i]).norm());
            rMin = std::min(rMin, distanceToOrigin(P[i], P[i + 1]));
        }
        ASSERT_GT(rMin, std::sqrt(1.0 - 1.0 / 8.0) - 1e-3);  // what the certificate guarantees (ε slack)
        const double L = S.back();
        const int n = 1000;
        const double h = L / n, bound = h / rMin + kEps + 1e-12;
        Vec q(2), previous = P.front();
        double largest = 0.0, angle = 0.0;
        std::size_t i = 0;
        for (int j = 0; j <= n; ++j)
        {
            const double s = std::min(L, j * h);
            while (i + 2 < P.size() && s > S[i + 1])
                ++i;
            const double t = std::clamp((s - S[i]) / (S[i + 1] - S[i]), 0.0, 1.0);
            ASSERT_TRUE(p->interpolate(P[i], P[i + 1], t, q)) << "s = " << s;
            EXPECT_LE(std::abs(circleF(q)), kEps) << "s = " << s;
            const double gap = (q - previous).norm();
            EXPECT_LE(gap, bound) << "s = " << s;
            largest = std::max(largest, gap);
            const double a = std::atan2(q[1], q[0]);
            EXPECT_GE(a, angle - 1e-9) << "s = " << s;  // never runs back along the circle
            angle = a;
            previous = q;
        }
        EXPECT_NEAR(angle, theta, 1e-9);  // the evaluation ends at the target
        EXPECT_GT(largest, 0.5 * h);      // the evaluation did move (the bound is not vacuous)
    }
}

// ---------------------------------------------------------------------------------------- parabola
/* y² − 1 = 0: the branches y = 1 and y = −1 are disjoint, so no continuous path joins (0, 1) to
   (τ, −1). Bounds [-2, 2]² rather than the thesis's [-1, 1] × [0, 2], which do not contain the
   targets (τ, −1). */
TEST(ProjectorParabola, ContinuousProjectorsRefuseEverySegmentAndStayOnTheStartBranch)
{
    auto space = box(-2.0, 2.0);
    for (ProjectorType t : kContinuous)
    {
        auto p = make(t, space, parabolaSet());
        for (int k = 0; k <= 20; ++k)
        {
            const double tau = 0.1 * k;
            SCOPED_TRACE(std::string(p->name()) + " tau = " + std::to_string(tau));
            PathProjection r;
            EXPECT_FALSE(p->project(xy(0.0, 1.0), xy(tau, -1.0), r));
            EXPECT_FALSE(r.success);
            ASSERT_FALSE(r.points.empty());
            EXPECT_EQ(r.points.front(), xy(0.0, 1.0));
            for (const Vec &q : r.points)
            {
                EXPECT_NEAR(q[1], 1.0, kEps);  // |y² − 1| ≤ ε on y > 0 means |y − 1| ≤ ε/2
                EXPECT_TRUE(space->satisfiesBounds(q));
            }
            if (t == ProjectorType::Progressive)
            {
                // σ = 2 everywhere on y = 1, so λ never falls below λ_min: Progressive walks along y = 1
                // toward x = τ; once there, the next IP projects back onto the current one, a step that
                // does not move, and the path is refused (it used to repeat that IP until its budget of
                // N_max IPs per unit length was spent). Never more than depth 0 .. ⌊N_max d⌋ + 1, and no
                // IP repeated.
                const double d = std::hypot(tau, 2.0);
                EXPECT_LE(r.points.size(),
                          static_cast<std::size_t>(std::floor(p->settings().maxPointsPerUnitLength * d)) + 2);
                for (std::size_t i = 1; i < r.points.size(); ++i)
                    EXPECT_GT((r.points[i] - r.points[i - 1]).norm(), 1e-9) << "IP " << i << " repeats IP " << i - 1;
            }
            else if (t == ProjectorType::Global && tau > 0.0)
            {
                EXPECT_GE(r.points.size(), 2u);  // the IPs inserted along y = 1 are kept
            }
        }
    }
}

/* RHP refuses a jump by the stretch of its first projected middle: from (0, 1 + 4e-5) (on y = 1
   within ε) to (τ, −1), the Hermite middle (τ/2, 2e-5) is just above the singular line; Newton
   sends it to m = (τ/2, 1), and ‖m − qe‖ = √(τ²/4 + 4) is more than 3/4 of ‖q0 − qe‖: refused
   after that single projection, with q0 as the prefix. */
TEST(ProjectorParabola, RecursiveHermiteDetectsTheStretchAtItsFirstMiddle)
{
    auto space = box(-2.0, 2.0);
    auto p = make(ProjectorType::RecursiveHermite, space, parabolaSet());
    const Vec q0 = xy(0.0, 1.00004);
    for (double tau : {0.0, 0.5, 1.0, 2.0})
    {
        PathProjection r;
        const std::size_t before = p->projections();
        EXPECT_FALSE(p->project(q0, xy(tau, -1.0), r)) << "tau = " << tau;
        EXPECT_EQ(p->projections() - before, 1u) << "tau = " << tau;
        ASSERT_EQ(r.points.size(), 1u) << "tau = " << tau;
        EXPECT_EQ(r.points.front(), q0);
    }
}

/* Pointwise projects samples q0 + (k/n)(qe − q0), k = 1..n, n = ⌈‖qe − q0‖ / pointwiseStep⌉
   (replicated here from the documented behaviour). The sample k = n/2 of an even n has y =
   1 + 0.5·(−2) = 0 exactly, where J = (0, 0): Newton has no direction and must fail, so
   Pointwise fails there, with the samples before it (all on y = 1) as its prefix. When n is odd
   no sample is on y = 0 (|y| ≥ 1/n), Newton sends each sample to the nearer branch, and
   Pointwise reports a "success" whose path jumps once from y = 1 to y = −1. So Pointwise's
   answer on this problem depends only on the parity of n — it never detects the
   discontinuity itself. */
TEST(ProjectorParabola, PointwiseJumpsUnlessASampleHitsTheSingularLine)
{
    auto space = box(-2.0, 2.0);
    auto p = make(ProjectorType::Pointwise, space, parabolaSet());
    int jumped = 0, failed = 0;
    for (int k = 0; k <= 20; ++k)
    {
        const double tau = 0.1 * k;
        SCOPED_TRACE("tau = " + std::to_string(tau));
        const Vec q0 = xy(0.0, 1.0), qe = xy(tau, -1.0);
        const int n = std::max(1, static_cast<int>(std::ceil(space->distance(q0, qe) / p->settings().pointwiseStep)));
        PathProjection r;
        const bool ok = p->project(q0, qe, r);
        if (n % 2 == 0)
        {
            ASSERT_EQ(q0[1] + (static_cast<double>(n / 2) / n) * (qe[1] - q0[1]), 0.0);  // the sample on y = 0
            EXPECT_FALSE(ok);
            ASSERT_EQ(r.points.size(), static_cast<std::size_t>(n / 2));  // q0 and samples 1 .. n/2 − 1
            for (const Vec &q : r.points)
                EXPECT_NEAR(q[1], 1.0, kEps);
            ++failed;
        }
        else
        {
            EXPECT_TRUE(ok);
            ASSERT_EQ(r.points.size(), static_cast<std::size_t>(n + 1));
            int jumps = 0;
            for (std::size_t i = 0; i < r.points.size(); ++i)
            {
                EXPECT_NEAR(std::abs(r.points[i][1]), 1.0, kEps);  // each point is on a branch...
                if (i > 0 && std::abs(r.points[i][1] - r.points[i - 1][1]) > 2.0 - 2.0 * kEps)
                    ++jumps;  // ... and exactly once on the other one (|Δy| ≈ 2)
            }
            EXPECT_EQ(jumps, 1);
            EXPECT_NEAR(r.points.back()[1], -1.0, kEps);
            ++jumped;
        }
    }
    EXPECT_GT(jumped, 0);  // both cases occur among the 21 segments
    EXPECT_GT(failed, 0);
}

// ---------------------------------------------------------------------------------------- prefixes
/* x·y = 0, segment (−1, 0) → (1, 0) along the x axis, through the crossing of the two axes where
   J = 0. σ(q) = ‖q‖ → 0 there and the continuity balls B(p, σ(p)/K) are open, so no chain of
   certified IPs can reach the origin: Progressive must refuse, with a prefix of IPs on the
   negative x axis that approaches the origin. (RHP is not expected to refuse here: the
   projection of this segment is the segment itself, which is continuous.) */
TEST(ProjectorPrefix, ProgressiveStopsBeforeTheSingularCrossing)
{
    auto space = box(-2.0, 2.0);
    auto p = make(ProjectorType::Progressive, space, axesSet());
    PathProjection r;
    EXPECT_FALSE(p->project(xy(-1.0, 0.0), xy(1.0, 0.0), r));
    ASSERT_GE(r.points.size(), 2u);
    EXPECT_EQ(r.points.front(), xy(-1.0, 0.0));
    for (std::size_t i = 0; i < r.points.size(); ++i)
    {
        const Vec &q = r.points[i];
        EXPECT_LE(std::abs(q[0] * q[1]), kEps);
        EXPECT_LT(q[0], 0.0);
        EXPECT_NEAR(q[1], 0.0, kEps);
        if (i > 0)
        {
            EXPECT_LT(1.0 * (q - r.points[i - 1]).norm(), r.points[i - 1].norm());  // K = 1, σ = ‖q‖
            EXPECT_GT(q[0], r.points[i - 1][0]);                                    // progress
        }
    }
    EXPECT_GT(r.points.back()[0], -0.1);  // it got close to the crossing before giving up
}

/* Global on the parabola (0, 1) → (1, −1): IPs inserted along y = 1 that stay there. */
TEST(ProjectorPrefix, GlobalReturnsItsValidatedIPs)
{
    auto space = box(-2.0, 2.0);
    auto p = make(ProjectorType::Global, space, parabolaSet());
    PathProjection r;
    EXPECT_FALSE(p->project(xy(0.0, 1.0), xy(1.0, -1.0), r));
    ASSERT_GE(r.points.size(), 2u);
    EXPECT_EQ(r.points.front(), xy(0.0, 1.0));
    for (std::size_t i = 0; i < r.points.size(); ++i)
    {
        EXPECT_NEAR(r.points[i][1], 1.0, kEps);
        if (i > 0)
        {
            // Alg. 2.2's certificate, σ = 2|y| computed by hand (= 2 on y = 1), K = 2.
            const double sigmaSum = 2.0 * std::abs(r.points[i - 1][1]) + 2.0 * std::abs(r.points[i][1]);
            EXPECT_LT(2.0 * (r.points[i] - r.points[i - 1]).norm(), sigmaSum);
        }
    }
}

/* RHP from the left branch of x² − y² = 0.04 to the right vertex (0.2, 0): the first halves are
   projected onto the left branch; it fails where a projected middle would have to cross, and
   keeps the IPs of the left branch it validated before. */
TEST(ProjectorPrefix, RecursiveHermiteReturnsTheLeftBranchPart)
{
    auto space = box(-2.0, 2.0);
    auto p = make(ProjectorType::RecursiveHermite, space, hyperbolaSet());
    const Vec q0 = xy(-std::sqrt(1.0 + kHyperbolaC), -1.0);
    PathProjection r;
    EXPECT_FALSE(p->project(q0, xy(std::sqrt(kHyperbolaC), 0.0), r));
    ASSERT_GE(r.points.size(), 2u);
    EXPECT_EQ(r.points.front(), q0);
    for (std::size_t i = 0; i < r.points.size(); ++i)
    {
        const Vec &q = r.points[i];
        EXPECT_LE(std::abs(q[0] * q[0] - q[1] * q[1] - kHyperbolaC), kEps);
        EXPECT_LT(q[0], 0.0);  // the left branch only
        if (i > 0)
        {
            EXPECT_LE((q - r.points[i - 1]).norm(), p->settings().hermiteStep);
        }
    }
}

// ---------------------------------------------------------------------------------------- hyperbola
namespace
{
    /* The two branches of x² − y² = 0.04 are disjoint: no continuous path from the left branch
       to the right vertex (0.2, 0). The segments avoid the singular point (0, 0). */
    std::vector<Vec> hyperbolaStarts()
    {
        std::vector<Vec> s;
        for (int k = 0; k <= 20; ++k)
        {
            const double y0 = -1.5 + 0.15 * k;
            s.push_back(xy(-std::sqrt(y0 * y0 + kHyperbolaC), y0));
        }
        return s;
    }
}  // namespace

TEST(ProjectorHyperbola, ProgressiveAndRecursiveHermiteRefuseToCrossBetweenBranches)
{
    auto space = box(-2.0, 2.0);
    for (ProjectorType t : {ProjectorType::Progressive, ProjectorType::RecursiveHermite})
    {
        auto p = make(t, space, hyperbolaSet());
        for (const Vec &q0 : hyperbolaStarts())
        {
            PathProjection r;
            EXPECT_FALSE(p->project(q0, xy(std::sqrt(kHyperbolaC), 0.0), r)) << p->name() << " from " << q0.transpose();
            for (const Vec &q : r.points)
                EXPECT_LT(q[0], 0.0) << p->name() << " from " << q0.transpose();
        }
    }
}

/* Alg. 2.2 as published accepts a pair of IPs when the union of their continuity balls covers the
   segment: from (−√2.29, −1.5) to (0.2, 0), σ = 4.26 and 0.4, K‖Δ‖ = 4.55 < 4.66, so it returned
   (q0, qe) as a certified path although proj(straight(q0, qe)) jumps from x ≈ −0.2 to x ≈ +0.22
   near t = 0.87 (20 of these 21 segments were accepted). Lemma 2.1 makes one Newton iteration
   continuous on each ball, not the converged projection; our Global asks, as Progressive does,
   for one IP inside the other's ball (4.55 < max(4.26, 0.4) fails), and refuses them all. */
TEST(ProjectorHyperbola, GlobalRefusesToCrossBetweenBranches)
{
    auto space = box(-2.0, 2.0);
    auto p = make(ProjectorType::Global, space, hyperbolaSet());
    for (const Vec &q0 : hyperbolaStarts())
    {
        PathProjection r;
        EXPECT_FALSE(p->project(q0, xy(std::sqrt(kHyperbolaC), 0.0), r)) << "from " << q0.transpose();
    }
}
