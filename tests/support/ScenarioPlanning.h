/* Test support: one MRRT solve of a scenario file through the library API (as `ompl-manip plan`
 * does), the path in the two forms the independent checker reads, and the checker's verdict as a
 * GoogleTest assertion. Shared by the suites that plan scenarios (test_path_checker,
 * test_goal_region, test_thesis_scenarios).
 */
#ifndef OMPL_MANIP_TESTS_SUPPORT_SCENARIO_PLANNING_
#define OMPL_MANIP_TESTS_SUPPORT_SCENARIO_PLANNING_

#include "PathChecker.h"

#include <ompl_manip/affordance/GraphFactory.h>
#include <ompl_manip/model/Device.h>
#include <ompl_manip/planners/ManipulationPath.h>

#include <ompl/geometric/SimpleSetup.h>

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ompl_manip_tests
{
    /** \brief A scenario of benchmarks/scenarios by file name. */
    std::string scenarioFile(const std::string &name);

    /** \brief The text of scenario `name` (benchmarks/scenarios) with its goal block (the text after
        "goal:" up to "planners:") replaced by `goalBody`, model paths made absolute so that the text
        can be loaded or written anywhere; a test failure if the file lacks either key. */
    std::string scenarioWithGoal(const std::string &name, const std::string &goalBody);

    /** \brief `text` written to the system's temporary directory as `stem`_<process id>.yaml (parallel
        runs do not share it); returns the path. */
    std::string writeTemporaryScenario(const std::string &stem, const std::string &text);

    /** \brief Densification of the written path (configuration-space distance). */
    constexpr double kPathStep = 0.005;

    struct Planned
    {
        bool solved{false};
        double seconds{0.0};
        unsigned int attempts{0};                 // solves run (the first that solved, or all)
        std::string json;                         // ManipulationPath::writeJson(kPathStep)
        std::vector<path_checker::PathState> ompl;  // the solution PathGeometric, interpolate()d
        std::size_t omplStatesBefore{0};
        std::vector<Eigen::VectorXd> omplBefore;  // the solution's states before interpolate()
        std::shared_ptr<const ompl_manip::model::Device> device;
        std::string summary;                      // ManipulationPath::printSummary
        ompl::geometric::SimpleSetupPtr setup;    // the solved setup (its problem definition holds the solution)
        std::shared_ptr<const ompl_manip::planners::ManipulationPath> path;  // MRRT's manipulation path
        std::string statistics;                   // MRRT::printTransitionStatistics of the last solve
    };

    struct PlanOptions
    {
        /** MRRT parameters (ParamSet names); default: local targets, range 0.35. */
        std::map<std::string, std::string> parameters{{"local_targets", "1"}, {"range", "0.35"}};
        /** Polls of the termination condition per solve (PollBudget.h). */
        std::size_t pollBudget{2000000};
        /** Solves tried (local seeds seed, seed + 1000, ...) until one solves. */
        unsigned int attempts{4};
    };

    /** \brief ompl::RNG::setSeed(seed), the scenario's world, the problem of `guidance`, MRRT with the
        options, solved under the poll budget. */
    Planned plan(const std::string &scenarioPath, ompl_manip::affordance::Guidance guidance, unsigned int seed,
                 const PlanOptions &options = PlanOptions());

    /** \brief The checker's verdict with the thresholds of the planned-path tests: residuals and leaf
        deviation <= 1e-3, no collision, no step over 1 cm, start and goal the scenario's. */
    testing::AssertionResult passesChecker(const path_checker::CheckReport &r, const std::string &context = "");
}  // namespace ompl_manip_tests

#endif
