#include "ompl_manip/tools/BenchmarkRunner.h"

#include "ompl_manip/planners/MRRT.h"
#include "ompl_manip/planners/ManipulationPathOptimizer.h"
#include "ompl_manip/tools/ComparisonBenchmark.h"
#include "ompl_manip/tools/ScenarioPlanners.h"
#include "ompl_manip/tools/ScenarioWorld.h"

#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <stdexcept>

namespace ompl_manip
{
    namespace tools
    {
        namespace
        {
            namespace ot = ompl::tools;

            const char *const plannerPrefixes[] = {"geometric_", "control_"};

            std::string jsonNumber(double v)
            {
                if (!std::isfinite(v))
                    return "null";
                std::ostringstream out;
                out << std::setprecision(6) << v;
                return out.str();
            }

            std::string toText(double v)
            {
                std::ostringstream out;
                out << std::setprecision(10) << v;
                return out.str();
            }

            /** The planners of one guidance: one setup, one Benchmark. */
            struct Group
            {
                affordance::Guidance guidance;
                std::vector<std::size_t> planners;  // indices into the scenario's planners
                ompl::geometric::SimpleSetupPtr setup;
                std::unique_ptr<ot::Benchmark> benchmark;
            };
        }  // namespace

        bool runSolvedExactly(const ot::Benchmark::RunProperties &run)
        {
            return runProperty<int>(run, "solved BOOLEAN", 0) != 0 &&
                   runProperty<int>(run, "approximate solution BOOLEAN", 0) == 0;
        }

        std::string plannerDisplayName(const std::string &logName)
        {
            for (const char *prefix : plannerPrefixes)
            {
                const std::string p(prefix);
                if (logName.compare(0, p.size(), p) == 0)
                    return logName.substr(p.size());
            }
            return logName;
        }

        PlannerBenchmarkResult summarizePlannerRuns(const ot::Benchmark::PlannerExperiment &planner)
        {
            PlannerBenchmarkResult r;
            r.planner = plannerDisplayName(planner.name);
            std::vector<double> times, lengths, optimized, optimizeTimes;
            double nodes = 0.0;
            for (const auto &run : planner.runs)
            {
                ++r.runs;
                r.solved += runSolvedExactly(run);
                if (runSolvedExactly(run))
                {
                    const double l = runProperty<double>(run, "solution length REAL", -1.0);
                    if (l >= 0.0)
                    {
                        lengths.push_back(l);
                        optimized.push_back(runProperty<double>(run, "simplified solution length REAL", l));
                        optimizeTimes.push_back(runProperty<double>(run, "simplification time REAL", 0.0));
                    }
                }
                // Every run counts, solved or not (an unsolved run with the time OMPL recorded).
                times.push_back(runProperty<double>(run, "time REAL", 0.0));
                nodes += runProperty<double>(run, "graph states INTEGER", 0.0);
            }
            if (r.runs)
            {
                r.success = double(r.solved) / double(r.runs);
                r.meanNodes = nodes / double(r.runs);
                double sum = 0.0;
                for (double t : times)
                    sum += t;
                r.meanTime = sum / double(r.runs);
            }
            r.medianTime = median(times);
            r.medianLength = median(lengths);
            r.medianOptimizedLength = median(optimized);
            r.medianOptimizeTime = median(optimizeTimes);
            return r;
        }

        std::string jsonString(const std::string &text)
        {
            std::string out = "\"";
            for (unsigned char c : text)
            {
                switch (c)
                {
                    case '"':
                        out += "\\\"";
                        break;
                    case '\\':
                        out += "\\\\";
                        break;
                    case '\n':
                        out += "\\n";
                        break;
                    case '\t':
                        out += "\\t";
                        break;
                    case '\r':
                        out += "\\r";
                        break;
                    default:
                        if (c < 0x20)
                        {
                            char buffer[8];
                            std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
                            out += buffer;
                        }
                        else
                            out += static_cast<char>(c);
                }
            }
            return out + "\"";
        }

        std::string BenchmarkResult::json() const
        {
            std::ostringstream out;
            out << "{\"scenario\": " << jsonString(scenario) << ", \"results\": [";
            for (std::size_t i = 0; i < planners.size(); ++i)
            {
                const PlannerBenchmarkResult &p = planners[i];
                out << (i ? ", " : "") << "{\"planner\": " << jsonString(p.planner)
                    << ", \"success\": " << jsonNumber(p.success) << ", \"median_s\": " << jsonNumber(p.medianTime)
                    << ", \"mean_nodes\": " << jsonNumber(p.meanNodes) << ", \"mean_s\": " << jsonNumber(p.meanTime)
                    << ", \"runs\": " << p.runs << ", \"solved\": " << p.solved << ", \"type\": " << jsonString(p.type)
                    << ", \"graph\": " << jsonString(p.graph) << ", \"median_length\": " << jsonNumber(p.medianLength)
                    << ", \"median_optimized_length\": " << jsonNumber(p.medianOptimizedLength)
                    << ", \"median_optimize_s\": " << jsonNumber(p.medianOptimizeTime) << "}";
            }
            out << "], \"runs\": " << runs << ", \"time_limit_s\": " << jsonNumber(timeLimit)
                << ", \"optimize_s\": " << jsonNumber(optimizeTime) << ", \"seed\": " << seed
                << "}";
            return out.str();
        }

        static void optimizeRun(const ompl::base::PlannerPtr &planner, double seconds, ot::Benchmark::RunProperties &run)
        {
            const ompl::base::ProblemDefinitionPtr &pdef = planner->getProblemDefinition();
            if (!pdef || !pdef->hasSolution())
                return;
            const auto ptc = ompl::base::timedPlannerTerminationCondition(seconds);
            const auto started = ompl::time::now();
            if (!planners::optimizeSolutionPath(pdef, ptc))
            {
                // Not a manipulation path: OMPL's simplifier, under the same budget.
                auto path = std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath());
                if (!path)
                    return;
                // atLeastOnce false: the budget holds (OMPL's first round alone took minutes on the humanoid).
                ompl::geometric::PathSimplifier simplifier(planner->getSpaceInformation(), pdef->getGoal());
                simplifier.simplify(*path, ptc, false);
            }
            const double used = ompl::time::seconds(ompl::time::now() - started);
            auto path = std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath());
            if (!path)
                return;
            // As ompl::tools::Benchmark records its own simplification.
            run["simplification time REAL"] = toText(used);
            run["simplified solution length REAL"] = toText(path->length());
            run["simplified solution smoothness REAL"] = toText(path->smoothness());
            run["simplified solution clearance REAL"] = toText(path->clearance());
            run["simplified solution segments INTEGER"] = std::to_string(path->getStateCount() - 1);
            run["simplified correct solution BOOLEAN"] = std::to_string(path->check());
            const ompl::base::StateSpacePtr &space = planner->getSpaceInformation()->getStateSpace();
            const unsigned int factor = space->getValidSegmentCountFactor();
            space->setValidSegmentCountFactor(factor * 4);
            run["simplified correct solution strict BOOLEAN"] = std::to_string(path->check());
            space->setValidSegmentCountFactor(factor);
        }

        BenchmarkRunner::BenchmarkRunner(ScenarioWorld &world, BenchmarkOptions options)
          : world_(world), options_(std::move(options))
        {
        }

        BenchmarkResult BenchmarkRunner::run()
        {
            const Scenario &scenario = world_.scenario();
            const unsigned int runs = options_.runs.value_or(scenario.runs);
            const double timeLimit = options_.timeLimit.value_or(scenario.timeLimit);
            const double optimizeTime = options_.optimizeTime.value_or(scenario.optimizeTime);
            if (!(optimizeTime >= 0.0) || !std::isfinite(optimizeTime))
                throw std::invalid_argument("benchmark of '" + scenario.name + "': the optimization time must be 0 or a "
                                            "positive number of seconds, not " + toText(optimizeTime));
            if (runs == 0)
                throw std::invalid_argument("benchmark of '" + scenario.name + "': the run count must be positive");
            if (!(timeLimit > 0.0) || !std::isfinite(timeLimit))
                throw std::invalid_argument("benchmark of '" + scenario.name + "': the time limit must be a positive "
                                            "number of seconds, not " + toText(timeLimit));
            if (scenario.planners.empty())
                throw std::invalid_argument("benchmark of '" + scenario.name + "': the scenario has no planner");

            if (options_.seed)
            {
                if (*options_.seed < 1 || *options_.seed > ScenarioLimits::maxSeed)
                    throw std::invalid_argument("benchmark of '" + scenario.name + "': the seed must be between 1 and " +
                                                std::to_string(ScenarioLimits::maxSeed) + ", not " +
                                                std::to_string(*options_.seed));
                ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(*options_.seed));
                if (ompl::RNG::getSeed() != *options_.seed)
                    throw std::invalid_argument("benchmark of '" + scenario.name + "': the seed " +
                                                std::to_string(*options_.seed) +
                                                " could not be applied: OMPL's random number generation had already "
                                                "started (seed OMPL before building the ScenarioWorld)");
            }

            std::string directory = options_.outputDirectory;
            if (directory.empty())
                directory = scenario.output.empty() ? std::string(".") : scenario.output;
            std::filesystem::create_directories(directory);
            const std::string base = (std::filesystem::path(directory) / scenario.name).string();

            // The planners grouped by guidance, groups in the order of their first planner.
            std::vector<Group> groups;
            for (std::size_t i = 0; i < scenario.planners.size(); ++i)
            {
                const affordance::Guidance g = scenario.planners[i].graph;
                auto it = std::find_if(groups.begin(), groups.end(), [g](const Group &group) { return group.guidance == g; });
                if (it == groups.end())
                {
                    groups.push_back(Group{g, {}, nullptr, nullptr});
                    it = groups.end() - 1;
                }
                it->planners.push_back(i);
            }

            // Progress: one line per run, counted over every run of every planner.
            const std::size_t totalRuns = std::size_t(runs) * scenario.planners.size();
            std::size_t nameWidth = 0;
            for (const PlannerSpec &spec : scenario.planners)
                nameWidth = std::max(nameWidth, spec.name.size());
            std::size_t done = 0;
            const auto started = std::chrono::steady_clock::now();
            auto postRun = [&](const ompl::base::PlannerPtr &planner, ot::Benchmark::RunProperties &run) {
                // As OMPL simplifies: every run with a solution path, exact or approximate.
                if (optimizeTime > 0.0)
                    optimizeRun(planner, optimizeTime, run);
                ++done;
                if (!options_.progress)
                    return;
                const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
                std::ostringstream line;
                line << "[run " << done << "/" << totalRuns << "] " << std::left << std::setw(int(nameWidth))
                     << planner->getName() << std::right << "  " << std::setw(8)
                     << (runSolvedExactly(run) ? "solved" : "unsolved") << "  " << std::fixed << std::setprecision(3)
                     << runProperty<double>(run, "time REAL", 0.0) << " s  (elapsed " << std::setprecision(1) << elapsed
                     << " s)\n";
                *options_.progress << line.str() << std::flush;
            };

            ComparisonBenchmark *merged = nullptr;
            std::vector<std::string> logNames;
            for (const PlannerSpec &spec : scenario.planners)
                logNames.push_back("geometric_" + spec.name);
            for (Group &group : groups)
            {
                const ManipulationProblem problem = world_.problem(group.guidance);
                group.setup = makeGraphSetup(problem);
                const ompl::base::SpaceInformationPtr &si = group.setup->getSpaceInformation();
                if (!merged)
                {
                    auto first = std::make_unique<ComparisonBenchmark>(*group.setup, scenario.name);
                    merged = first.get();
                    group.benchmark = std::move(first);
                }
                else
                    group.benchmark = std::make_unique<ot::Benchmark>(*group.setup, scenario.name);
                for (std::size_t i : group.planners)
                {
                    ompl::base::PlannerPtr planner = makePlanner(scenario.planners[i], si, scenario.file);
                    if (!group.setup->getPlanner())
                        group.setup->setPlanner(planner);
                    group.benchmark->addPlanner(planner);
                }
                group.setup->setup();
                // Every run starts alike: the planner cleared and, for a goal region, its samples forgotten
                // and its sampling thread restarted on a seed of the run's own (from OMPL's sequence).
                auto region = std::dynamic_pointer_cast<graph::GraphGoalRegion>(
                    group.setup->getProblemDefinition()->getGoal());
                auto seeds = std::make_shared<ompl::RNG>();
                group.benchmark->setPreRunEvent([region, seeds](const ompl::base::PlannerPtr &planner) {
                    planner->clear();
                    if (region)
                        region->restart(static_cast<std::uint_fast32_t>(seeds->uniformInt(1, 1 << 30)));
                });
                group.benchmark->setPostRunEvent(postRun);

                // Experiment parameters (only the merged benchmark's reach the log).
                std::size_t crossed = 0, internal = 0;
                for (std::size_t t = 0; t < problem.graph->transitionCount(); ++t)
                {
                    crossed += problem.graph->transition(static_cast<int>(t)).isCrossedFoliation();
                    internal += problem.graph->transition(static_cast<int>(t)).internal;
                }
                const std::string prefix = std::string("graph_") + affordance::guidanceName(group.guidance) + "_";
                merged->addExperimentParameter(prefix + "states", "INTEGER", std::to_string(problem.graph->stateCount()));
                merged->addExperimentParameter(prefix + "transitions", "INTEGER",
                                               std::to_string(problem.graph->transitionCount()));
                merged->addExperimentParameter(prefix + "internal_transitions", "INTEGER", std::to_string(internal));
                merged->addExperimentParameter(prefix + "crossed_foliation_transitions", "INTEGER", std::to_string(crossed));
                if (&group == &groups.front())
                    merged->addExperimentParameter("collision_step", "REAL", toText(problem.collisionStep));
            }

            // Time limit, 4096 MB, runs, progress polled every 0.05 s, no progress bar, console output
            // not saved, and OMPL's simplification of every solution (PathSimplifier through our state
            // space: its simplified_* columns, correct_solution included, go to the database; the
            // recorded `time` stays the planner's solve time alone).
            const ot::Benchmark::Request request(timeLimit, 4096.0, runs, 0.05, false, false, false);
            if (options_.progress)
                *options_.progress << "== " << scenario.name << ": " << scenario.planners.size() << " planner(s) x "
                                   << runs << " run(s) of at most " << toText(timeLimit) << " s" << std::endl;
            for (Group &group : groups)
                group.benchmark->benchmark(request);
            for (std::size_t k = 1; k < groups.size(); ++k)
                merged->appendPlannersOf(*groups[k].benchmark);
            merged->orderPlanners(logNames);

            BenchmarkResult result;
            result.scenario = scenario.name;
            result.runs = runs;
            result.timeLimit = timeLimit;
            result.optimizeTime = optimizeTime;
            result.seed = ompl::RNG::getSeed();
            for (const auto &planner : merged->getRecordedExperimentData().planners)
            {
                PlannerBenchmarkResult r = summarizePlannerRuns(planner);
                for (const PlannerSpec &spec : scenario.planners)
                    if (spec.name == r.planner)
                    {
                        r.type = spec.type;
                        r.graph = affordance::guidanceName(spec.graph);
                    }
                result.planners.push_back(std::move(r));
            }

            result.log = base + ".log";
            if (!merged->saveResultsToFile(result.log.c_str()))
                throw std::runtime_error("cannot write the benchmark log '" + result.log + "'");

            result.jsonFile = base + ".json";
            std::ofstream json(result.jsonFile);
            json << result.json() << "\n";
            if (!json)
                throw std::runtime_error("cannot write '" + result.jsonFile + "'");
            return result;
        }
    }  // namespace tools
}  // namespace ompl_manip
