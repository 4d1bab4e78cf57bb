/* MRRT's solutions reached through OMPL's own interfaces only: getSolutionPath(),
 * PathGeometric::interpolate(), check(), PathSimplifier (reduceVertices, collapseCloseVertices,
 * shortcutPath, smoothBSpline, perturbPath, simplifyMax, simplify with findBetterGoal).
 * Every state these produce must satisfy the constraints of its graph state and be collision-free,
 * and consecutive states must be close (no jump): OMPL's interpolate() cuts each edge into pieces
 * no longer than the validity-checking resolution, so two consecutive output states farther apart
 * than a few resolutions mean that interpolation left the certified segment. The values checked here
 * come from the graph's own constraint evaluation (ConstraintGraph::contains on the state's label)
 * and the collision checker; the independent checker of tests/support checks the same paths with
 * its own kinematics and geometry.
 *
 * Also: the same seed gives a byte-identical path file (`ompl-manip plan`, two processes), the
 * RRTConnect baseline on the whole-graph space returns, and the space's projections stop once an
 * interrupt (planners::Interruptible's) holds.
 */
#include "PollBudget.h"

#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/tools/ScenarioPlanners.h>
#include <ompl_manip/tools/ScenarioWorld.h>
#include <ompl_manip/util/Interrupt.h>

#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

using namespace ompl_manip;

namespace
{
    // Planning is about ten times slower under AddressSanitizer (./run test's second pass).
#if defined(__SANITIZE_ADDRESS__)
    constexpr double kSlowdown = 10.0;
#else
    constexpr double kSlowdown = 1.0;
#endif
    // MRRT's budget per solve: polls of its termination condition, not seconds (PollBudget.h), so
    // that which runs solve is the same on every machine and under any load.
    constexpr std::size_t kPollBudget = 2000000;
    const std::string kMainScenario = std::string(OMPL_MANIP_SOURCE_DIR) + "/benchmarks/scenarios/ur5_ball_in_box.yaml";

    struct Solved
    {
        ompl::geometric::SimpleSetupPtr ss;
        std::shared_ptr<planners::MRRT> mrrt;
    };

    Solved solve(tools::ScenarioWorld &world, affordance::Guidance guidance, std::uint_fast32_t seed = 1)
    {
        const tools::ManipulationProblem problem = world.problem(guidance);
        Solved s;
        s.ss = tools::makeGraphSetup(problem);
        s.mrrt = std::make_shared<planners::MRRT>(s.ss->getSpaceInformation());
        s.mrrt->setLocalTargets(true);
        s.mrrt->setRange(0.35);
        s.mrrt->setLocalSeed(seed);  // reproducible whatever ran before in the process
        s.ss->setPlanner(s.mrrt);
        s.ss->setup();
        s.ss->solve(ompl_manip_tests::pollBudget(kPollBudget));
        return s;
    }

    /* Every state valid and in its (labelled) graph state; consecutive states at most `maxGap` apart.
       Returns the largest gap. */
    double expectSound(const ompl::geometric::PathGeometric &path, const graph::GraphStateSpace &space,
                       double maxGap, const std::string &what, bool collisions = true)
    {
        const auto &si = path.getSpaceInformation();
        const auto &g = space.graph();
        constraints::FunctionWorkspace ws;
        const double tol = 1.5 * space.solverSettings().tolerance;
        double largest = 0.0;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const ompl::base::State *s = path.getState(i);
            const int gs = s->as<graph::GraphStateSpace::StateType>()->graphState;
            EXPECT_GE(gs, 0) << what << ": state " << i << " has no graph state";
            if (gs >= 0)
            {
                EXPECT_TRUE(g.contains(gs, space.configuration(s), ws, tol))
                    << what << ": state " << i << " violates the constraints of '" << g.state(gs).name << "'";
            }
            if (collisions)
            {
                EXPECT_TRUE(si->isValid(s)) << what << ": state " << i << " is in collision";
            }
            if (i > 0)
            {
                const double d = si->distance(path.getState(i - 1), s);
                largest = std::max(largest, d);
                EXPECT_LE(d, maxGap) << what << ": states " << i - 1 << " and " << i << " are " << d << " apart";
            }
        }
        return largest;
    }
}  // namespace

/* OMPL's PathSimplifier with its own seed (its generator is protected): reproducible whatever ran before. */
class SeededSimplifier : public ompl::geometric::PathSimplifier
{
public:
    SeededSimplifier(const ompl::base::SpaceInformationPtr &si, std::uint_fast32_t seed,
                     const ompl::base::GoalPtr &goal = ompl::base::GoalPtr())
      : ompl::geometric::PathSimplifier(si, goal)
    {
        rng_.setLocalSeed(seed);
    }
};

class OmplInterfaces : public ::testing::TestWithParam<affordance::Guidance>
{
};

TEST_P(OmplInterfaces, SolutionInterpolatedCheckedAndSimplifiedStaysSound)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    tools::ScenarioWorld world(tools::loadScenario(kMainScenario));
    // A run may miss its time limit (MRRT on the `states` graph solves ~90 % of runs in 20 s): up to
    // six runs, three solved ones checked, at least two required.
    int solved = 0;
    const int wanted = kSlowdown > 1.0 ? 1 : 3;
    for (int run = 0; run < 6 && solved < wanted; ++run)
    {
        SCOPED_TRACE("run " + std::to_string(run));
        Solved s = solve(world, GetParam(), 7001u + static_cast<std::uint_fast32_t>(run));
        if (!s.ss->haveExactSolutionPath())
            continue;
        ++solved;
        const auto &space = *std::dynamic_pointer_cast<graph::GraphStateSpace>(s.ss->getStateSpace());
        const auto si = s.ss->getSpaceInformation();
        const double resolution = si->getStateValidityCheckingResolution() * space.getMaximumExtent();
        // OMPL cuts an edge into pieces of at most the resolution (chord length); the curve between two
        // pieces is a short projected arc: three resolutions is far below any jump between branches.
        const double maxGap = 3.0 * resolution;

        const ompl::geometric::PathGeometric solution = s.ss->getSolutionPath();
        EXPECT_TRUE(solution.check()) << "the solution as returned";

        ompl::geometric::PathGeometric dense(solution);
        dense.interpolate();
        EXPECT_GT(dense.getStateCount(), solution.getStateCount());
        EXPECT_TRUE(dense.check()) << "the solution after PathGeometric::interpolate()";
        expectSound(dense, space, maxGap, "interpolate()");

        // Many more states than the resolution asks for (60 per edge: the old guard in
        // GraphStateSpace::interpolate returned the edge's start after 50 calls). Collision checking is
        // discrete at the resolution, as everywhere in OMPL: a state between two checked samples may
        // graze an obstacle, so only the constraints and the continuity are asserted here.
        ompl::geometric::PathGeometric fine(solution);
        fine.interpolate(static_cast<unsigned int>(solution.getStateCount() * 60));
        expectSound(fine, space, maxGap, "interpolate(n)", false);

        // OMPL's simplifier: every routine keeps the path valid for check(), and PathGeometric interpolates
        // the result continuously on the constraints. shortcutPath, findBetterGoal, perturbPath and
        // smoothBSpline cut motions at interpolated states and keep the pieces path[i] → s without
        // checking them: those pieces are pieces of the certified curves they were cut from.
        auto expectSimplifiedSound = [&](const ompl::geometric::PathGeometric &p, const std::string &what) {
            EXPECT_TRUE(p.check()) << what << ": check()";
            ompl::geometric::PathGeometric reversed(p);
            reversed.reverse();
            EXPECT_TRUE(reversed.check()) << what << ", reversed: check()";
            ompl::geometric::PathGeometric densified(p);
            densified.interpolate(static_cast<unsigned int>(
                std::max(60.0 * static_cast<double>(p.getStateCount()), 2.0 * p.length() / resolution)));
            expectSound(densified, space, maxGap, what + ", interpolate(n)", false);
        };
        const auto seed = 9100u + static_cast<std::uint_fast32_t>(run);
        {
            SeededSimplifier simplifier(si, seed);
            ompl::geometric::PathGeometric p(solution);
            simplifier.reduceVertices(p);
            expectSimplifiedSound(p, "reduceVertices");
            simplifier.collapseCloseVertices(p);
            expectSimplifiedSound(p, "collapseCloseVertices");
        }
        {
            SeededSimplifier simplifier(si, seed);
            ompl::geometric::PathGeometric p(solution);
            simplifier.shortcutPath(p);
            expectSimplifiedSound(p, "shortcutPath");
            // Shortcuts of shortcuts: the pieces of pieces of one motion.
            simplifier.shortcutPath(p);
            simplifier.shortcutPath(p);
            expectSimplifiedSound(p, "shortcutPath three times");
        }
        {
            // On the densified solution: every motion is a piece of a motion of the solution.
            SeededSimplifier simplifier(si, seed);
            ompl::geometric::PathGeometric p(dense);
            simplifier.shortcutPath(p);
            expectSimplifiedSound(p, "shortcutPath after interpolate()");
        }
        {
            SeededSimplifier simplifier(si, seed);
            ompl::geometric::PathGeometric p(solution);
            simplifier.smoothBSpline(p, 3, p.length() / 100.0);
            expectSimplifiedSound(p, "smoothBSpline");
            simplifier.perturbPath(p, 0.1 * space.getMaximumExtent(), 20, 10);
            expectSimplifiedSound(p, "perturbPath");
        }
        {
            SeededSimplifier simplifier(si, seed);
            ompl::geometric::PathGeometric p(solution);
            EXPECT_TRUE(simplifier.simplifyMax(p)) << "simplifyMax";
            expectSimplifiedSound(p, "simplifyMax");
        }
        {
            // With the goal: findBetterGoal joins a state cut from the path's end to a new goal state.
            SeededSimplifier simplifier(si, seed, s.ss->getGoal());
            ompl::geometric::PathGeometric p(solution);
            EXPECT_TRUE(simplifier.simplify(p, 30.0 * kSlowdown)) << "simplify";
            expectSimplifiedSound(p, "simplify with the goal");
        }
    }
    EXPECT_GE(solved, std::min(wanted, 2));
}

INSTANTIATE_TEST_SUITE_P(Guidances, OmplInterfaces,
                         ::testing::Values(affordance::Guidance::Waypoints, affordance::Guidance::States,
                                           affordance::Guidance::None),
                         [](const ::testing::TestParamInfo<affordance::Guidance> &info) {
                             return std::string(affordance::guidanceName(info.param));
                         });

/* PathSimplifier::shortcutPath checks a shortcut s0 → s1 and, when s1 comes first on the path, keeps
   s1 → s0. On the way-point graph a loop of "free" may end at a configuration labelled with the grasp
   state; its reverse leaves the grasp state, which has no transition lying in "free". (A regression
   test: the space refused that reverse, and simplifyMax of this solution — MRRT seed 7011, simplifier
   seed 25 — gave a path that check() refused, as run 22 of MRRT_waypoint in the main job.) */
TEST(OmplInterfacesSimplify, ShortcutKeptInTheReverseDirectionPassesCheck)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    tools::ScenarioWorld world(tools::loadScenario(kMainScenario));
    Solved s = solve(world, affordance::Guidance::Waypoints, 7011u);
    ASSERT_TRUE(s.ss->haveExactSolutionPath());
    const auto si = s.ss->getSpaceInformation();
    ompl::geometric::PathGeometric p(s.ss->getSolutionPath());
    ASSERT_TRUE(p.check());
    SeededSimplifier simplifier(si, 25u);
    simplifier.simplifyMax(p);
    EXPECT_TRUE(p.check()) << "simplifyMax";
    // Every motion of the result in both directions (OMPL takes a motion and its reverse for one).
    for (std::size_t i = 0; i + 1 < p.getStateCount(); ++i)
        EXPECT_TRUE(si->checkMotion(p.getState(i + 1), p.getState(i))) << "motion " << i << " reversed";
}

/* Interpolation depends on its arguments only: the same call gives the same state, whatever came
   before (no count of earlier calls, no memory of the previous target). */
TEST(OmplInterfacesInterpolate, SameArgumentsSameState)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    tools::ScenarioWorld world(tools::loadScenario(kMainScenario));
    Solved s = solve(world, affordance::Guidance::Waypoints);
    ASSERT_TRUE(s.ss->haveExactSolutionPath());
    const auto si = s.ss->getSpaceInformation();
    const auto &path = s.ss->getSolutionPath();
    ompl::base::State *a = si->allocState(), *b = si->allocState();
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), 0.37, a);
        for (int k = 0; k < 120; ++k)  // many calls toward the same target
            si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), 0.01 * (k % 100), b);
        si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), 0.37, b);
        EXPECT_TRUE(si->getStateSpace()->equalStates(a, b)) << "edge " << i;
    }
    si->freeState(a);
    si->freeState(b);
}

/* A piece of a motion is a piece of that motion's own certified curve. OMPL's PathSimplifier cuts a
   motion a → b at s = interpolate(a, b, t) and keeps a → s and s → b without checking them; PathGeometric
   interpolates them again. On GraphStateSpace these pieces must follow the curve of a → b (a new projection
   of the chord a → s is another curve: it may leave the leaf's tolerance, take another transition or fail
   to certify), whatever the order in which they are cut: prefix, suffix, reversed, a piece of a piece. */
TEST(OmplInterfacesSubMotions, PiecesOfAMotionFollowItsCertifiedCurve)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    tools::ScenarioWorld world(tools::loadScenario(kMainScenario));
    for (const auto guidance : {affordance::Guidance::Waypoints, affordance::Guidance::None})
    {
        SCOPED_TRACE(affordance::guidanceName(guidance));
        Solved s = solve(world, guidance, 7003u);
        ASSERT_TRUE(s.ss->haveExactSolutionPath());
        const auto si = s.ss->getSpaceInformation();
        const auto &space = *si->getStateSpace();
        const auto &path = s.ss->getSolutionPath();
        const double resolution = si->getStateValidityCheckingResolution() * space.getMaximumExtent();
        ompl::base::State *piece = si->allocState(), *x = si->allocState(), *y = si->allocState(),
                          *u = si->allocState(), *v = si->allocState();
        // The point at parameter t of the curve a → b, and whether the state x is that point.
        auto same = [&](const ompl::base::State *a, const ompl::base::State *b, double t, const ompl::base::State *q) {
            space.interpolate(a, b, t, y);
            return si->distance(q, y) < 1e-9;
        };
        int edges = 0;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const ompl::base::State *a = path.getState(i), *b = path.getState(i + 1);
            if (si->distance(a, b) < 4.0 * resolution)
                continue;
            ++edges;
            SCOPED_TRACE("edge " + std::to_string(i));
            // One curve both ways: OMPL's simplifier checks s0 → s1 and may keep s1 → s0.
            EXPECT_EQ(si->checkMotion(b, a), si->checkMotion(a, b));
            for (const double t : {0.3, 0.75})
            {
                space.interpolate(b, a, t, x);
                EXPECT_TRUE(same(a, b, 1.0 - t, x)) << "b → a at " << t;
            }
            for (const double t : {0.25, 0.5, 0.8})
            {
                space.interpolate(a, b, t, piece);
                EXPECT_TRUE(si->checkMotion(a, piece)) << "prefix to " << t;
                EXPECT_TRUE(si->checkMotion(piece, b)) << "suffix from " << t;
                EXPECT_TRUE(si->checkMotion(piece, a)) << "reversed prefix to " << t;
                EXPECT_TRUE(si->checkMotion(b, piece)) << "reversed suffix from " << t;
                for (const double t2 : {0.3, 0.6})
                {
                    space.interpolate(a, piece, t2, x);
                    EXPECT_TRUE(same(a, b, t * t2, x)) << "prefix to " << t << " at " << t2;
                    space.interpolate(piece, b, t2, x);
                    EXPECT_TRUE(same(a, b, t + t2 * (1.0 - t), x)) << "suffix from " << t << " at " << t2;
                    space.interpolate(piece, a, t2, x);
                    EXPECT_TRUE(same(a, b, t * (1.0 - t2), x)) << "reversed prefix to " << t << " at " << t2;
                }
            }
            // Two cuts on one motion (shortcutPath's s0, s1 on one edge), and a piece of a piece.
            space.interpolate(a, b, 0.3, u);
            space.interpolate(a, b, 0.7, v);
            EXPECT_TRUE(si->checkMotion(u, v));
            EXPECT_TRUE(si->checkMotion(v, u));
            space.interpolate(u, v, 0.5, x);
            EXPECT_TRUE(same(a, b, 0.5, x));
            space.interpolate(a, u, 0.5, x);  // 0.15 of a → b
            space.interpolate(x, v, 0.5, piece);  // halfway from 0.15 to 0.7
            EXPECT_TRUE(same(a, b, 0.425, piece));
            EXPECT_TRUE(si->checkMotion(x, piece));
            ompl::geometric::PathGeometric cut(si);
            for (const ompl::base::State *st : {a, static_cast<const ompl::base::State *>(u),
                                                static_cast<const ompl::base::State *>(v), b})
                cut.append(st);
            EXPECT_TRUE(cut.check());
        }
        EXPECT_GT(edges, 0);
        for (auto *st : {piece, x, y, u, v})
            si->freeState(st);
    }
}

/* RRTConnect on the whole-graph space (the baseline): its connect loop does not poll the termination
   condition, so a motion toward an unreachable target must end by itself. A hang is caught by the
   test's ctest timeout; nothing here asserts on time. */
TEST(OmplInterfacesBaseline, RRTConnectOnTheGraphSpaceReturns)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    tools::ScenarioWorld world(tools::loadScenario(kMainScenario));
    const tools::ManipulationProblem problem = world.problem(affordance::Guidance::None);
    auto ss = tools::makeGraphSetup(problem);
    ss->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(ss->getSpaceInformation()));
    ss->setup();
    ss->solve(3.0);
    if (ss->haveExactSolutionPath())
    {
        EXPECT_TRUE(ss->getSolutionPath().check());
    }
}

/* Two cases a probe over 46 solutions found failing check() once pieces followed their curves (690
   simplifier runs, each case the only failure of its kind): simplifyMax on the `states` graph kept the
   reverse of a shortcut it had checked, another curve while motions were projected from their first
   state; three shortcutPath calls on the way-point graph kept as the start of a reversed shortcut an
   interpolated state in collision (between two samples of the motion it was cut from), which the motion
   validator did not check. Motions now have one curve both ways and their start is checked. The
   planner's solutions have changed since the probe (the seeds no longer give those paths); the same
   simplifier calls run on solutions of seeds that solve quickly under the poll budget. */
TEST(OmplInterfacesSubMotions, SimplifierCasesThatKeptUncheckedMotions)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    tools::ScenarioWorld world(tools::loadScenario(kMainScenario));
    {
        Solved s = solve(world, affordance::Guidance::States, 1u);
        ASSERT_TRUE(s.ss->haveExactSolutionPath());
        SeededSimplifier simplifier(s.ss->getSpaceInformation(), 4u);
        ompl::geometric::PathGeometric p(s.ss->getSolutionPath());
        simplifier.simplifyMax(p);
        EXPECT_TRUE(p.check()) << "states graph, simplifyMax";
    }
    {
        Solved s = solve(world, affordance::Guidance::Waypoints, 4u);
        ASSERT_TRUE(s.ss->haveExactSolutionPath());
        SeededSimplifier simplifier(s.ss->getSpaceInformation(), 402u);
        ompl::geometric::PathGeometric p(s.ss->getSolutionPath());
        for (int k = 0; k < 3; ++k)
            simplifier.shortcutPath(p);
        EXPECT_TRUE(p.check()) << "way-point graph, shortcutPath three times";
    }
}

/* On the whole-graph space, RRTConnect's steps project long motions (toward random targets across the
   space) and its connect loop does not poll the termination condition: under a util::InterruptScope
   (what planners::Interruptible, the scenario's "RRTConnect", puts around solve()) the projection in
   flight stops at the condition's next poll once it holds, the interpolation then does not move and a
   valid motion is refused; under a condition that does not hold, results are those without a scope.
   Polls are counted, no clock. */
TEST(OmplInterfacesBaseline, GraphSpaceStopsItsProjectionsOnceAnInterruptHolds)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    tools::ScenarioWorld world(tools::loadScenario(kMainScenario));
    const tools::ManipulationProblem problem = world.problem(affordance::Guidance::None);
    auto ss = tools::makeGraphSetup(problem);
    ss->setup();
    const auto si = ss->getSpaceInformation();
    const auto &space = *std::dynamic_pointer_cast<graph::GraphStateSpace>(ss->getStateSpace());
    // One long motion holding the ball: from the goal, the arm to its start pose, the ball in the gripper.
    ompl::base::ScopedState<> start(ss->getStateSpace()), far(start), x(start), y(start);
    space.configuration(start.get()) = problem.goals.front();
    const int held = space.labelState(start.get());
    ASSERT_GE(held, 0);
    space.configuration(far.get()) = problem.goals.front();
    const int arm = problem.device->joints()[problem.device->jointIndex("ur5/shoulder_pan_joint")].iq;
    space.configuration(far.get()).segment(arm, 6) = problem.start.segment(arm, 6);
    ASSERT_TRUE(space.projectOntoState(held, space.configuration(far.get())));
    ASSERT_EQ(space.labelState(far.get()), held);
    space.interpolate(start.get(), far.get(), 0.5, x.get());
    ASSERT_GT(si->distance(start.get(), x.get()), 0.1);
    const bool valid = si->checkMotion(start.get(), x.get());
    {
        util::InterruptScope scope([]() { return false; });
        space.interpolate(start.get(), far.get(), 0.5, y.get());
        EXPECT_EQ(space.configuration(y.get()), space.configuration(x.get()));
        EXPECT_EQ(si->checkMotion(start.get(), x.get()), valid);
    }
    {
        util::InterruptScope scope([]() { return true; });
        space.interpolate(start.get(), far.get(), 0.5, y.get());
        EXPECT_LT(si->distance(start.get(), y.get()), 1e-12);
        EXPECT_LT(y->as<graph::GraphStateSpace::StateType>()->motionParameter, 0.0);
        EXPECT_FALSE(si->checkMotion(start.get(), x.get()));
    }
    // A condition that starts to hold at its 20th poll, in the middle of the projection: the call
    // returns within a few more polls (the forward and the reverse projection each stop at their
    // next one), with a state that records no motion.
    int polls = 0, after = 0;
    {
        util::InterruptScope scope([&]() {
            ++polls;
            if (polls <= 20)
                return false;
            ++after;
            return true;
        });
        space.interpolate(start.get(), far.get(), 0.5, y.get());
    }
    EXPECT_GT(polls, 20) << "the projection polls the condition";
    EXPECT_LE(after, 6);
    EXPECT_LT(y->as<graph::GraphStateSpace::StateType>()->motionParameter, 0.0);
}

/* The same seed gives a byte-identical path file. */
TEST(OmplInterfacesDeterminism, SameSeedSamePathFile)
{
    const std::string program = std::string(OMPL_MANIP_CLI);
    std::string contents[2];
    for (int k = 0; k < 2; ++k)
    {
        const std::string dir = ::testing::TempDir() + "/ompl_manip_determinism_" + std::to_string(k);
        const std::string cmd = "'" + program + "' plan '" + kMainScenario + "' --seed 7 --output '" + dir +
                                "' > /dev/null 2>&1";
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        std::ifstream in(dir + "/ur5_ball_in_box_path.json");
        ASSERT_TRUE(in.good());
        std::stringstream ss;
        ss << in.rdbuf();
        contents[k] = ss.str();
    }
    EXPECT_FALSE(contents[0].empty());
    EXPECT_EQ(contents[0], contents[1]);
}

/* Two MRRT planners solving in two threads at once give the paths they give alone (same local seed). */
TEST(OmplInterfacesDeterminism, TwoThreadsGiveTheResultsTheyGiveAlone)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    tools::ScenarioWorld world(tools::loadScenario(kMainScenario));
    const tools::ManipulationProblem problem = world.problem(affordance::Guidance::Waypoints);
    auto make = [&](std::uint_fast32_t seed) {
        Solved s;
        s.ss = tools::makeGraphSetup(problem);
        s.mrrt = std::make_shared<planners::MRRT>(s.ss->getSpaceInformation());
        s.mrrt->setLocalTargets(true);
        s.mrrt->setRange(0.35);
        s.mrrt->setLocalSeed(seed);
        s.ss->setPlanner(s.mrrt);
        s.ss->setup();
        return s;
    };
    auto json = [](const Solved &s) {
        std::ostringstream out;
        if (s.mrrt->manipulationPath())
            s.mrrt->manipulationPath()->writeJson(out, 0.05);
        return out.str();
    };
    // A time limit the planner never reaches (it solves in milliseconds): the result is then the
    // same whatever the load, and an iteration budget is not needed.
    const double limit = 30.0 * kSlowdown;
    Solved a = make(101), b = make(202);
    a.ss->solve(limit);
    b.ss->solve(limit);
    ASSERT_TRUE(a.ss->haveExactSolutionPath() && b.ss->haveExactSolutionPath());
    const std::string aloneA = json(a), aloneB = json(b);
    EXPECT_NE(aloneA, aloneB);  // the seeds matter
    Solved c = make(101), d = make(202);
    std::thread tc([&]() { c.ss->solve(limit); });
    std::thread td([&]() { d.ss->solve(limit); });
    tc.join();
    td.join();
    EXPECT_EQ(json(c), aloneA);
    EXPECT_EQ(json(d), aloneB);
}
