/* bench_path_optimization — issue 16: manipulation path optimization and time parameterization on
 * the main job's scenario (ur5_ball_in_box), the pick-and-place scenario and the 7-DoF arm's
 * pick-and-place (benchmarks/scenarios/).
 *
 *   bench_path_optimization [--samples N] [--seed S] [--planner-defaults]
 *                           (default 20 paths per scenario, seed 1)
 *
 * ompl::RNG is seeded once with S; for each scenario and run the scenario's first planner (MRRT)
 * solves within the scenario's time limit, with the scenario's parameters or, with
 * --planner-defaults, MRRT's defaults (no local targets: the longer paths a new user gets from a
 * scenario that sets none); its path is optimized by planners::ManipulationPathOptimizer with a budget of the
 * scenario's `optimize` seconds (1 s by default), then time-parameterized (URDF velocity limits, the
 * scenario's `timing`). Per scenario, medians over the solved runs: raw and optimized length
 * (ManipulationPath::length, configuration distance along the interpolation points, which is the
 * OMPL PathGeometric length), the reduction raw / optimized, the straight configuration distance
 * from start to goal (a lower bound of any path's length), the length of the polyline from the start
 * through the configurations the optimizer keeps (the junctions of the way-point chains between two
 * states: pre-grasp, grasp, pre-placement, …) to the goal (a lower bound of any path that keeps
 * the raw path's transitions), optimization time (and its maximum),
 * trajectory duration. Validity of every optimized path, two ways: OMPL's PathGeometric::check()
 * of the optimized ManipulationPathGeometric (the library's motion validator), and the
 * independent path checker of the tests (tests/support/PathChecker: its own URDF parsing, FK,
 * residuals, FCL), on the path densified at 0.005.
 * Last line: {"results": [{"scenario", "runs", "solved", "median_length", "median_optimized_length",
 * "median_reduction", "min_reduction", "median_straight_distance", "median_kept_bound", "median_optimize_s",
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
        std::vector<double> raw, optimized, reduction, straight, kept, seconds, duration;
    };
}  // namespace

int main(int argc, char **argv)
{
    std::size_t samples = 20;
    unsigned long seed = 1;
    bool plannerDefaults = false;
    std::vector<char *> args;
    for (int i = 0; i < argc; ++i)
        if (std::string(argv[i]) == "--planner-defaults")
            plannerDefaults = true;
        else
            args.push_back(argv[i]);
    if (!benchmarks::parseSamplesAndSeed(static_cast<int>(args.size()), args.data(), samples, seed))
        return 2;
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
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
            tools::ScenarioWorld world(tools::loadScenario(file));
            const tools::Scenario &scenario = world.scenario();
            tools::PlannerSpec spec = scenario.planners.front();
            if (plannerDefaults)
                spec.parameters.clear();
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
            const auto &cs = path.space()->configurationSpace();
            row.straight.push_back(cs.distance(ips.front().q, ips.back().q));
            {
                // Start, the chain junctions between two segments (in a way-point state both enter or
                // leave), goal.
                const auto &g = path.space()->graph();
                constraints::FunctionWorkspace fws;
                Eigen::VectorXd previous = ips.front().q;
                double bound = 0.0;
                const auto &segments = path.segments();
                for (std::size_t k = 0; k + 1 < segments.size(); ++k)
                {
                    const auto &A = g.transition(segments[k].transition), &B = g.transition(segments[k + 1].transition);
                    for (int W : {A.origin, A.destination})
                        if (g.state(W).waypoint && (B.origin == W || B.destination == W) &&
                            g.contains(W, segments[k].last(), fws, 1e-4))
                        {
                            bound += cs.distance(previous, segments[k].last());
                            previous = segments[k].last();
                            break;
                        }
                }
                row.kept.push_back(bound + cs.distance(previous, ips.back().q));
            }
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
                      << stats.seconds << " s (" << stats.attempts << " attempts: " << stats.shortcuts << " shortcuts, "
                      << stats.partialShortcuts << " partial, " << stats.turnShifts << " turns, " << stats.merges
                      << " merges, " << stats.rejectedWalks << " walks refused), trajectory " << row.duration.back() << " s"
                      << std::endl;
        }
        rows.push_back(std::move(row));
    }

    std::cout << "\n" << std::left << std::setw(26) << "scenario" << std::right << std::setw(7) << "solved"
              << std::setw(9) << "raw L" << std::setw(9) << "opt L" << std::setw(8) << "ratio" << std::setw(8) << "min"
              << std::setw(10) << "straight" << std::setw(8) << "kept" << std::setw(9) << "opt s" << std::setw(9) << "max s" << std::setw(7)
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
                  << tools::median(r.straight) << std::setw(8) << tools::median(r.kept) << std::setprecision(3)
                  << std::setw(9) << tools::median(r.seconds)
                  << std::setw(9) << maxSeconds << std::setw(7) << r.valid << std::setw(9) << r.checkerValid
                  << std::setprecision(2) << std::setw(11) << tools::median(r.duration) << std::defaultfloat << "\n";
        json << (k ? ", " : "") << "{\"scenario\": \"" << r.scenario << "\", \"runs\": " << r.runs
             << ", \"solved\": " << r.solved << ", \"median_length\": " << tools::median(r.raw)
             << ", \"median_optimized_length\": " << tools::median(r.optimized)
             << ", \"median_reduction\": " << tools::median(r.reduction) << ", \"min_reduction\": " << minReduction
             << ", \"median_straight_distance\": " << tools::median(r.straight)
             << ", \"median_kept_bound\": " << tools::median(r.kept)
             << ", \"median_optimize_s\": " << tools::median(r.seconds) << ", \"max_optimize_s\": " << maxSeconds
             << ", \"valid\": " << r.valid << ", \"checker_valid\": " << r.checkerValid
             << ", \"median_duration_s\": " << tools::median(r.duration) << "}";
    }
    json << "], \"samples\": " << samples << ", \"seed\": " << seed
         << ", \"planner_parameters\": \"" << (plannerDefaults ? "defaults" : "scenario") << "\"}";
    std::cout << "(ratio: raw / optimized length per path, median and minimum; straight: configuration distance\n"
                 " from start to goal; kept: length of the polyline through the chain junctions the optimizer keeps; opt s: optimization time; valid: PathGeometric::check() of the optimized path;\n"
                 " checker: the independent path checker; duration: the time-parameterized trajectory, s)\n";
    std::cout << json.str() << std::endl;
    return 0;
}
