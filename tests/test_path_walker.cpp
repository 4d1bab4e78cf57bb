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

#include <algorithm>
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

namespace
{
    /* Three segments through (0,0), (1,0), (1,1), (2,1), each a half circle bulging to the left of its
       chord (arc π/2 ≈ 1.57 times the chord): the walker halves its parameter step along them. */
    const std::vector<Eigen::VectorXd> kBulging{xy(0, 0), xy(1, 0), xy(1, 1), xy(2, 1)};
    bool bulging(std::size_t i, double t, Eigen::Ref<Eigen::VectorXd> out)
    {
        const Eigen::Vector2d a = kBulging[i], b = kBulging[i + 1], c = 0.5 * (a + b), h = 0.5 * (b - a);
        const Eigen::Vector2d n(-h.y(), h.x());
        const double phi = M_PI * (1.0 - t);
        out = c + std::cos(phi) * h + std::sin(phi) * n;
        return true;
    }

    std::vector<Eigen::VectorXd> visitedSamples(PathWalker &walker, double from, double to, double step,
                                                model::WalkEnd *end = nullptr,
                                                const PathWalker::Validity &valid = {})
    {
        Eigen::VectorXd qFrom(2), qTo(2);
        walker.pointAt(kBulging, bulging, from, qFrom);
        walker.pointAt(kBulging, bulging, to, qTo);
        std::vector<Eigen::VectorXd> samples;
        const auto r = walker.walkPart(kBulging, bulging, from, to, qFrom, qTo, valid, WalkOrder::Prefix, stepOf(step),
                                       {}, [&](std::size_t, double, const Eigen::VectorXd &q) { samples.push_back(q); });
        if (end)
            *end = r.end;
        return samples;
    }
}  // namespace

/* A part of a chain is walked on the whole chain's samples (plus its two ends): a part of a valid
   chain cannot meet a sample the whole walk did not check, except its own ends. */
TEST(PathWalker, APartIsWalkedOnTheSamplesOfTheWholeChain)
{
    const auto space = plane();
    PathWalker walker(space);
    const double step = 0.07;
    std::vector<Eigen::VectorXd> whole;
    ASSERT_TRUE(walker
                    .walk(kBulging, bulging, {}, WalkOrder::Prefix, stepOf(step), {},
                          [&](std::size_t, double, const Eigen::VectorXd &q) { whole.push_back(q); })
                    .valid());
    for (const auto &fromTo : std::vector<std::pair<double, double>>{{0.23, 0.81}, {0.05, 0.3}, {0.4, 0.45}, {0.0, 1.0}})
    {
        SCOPED_TRACE(std::to_string(fromTo.first) + " → " + std::to_string(fromTo.second));
        model::WalkEnd end;
        const auto part = visitedSamples(walker, fromTo.first, fromTo.second, step, &end);
        ASSERT_EQ(end, WalkEnd::Complete);
        ASSERT_GE(part.size(), 2u);
        Eigen::VectorXd q(2);
        walker.pointAt(kBulging, bulging, fromTo.first, q);
        EXPECT_EQ(part.front(), q);
        walker.pointAt(kBulging, bulging, fromTo.second, q);
        EXPECT_EQ(part.back(), q);
        for (std::size_t k = 1; k + 1 < part.size(); ++k)
            EXPECT_NE(std::find(whole.begin(), whole.end(), part[k]), whole.end()) << "sample " << k << " is new";
        for (std::size_t k = 1; k < part.size(); ++k)
            EXPECT_LE((part[k] - part[k - 1]).norm(), step * (1.0 + 1e-9));
        // Backward: the same samples in reverse order.
        auto back = visitedSamples(walker, fromTo.second, fromTo.first, step, &end);
        ASSERT_EQ(end, WalkEnd::Complete);
        std::reverse(back.begin(), back.end());
        ASSERT_EQ(back.size(), part.size());
        for (std::size_t k = 0; k < part.size(); ++k)
            EXPECT_EQ(back[k], part[k]);
    }
}

TEST(PathWalker, APartStopsAtAWallFromEitherEndAndNamesItsPlaceOnTheChain)
{
    const auto space = plane();
    PathWalker walker(space);
    const std::vector<Eigen::VectorXd> P{xy(0, 0), xy(1, 0), xy(2, 0)};
    const auto line = walker.straight(P);
    auto wall = [](const Eigen::Ref<const Eigen::VectorXd> &q) { return q[0] <= 1.25 + 1e-12; };
    Eigen::VectorXd a(2), b(2);
    walker.pointAt(P, line, 0.2, a);  // (0.4, 0)
    walker.pointAt(P, line, 0.9, b);  // (1.8, 0)
    auto r = walker.walkPart(P, line, 0.2, 0.9, a, b, wall, WalkOrder::Prefix, stepOf(0.1));
    EXPECT_EQ(r.end, WalkEnd::Invalid);
    EXPECT_NEAR(r.lastValid[0], 1.2, 1e-12);  // the chain's grid: 0.1 apart from each IP
    EXPECT_EQ(r.segment, 1u);
    EXPECT_NEAR(walker.parameterOf(P, r.segment, r.t), 0.6, 1e-12);
    // From the other end, nothing of it is valid (its first sample, 1.7, is behind the wall).
    r = walker.walkPart(P, line, 0.9, 0.2, b, a, wall, WalkOrder::Prefix, stepOf(0.1));
    EXPECT_EQ(r.end, WalkEnd::Invalid);
    EXPECT_EQ(r.lastValid, b);
    EXPECT_NEAR(walker.parameterOf(P, r.segment, r.t), 0.9, 1e-12);
    // Bisection and AllOrNothing refuse it; a part before the wall is valid in every order.
    for (auto order : {WalkOrder::Bisection, WalkOrder::AllOrNothing})
    {
        EXPECT_FALSE(walker.walkPart(P, line, 0.2, 0.9, a, b, wall, order, stepOf(0.1)).valid());
        EXPECT_TRUE(walker.walkPart(P, line, 0.6, 0.2, xy(1.2, 0), a, wall, order, stepOf(0.1)).valid());
    }
}

TEST(PathWalker, APartBridgesAnEndFarFromItsNeighbourAndRefusesAnEndOffTheChain)
{
    const auto space = plane();
    PathWalker walker(space);
    const std::vector<Eigen::VectorXd> P{xy(0, 0), xy(1, 0)};
    // A bump of height 1 between the grid samples t = 0.5 and 0.75 (step 0.3: nominal 0.25), invisible
    // to the grid of the whole walk.
    auto bump = [](std::size_t, double t, Eigen::Ref<Eigen::VectorXd> out) {
        const double s = (t > 0.5 && t < 0.75) ? std::sin(M_PI * (t - 0.5) / 0.25) : 0.0;
        out = xy(t, s * s);
        return true;
    };
    std::vector<Eigen::VectorXd> samples;
    auto r = walker.walkPart(P, bump, 0.625, 1.0, xy(0.625, 1.0), xy(1, 0), {}, WalkOrder::Prefix, stepOf(0.3), {},
                             [&](std::size_t, double, const Eigen::VectorXd &q) { samples.push_back(q); });
    ASSERT_TRUE(r.valid());
    ASSERT_GT(samples.size(), 3u);  // bridged down the bump, then 0.75, 1
    for (std::size_t k = 1; k < samples.size(); ++k)
        EXPECT_LE((samples[k] - samples[k - 1]).norm(), 0.3 * (1.0 + 1e-9));
    // An end that is not on the chain: no curve point joins it within the step.
    r = walker.walkPart(P, walker.straight(P), 0.2, 0.8, xy(0.2, 0), xy(0.8, 2.0), {}, WalkOrder::Prefix,
                        stepOf(0.1));
    EXPECT_EQ(r.end, WalkEnd::Gap);
    EXPECT_GE(r.lastValid[0], 0.7 - 1e-12);  // the chain's samples, then the bridge toward the end
    EXPECT_LT(r.lastValid[0], 0.8);
    EXPECT_EQ(r.lastValid[1], 0.0);
    int polls = 0;
    EXPECT_EQ(walker
                  .walkPart(P, walker.straight(P), 0.0, 1.0, xy(0, 0), xy(1, 0), {}, WalkOrder::Prefix, stepOf(0.01),
                            [&]() { return ++polls > 5; })
                  .end,
              WalkEnd::Interrupted);
}
