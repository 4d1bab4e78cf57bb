/* Goals given by object poses (graph/GoalRegion.h, tools/ScenarioWorld): a scenario goal that
 * leaves robot joints free is a region; its samples lie exactly in the goal's graph state with the
 * objects exactly at their goal poses (checked with the independent checker's own kinematics and
 * residuals); MRRT and OMPL's PlannerInputStates get goal states from it; the planned path passes
 * the independent path checker; goals no configuration can reach are refused with a message that
 * names them.
 */
#include "PathChecker.h"
#include "PollBudget.h"
#include "ScenarioPlanning.h"

#include <ompl_manip/graph/GoalRegion.h>
#include <ompl_manip/graph/GraphStateSpace.h>
#include <ompl_manip/tools/ScenarioWorld.h>

#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <unistd.h>

using namespace ompl_manip;
namespace pc = path_checker;
using testing::HasSubstr;

namespace
{
    const std::string kGoalJoints =
        "  joints: {ur5/shoulder_pan_joint: 0, ur5/shoulder_lift_joint: -1.7, ur5/elbow_joint: 1.7,\n"
        "           ur5/wrist_1_joint: -1.57, ur5/wrist_2_joint: -1.57, ur5/wrist_3_joint: 0}\n";
    const std::string kGoalBall = "    ball: {xyz: [0.3, 0.3, 0.792], rpy: [0, 0, 0]}\n";

    std::string pickAndPlaceWithGoal(const std::string &goalBody)
    {
        return ompl_manip_tests::scenarioWithGoal("ur5_ball_pick_and_place.yaml", goalBody);
    }

    std::string writeScenario(const std::string &name, const std::string &text)
    {
        return ompl_manip_tests::writeTemporaryScenario(name, text);
    }

    tools::ScenarioWorld worldOf(const std::string &text)
    {
        return tools::ScenarioWorld(tools::loadScenarioString(text, "goal_region_test.yaml", "."));
    }

    std::string errorOf(const std::string &text)
    {
        try
        {
            worldOf(text);
        }
        catch (const tools::ScenarioError &e)
        {
            return e.what();
        }
        return "";
    }

    /** The ball's root link pose by the checker's own kinematics. */
    pc::Pose ballPose(const pc::World &checker, const Eigen::VectorXd &q)
    {
        const auto links = checker.forwardKinematics(q);
        return links[static_cast<std::size_t>(checker.linkIndex("ball/base_link"))];
    }

    class GoalRegionTest : public testing::Test
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            ompl::RNG::setSeed(1);
        }
    };
}  // namespace

TEST_F(GoalRegionTest, StateNamesRoundTripThroughTheFactory)
{
    tools::ScenarioWorld world = worldOf(pickAndPlaceWithGoal(kGoalJoints + "  objects:\n" + kGoalBall));
    const auto &factory = world.factory();
    const auto &g = *world.graph(affordance::Guidance::Waypoints);
    EXPECT_EQ(factory.stateName({}), "free");
    EXPECT_EQ(factory.stateName({{"ur5/gripper", "ball/handle"}}), "ur5/gripper > ball/handle");
    int named = 0;
    for (std::size_t i = 0; i < g.stateCount(); ++i)
    {
        const auto &state = g.state(static_cast<int>(i));
        if (state.waypoint)
            continue;
        std::vector<std::pair<std::string, std::string>> grasps;
        const pc::StateSpec spec = pc::parseStateName(state.name);  // the checker's own parser
        for (const auto &gh : spec.grasps)
            grasps.emplace_back(gh.first, gh.second);
        EXPECT_EQ(factory.stateName(grasps), state.name);
        ++named;
    }
    EXPECT_EQ(named, 2);
    EXPECT_THROW(factory.stateName({{"ur5/hand", "ball/handle"}}), std::invalid_argument);
    EXPECT_THROW(factory.stateName({{"ur5/gripper", "ball/knob"}}), std::invalid_argument);
    EXPECT_THROW(factory.stateName({{"ur5/gripper", "ball/handle"}, {"ur5/gripper", "ball/handle"}}),
                 std::invalid_argument);
}

TEST_F(GoalRegionTest, AGoalWithObjectPosesOnlyIsARegion)
{
    tools::ScenarioWorld full = worldOf(pickAndPlaceWithGoal(kGoalJoints + "  objects:\n" + kGoalBall));
    EXPECT_EQ(full.goals().size(), 1u);
    EXPECT_TRUE(full.goalRegions().empty());

    tools::ScenarioWorld world = worldOf(pickAndPlaceWithGoal("  objects:\n" + kGoalBall));
    EXPECT_TRUE(world.goals().empty());
    ASSERT_EQ(world.goalRegions().size(), 1u);
    const graph::GoalRegionDefinition &r = world.goalRegions()[0];
    EXPECT_EQ(r.name, "goal");
    EXPECT_EQ(r.state, "free");
    EXPECT_EQ(r.locks.size(), 1u);  // the ball's root
    EXPECT_EQ(r.fixed.size(), 7u);  // its 7 coordinates
    // The free joints keep the start's values in the reference: the first sample is the start's arm.
    const model::Device &d = *world.device();
    const model::Joint &pan = d.joints()[static_cast<std::size_t>(d.findJoint("ur5/shoulder_pan_joint"))];
    EXPECT_EQ(r.reference[pan.iq], world.start()[pan.iq]);

    // A subset of the robot's joints still leaves the others free.
    tools::ScenarioWorld some = worldOf(pickAndPlaceWithGoal("  joints: {ur5/shoulder_pan_joint: 0.5}\n  objects:\n" + kGoalBall));
    ASSERT_EQ(some.goalRegions().size(), 1u);
    EXPECT_EQ(some.goalRegions()[0].locks.size(), 2u);
    EXPECT_EQ(some.goalRegions()[0].reference[pan.iq], 0.5);
}

TEST_F(GoalRegionTest, SamplesSatisfyTheGoalStateExactly)
{
    const std::string file = writeScenario("goal_region_place", pickAndPlaceWithGoal("  objects:\n" + kGoalBall));
    tools::ScenarioWorld world(tools::loadScenario(file));
    const pc::World checker(file);
    const auto g = world.graph(affordance::Guidance::Waypoints);
    graph::GoalRegionSampler sampler(g, world.goalRegions().at(0));
    ompl::RNG rng;
    rng.setLocalSeed(3);
    constraints::FunctionWorkspace ws;
    const pc::Pose goal = pc::Pose(Eigen::Translation3d(0.3, 0.3, 0.792));
    std::vector<Eigen::VectorXd> samples;
    Eigen::VectorXd q(world.device()->nq());
    for (int a = 0; a < 100 && samples.size() < 10; ++a)
        if (sampler.attempt(rng, q))
            samples.push_back(q);
    ASSERT_EQ(samples.size(), 10u);
    for (const auto &x : samples)
    {
        EXPECT_EQ(g->state(g->stateOf(x, ws)).name, "free");
        EXPECT_TRUE(world.device()->configurationSpace().satisfiesBounds(x));
        const pc::Pose ball = ballPose(checker, x);
        EXPECT_LT((ball.translation() - goal.translation()).norm(), 1e-12);
        EXPECT_LT((ball.linear() - goal.linear()).norm(), 1e-12);
        EXPECT_LT(checker.placementResidual(checker.forwardKinematics(x), "ball", false), 1e-6);
    }
    // The robot is free: the samples after the first spread over the arm's joints.
    const model::Device &d = *world.device();
    const int pan = d.joints()[static_cast<std::size_t>(d.findJoint("ur5/shoulder_pan_joint"))].iq;
    double spread = 0.0;
    for (const auto &x : samples)
        spread = std::max(spread, std::abs(x[pan] - samples[0][pan]));
    EXPECT_GT(spread, 0.5);
    EXPECT_EQ(samples[0], world.goalRegions()[0].reference) << "the first attempt projects the reference itself";
}

TEST_F(GoalRegionTest, GraspGoalSamplesHoldTheHandle)
{
    const std::string file =
        writeScenario("goal_region_grasp", pickAndPlaceWithGoal("  objects: {ball: {grasp: \"ur5/gripper > ball/handle\"}}\n"));
    tools::ScenarioWorld world(tools::loadScenario(file));
    ASSERT_EQ(world.goalRegions().size(), 1u);
    EXPECT_EQ(world.goalRegions()[0].state, "ur5/gripper > ball/handle");
    EXPECT_TRUE(world.goalRegions()[0].locks.empty());
    const pc::World checker(file);
    const auto g = world.graph(affordance::Guidance::Waypoints);
    graph::GoalRegionSampler sampler(g, world.goalRegions()[0]);
    ompl::RNG rng;
    rng.setLocalSeed(4);
    Eigen::VectorXd q(world.device()->nq());
    int found = 0;
    for (int a = 0; a < 200 && found < 5; ++a)
        if (sampler.attempt(rng, q))
        {
            ++found;
            EXPECT_LT(checker.graspResidual(checker.forwardKinematics(q), "ur5/gripper", "ball/handle", false), 1e-4);
        }
    EXPECT_EQ(found, 5);
}

TEST_F(GoalRegionTest, OmplPlannerInputStatesGetGoalStatesFromTheRegion)
{
    tools::ScenarioWorld world = worldOf(pickAndPlaceWithGoal("  objects:\n" + kGoalBall));
    auto ss = tools::makeGraphSetup(world.problem(affordance::Guidance::Waypoints));
    ss->setup();
    auto region = std::dynamic_pointer_cast<graph::GraphGoalRegion>(ss->getGoal());
    ASSERT_TRUE(region);
    ompl::base::PlannerInputStates pis;
    pis.use(ss->getProblemDefinition());
    const ompl::base::State *first = pis.nextGoal(ompl_manip_tests::pollBudget(6000));  // waits 10 ms per poll
    ASSERT_NE(first, nullptr);
    EXPECT_TRUE(region->isSatisfied(first));
    EXPECT_EQ(region->distanceGoal(first), 0.0);
    EXPECT_TRUE(ss->getSpaceInformation()->isValid(first));
    // The start (ball elsewhere) is not in the goal and is at a positive distance.
    const ompl::base::State *start = ss->getProblemDefinition()->getStartState(0);
    EXPECT_FALSE(region->isSatisfied(start));
    EXPECT_GT(region->distanceGoal(start), 0.0);
    // The thread stops at its sample budget.
    for (int k = 0; k < 3000 && region->isSampling(); ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_FALSE(region->isSampling());
    EXPECT_EQ(region->getStateCount(), region->options().maxSamples);
}

TEST_F(GoalRegionTest, TheSampleSequenceDependsOnTheSeedOnly)
{
    tools::ScenarioWorld world = worldOf(pickAndPlaceWithGoal("  objects:\n" + kGoalBall));
    auto samplesOf = [&](std::uint_fast32_t seed) {
        auto ss = tools::makeGraphSetup(world.problem(affordance::Guidance::Waypoints));
        ss->setup();
        auto region = std::dynamic_pointer_cast<graph::GraphGoalRegion>(ss->getGoal());
        // Let the first thread finish (stopping it before it starts makes OMPL warn), then restart.
        for (int k = 0; k < 3000 && region->isSampling(); ++k)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        region->restart(seed);
        for (int k = 0; k < 3000 && region->isSampling(); ++k)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        const auto space = std::dynamic_pointer_cast<graph::GraphStateSpace>(ss->getStateSpace());
        std::vector<Eigen::VectorXd> qs;
        for (std::size_t i = 0; i < region->getStateCount(); ++i)
            qs.push_back(space->configuration(region->getState(static_cast<unsigned int>(i))));
        return qs;
    };
    const auto a = samplesOf(11), b = samplesOf(11), c = samplesOf(12);
    ASSERT_EQ(a.size(), 8u);
    EXPECT_EQ(a, b);
    ASSERT_EQ(c.size(), 8u);
    EXPECT_EQ(a[0], c[0]);  // the reference's projection
    EXPECT_NE(a[1], c[1]);
}

TEST_F(GoalRegionTest, MrrtSolvesAGoalOfObjectPosesAndThePathPassesTheChecker)
{
    const std::string file = writeScenario("goal_region_plan", pickAndPlaceWithGoal("  objects:\n" + kGoalBall));
    // The way-point graph only: the bare graph solves too (about 3 s in Release) but took most of
    // this test's 178 s under the sanitizers.
    for (auto guidance : {affordance::Guidance::Waypoints})
    {
        const ompl_manip_tests::Planned p = ompl_manip_tests::plan(file, guidance, 2);
        ASSERT_TRUE(p.solved) << affordance::guidanceName(guidance) << "\n" << p.statistics;
        const pc::World checker(file);
        const auto states = pc::readPathJson(p.json);
        EXPECT_TRUE(ompl_manip_tests::passesChecker(checker.check(states), p.summary)) << affordance::guidanceName(guidance);
        EXPECT_TRUE(ompl_manip_tests::passesChecker(checker.check(p.ompl), p.summary)) << affordance::guidanceName(guidance);
        // The end: the ball exactly at its goal pose, placed, by the checker's kinematics.
        const pc::Pose ball = ballPose(checker, states.back().q);
        EXPECT_LT((ball.translation() - Eigen::Vector3d(0.3, 0.3, 0.792)).norm(), 1e-6);
        EXPECT_EQ(states.back().state, "free");
    }
}

TEST_F(GoalRegionTest, UnreachableGoalPosesAreRefusedByName)
{
    // On the table, but 1.06 m from the arm's base: no grasp within the joint limits holds it there.
    const std::string far = errorOf(pickAndPlaceWithGoal("  objects:\n    ball: {xyz: [0.75, 0.34, 0.792], rpy: [0, 0, 0]}\n"));
    EXPECT_THAT(far, HasSubstr("goal.objects.ball"));
    EXPECT_THAT(far, HasSubstr("out of reach of every allowed grasp"));
    EXPECT_THAT(far, HasSubstr("ur5/gripper > ball/handle"));
    EXPECT_THAT(far, HasSubstr("0.75"));
    // 10 cm above the table: on no contact surface.
    const std::string air = errorOf(pickAndPlaceWithGoal("  objects:\n    ball: {xyz: [0.3, 0.3, 0.892], rpy: [0, 0, 0]}\n"));
    EXPECT_THAT(air, HasSubstr("goal.objects.ball"));
    EXPECT_THAT(air, HasSubstr("off every contact surface"));
    // Reachable and placed, but the only configurations there collide: the arm locked into the table.
    const std::string locked = errorOf(pickAndPlaceWithGoal(
        "  joints: {ur5/shoulder_lift_joint: 0.6, ur5/elbow_joint: 0}\n  objects:\n" + kGoalBall));
    EXPECT_THAT(locked, HasSubstr("goal: no configuration of the goal"));
    EXPECT_THAT(locked, HasSubstr("collision"));
    // And the reachable goal passes.
    EXPECT_EQ(errorOf(pickAndPlaceWithGoal("  objects:\n" + kGoalBall)), "");
}
