/* bench_constrained_planning — RRTConnect on ompl::base::ProjectedStateSpace against RRTConnect
 * on ompl_manip's ContinuousProjectedStateSpace, same problems, same constraint, same validity
 * checker, same delta, lambda, tolerance and iteration limit: only the class name of the space
 * differs.
 *
 *   bench_constrained_planning [--runs N] [--time T] [--out DIR] [--seed S] [--problems LIST]
 *
 *   --runs N      runs per planner and problem (default 50)
 *   --time T      time limit of one run in seconds (default 5)
 *   --out DIR     results directory (default results/)
 *   --seed S      ompl::RNG seed (default 1)
 *   --problems L  comma-separated subset of sphere,chain,ur5 (default all)
 *
 * Problems (benchmarks/problems/ConstrainedProblems.h): (a) the sphere with three obstacle
 * bands, (b) a 5-link planar chain whose tip stays on a line, among discs, (c) the UR5 welding
 * task (gripper on a horizontal line with a fixed orientation) in the UR5 table scene.
 *
 * Every problem is one ompl::tools::Benchmark experiment with two planners,
 * "RRTConnect_Projected" and "RRTConnect_ContinuousProjected" (each planner is benchmarked on
 * its own SimpleSetup — OMPL binds a Benchmark to one SpaceInformation — and the second
 * planner's data is appended to the first experiment before the log is written by OMPL's own
 * writer). The post-run event densifies every exact solution (each edge replaced by the
 * space's own geodesic, as PathGeometric::interpolate does) and adds these run properties:
 *   "max constraint violation REAL"  max ‖F‖ over the densified states
 *   "max chord violation REAL"       max ‖F‖ on the straight steps between them
 *   "largest step REAL"              longest step between consecutive densified states
 *   "branch jumps INTEGER"           steps longer than lambda * delta (jumps between branches)
 *   "discontinuities INTEGER"        steps that do not refine: bisected 3 times with projected
 *                                    midpoints, a half keeps > 3/4 of its parent (or a projection
 *                                    fails): a jump between branches shorter than lambda * delta
 *   "unreached edges INTEGER"        solution edges whose geodesic stopped short
 *   "densified states INTEGER"
 * and, for ContinuousProjectedStateSpace, its counters "geodesics INTEGER",
 * "refused geodesics INTEGER" and "largest geodesic step REAL" (per run: the pre-run event
 * calls clear()).
 *
 * Output under DIR: constrained_<problem>.log (one per problem), bench_constrained_planning.db
 * (ompl_benchmark_statistics on those logs, if the tool is installed), and
 * bench_constrained_planning.json. Last line of stdout: {"ours_success", "ompl_success",
 * "ours_median_s", "ompl_median_s", "ours_branch_jumps", "ompl_branch_jumps"} over all
 * problems: success = fraction of runs with an exact solution, medians of the solve time of
 * every run (a failed run counts with its time, i.e. the limit), branch jumps = runs whose
 * densified solution has at least one jump.
 */
#include "problems/ConstrainedProblems.h"
#include "common/BenchmarkTools.h"
#include "common/ComparisonBenchmark.h"

#include <ompl_manip/spaces/ContinuousProjectedStateSpace.h>

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace ompl_manip;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace
{
    enum class SpaceKind
    {
        Projected,
        ContinuousProjected
    };

    const char *kindName(SpaceKind kind)
    {
        return kind == SpaceKind::Projected ? "Projected" : "ContinuousProjected";
    }

    /** One problem set up on one kind of space, the way OMPL's constrained demos do it. */
    struct Setup
    {
        std::shared_ptr<ob::ConstrainedStateSpace> space;
        std::shared_ptr<ob::ConstrainedSpaceInformation> si;
        std::unique_ptr<og::SimpleSetup> ss;
        std::shared_ptr<og::RRTConnect> planner;
    };

    Setup makeSetup(const benchmarks::ConstrainedProblem &problem, SpaceKind kind)
    {
        Setup s;
        auto ambient = problem.makeAmbientSpace();
        if (kind == SpaceKind::Projected)
            s.space = std::make_shared<ob::ProjectedStateSpace>(ambient, problem.constraint);
        else
            s.space = std::make_shared<spaces::ContinuousProjectedStateSpace>(ambient, problem.constraint);
        s.si = std::make_shared<ob::ConstrainedSpaceInformation>(s.space);
        s.ss = std::make_unique<og::SimpleSetup>(s.si);
        s.space->setDelta(problem.delta);
        s.space->setLambda(problem.lambda);
        s.ss->setStateValidityChecker(problem.makeValidityChecker(s.si));
        ob::ScopedState<> start(s.space), goal(s.space);
        start->as<ob::ConstrainedStateSpace::StateType>()->copy(problem.start);
        goal->as<ob::ConstrainedStateSpace::StateType>()->copy(problem.goal);
        s.ss->setStartAndGoalStates(start, goal);
        s.planner = std::make_shared<og::RRTConnect>(s.si);
        s.planner->setName(std::string("RRTConnect_") + kindName(kind));
        if (problem.range > 0.0)
            s.planner->setRange(problem.range);
        s.ss->setPlanner(s.planner);
        s.ss->setup();
        return s;
    }

    struct RunRecord
    {
        bool solved;
        double time;
        bool jump;
        bool discontinuous;
        double violation;
    };

    struct Summary
    {
        std::vector<RunRecord> runs;
        double maxViolation{0.0}, maxChordViolation{0.0}, largestStep{0.0};
        std::size_t geodesics{0}, refused{0};
    };

    Summary summarize(const ot::Benchmark::PlannerExperiment &planner)
    {
        Summary s;
        for (const auto &run : planner.runs)
        {
            const bool solved = benchmarks::runProperty<int>(run, "solved BOOLEAN", 0) != 0 &&
                                benchmarks::runProperty<int>(run, "approximate solution BOOLEAN", 0) == 0;
            RunRecord r{solved, benchmarks::runProperty<double>(run, "time REAL", 0.0),
                        benchmarks::runProperty<long>(run, "branch jumps INTEGER", 0) > 0,
                        benchmarks::runProperty<long>(run, "discontinuities INTEGER", 0) > 0,
                        benchmarks::runProperty<double>(run, "max constraint violation REAL", 0.0)};
            s.runs.push_back(r);
            if (solved)
            {
                s.maxViolation = std::max(s.maxViolation, r.violation);
                s.maxChordViolation = std::max(s.maxChordViolation, benchmarks::runProperty<double>(run, "max chord violation REAL", 0.0));
                s.largestStep = std::max(s.largestStep, benchmarks::runProperty<double>(run, "largest step REAL", 0.0));
            }
            s.geodesics += benchmarks::runProperty<std::size_t>(run, "geodesics INTEGER", 0);
            s.refused += benchmarks::runProperty<std::size_t>(run, "refused geodesics INTEGER", 0);
        }
        return s;
    }

    std::string toString(double v)
    {
        std::ostringstream out;
        out << std::setprecision(10) << v;
        return out.str();
    }

    void usage(const char *program)
    {
        std::cerr << "usage: " << program
                  << " [--runs N] [--time SECONDS] [--out DIR] [--seed S] [--problems sphere,chain,ur5]\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    unsigned int runs = 50;
    double timeLimit = 5.0;
    std::string out = "results";
    unsigned long seed = 1;
    std::string problemList = "sphere,chain,ur5";
    for (int i = 1; i < argc; ++i)
    {
        const bool hasValue = i + 1 < argc;
        if (!std::strcmp(argv[i], "--runs") && hasValue)
            runs = static_cast<unsigned int>(std::strtoul(argv[++i], nullptr, 10));
        else if (!std::strcmp(argv[i], "--time") && hasValue)
            timeLimit = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--out") && hasValue)
            out = argv[++i];
        else if (!std::strcmp(argv[i], "--seed") && hasValue)
            seed = std::strtoul(argv[++i], nullptr, 10);
        else if (!std::strcmp(argv[i], "--problems") && hasValue)
            problemList = argv[++i];
        else
        {
            usage(argv[0]);
            return 2;
        }
    }
    if (runs == 0 || !(timeLimit > 0.0))
    {
        std::cerr << "--runs must be positive and --time a positive number of seconds\n";
        return 2;
    }
    ompl::RNG::setSeed(seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::filesystem::create_directories(out);

    std::vector<benchmarks::ConstrainedProblem> problems;
    std::vector<std::string> tags;
    std::stringstream list(problemList);
    for (std::string tag; std::getline(list, tag, ',');)
    {
        if (tag == "sphere")
            problems.push_back(benchmarks::sphereProblem());
        else if (tag == "chain")
            problems.push_back(benchmarks::planarChainProblem());
        else if (tag == "ur5")
            problems.push_back(benchmarks::ur5WeldingProblem());
        else
        {
            std::cerr << "unknown problem '" << tag << "' (expected sphere, chain or ur5)\n";
            return 2;
        }
        tags.push_back(tag);
    }

    // No simplification: the measured path is the planner's own solution.
    const ot::Benchmark::Request request(timeLimit, 4096.0, runs, 0.05, false, false, false);
    std::vector<std::string> logs;
    std::vector<std::pair<std::string, std::array<Summary, 2>>> table;
    for (std::size_t p = 0; p < problems.size(); ++p)
    {
        const auto &problem = problems[p];
        std::array<Setup, 2> setups = {makeSetup(problem, SpaceKind::Projected),
                                       makeSetup(problem, SpaceKind::ContinuousProjected)};
        benchmarks::ComparisonBenchmark first(*setups[0].ss, problem.name);
        ot::Benchmark second(*setups[1].ss, problem.name);
        std::array<ot::Benchmark *, 2> benches = {&first, &second};
        for (std::size_t k = 0; k < 2; ++k)
        {
            auto space = setups[k].space;
            auto *ours = dynamic_cast<spaces::ContinuousProjectedStateSpace *>(space.get());
            benches[k]->addPlanner(setups[k].planner);
            benches[k]->addExperimentParameter("delta", "REAL", toString(problem.delta));
            benches[k]->addExperimentParameter("lambda", "REAL", toString(problem.lambda));
            benches[k]->addExperimentParameter("tolerance", "REAL", toString(problem.constraint->getTolerance()));
            benches[k]->setPreRunEvent([space](const ob::PlannerPtr &) { space->clear(); });
            benches[k]->setPostRunEvent([space, ours](const ob::PlannerPtr &planner, ot::Benchmark::RunProperties &run) {
                if (ours != nullptr)
                {
                    // Before measuring: the measurement computes geodesics too.
                    run["geodesics INTEGER"] = std::to_string(ours->getGeodesicCount());
                    run["refused geodesics INTEGER"] = std::to_string(ours->getRefusedGeodesicCount());
                    run["largest geodesic step REAL"] = toString(ours->getLargestStep());
                }
                const ob::ProblemDefinitionPtr &pdef = planner->getProblemDefinition();
                if (!pdef->hasExactSolution())
                    return;
                auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
                if (!path)
                    return;
                const benchmarks::PathQuality q =
                    benchmarks::measurePath(*space, *path, space->getLambda() * space->getDelta());
                run["max constraint violation REAL"] = toString(q.maxViolation);
                run["max chord violation REAL"] = toString(q.maxChordViolation);
                run["largest step REAL"] = toString(q.largestStep);
                run["branch jumps INTEGER"] = std::to_string(q.jumps);
                run["discontinuities INTEGER"] = std::to_string(q.discontinuities);
                run["unreached edges INTEGER"] = std::to_string(q.unreachedEdges);
                run["densified states INTEGER"] = std::to_string(q.states);
            });
            std::cerr << "== " << problem.name << ": RRTConnect on " << kindName(SpaceKind(k)) << "StateSpace, "
                      << runs << " runs of at most " << timeLimit << " s" << std::endl;
            benches[k]->benchmark(request);
        }
        std::array<Summary, 2> summaries = {summarize(first.getRecordedExperimentData().planners.at(0)),
                                            summarize(second.getRecordedExperimentData().planners.at(0))};
        first.appendPlannersOf(second);
        const std::string log = out + "/constrained_" + tags[p] + ".log";
        if (!first.saveResultsToFile(log.c_str()))
        {
            std::cerr << "cannot write " << log << "\n";
            return 1;
        }
        logs.push_back(log);
        table.emplace_back(problem.name, std::move(summaries));
    }

    // The database (Planner Arena's format).
    const std::string db = out + "/bench_constrained_planning.db";
    std::filesystem::remove(db);
    if (std::system("command -v ompl_benchmark_statistics > /dev/null 2>&1") == 0)
    {
        std::string command = "ompl_benchmark_statistics";
        for (const auto &log : logs)
            command += " '" + log + "'";
        command += " -d '" + db + "' > /dev/null";
        if (std::system(command.c_str()) != 0)
            std::cerr << "ompl_benchmark_statistics failed: " << command << "\n";
    }
    else
        std::cerr << "ompl_benchmark_statistics not found (Debian package ompl-demos): no database written\n";

    // The table.
    std::cout << std::left << std::setw(14) << "problem" << std::setw(31) << "space" << std::right << std::setw(9)
              << "success" << std::setw(11) << "median s" << std::setw(12) << "max |F|" << std::setw(12)
              << "chord |F|" << std::setw(11) << "max step" << std::setw(7) << "jumps" << std::setw(9) << "discont" << std::setw(15) << "refused"
              << "\n";
    std::array<std::vector<double>, 2> times;
    std::array<std::size_t, 2> solved = {0, 0}, total = {0, 0}, jumps = {0, 0}, discontinuous = {0, 0};
    for (const auto &row : table)
        for (std::size_t k = 0; k < 2; ++k)
        {
            const Summary &s = row.second[k];
            std::vector<double> t;
            std::size_t ok = 0, withJump = 0, withDiscontinuity = 0;
            for (const RunRecord &r : s.runs)
            {
                t.push_back(r.time);
                ok += r.solved;
                withJump += r.solved && r.jump;
                withDiscontinuity += r.solved && r.discontinuous;
            }
            times[k].insert(times[k].end(), t.begin(), t.end());
            solved[k] += ok;
            total[k] += s.runs.size();
            jumps[k] += withJump;
            discontinuous[k] += withDiscontinuity;
            std::ostringstream refused;
            if (k == 1)
                refused << s.refused << "/" << s.geodesics;
            else
                refused << "-";
            std::cout << std::left << std::setw(14) << row.first << std::setw(31)
                      << (std::string(kindName(SpaceKind(k))) + "StateSpace") << std::right << std::fixed
                      << std::setprecision(2) << std::setw(9) << (s.runs.empty() ? 0.0 : double(ok) / s.runs.size())
                      << std::setprecision(4) << std::setw(11) << benchmarks::median(t) << std::scientific << std::setprecision(2)
                      << std::setw(12) << s.maxViolation << std::setw(12) << s.maxChordViolation << std::fixed
                      << std::setprecision(4) << std::setw(11) << s.largestStep << std::setw(7) << withJump
                      << std::setw(9) << withDiscontinuity << std::setw(15) << refused.str() << "\n";
        }
    std::cout << "(success: fraction of runs with an exact solution; median s: solve time of every run; max |F|,\n"
                 " chord |F|, max step: over the densified solutions; jumps: runs with a step > lambda*delta;\n"
                 " discont: runs with a step that does not refine (a jump shorter than lambda*delta);\n"
                 " refused: geodesics the projector refused / computed, over all runs)\n";

    auto fraction = [](std::size_t a, std::size_t b) { return b ? double(a) / double(b) : 0.0; };
    std::ostringstream json;
    json << std::setprecision(6) << "{\"ours_success\": " << fraction(solved[1], total[1])
         << ", \"ompl_success\": " << fraction(solved[0], total[0]) << ", \"ours_median_s\": " << benchmarks::median(times[1])
         << ", \"ompl_median_s\": " << benchmarks::median(times[0]) << ", \"ours_branch_jumps\": " << jumps[1]
         << ", \"ompl_branch_jumps\": " << jumps[0] << ", \"ours_discontinuities\": " << discontinuous[1]
         << ", \"ompl_discontinuities\": " << discontinuous[0] << ", \"runs\": " << runs << ", \"time_limit_s\": " << timeLimit
         << ", \"problems\": " << problems.size() << "}";
    std::ofstream(out + "/bench_constrained_planning.json") << json.str() << "\n";
    std::cout << json.str() << std::endl;
    return 0;
}
