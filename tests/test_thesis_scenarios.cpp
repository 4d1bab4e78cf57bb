/* The thesis's experiments as scenario files (issue 14; thesis Sec. 5.2.1, 5.2.2, 5.3.2):
 * rearrangement cases 1-4, the drawer, the placard; issue 15's humanoid turning a placard and
 * climbing stairs (thesis Sec. 5.3.1). Each loads, its world and goal region
 * validate, the graph of every guidance validates with the sizes the scenario files quote, and
 * (label "slow") a fixed-seed MRRT run on the way-point graph solves it within a generous budget
 * of termination-condition polls, its path passing the independent path checker (every object
 * placed and still or rigidly held at every densified point, no collision, start and goal exact).
 */
#include "PathChecker.h"
#include "ScenarioPlanning.h"

#include <ompl_manip/tools/ScenarioWorld.h>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

using namespace ompl_manip;
namespace pc = path_checker;

namespace
{
    struct Case
    {
        std::string scenario;
        std::size_t waypointStates, waypointTransitions;  // of the way-point graph, foliations included
        unsigned int seed;
    };

    void PrintTo(const Case &c, std::ostream *out)
    {
        *out << c.scenario;
    }

    std::vector<Case> cases()
    {
        return {{"rearrange_1_shift", 9, 29, 1},         {"rearrange_2_swap", 9, 29, 1},
                {"rearrange_3_swap_two_arms", 31, 109, 1}, {"rearrange_4_permute_three", 67, 244, 1},
                {"drawer", 12, 42, 1},                    {"placard", 23, 80, 1},
                {"humanoid_placard", 97, 394, 1}, {"humanoid_stairs", 7, 25, 1}};
    }

    std::string caseName(const testing::TestParamInfo<Case> &info)
    {
        return info.param.scenario;
    }
}  // namespace

class ThesisScenario : public testing::TestWithParam<Case>
{
};

TEST_P(ThesisScenario, LoadsAndEveryGraphValidates)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Case &c = GetParam();
    tools::ScenarioWorld world(tools::loadScenario(ompl_manip_tests::scenarioFile(c.scenario + ".yaml")));
    // Goals are written as a user would: object poses (and grasps) only, the robot free.
    EXPECT_TRUE(world.goals().empty());
    ASSERT_EQ(world.goalRegions().size(), 1u);
    for (auto guidance : {affordance::Guidance::None, affordance::Guidance::States, affordance::Guidance::Waypoints})
    {
        const auto g = world.graph(guidance);
        EXPECT_NO_THROW(g->validate());
        std::size_t foliations = 0;
        for (std::size_t t = 0; t < g->transitionCount(); ++t)
            foliations += g->transition(static_cast<int>(t)).foliation ? 1 : 0;
        std::cout << "[ graph ] " << c.scenario << " " << affordance::guidanceName(guidance) << ": " << g->stateCount()
                  << " states, " << g->transitionCount() << " transitions (" << foliations << " foliations)" << std::endl;
        EXPECT_GE(g->findState(world.goalRegions()[0].state), 0);
    }
    const auto g = world.graph(affordance::Guidance::Waypoints);
    EXPECT_EQ(g->stateCount(), c.waypointStates);
    EXPECT_EQ(g->transitionCount(), c.waypointTransitions);
    // Every crossed foliation crosses one object's placement or one grasp, never a whole loop.
    for (std::size_t t = 0; t < g->transitionCount(); ++t)
    {
        const auto &T = g->transition(static_cast<int>(t));
        if (T.isCrossedFoliation())
        {
            EXPECT_TRUE(g->transition(T.crossing).foliation) << T.name;
        }
    }
}

class ThesisScenarioPlan : public testing::TestWithParam<Case>
{
};

TEST_P(ThesisScenarioPlan, MrrtSolvesAndThePathPassesTheChecker)
{
    const Case &c = GetParam();
    const std::string file = ompl_manip_tests::scenarioFile(c.scenario + ".yaml");
    ompl_manip_tests::PlanOptions options;
    // The parameters of the scenario's own MRRT_waypoint planner.
    options.parameters = {};
    {
        const tools::Scenario s = tools::loadScenario(file);
        for (const auto &p : s.planners)
            if (p.name == "MRRT_waypoint")
                options.parameters = p.parameters;
    }
    options.pollBudget = 20000000;  // ~10x what the median run polls (PollBudget.h)
    options.attempts = 2;
    const ompl_manip_tests::Planned p = ompl_manip_tests::plan(file, affordance::Guidance::Waypoints, c.seed, options);
    ASSERT_TRUE(p.solved) << c.scenario << ": no solution in " << options.attempts << " x " << options.pollBudget
                          << " polls\n"
                          << p.statistics;
    std::cout << "[ plan ] " << c.scenario << ": solved in " << p.seconds << " s (" << p.attempts << " attempt(s))"
              << std::endl;
    const pc::World checker(file);
    EXPECT_TRUE(ompl_manip_tests::passesChecker(checker.check(pc::readPathJson(p.json)), p.summary));
    EXPECT_TRUE(ompl_manip_tests::passesChecker(checker.check(p.ompl), p.summary));
}

// Two executables from this file (tests/CMakeLists.txt): the checks of the files, and the plans
// (label "slow": `./run test` runs the drawer and case 1 of them unless OMPL_MANIP_SLOW_TESTS says).
#ifdef OMPL_MANIP_THESIS_PLANS
INSTANTIATE_TEST_SUITE_P(Scenarios, ThesisScenarioPlan, testing::ValuesIn(cases()), caseName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ThesisScenario);
#else
INSTANTIATE_TEST_SUITE_P(Scenarios, ThesisScenario, testing::ValuesIn(cases()), caseName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ThesisScenarioPlan);
#endif
