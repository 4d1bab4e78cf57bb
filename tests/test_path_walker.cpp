/* Tests of model/PathWalker.h on curves whose geometry is known in closed form:
 *  - a half circle of radius 1 given as one segment (0,1)→(0,-1) through the curve
 *    c(t) = (sin πt, cos πt): its arc is π/2 ≈ 1.57 times its chord, so sampling the parameter at
 *    chord/step would leave gaps up to 1.57 step; the walker must keep every gap ≤ step;
 *  - a curve that jumps at t = 0.6 (a branch switch): the walk ends with Gap before the jump;
 *  - a curve that cannot be evaluated beyond t = 0.3: Unevaluable, prefix up to t < 0.3;
 *  - a wall x > 0.5 on the straight path (0,0)→(1,0): Prefix stops at the last sample with x ≤ 0.5,
 *    Bisection visits the middle sample first;
 *  - NaN points, a budget, the interrupt.
 */
#include <ompl_manip/model/PathWalker.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

using namespace ompl_manip;
using model::PathWalker;
using model::WalkEnd;
using model::WalkOrder;

namespace
{
    model::ConfigurationSpace plane()
    {
        model::ConfigurationSpace s;
        s.addRealVector("xy", Eigen::Vector2d::Constant(-10.0), Eigen::Vector2d::Constant(10.0));
        return s;
    }

    Eigen::VectorXd xy(double x, double y)
    {
        Eigen::VectorXd v(2);
        v << x, y;
        return v;
    }

    model::WalkSettings stepOf(double step)
    {
        model::WalkSettings w;
        w.step = step;
        return w;
    }
}  // namespace

TEST(PathWalker, KeepsEverySampleWithinTheStepOnACurveLongerThanItsChord)
{
    const auto space = plane();
    PathWalker walker(space);
    const std::vector<Eigen::VectorXd> P{xy(0, 1), xy(0, -1)};
    auto halfCircle = [](std::size_t, double t, Eigen::Ref<Eigen::VectorXd> out) {
        out = xy(std::sin(M_PI * t), std::cos(M_PI * t));
        return true;
    };
    std::vector<Eigen::VectorXd> samples;
    const double step = 0.05;
    const auto r = walker.walk(P, halfCircle, {}, WalkOrder::Prefix, stepOf(step), {},
                               [&](std::size_t, double, const Eigen::VectorXd &q) { samples.push_back(q); });
    ASSERT_TRUE(r.valid());
    ASSERT_GE(samples.size(), 2u);
    EXPECT_EQ(samples.front(), P.front());
    EXPECT_EQ(samples.back(), P.back());
    double largest = 0.0;
    for (std::size_t i = 1; i < samples.size(); ++i)
        largest = std::max(largest, (samples[i] - samples[i - 1]).norm());
    EXPECT_LE(largest, step * (1.0 + 1e-9));
    // The arc is π long: at least π / step samples after the first.
    EXPECT_GE(samples.size() - 1, static_cast<std::size_t>(std::floor(M_PI / step)));
    EXPECT_NEAR(r.length, M_PI, 0.01);  // the polygon through the samples approaches the arc
}

TEST(PathWalker, AJumpEndsTheWalkWithAGapBeforeIt)
{
    const auto space = plane();
    PathWalker walker(space);
    const std::vector<Eigen::VectorXd> P{xy(0, 0), xy(1, 1)};
    auto jumping = [](std::size_t, double t, Eigen::Ref<Eigen::VectorXd> out) {
        out = xy(t, t < 0.6 ? 0.0 : 1.0);  // y jumps from 0 to 1 at t = 0.6
        return true;
    };
    const auto r = walker.walk(P, jumping, {}, WalkOrder::Prefix, stepOf(0.02));
    EXPECT_EQ(r.end, WalkEnd::Gap);
    EXPECT_LT(r.t, 0.6);
    EXPECT_GT(r.t, 0.55);
    EXPECT_DOUBLE_EQ(r.lastValid[1], 0.0);
}

TEST(PathWalker, ASampleThatCannotBeEvaluatedEndsTheWalk)
{
    const auto space = plane();
    PathWalker walker(space);
    const std::vector<Eigen::VectorXd> P{xy(0, 0), xy(1, 0)};
    auto partial = [](std::size_t, double t, Eigen::Ref<Eigen::VectorXd> out) {
        out = xy(t, 0.0);
        return t < 0.3;
    };
    const auto r = walker.walk(P, partial, {}, WalkOrder::Prefix, stepOf(0.1));
    EXPECT_EQ(r.end, WalkEnd::Unevaluable);
    EXPECT_LT(r.t, 0.3);
    EXPECT_NEAR(r.t, 0.2, 1e-12);  // samples at 0.1, 0.2; 0.3 fails
}

TEST(PathWalker, PrefixStopsBeforeAWallAndBisectionChecksTheMiddleFirst)
{
    const auto space = plane();
    PathWalker walker(space);
    const std::vector<Eigen::VectorXd> P{xy(0, 0), xy(1, 0)};
    std::vector<double> visited;
    auto wall = [&](const Eigen::Ref<const Eigen::VectorXd> &q) {
        visited.push_back(q[0]);
        return q[0] <= 0.5 + 1e-12;
    };
    auto r = walker.walk(P, walker.straight(P), wall, WalkOrder::Prefix, stepOf(0.1));
    EXPECT_EQ(r.end, WalkEnd::Invalid);
    EXPECT_NEAR(r.lastValid[0], 0.5, 1e-12);
    ASSERT_EQ(visited.size(), 6u);  // 0.1 … 0.5 valid, 0.6 invalid
    visited.clear();
    r = walker.walk(P, walker.straight(P), wall, WalkOrder::Bisection, stepOf(0.1));
    EXPECT_EQ(r.end, WalkEnd::Invalid);
    ASSERT_FALSE(visited.empty());
    // Ten samples 0.1 … 1.0: the first checked is the 8th (largest power of two ≤ 10), i.e. x = 0.8.
    EXPECT_NEAR(visited.front(), 0.8, 1e-12);
    EXPECT_EQ(visited.size(), 1u);
}

TEST(PathWalker, NonFiniteInputBudgetAndInterruptEndTheWalk)
{
    const auto space = plane();
    PathWalker walker(space);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<Eigen::VectorXd> P{xy(0, 0), xy(nan, 0)};
    EXPECT_EQ(walker.walk(P, walker.straight(P), {}, WalkOrder::Prefix, stepOf(0.1)).end, WalkEnd::Unevaluable);
    P = {xy(0, 0), xy(5, 0)};
    model::WalkSettings small = stepOf(1e-3);
    small.maxSamples = 100;
    EXPECT_EQ(walker.walk(P, walker.straight(P), {}, WalkOrder::Prefix, small).end, WalkEnd::Budget);
    int polls = 0;
    EXPECT_EQ(walker.walk(P, walker.straight(P), {}, WalkOrder::Prefix, stepOf(0.1), [&]() { return ++polls > 3; }).end,
              WalkEnd::Interrupted);
    EXPECT_THROW(walker.walk(P, walker.straight(P), {}, WalkOrder::Prefix, stepOf(0.0)), std::invalid_argument);
}

TEST(PathWalker, PointAtAndParameterOfFollowTheChords)
{
    const auto space = plane();
    PathWalker walker(space);
    const std::vector<Eigen::VectorXd> P{xy(0, 0), xy(1, 0), xy(1, 3)};  // chords 1 and 3
    Eigen::VectorXd out(2);
    ASSERT_TRUE(walker.pointAt(P, walker.straight(P), 0.5, out));  // 2 of 4 along: (1, 1)
    EXPECT_NEAR(out[0], 1.0, 1e-12);
    EXPECT_NEAR(out[1], 1.0, 1e-12);
    EXPECT_NEAR(walker.parameterOf(P, 1, 1.0 / 3.0), 0.5, 1e-12);
    EXPECT_NEAR(walker.parameterOf(P, 0, 0.5), 0.125, 1e-12);
    EXPECT_NEAR(walker.chordLength(P), 4.0, 1e-12);
}
