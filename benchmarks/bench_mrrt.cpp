/* bench_mrrt — Manipulation-RRT (planners::MRRT) on the hand-built manipulation problems of
 * demos/scenes/ManipulationProblems.h, against the stock OMPL planner it generalizes.
 *
 *   bench_mrrt [--runs N] [--time T] [--seed S] [--output DIR] [--problems LIST] [--mrrt-only] [--no-plots]
 *
 *   --runs N       runs per planner and problem (default 50)
 *   --time T       time limit of one run in seconds (default 30)
 *   --seed S       ompl::RNG seed (default 1)
 *   --output DIR   results directory (default results/; --out is accepted too)
 *   --problems L   comma-separated subset of planar,bottle,trivial (default all)
 *   --mrrt-only    on (a) and (b), benchmark MRRT alone (the baselines spend the whole limit)
 *   --no-plots     do not call plot_benchmark.py (found as src/cli/ExternalTools.h says)
 *
 * Experiments (one ompl::tools::Benchmark each, names without spaces since
 * ompl_benchmark_statistics keeps only the last word of an experiment name):
 *   mrrt_planar   (a) the planar 3-link arm moving a disc along a table line, and
 *   mrrt_bottle   (b) the UR5-like arm moving a bottle on the table, each on
 *                 makeGraphSetup(problem) (a SimpleSetup on the whole graph's GraphStateSpace):
 *                   "MRRT"              Manipulation-RRT, crossed-foliation transitions on
 *                   "MRRT_nocf"         the same with crossed_foliation=false
 *                   "RRTConnect_graph"  ompl::geometric::RRTConnect on the same GraphStateSpace
 *                                       (GraphMotionValidator decides which motions exist)
 *   mrrt_trivial  (c) the UR5-like arm alone around the pillar (a graph of one state, one loop
 *                 transition, no constraint):
 *                   "MRRT"              on makeGraphSetup(trivial)
 *                   "RRTConnect"        ompl::geometric::RRTConnect on the plain
 *                                       spaces::ConfigurationStateSpace of the same device
 *                 OMPL binds a Benchmark to one SimpleSetup, so each of the two setups is
 *                 benchmarked by its own Benchmark; the second one's planner data is then
 *                 appended to the first (as bench_constrained_planning does) so that one log,
 *                 written by OMPL's own writer, holds both planners of the experiment.
 *
 * Every run of an MRRT planner gets these run properties (columns of the runs table):
 *   "mrrt_nodes INTEGER"                     roadmap nodes (MRRT::nodeCount())
 *   "mrrt_components INTEGER"                connected components of the roadmap
 *   and, summed over the graph's transitions (MRRT::transitionStatistics()), from MRRT's own
 *   PlannerData properties (planners/MRRT.h; Benchmark copies them into every run):
 *   "mrrt_attempts INTEGER", "mrrt_projection_failures INTEGER",
 *   "mrrt_path_projection_failures INTEGER", "mrrt_collisions INTEGER",
 *   "mrrt_extension_successes INTEGER", "mrrt_connections INTEGER".
 *
 * Output under DIR: mrrt_<problem>.log (one per problem), bench_mrrt.db
 * (ompl_benchmark_statistics on those logs, if installed), bench_mrrt_<experiment>.png
 * (plot_benchmark.py on the database, if python3 with matplotlib is there) and bench_mrrt.json.
 * stdout: a table, then as its last line one JSON object (keys of a problem that is not
 * selected are left out): <problem>_<planner>_success (fraction 0..1 of runs with an exact
 * solution), <problem>_<planner>_median_s (median solve time over all runs), mean node counts
 * <problem>_mrrt_mean_nodes, with <planner> one of mrrt, nocf, rrtconnect.
 */
#include "ExternalTools.h"
#include "ManipulationProblems.h"
#include "common/BenchmarkTools.h"
#include "common/ComparisonBenchmark.h"

#include <ompl_manip/graph/GraphStateSpace.h>
#include <ompl_manip/planners/Interruptible.h>
#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/spaces/CollisionValidityChecker.h>
#include <ompl_manip/spaces/ConfigurationStateSpace.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

using namespace ompl_manip;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace
{
    /** The totals of MRRT's PlannerData properties (planners/MRRT.h) the table shows, in its order. */
    const std::vector<std::string> &mrrtTotals()
    {
        static const std::vector<std::string> names{"mrrt_nodes",
                                                    "mrrt_components",
                                                    "mrrt_attempts",
                                                    "mrrt_projection_failures",
                                                    "mrrt_path_projection_failures",
                                                    "mrrt_collisions",
                                                    "mrrt_extension_successes",
                                                    "mrrt_connections"};
        return names;
    }

    std::string toString(double v)
    {
        std::ostringstream out;
        out << std::setprecision(10) << v;
        return out.str();
    }

    /** Pre-run event: every run starts from an empty planner. */
    void clearPlanner(const ob::PlannerPtr &planner)
    {
        planner->clear();
    }

    /** What the recorded experiment data says about one planner. */
    struct PlannerSummary
    {
        std::string name;  // without OMPL's "geometric_" prefix
        std::size_t runs{0}, solved{0};
        double medianTime{0.0};
        double maxOverrun{-1.0};  // seconds past the limit, over unsolved runs (-1: none unsolved)
        bool isMrrt{false};
        std::map<std::string, double> means;  // mean of each MRRT counter over the runs
        double success() const
        {
            return runs ? double(solved) / double(runs) : 0.0;
        }
    };

    PlannerSummary summarize(const ot::Benchmark::PlannerExperiment &planner, double timeLimit)
    {
        PlannerSummary s;
        s.name = planner.name;
        const std::string prefix = "geometric_";
        if (s.name.compare(0, prefix.size(), prefix) == 0)
            s.name = s.name.substr(prefix.size());
        std::vector<double> times;
        std::map<std::string, double> sums;
        for (const auto &run : planner.runs)
        {
            // Success = an exact solution ("solved" is also set for approximate ones).
            const bool solved = benchmarks::runProperty<int>(run, "solved BOOLEAN", 0) != 0 &&
                                benchmarks::runProperty<int>(run, "approximate solution BOOLEAN", 0) == 0;
            ++s.runs;
            s.solved += solved;
            // Every run counts, solved or not: for an unsolved run the recorded solve time is the
            // time it was given (the time limit), so the median is an upper bound once fewer
            // than half of the runs succeed.
            times.push_back(benchmarks::runProperty<double>(run, "time REAL", 0.0));
            // How late an unsolved run stopped after its termination condition (the issue asks
            // for 10 ms at most).
            if (!solved)
                s.maxOverrun = std::max(s.maxOverrun, times.back() - timeLimit);
            if (run.count("mrrt_nodes INTEGER"))
                s.isMrrt = true;
            for (const std::string &counter : mrrtTotals())
                sums[counter] += benchmarks::runProperty<double>(run, counter + " INTEGER", 0.0);
        }
        s.medianTime = benchmarks::median(times);
        if (s.isMrrt)
            for (const auto &kv : sums)
                s.means[kv.first] = s.runs ? kv.second / double(s.runs) : 0.0;
        return s;
    }

    struct ProblemResult
    {
        std::string tag;
        std::vector<PlannerSummary> planners;
        double stopLatencyMs{-1.0};  // max delay of MRRT after an exact termination condition fired
        const PlannerSummary *find(const std::string &name) const
        {
            for (const auto &p : planners)
                if (p.name == name)
                    return &p;
            return nullptr;
        }
    };

    /** The plain SimpleSetup of a problem (no graph): its device's ConfigurationStateSpace, the
        collision validity checker at the problem's resolution, start and goals (as
        demos::makeSimpleSetup builds it for the UR5 table scene). */
    og::SimpleSetupPtr makePlainSetup(const demos::ManipulationProblem &problem)
    {
        auto cs = std::shared_ptr<const model::ConfigurationSpace>(problem.device, &problem.device->configurationSpace());
        auto space = std::make_shared<spaces::ConfigurationStateSpace>(cs);
        auto ss = std::make_shared<og::SimpleSetup>(space);
        const ob::SpaceInformationPtr &si = ss->getSpaceInformation();
        ss->setStateValidityChecker(std::make_shared<spaces::CollisionValidityChecker>(si, problem.collision));
        si->setStateValidityCheckingResolution(demos::validityResolution(problem, *si->getStateSpace()));
        ob::ScopedState<> start(space);
        space->setConfiguration(start.get(), problem.start);
        ss->setStartState(start);
        auto goals = std::make_shared<ob::GoalStates>(si);
        for (const Eigen::VectorXd &q : problem.goals)
        {
            ob::ScopedState<> goal(space);
            space->setConfiguration(goal.get(), q);
            goals->addState(goal);
        }
        ss->setGoal(goals);
        return ss;
    }

    void describeGraph(ot::Benchmark &b, const demos::ManipulationProblem &problem)
    {
        std::size_t crossed = 0;
        for (std::size_t i = 0; i < problem.graph->transitionCount(); ++i)
            crossed += problem.graph->transition(static_cast<int>(i)).isCrossedFoliation();
        b.addExperimentParameter("graph_states", "INTEGER", std::to_string(problem.graph->stateCount()));
        b.addExperimentParameter("graph_transitions", "INTEGER", std::to_string(problem.graph->transitionCount()));
        b.addExperimentParameter("crossed_foliation_transitions", "INTEGER", std::to_string(crossed));
        b.addExperimentParameter("collision_step", "REAL", toString(problem.collisionStep));
    }

    void prepare(ot::Benchmark &b)
    {
        b.setPreRunEvent(&clearPlanner);
    }

    /** How late MRRT returns after its termination condition fires. ompl::tools::Benchmark's own
        condition is only polled every min(limit / 100, 0.1) s, so its "time" of an unsolved run
        overshoots by up to 100 ms for any planner; this measures MRRT alone, with a condition that
        reads the clock at every call: 10 unsolved runs of 0.25 s (the planner given is one that
        rarely solves in that time), the largest delay in ms (-1 if every run solved). */
    double stopLatency(const og::SimpleSetupPtr &ss, const ob::PlannerPtr &planner)
    {
        const double limit = 0.25;
        double worst = -1.0;
        for (int i = 0; i < 10; ++i)
        {
            planner->clear();
            ss->getProblemDefinition()->clearSolutionPaths();
            planner->setProblemDefinition(ss->getProblemDefinition());
            const auto t0 = std::chrono::steady_clock::now();
            const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(limit));
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (status != ob::PlannerStatus::EXACT_SOLUTION)
                worst = std::max(worst, 1000.0 * (elapsed - limit));
        }
        planner->clear();
        ss->getProblemDefinition()->clearSolutionPaths();
        return worst;
    }

    /** (a), (b): MRRT, MRRT without crossed foliation and RRTConnect on one GraphStateSpace setup. */
    ProblemResult runGraphProblem(const std::string &tag, const demos::ManipulationProblem &problem,
                                  const ot::Benchmark::Request &request, const std::string &out,
                                  std::vector<std::string> &logs, bool mrrtOnly)
    {
        og::SimpleSetupPtr ss = demos::makeGraphSetup(problem);
        const ob::SpaceInformationPtr &si = ss->getSpaceInformation();
        auto mrrt = std::make_shared<planners::MRRT>(si);
        mrrt->setName("MRRT");
        auto nocf = std::make_shared<planners::MRRT>(si);
        nocf->setName("MRRT_nocf");
        nocf->setCrossedFoliation(false);
        // Its steps project long motions and its connect loop does not poll the termination condition:
        // Interruptible stops the projection in flight when the time is up (planners/Interruptible.h).
        auto rrtc = std::make_shared<planners::Interruptible<og::RRTConnect>>(si);
        rrtc->setName("RRTConnect_graph");
        ss->setPlanner(mrrt);
        ss->setup();

        ot::Benchmark b(*ss, "mrrt_" + tag);
        b.addPlanner(mrrt);
        if (!mrrtOnly)
        {
            b.addPlanner(nocf);
            b.addPlanner(rrtc);
        }
        describeGraph(b, problem);
        prepare(b);
        std::cerr << "== mrrt_" << tag << ": MRRT, MRRT_nocf, RRTConnect_graph, " << request.runCount
                  << " runs of at most " << request.maxTime << " s" << std::endl;
        b.benchmark(request);

        const std::string log = out + "/mrrt_" + tag + ".log";
        if (!b.saveResultsToFile(log.c_str()))
            throw std::runtime_error("cannot write " + log);
        logs.push_back(log);
        ProblemResult result{tag, {}};
        for (const auto &planner : b.getRecordedExperimentData().planners)
            result.planners.push_back(summarize(planner, request.maxTime));
        if (!mrrtOnly)
            result.stopLatencyMs = stopLatency(ss, nocf);
        return result;
    }

    /** (c): MRRT on the one-state graph against RRTConnect on the plain configuration space. */
    ProblemResult runTrivialProblem(const ot::Benchmark::Request &request, const std::string &out,
                                    std::vector<std::string> &logs)
    {
        const demos::ManipulationProblem problem = demos::makeUr5TrivialProblem();
        og::SimpleSetupPtr graphSetup = demos::makeGraphSetup(problem);
        auto mrrt = std::make_shared<planners::MRRT>(graphSetup->getSpaceInformation());
        mrrt->setName("MRRT");
        graphSetup->setPlanner(mrrt);
        graphSetup->setup();

        og::SimpleSetupPtr plainSetup = makePlainSetup(problem);
        auto rrtc = std::make_shared<og::RRTConnect>(plainSetup->getSpaceInformation());
        rrtc->setName("RRTConnect");
        plainSetup->setPlanner(rrtc);
        plainSetup->setup();

        benchmarks::ComparisonBenchmark first(*graphSetup, "mrrt_trivial");
        ot::Benchmark second(*plainSetup, "mrrt_trivial");
        first.addPlanner(mrrt);
        second.addPlanner(rrtc);
        for (ot::Benchmark *b : {static_cast<ot::Benchmark *>(&first), &second})
        {
            describeGraph(*b, problem);
            prepare(*b);
        }
        std::cerr << "== mrrt_trivial: MRRT on the one-state graph, " << request.runCount << " runs of at most "
                  << request.maxTime << " s" << std::endl;
        first.benchmark(request);
        std::cerr << "== mrrt_trivial: RRTConnect on the plain ConfigurationStateSpace, " << request.runCount
                  << " runs of at most " << request.maxTime << " s" << std::endl;
        second.benchmark(request);

        ProblemResult result{"trivial", {}};
        result.planners.push_back(summarize(first.getRecordedExperimentData().planners.at(0), request.maxTime));
        result.planners.push_back(summarize(second.getRecordedExperimentData().planners.at(0), request.maxTime));
        first.appendPlannersOf(second);
        const std::string log = out + "/mrrt_trivial.log";
        if (!first.saveResultsToFile(log.c_str()))
            throw std::runtime_error("cannot write " + log);
        logs.push_back(log);
        return result;
    }

    void writeDatabase(const std::vector<std::string> &logs, const std::string &db)
    {
        ompl_manip::cli::writeStatisticsDatabase(logs, db, std::cerr);
    }

    void writePlots(const std::string &db, const std::string &prefix)
    {
        if (!std::filesystem::exists(db))
            return;
        ompl_manip::cli::runPlotScript(db,
                                       {prefix, "--property", "mrrt_nodes", "--property", "mrrt_projection_failures",
                                        "--property", "mrrt_collisions"},
                                       {}, std::cerr);
    }

    void printTable(const std::vector<ProblemResult> &results)
    {
        std::cout << std::left << std::setw(9) << "problem" << std::setw(18) << "planner" << std::right << std::setw(6)
                  << "runs" << std::setw(9) << "success" << std::setw(11) << "median s" << std::setw(10) << "nodes"
                  << std::setw(7) << "comps" << std::setw(10) << "attempts" << std::setw(10) << "proj.f" << std::setw(10)
                  << "path.f" << std::setw(10) << "collis." << std::setw(10) << "ext.ok" << std::setw(9) << "conn."
                  << "\n";
        for (const ProblemResult &r : results)
            for (const PlannerSummary &p : r.planners)
            {
                std::cout << std::left << std::setw(9) << r.tag << std::setw(18) << p.name << std::right << std::setw(6)
                          << p.runs << std::fixed << std::setprecision(2) << std::setw(9) << p.success()
                          << std::setprecision(4) << std::setw(11) << p.medianTime << std::setprecision(1);
                const int widths[] = {10, 7, 10, 10, 10, 10, 10, 9};  // as the header's
                for (std::size_t k = 0; k < 8; ++k)
                    if (p.isMrrt)
                        std::cout << std::setw(widths[k]) << p.means.at(mrrtTotals()[k]);
                    else
                        std::cout << std::setw(widths[k]) << "-";
                std::cout << std::defaultfloat << "\n";
            }
        std::cout << "(success: fraction of runs with an exact solution; median s: solve time over all runs, an\n"
                     " unsolved run counting with the time limit; MRRT columns: means per run of the roadmap's nodes\n"
                     " and components and, summed over transitions, extension attempts, target projection failures,\n"
                     " path projection failures, collisions, successful extensions and connections)\n";
    }

    void usage(const char *program)
    {
        std::cerr << "usage: " << program
                  << " [--runs N] [--time SECONDS] [--seed S] [--output DIR] [--problems planar,bottle,trivial]"
                     " [--mrrt-only] [--no-plots]\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    unsigned int runs = 50;
    double timeLimit = 30.0;
    std::string out = "results";
    unsigned long seed = 1;
    std::string problemList = "planar,bottle,trivial";
    bool plots = true, mrrtOnly = false;
    // (BenchmarkTools.h's parser only knows --samples/--seed: the flags are parsed here.)
    for (int i = 1; i < argc; ++i)
    {
        const bool hasValue = i + 1 < argc;
        if (!std::strcmp(argv[i], "--runs") && hasValue)
            runs = static_cast<unsigned int>(std::strtoul(argv[++i], nullptr, 10));
        else if (!std::strcmp(argv[i], "--time") && hasValue)
            timeLimit = std::atof(argv[++i]);
        else if ((!std::strcmp(argv[i], "--output") || !std::strcmp(argv[i], "--out")) && hasValue)
            out = argv[++i];
        else if (!std::strcmp(argv[i], "--seed") && hasValue)
            seed = std::strtoul(argv[++i], nullptr, 10);
        else if (!std::strcmp(argv[i], "--problems") && hasValue)
            problemList = argv[++i];
        else if (!std::strcmp(argv[i], "--no-plots"))
            plots = false;
        else if (!std::strcmp(argv[i], "--mrrt-only"))
            mrrtOnly = true;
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
    std::vector<std::string> tags;
    std::stringstream list(problemList);
    for (std::string tag; std::getline(list, tag, ',');)
    {
        if (tag != "planar" && tag != "bottle" && tag != "trivial")
        {
            std::cerr << "unknown problem '" << tag << "' (expected planar, bottle or trivial)\n";
            return 2;
        }
        if (std::find(tags.begin(), tags.end(), tag) == tags.end())
            tags.push_back(tag);
    }
    if (tags.empty())
    {
        usage(argv[0]);
        return 2;
    }

    // Before any problem, space, sampler or planner (and so any ompl::RNG) exists.
    ompl::RNG::setSeed(seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::filesystem::create_directories(out);

    // maxMem 4096 MB, progress shown, console output not saved, and no simplification
    // (simplify=false): the recorded "time" is the planner's solve time alone, not solve +
    // path simplification.
    const ot::Benchmark::Request request(timeLimit, 4096.0, runs, 0.05, true, false, false);
    std::vector<std::string> logs;
    std::vector<ProblemResult> results;
    try
    {
        for (const std::string &tag : tags)
        {
            if (tag == "planar")
                results.push_back(runGraphProblem(tag, demos::makePlanarDiscProblem(true), request, out, logs, mrrtOnly));
            else if (tag == "bottle")
                results.push_back(runGraphProblem(tag, demos::makeUr5BottleProblem(true), request, out, logs, mrrtOnly));
            else
                results.push_back(runTrivialProblem(request, out, logs));
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "bench_mrrt: " << e.what() << "\n";
        return 1;
    }

    const std::string db = out + "/bench_mrrt.db";
    writeDatabase(logs, db);
    if (plots)
        writePlots(db, out + "/bench_mrrt");

    printTable(results);

    // The figures. JSON key planner tags: MRRT -> mrrt, MRRT_nocf -> nocf, RRTConnect(_graph) -> rrtconnect.
    std::ostringstream json;
    json << std::setprecision(6) << "{";
    bool firstKey = true;
    auto key = [&](const std::string &name, auto value) {
        json << (firstKey ? "" : ", ") << "\"" << name << "\": " << value;
        firstKey = false;
    };
    const std::pair<const char *, const char *> plannerTags[] = {
        {"MRRT", "mrrt"}, {"MRRT_nocf", "nocf"}, {"RRTConnect_graph", "rrtconnect"}, {"RRTConnect", "rrtconnect"}};
    for (const ProblemResult &r : results)
        for (const auto &pt : plannerTags)
            if (const PlannerSummary *p = r.find(pt.first))
            {
                const std::string prefix = r.tag + "_" + pt.second;
                key(prefix + "_success", p->success());
                key(prefix + "_median_s", p->medianTime);
                if (p->isMrrt)
                    key(prefix + "_mean_nodes", p->means.at("mrrt_nodes"));
                if (p->isMrrt && p->maxOverrun >= 0.0)
                    key(prefix + "_max_overrun_ms", 1000.0 * p->maxOverrun);
            }
    for (const ProblemResult &r : results)
        if (r.stopLatencyMs >= 0.0)
            key(r.tag + "_mrrt_stop_latency_ms", r.stopLatencyMs);
    key("runs", runs);
    key("time_limit_s", timeLimit);
    key("seed", seed);
    json << "}";
    std::ofstream(out + "/bench_mrrt.json") << json.str() << "\n";
    std::cout << json.str() << std::endl;
    return 0;
}
