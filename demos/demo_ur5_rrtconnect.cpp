/* Demo: RRT-Connect for the UR5-like arm around a pillar on a table.
 *
 *   demo_ur5_rrtconnect [--seed N] [--time SECONDS]
 *
 * Builds the scene from demos/models (URDF, FCL, a mesh table top), plans with
 * ompl::geometric::RRTConnect on ompl_manip's ConfigurationStateSpace, checks
 * the densified path state by state, and prints it (one configuration a line).
 */
#include "DemoScenes.h"

#include <ompl_manip/spaces/CollisionValidityChecker.h>
#include <ompl_manip/spaces/ConfigurationStateSpace.h>

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdlib>
#include <cstring>
#include <iostream>

using namespace ompl_manip;

int main(int argc, char **argv)
{
    unsigned long seed = 1;
    double timeLimit = 10.0;
    for (int i = 1; i < argc; ++i)
    {
        if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
            seed = std::strtoul(argv[++i], nullptr, 10);
        else if (!std::strcmp(argv[i], "--time") && i + 1 < argc)
            timeLimit = std::atof(argv[++i]);
        else
        {
            std::cerr << "usage: " << argv[0] << " [--seed N] [--time SECONDS]\n";
            return 2;
        }
    }
    ompl::RNG::setSeed(seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // the path goes to stdout, OMPL's chatter would mix in

    auto scene = demos::makeUr5TableScene(false);
    auto setup = demos::makeSimpleSetup(scene);
    auto &ss = *setup;
    auto space = ss.getStateSpace()->as<spaces::ConfigurationStateSpace>();
    auto checker = std::static_pointer_cast<spaces::CollisionValidityChecker>(ss.getStateValidityChecker());
    for (auto *s : {ss.getProblemDefinition()->getStartState(0), ss.getGoal()->as<ompl::base::GoalState>()->getState()})
    {
        collision::CollisionReport report;
        if (!checker->isValid(s, report))
        {
            std::cerr << "invalid " << (s == ss.getProblemDefinition()->getStartState(0) ? "start" : "goal") << ": "
                      << report.message << "\n";
            return 1;
        }
    }
    ss.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(ss.getSpaceInformation()));

    const ompl::base::PlannerStatus status = ss.solve(timeLimit);
    if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
    {
        std::cerr << "no exact solution: " << status.asString() << "\n";
        return 1;
    }
    ss.simplifySolution();
    auto path = ss.getSolutionPath();
    path.interpolate();
    // Validate the densified path at 5 mm / 5 mrad steps through the collision layer.
    collision::CollisionChecker validator(scene.collision);
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        double fraction = 0.0;
        collision::CollisionReport report;
        if (!validator.isPathValid(space->configuration(path.getState(i)), space->configuration(path.getState(i + 1)),
                                   0.005, &fraction, &report))
        {
            std::cerr << "path segment " << i << " invalid at " << fraction << ": " << report.message << "\n";
            return 1;
        }
    }
    std::cout << "# RRTConnect solved in " << ss.getLastPlanComputationTime() << " s; path length "
              << path.length() << ", " << path.getStateCount() << " states, every segment valid at 0.005\n";
    std::cout << "# columns: ur5 joints 1-6 (rad)\n";
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        std::cout << space->configuration(path.getState(i)).transpose() << "\n";
    return 0;
}
