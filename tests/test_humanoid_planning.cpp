/* Planning for a robot that stands (issue 15): goal regions whose free coordinates include leaf
 * parameters. The humanoid of humanoid_placard.yaml holds the placard in its right hand; the goal
 * names the placard's pose only (5 cm higher, same grasp), so where the feet stand is free in the
 * goal and is a leaf parameter of every state (a foot may slide on the floor). With every foot
 * lift weighted 0 (the scenario's own weights) no motion changes the feet's leaf, and the goal's
 * samples lie on leaves the start's component never reaches: MRRT reaches the region only by
 * projecting its nodes onto it within their own leaf (MRRT::setGoalInLeaf). With that on it
 * solves and the path passes the independent checker (stances, static stability by the checker's
 * own masses and enumeration, soles still, collisions); with it off the same budget does not.
 */
#include "PathChecker.h"
#include "ScenarioPlanning.h"

#include <ompl_manip/tools/Scenario.h>
#include <ompl_manip/tools/ScenarioWorld.h>

#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <unistd.h>

using namespace ompl_manip;
namespace pc = path_checker;

namespace
{
    /** humanoid_placard.yaml with its goal block replaced, written to the temporary directory (the
        checker reads files). */
    std::string placardWithGoal(const std::string &goalBody)
    {
        return ompl_manip_tests::writeTemporaryScenario(
            "humanoid_goal_in_leaf", ompl_manip_tests::scenarioWithGoal("humanoid_placard.yaml", goalBody));
    }

    /** The placard's pose at the scenario's start, by the checker's own kinematics. */
    pc::Pose startPlacardPose(const std::string &file)
    {
        const tools::ScenarioWorld world(tools::loadScenario(file));
        const pc::World checker(file);
        const auto links = checker.forwardKinematics(world.start());
        return links[static_cast<std::size_t>(checker.linkIndex("placard/base_link"))];
    }

    /** The scenario's own MRRT_waypoint parameters (foot lifts and releases weighted 0). */
    std::map<std::string, std::string> scenarioParameters(const std::string &file)
    {
        for (const auto &p : tools::loadScenario(file).planners)
            if (p.name == "MRRT_waypoint")
                return p.parameters;
        ADD_FAILURE() << file << ": no MRRT_waypoint planner";
        return {};
    }
}  // namespace

TEST(HumanoidPlanning, AGoalThatLeavesTheFeetFreeIsReachedWithinTheFeetLeaf)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string original = ompl_manip_tests::scenarioFile("humanoid_placard.yaml");
    const pc::Pose start = startPlacardPose(original);
    // The goal: the start's orientation (URDF roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll)), 5 cm higher.
    const Eigen::Matrix3d &R = start.linear();
    const double roll = std::atan2(R(2, 1), R(2, 2)), pitch = std::asin(-R(2, 0)), yaw = std::atan2(R(1, 0), R(0, 0));
    ASSERT_TRUE((Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix()
                      .isApprox(R, 1e-12));
    const Eigen::Vector3d goal = start.translation() + Eigen::Vector3d(0, 0, 0.05);
    std::ostringstream body;
    body.precision(17);
    body << "  stance: [humanoid/left_foot, humanoid/right_foot]\n  objects:\n    placard: {xyz: [" << goal.x() << ", "
         << goal.y() << ", " << goal.z() << "], rpy: [" << roll << ", " << pitch << ", " << yaw
         << "], grasp: \"humanoid/right_gripper > placard/upper\"}\n";
    const std::string file = placardWithGoal(body.str());

    ompl_manip_tests::PlanOptions options;
    options.parameters = scenarioParameters(original);
    options.pollBudget = 100000;  // the solve polls a few thousand times
    options.attempts = 1;
    options.parameters["goal_in_leaf"] = "1";
    const ompl_manip_tests::Planned p = ompl_manip_tests::plan(file, affordance::Guidance::Waypoints, 1, options);
    ASSERT_TRUE(p.solved) << p.statistics;
    std::cout << "[ plan ] solved in " << p.seconds << " s" << std::endl;
    const pc::World checker(file);
    const auto states = pc::readPathJson(p.json);
    EXPECT_TRUE(ompl_manip_tests::passesChecker(checker.check(states), p.summary));
    EXPECT_TRUE(ompl_manip_tests::passesChecker(checker.check(p.ompl), p.summary));
    // The end: the placard exactly at the goal pose, by the checker's kinematics (the checker has
    // already found the soles still on the floor throughout).
    const auto end = checker.forwardKinematics(states.back().q);
    EXPECT_LT((end[static_cast<std::size_t>(checker.linkIndex("placard/base_link"))].translation() - goal).norm(), 1e-6);

    // Without it the goal's samples (feet on other leaves) cannot be joined: the same budget fails.
    options.parameters["goal_in_leaf"] = "0";
    const ompl_manip_tests::Planned off = ompl_manip_tests::plan(file, affordance::Guidance::Waypoints, 1, options);
    EXPECT_FALSE(off.solved) << off.summary;
}
