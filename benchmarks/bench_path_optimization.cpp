/* bench_path_optimization — issue 16: manipulation path optimization and time parameterization on
 * the main job's scenario (ur5_ball_in_box), the pick-and-place scenario and the 7-DoF arm's
 * pick-and-place (benchmarks/scenarios/).
 *
 *   bench_path_optimization [--samples N] [--seed S]   (default 20 paths per scenario, seed 1)
 *
 * For each scenario and run i (ompl::RNG seeded with S + i before the world is built, as
 * `ompl-manip plan --seed` does), the scenario's first planner (MRRT) solves within the scenario's
 * time limit; its path is optimized by planners::ManipulationPathOptimizer with a budget of the
 * scenario's `optimize` seconds (1 s by default), then time-parameterized (URDF velocity limits, the
 * scenario's `timing`). Per scenario, medians over the solved runs: raw and optimized length
 * (ManipulationPath::length, configuration distance along the interpolation points, which is the
 * OMPL PathGeometric length), the reduction raw / optimized, the straight configuration distance
 * from start to goal (a lower bound of any path's length), optimization time (and its maximum),
 * trajectory duration. Validity of every optimized path, two ways: OMPL's PathGeometric::check()
 * of the optimized ManipulationPathGeometric (the library's motion validator), and the
 * independent path checker of the tests (tests/support/PathChecker: its own URDF parsing, FK,
 * residuals, FCL), on the path densified at 0.005.
 * Last line: {"results": [{"scenario", "runs", "solved", "median_length", "median_optimized_length",
 * "median_reduction", "min_reduction", "median_straight_distance", "median_optimize_s",
 * "max_optimize_s", "valid", "checker_valid", "median_duration_s"}, …], "samples", "seed"}.
 */
#include "PathChecker.h"
#include "common/BenchmarkTools.h"

#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/planners/ManipulationPathGeometric.h>
#include <ompl_manip/planners/ManipulationPathOptimizer.h>
#include <ompl_manip/planners/TimeParameterization.h>
#include <ompl_manip/tools/BenchmarkRunner.h>
#include <ompl_manip/tools/ScenarioPlanners.h>
#include <ompl_manip/tools/ScenarioWorld.h>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace ompl_manip;

namespace
{
    struct Row
    {
        std::string scenario;
        std::size_t runs{0}, solved{0}, valid{0}, checkerValid{0};
        std::vector<double> raw, optimized, reduction, straight, seconds, duration;
    };
}  // namespace

int main(int argc, char **argv)
{
    std::size_t samples = 20;
    unsigned long seed = 1;
    if (!benchmarks::parseSamplesAndSeed(argc, argv, samples, seed))
        return 2;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const std::string dir = std::string(OMPL_MANIP_SOURCE_DIR) + "/benchmarks/scenarios/";
    std::vector<Row> rows;
    for (const char *name : {"ur5_ball_in_box", "ur5_ball_pick_and_place", "arm7_pick_and_place"})
    {
        Row row;
        row.scenario = name;
        const std::string file = dir + name + ".yaml";
        const path_checker::World checker(file);
        for (std::size_t i = 0; i < samples; ++i)
        {
            ++row.runs;
            ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed + i));
            tools::ScenarioWorld world(tools::loadScenario(file));
            const tools::Scenario &scenario = world.scenario();
            const tools::PlannerSpec &spec = scenario.planners.front();
            const tools::ManipulationProblem problem = world.problem(spec.graph);
            auto ss = tools::makeGraphSetup(problem);
            auto planner = tools::makePlanner(spec, ss->getSpaceInformation(), scenario.file);
            ss->setPlanner(planner);
            ss->setup();
            const auto status = ss->solve(scenario.timeLimit);
            auto mrrt = std::dynamic_pointer_cast<planners::MRRT>(planner);
            if (status != ompl::base::PlannerStatus::EXACT_SOLUTION || !mrrt || !mrrt->manipulationPath())
                continue;
            ++row.solved;
            const planners::ManipulationPath &raw = *mrrt->manipulationPath();
            planners::ManipulationPathOptimizer optimizer(ss->getSpaceInformation());
            planners::PathOptimizationStatistics stats;
            const planners::ManipulationPath path = optimizer.optimize(raw, scenario.optimizeTime, &stats);
            const auto ips = path.interpolationPoints();
            row.raw.push_back(raw.length());
            row.optimized.push_back(path.length());
            row.reduction.push_back(path.length() > 0.0 ? raw.length() / path.length() : 1.0);
            row.straight.push_back(path.space()->configurationSpace().distance(ips.front().q, ips.back().q));
            row.seconds.push_back(stats.seconds);
            planners::ManipulationPathGeometric geometric(ss->getSpaceInformation(), path, 0.0);
            row.valid += geometric.check();
            std::ostringstream json;
            path.writeJson(json, 0.005);
            const path_checker::CheckReport report = checker.check(path_checker::readPathJson(json.str()));
            const bool ok = report.ok && report.collisionStates == 0 && report.maxJump <= 0.01 && report.startOk &&
                            report.goalOk;
            row.checkerValid += ok;
            if (!ok)
                std::cerr << name << " run " << i << ": the checker refuses the optimized path:\n" << report.message << "\n";
            const auto limits = planners::TimingLimits::fromDevice(*problem.device, scenario.timing.acceleration,
                                                                   scenario.timing.velocity);
            row.duration.push_back(planners::timeParameterize(path, limits, problem.collisionStep).duration());
            std::cout << name << " run " << i << ": raw " << raw.length() << " (" << raw.segments().size()
                      << " segments), optimized " << path.length() << " (" << path.segments().size() << "), "
                      << stats.seconds << " s, trajectory " << row.duration.back() << " s" << std::endl;
        }
        rows.push_back(std::move(row));
    }

    std::cout << "\n" << std::left << std::setw(26) << "scenario" << std::right << std::setw(7) << "solved"
              << std::setw(9) << "raw L" << std::setw(9) << "opt L" << std::setw(8) << "ratio" << std::setw(8) << "min"
              << std::setw(10) << "straight" << std::setw(9) << "opt s" << std::setw(9) << "max s" << std::setw(7)
              << "valid" << std::setw(9) << "checker" << std::setw(11) << "duration" << "\n";
    std::ostringstream json;
    json << "{\"results\": [";
    for (std::size_t k = 0; k < rows.size(); ++k)
    {
        const Row &r = rows[k];
        const double minReduction = r.reduction.empty() ? 0.0 : *std::min_element(r.reduction.begin(), r.reduction.end());
        const double maxSeconds = r.seconds.empty() ? 0.0 : *std::max_element(r.seconds.begin(), r.seconds.end());
        std::cout << std::left << std::setw(26) << r.scenario << std::right << std::setw(4) << r.solved << "/"
                  << std::setw(2) << r.runs << std::fixed << std::setprecision(2) << std::setw(9)
                  << tools::median(r.raw) << std::setw(9) << tools::median(r.optimized) << std::setw(8)
                  << tools::median(r.reduction) << std::setw(8) << minReduction << std::setw(10)
                  << tools::median(r.straight) << std::setprecision(3) << std::setw(9) << tools::median(r.seconds)
                  << std::setw(9) << maxSeconds << std::setw(7) << r.valid << std::setw(9) << r.checkerValid
                  << std::setprecision(2) << std::setw(11) << tools::median(r.duration) << std::defaultfloat << "\n";
        json << (k ? ", " : "") << "{\"scenario\": \"" << r.scenario << "\", \"runs\": " << r.runs
             << ", \"solved\": " << r.solved << ", \"median_length\": " << tools::median(r.raw)
             << ", \"median_optimized_length\": " << tools::median(r.optimized)
             << ", \"median_reduction\": " << tools::median(r.reduction) << ", \"min_reduction\": " << minReduction
             << ", \"median_straight_distance\": " << tools::median(r.straight)
             << ", \"median_optimize_s\": " << tools::median(r.seconds) << ", \"max_optimize_s\": " << maxSeconds
             << ", \"valid\": " << r.valid << ", \"checker_valid\": " << r.checkerValid
             << ", \"median_duration_s\": " << tools::median(r.duration) << "}";
    }
    json << "], \"samples\": " << samples << ", \"seed\": " << seed << "}";
    std::cout << "(ratio: raw / optimized length per path, median and minimum; straight: configuration distance\n"
                 " from start to goal; opt s: optimization time; valid: PathGeometric::check() of the optimized path;\n"
                 " checker: the independent path checker; duration: the time-parameterized trajectory, s)\n";
    std::cout << json.str() << std::endl;
    return 0;
}
