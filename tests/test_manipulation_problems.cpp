/* Manipulation-RRT on the hand-built problems of demos/scenes/ManipulationProblems.h: the planar
 * disc (a, crossed foliations), the UR5-like arm and a bottle (b) and the trivial one-state graph
 * (c). The solutions themselves are checked: every segment admissible for its transition
 * (constraints within ε at densified points, its leaf constant), collision-free, continuous,
 * consecutive segments meeting in both transitions' states, start and goal at the ends. */
#include "PollBudget.h"

#include "ManipulationProblems.h"

#include <ompl_manip/collision/CollisionChecker.h>
#include <ompl_manip/planners/MRRT.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

using namespace ompl_manip;
namespace ob = ompl::base;

namespace
{
    void seed(unsigned int n)
    {
        ompl::RNG::setSeed(n + (std::getenv("SEED_OFFSET") ? static_cast<unsigned>(std::atoi(std::getenv("SEED_OFFSET"))) : 0u));
    }

    struct Solved
    {
        demos::ManipulationProblem problem;
        ompl::geometric::SimpleSetupPtr ss;
        std::shared_ptr<planners::MRRT> planner;
        graph::GraphStateSpacePtr space;
        ob::PlannerStatus status;
    };

    /** MRRT under a budget of termination-condition polls (PollBudget.h: the same work on any machine,
        under any load, under the sanitizers), about 10x what the seeded run polls in Release. */
    Solved plan(demos::ManipulationProblem problem, std::size_t polls, bool crossedFoliation = true)
    {
        Solved s;
        s.problem = std::move(problem);
        s.ss = demos::makeGraphSetup(s.problem);
        s.planner = std::make_shared<planners::MRRT>(s.ss->getSpaceInformation());
        s.planner->setCrossedFoliation(crossedFoliation);
        s.ss->setPlanner(s.planner);
        s.ss->setup();
        s.space = std::dynamic_pointer_cast<graph::GraphStateSpace>(s.ss->getStateSpace());
        s.status = s.ss->solve(ompl_manip_tests::pollBudget(polls));
        return s;
    }

    /** The checks of the file comment, at the points the planner checked for collisions: segments
        cut into ceil(length / collision step) equal parts between consecutive IPs. */
    void checkSolution(const Solved &s)
    {
        const double step = s.problem.collisionStep;
        ASSERT_EQ(s.status, ob::PlannerStatus::EXACT_SOLUTION);
        const auto &path = s.planner->manipulationPath();
        ASSERT_TRUE(path);
        ASSERT_FALSE(path->empty());
        const auto &g = s.space->graph();
        const auto &cs = s.space->configurationSpace();
        const double tol = 1e-4;
        constraints::FunctionWorkspace ws;
        collision::CollisionChecker checker(s.problem.collision);
        const auto &segments = path->segments();
        for (std::size_t k = 0; k < segments.size(); ++k)
        {
            const auto &seg = segments[k];
            SCOPED_TRACE("segment " + std::to_string(k) + " '" + seg.name + "'" + (seg.reversed ? " (reversed)" : ""));
            ASSERT_GE(seg.transition, 0);
            ASSERT_GE(seg.points.size(), 2u);
            EXPECT_EQ(seg.name, g.transition(seg.transition).name);
            // Densify in generation order, as the planner certified it.
            std::vector<Eigen::VectorXd> dense{seg.points.front()};
            Eigen::VectorXd q(cs.nq());
            for (std::size_t i = 1; i < seg.points.size(); ++i)
            {
                const double d = cs.distance(seg.points[i - 1], seg.points[i]);
                const int n = std::max(1, static_cast<int>(std::ceil(d / step)));
                for (int j = 1; j < n; ++j)
                {
                    ASSERT_TRUE(s.space->interpolateAlong(seg.transition, seg.points.front(), seg.points[i - 1],
                                                          seg.points[i], static_cast<double>(j) / n, q));
                    dense.push_back(q);
                }
                dense.push_back(seg.points[i]);
            }
            // Def. 3.3: starts in the origin, stays in the transition's state, on one leaf.
            EXPECT_TRUE(g.admits(seg.transition, dense, ws, tol));
            EXPECT_TRUE(g.onLeaf(seg.transition, seg.leaf, seg.points.front(), ws, tol));
            for (std::size_t i = 0; i < dense.size(); ++i)
            {
                EXPECT_TRUE(g.contains(g.transition(seg.transition).state, dense[i], ws, tol)) << "point " << i;
                EXPECT_TRUE(g.onLeaf(seg.transition, seg.leaf, dense[i], ws, tol)) << "point " << i << " left the leaf";
                collision::CollisionReport report;
                EXPECT_TRUE(checker.isValid(dense[i], &report)) << "point " << i << ": " << report.message;
                // Continuity: the projection of a straight step of at most `step` moves little.
                if (i > 0)
                {
                    EXPECT_LT(cs.distance(dense[i - 1], dense[i]), 3.0 * step) << "jump at point " << i;
                }
            }
            // Consecutive segments meet, in the states of both transitions.
            if (k + 1 < segments.size())
            {
                const auto &next = segments[k + 1];
                EXPECT_LT(cs.distance(seg.last(), next.first()), 1e-9);
                EXPECT_TRUE(g.contains(g.transition(seg.transition).state, seg.last(), ws, tol));
                EXPECT_TRUE(g.contains(g.transition(next.transition).state, next.first(), ws, tol));
            }
        }
        EXPECT_LT(cs.distance(segments.front().first(), s.problem.start), 1e-9);
        bool atGoal = false;
        for (const auto &goal : s.problem.goals)
            atGoal = atGoal || cs.distance(segments.back().last(), goal) < 1e-9;
        EXPECT_TRUE(atGoal);

        // The OMPL path runs from the start to the goal through valid, labelled states.
        const auto *geometric = s.ss->getProblemDefinition()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        ASSERT_GE(geometric->getStateCount(), 2u);
        EXPECT_LT(cs.distance(s.space->configuration(geometric->getState(0)), s.problem.start), 1e-9);
        for (std::size_t i = 0; i < geometric->getStateCount(); ++i)
            EXPECT_GE(geometric->getState(i)->as<graph::GraphStateSpace::StateType>()->graphState, 0);
    }

    /** Index of the first coordinate of a model's root joint. */
    int rootCoordinate(const demos::ManipulationProblem &p, const std::string &model)
    {
        return p.device->joints()[static_cast<std::size_t>(p.device->jointIndex(model + "/root_joint"))].iq;
    }
}  // namespace

TEST(ManipulationProblems, StartsAndGoalsArePlacedAndCollisionFree)
{
    for (const auto &p : {demos::makePlanarDiscProblem(), demos::makeUr5BottleProblem()})
    {
        SCOPED_TRACE(p.name);
        p.graph->validate();
        constraints::FunctionWorkspace ws;
        collision::CollisionChecker checker(p.collision);
        const int placement = p.graph->findState("placement"), grasp = p.graph->findState("grasp");
        ASSERT_GE(placement, 0);
        ASSERT_GE(grasp, 0);
        EXPECT_LT(grasp, placement) << "grasp has the higher priority";
        for (const auto &q : std::vector<Eigen::VectorXd>{p.start, p.goals.front()})
        {
            collision::CollisionReport report;
            EXPECT_TRUE(checker.isValid(q, &report)) << report.message;
            EXPECT_EQ(p.graph->stateOf(q, ws), placement);
        }
        // Start and goal differ by the object's placement: different leaves of "transit".
        const int transit = p.graph->findTransition("transit");
        EXPECT_FALSE(p.graph->sameLeaf(transit, p.start, p.goals.front(), ws));
        // Crossed-foliation transitions cross the two foliations.
        const auto &cfGrasp = p.graph->transition(p.graph->findTransition("approach (cf)"));
        EXPECT_EQ(cfGrasp.crossing, p.graph->findTransition("transfer"));
        const auto &cfRelease = p.graph->transition(p.graph->findTransition("release (cf)"));
        EXPECT_EQ(cfRelease.crossing, transit);
    }
    EXPECT_LT(demos::makePlanarDiscProblem(false).graph->findTransition("approach (cf)"), 0);
}

TEST(ManipulationProblems, GraspAndPlacementConstraintsOnHandBuiltConfigurations)
{
    // Planar: the disc 6 cm in front of the hand (radius 5 cm + 1 cm clearance) is grasped.
    const auto p = demos::makePlanarDiscProblem();
    constraints::FunctionWorkspace ws;
    const int grasp = p.graph->findState("grasp"), placement = p.graph->findState("placement");
    Eigen::VectorXd q = p.device->configuration({{"arm/j1", 0.0}, {"arm/j2", 0.0}, {"arm/j3", 0.0}});
    const int iq = rootCoordinate(p, "disc");
    // Arm stretched along +x: the hand is at x = 1.2; the disc at 1.26, rotated by 0.7 rad.
    q.segment(iq, 4) << 1.26, 0.0, std::cos(0.7), std::sin(0.7);
    EXPECT_TRUE(p.graph->contains(grasp, q, ws));
    EXPECT_FALSE(p.graph->contains(placement, q, ws));  // not on the line y = -0.45
    q[iq] = 1.27;
    EXPECT_FALSE(p.graph->contains(grasp, q, ws));
    // The grasp parameter is the disc's angle relative to the hand: turning the disc changes the
    // leaf of "transfer", moving the arm and disc together does not.
    q[iq] = 1.26;
    const int transfer = p.graph->findTransition("transfer");
    Eigen::VectorXd turned = q;
    turned.segment(iq + 2, 2) << std::cos(0.9), std::sin(0.9);
    EXPECT_TRUE(p.graph->contains(grasp, turned, ws));
    EXPECT_FALSE(p.graph->sameLeaf(transfer, q, turned, ws));
    const Eigen::VectorXd leaf = p.graph->leafOf(transfer, q, ws);
    EXPECT_TRUE(p.graph->onLeaf(transfer, leaf, q, ws));
}

TEST(ManipulationProblems, MrrtSolvesThePlanarCrossedFoliationProblem)
{
    seed(5);
    const Solved s = plan(demos::makePlanarDiscProblem(), 2000000);  // seed 5 polls 122,366 times
    checkSolution(s);
    // The disc moved from the right of the table line to the left, so the path grasps it: some
    // segment lies in the grasp state.
    bool grasped = false;
    for (const auto &seg : s.planner->manipulationPath()->segments())
        grasped = grasped || s.space->graph().transition(seg.transition).state == s.space->graph().findState("grasp");
    EXPECT_TRUE(grasped);
}

TEST(ManipulationProblems, MrrtSolvesTheUr5BottleProblem)
{
    seed(3);
    const Solved s = plan(demos::makeUr5BottleProblem(), 6000000);  // seed 3 polls 629,224 times
    checkSolution(s);
    // The bottle stands at the goal place at the end.
    const int iq = rootCoordinate(s.problem, "bottle");
    const auto &end = s.planner->manipulationPath()->segments().back().last();
    EXPECT_NEAR(end[iq], s.problem.goals.front()[iq], 1e-6);
    EXPECT_NEAR(end[iq + 1], s.problem.goals.front()[iq + 1], 1e-6);
}

TEST(ManipulationProblems, MrrtOnTheTrivialGraphIsAnRrtConnect)
{
    seed(9);
    const Solved s = plan(demos::makeUr5TrivialProblem(), 500000);  // seed 9 polls 21,679 times
    checkSolution(s);
    for (const auto &seg : s.planner->manipulationPath()->segments())
    {
        EXPECT_EQ(seg.name, "move");
        EXPECT_EQ(seg.points.size(), 2u) << "no constraint: straight segments";
    }
    // And RRTConnect on the same whole-graph space solves it too (every motion admitted by "move").
    auto ss = demos::makeGraphSetup(s.problem);
    ss->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(ss->getSpaceInformation()));
    EXPECT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST(ManipulationProblems, UnreachableGoalLeafEndsInTimeout)
{
    seed(11);
    auto p = demos::makePlanarDiscProblem();
    // The disc's goal place is beyond the arm's reach (1.2 m + 6 cm): its leaf of "transit" is
    // never reached by a grasp, so no path exists.
    p.goals.front()[rootCoordinate(p, "disc")] = -1.29;
    const Solved s = plan(std::move(p), 100000);
    EXPECT_EQ(s.status, ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(s.ss->getProblemDefinition()->hasSolution());
    EXPECT_FALSE(s.planner->manipulationPath());
}

TEST(ManipulationProblems, StartInNoStateIsInvalid)
{
    seed(12);
    auto p = demos::makePlanarDiscProblem();
    // The disc floats above the table line, not in the hand: neither placed nor grasped.
    p.start[rootCoordinate(p, "disc") + 1] = 0.3;
    const Solved s = plan(std::move(p), 100000);
    EXPECT_EQ(s.status, ob::PlannerStatus::INVALID_START);
}

TEST(ManipulationProblems, GraphMotionValidatorRefusesMotionsNoTransitionAdmits)
{
    // The bottle start and goal differ by the bottle's place: no transition's leaf holds both,
    // so the whole-graph space refuses the direct motion that a plain space would test for
    // collisions only.
    const auto p = demos::makeUr5BottleProblem();
    auto ss = demos::makeGraphSetup(p);
    ss->setup();
    auto space = std::dynamic_pointer_cast<graph::GraphStateSpace>(ss->getStateSpace());
    EXPECT_NO_THROW(space->sanityChecks());
    ob::ScopedState<> a(space), b(space), c(space);
    space->configuration(a.get()) = p.start;
    space->configuration(b.get()) = p.goals.front();
    space->labelState(a.get());
    space->labelState(b.get());
    EXPECT_EQ(space->admittingTransition(a.get(), b.get()), -1);
    EXPECT_FALSE(ss->getSpaceInformation()->checkMotion(a.get(), b.get()));
    // The same arm motion with the bottle left at the start place is a transit.
    Eigen::VectorXd q = p.start;
    const int iq = rootCoordinate(p, "bottle");
    q.head(iq) = p.goals.front().head(iq);
    q[0] += 0.3;  // some arm motion
    space->configuration(c.get()) = q;
    space->labelState(c.get());
    EXPECT_EQ(space->admittingTransition(a.get(), c.get()), p.graph->findTransition("transit"));
}

TEST(ManipulationProblems, PathExportsLabelEveryState)
{
    seed(5);
    const Solved s = plan(demos::makePlanarDiscProblem(), 2000000);  // seed 5 polls 122,366 times
    ASSERT_EQ(s.status, ob::PlannerStatus::EXACT_SOLUTION);
    const auto &path = *s.planner->manipulationPath();
    const auto dense = path.densify(0.05);
    std::ostringstream csv, json;
    path.writeCsv(csv, 0.05);
    path.writeJson(json, 0.05);
    std::size_t lines = 0;
    std::string line;
    std::istringstream in(csv.str());
    std::getline(in, line);
    EXPECT_EQ(line.rfind("segment,transition,q0,", 0), 0u) << line;
    while (std::getline(in, line))
    {
        ++lines;
        EXPECT_EQ(std::count(line.begin(), line.end(), ','), 1 + s.space->configurationSpace().nq()) << line;
    }
    EXPECT_EQ(lines, dense.size());
    const std::string text = json.str();
    for (const auto &seg : path.segments())
        EXPECT_THAT(text, testing::HasSubstr("\"transition\": \"" + seg.name + "\""));
    EXPECT_EQ(std::count(text.begin(), text.end(), '{'), std::count(text.begin(), text.end(), '}'));
    EXPECT_EQ(std::count(text.begin(), text.end(), '['), std::count(text.begin(), text.end(), ']'));
}
