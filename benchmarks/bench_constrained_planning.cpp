/* bench_constrained_planning — RRTConnect on ompl::base::ProjectedStateSpace against RRTConnect
 * on ompl_manip's ContinuousProjectedStateSpace, same problems, same constraint, same validity
 * checker, same delta, lambda, tolerance and iteration limit: only the class name of the space
 * differs.
 *
 *   bench_constrained_planning [--runs N] [--time T] [--out DIR] [--seed S] [--problems LIST]
 *                              [--hang-after S]
 *
 *   --runs N        runs per planner and problem (default 50)
 *   --time T        time limit of one run in seconds (default 5)
 *   --out DIR       results directory (default results/)
 *   --seed S        ompl::RNG seed (default 1)
 *   --problems L    comma-separated subset of sphere,chain,ur5,chain5,chain10,chain5_open
 *                   (default sphere,chain,ur5,chain5,chain10)
 *   --hang-after S  a run still planning S seconds after its time limit is killed and recorded as
 *                   hung (default 10)
 *
 * Problems (benchmarks/problems/ConstrainedProblems.h, ChainMazeProblems.h): (a) the sphere with
 * three obstacle bands, (b) a 5-link planar chain whose tip stays on a line, among discs, (c) the
 * UR5 welding task (gripper on a horizontal line with a fixed orientation) in the UR5 table
 * scene, (d) chain5_maze and chain10_maze: 5 and 10 unit links, the tip on a line, a maze of
 * rectangles, written as an OMPL user writes a constrained problem (a stock ompl::base::Constraint
 * with an analytic Jacobian); (e) chain5_open (not in the default list): the 5-link chain in free
 * space toward a goal RRTConnect does not reach within a few seconds, so that every run shows
 * whether the planner stops at its limit.
 *
 * Every run is planned in a child process (fork) that streams its run properties back: a run
 * that does not return within --hang-after seconds past its limit (RRTConnect's connect loop
 * does not poll the termination condition; README, "Hang of RRTConnect on chains") is killed,
 * recorded with status "Crash", "hung BOOLEAN" 1 and the time at which it was killed, and the
 * remaining runs go on in a new child (its random generator skipped ahead by 1000 seeds per run
 * already done, so that it does not replay the runs before). Without a hang the runs are those of
 * one ompl::tools::Benchmark in one process.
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
 *   "branch jumps INTEGER"           steps a → b whose dense continuation from a (the nearest
 *                                    point of the constraint set to the straight path a → b,
 *                                    traced in chord steps of 0.01; common/Continuation.h) does
 *                                    not end at b: the step leaves a's branch. (This replaces a
 *                                    "step longer than lambda * delta" rule, which both spaces
 *                                    satisfy by construction.)
 *   "discontinuities INTEGER"        steps that do not refine: bisected 3 times with projected
 *                                    midpoints, a half keeps > 3/4 of its parent (or a projection
 *                                    fails): a jump between branches shorter than lambda * delta
 *   "unreached edges INTEGER"        solution edges whose geodesic stopped short
 *   "densified states INTEGER"
 *   "overrun REAL"                   time − the time limit (every run; OMPL's own "time REAL")
 *   "hung BOOLEAN"                   killed --hang-after seconds past the limit
 * and, for ContinuousProjectedStateSpace, its counters "geodesics INTEGER",
 * "refused geodesics INTEGER" and "largest geodesic step REAL" (per run: the pre-run event
 * calls clear()).
 *
 * Output under DIR: constrained_<problem>.log (one per problem), bench_constrained_planning.db
 * (ompl_benchmark_statistics on those logs, if the tool is installed), and
 * bench_constrained_planning.json. Last line of stdout: {"ours_success", "ompl_success",
 * "ours_median_s", "ompl_median_s", "ours_branch_jumps", "ompl_branch_jumps",
 * "ours_max_overrun_s", "ompl_max_overrun_s", "ours_hung", "ompl_hung", …, and per problem
 * "<problem>_<ours|ompl>_{success,median_s,max_overrun_s,hung}"} over all problems: success =
 * fraction of runs with an exact solution, medians of the solve time of every run (a failed run
 * counts with its time, i.e. the limit; a hung run with the time it was killed at), branch jumps
 * = runs whose densified solution has at least one jump, max overrun = the largest
 * time − limit of any run (goal: ≤ 0.1 s), hung = runs killed.
 */
#include "ExternalTools.h"
#include "problems/ChainMazeProblems.h"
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
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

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

    std::string toString(double v)
    {
        std::ostringstream out;
        out << std::setprecision(10) << v;
        return out.str();
    }

    struct RunRecord
    {
        bool solved;
        double time;
        double overrun;
        bool hung;
        bool jump;
        bool discontinuous;
        double violation;
    };

    struct Summary
    {
        std::vector<RunRecord> runs;
        double maxViolation{0.0}, maxChordViolation{0.0}, largestStep{0.0};
        double maxOverrun{-std::numeric_limits<double>::infinity()};
        std::size_t hung{0};
        std::size_t geodesics{0}, refused{0};
    };

    Summary summarize(const ot::Benchmark::PlannerExperiment &planner, double timeLimit)
    {
        Summary s;
        for (const auto &run : planner.runs)
        {
            const bool solved = benchmarks::runProperty<int>(run, "solved BOOLEAN", 0) != 0 &&
                                benchmarks::runProperty<int>(run, "approximate solution BOOLEAN", 0) == 0;
            const double time = benchmarks::runProperty<double>(run, "time REAL", 0.0);
            RunRecord r{solved,
                        time,
                        time - timeLimit,
                        benchmarks::runProperty<int>(run, "hung BOOLEAN", 0) != 0,
                        benchmarks::runProperty<long>(run, "branch jumps INTEGER", 0) > 0,
                        benchmarks::runProperty<long>(run, "discontinuities INTEGER", 0) > 0,
                        benchmarks::runProperty<double>(run, "max constraint violation REAL", 0.0)};
            s.runs.push_back(r);
            s.maxOverrun = std::max(s.maxOverrun, r.overrun);
            s.hung += r.hung;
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

    /** A ComparisonBenchmark whose runs are planned elsewhere (in child processes): record() fills
        what benchmark() records about the experiment before its first run (host, seed, limits,
        planner names and parameters, the setup as SimpleSetup::print shows it), addRun() the runs.
        (Benchmark::benchmark cannot do the first part alone: a run count of 0 means "as many runs
        as fit in maxTime".) */
    class IsolatedBenchmark : public benchmarks::ComparisonBenchmark
    {
    public:
        using benchmarks::ComparisonBenchmark::ComparisonBenchmark;
        void record(double maxTime, double maxMem)
        {
            gsetup_->setup();
            exp_.maxTime = maxTime;
            exp_.maxMem = maxMem;
            exp_.runCount = 0;
            exp_.host = ompl::machine::getHostname();
            exp_.cpuInfo = ompl::machine::getCPUInfo();
            exp_.seed = ompl::RNG::getSeed();
            exp_.startTime = ompl::time::now();
            exp_.totalDuration = 0.0;
            exp_.planners.assign(planners_.size(), PlannerExperiment());
            std::ostringstream info;
            gsetup_->print(info);
            info << "\nProperties of benchmarked planners:\n";
            for (std::size_t i = 0; i < planners_.size(); ++i)
            {
                planners_[i]->setProblemDefinition(gsetup_->getProblemDefinition());
                if (!planners_[i]->isSetup())
                    planners_[i]->setup();
                exp_.planners[i].name = "geometric_" + planners_[i]->getName();
                planners_[i]->params().getParams(exp_.planners[i].common);
                planners_[i]->getSpaceInformation()->params().getParams(exp_.planners[i].common);
                planners_[i]->printProperties(info);
            }
            exp_.setupInfo = info.str();
        }
        void addRun(const RunProperties &run, double seconds)
        {
            exp_.planners.at(0).runs.push_back(run);
            exp_.runCount = static_cast<unsigned int>(exp_.planners.at(0).runs.size());
            exp_.totalDuration += seconds;
        }
    };

    /** The post-run event's measurements (also used in the child processes). */
    void measureRun(const std::shared_ptr<ob::ConstrainedStateSpace> &space, const ob::PlannerPtr &planner,
                    ot::Benchmark::RunProperties &run, double timeLimit);

    std::string escape(const std::string &v)
    {
        std::string out;
        for (char c : v)
            out += (c == '\n' || c == '\t') ? ' ' : c;
        return out;
    }

    bool writeAll(int fd, const std::string &text)
    {
        std::size_t done = 0;
        while (done < text.size())
        {
            const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
            if (n < 0 && errno == EINTR)
                continue;
            if (n <= 0)
                return false;
            done += static_cast<std::size_t>(n);
        }
        return true;
    }

    /** Plan `runs` runs of one setup, each in a child process (see the file comment); the runs go
        into `bench` (whose benchmark() has recorded the experiment with no run). */
    void runIsolated(Setup &setup, const std::string &name, unsigned int runs, double timeLimit, double hangAfter,
                     IsolatedBenchmark &bench)
    {
        using Clock = std::chrono::steady_clock;
        unsigned int next = 0;  // the next run to plan
        while (next < runs)
        {
            int fds[2];
            if (::pipe(fds) != 0)
                throw std::runtime_error("pipe failed");
            std::cout.flush();
            std::cerr.flush();
            const pid_t pid = ::fork();
            if (pid < 0)
                throw std::runtime_error("fork failed");
            if (pid == 0)
            {
                // Child: runs next … runs − 1 in one ompl::tools::Benchmark, each streamed back as
                // "S" (started), "R" (planner returned), its properties, "E".
                ::close(fds[0]);
                const int out = fds[1];
                for (unsigned long k = 0; k < 1000ul * next; ++k)
                    ompl::RNG skip;  // each generator takes the next seed
                ot::Benchmark b(*setup.ss, name);
                b.addPlanner(setup.planner);
                auto space = setup.space;
                b.setPreRunEvent([space, out](const ob::PlannerPtr &) {
                    space->clear();
                    writeAll(out, "S\n");
                });
                b.setPostRunEvent([space, out, timeLimit](const ob::PlannerPtr &planner, ot::Benchmark::RunProperties &run) {
                    writeAll(out, "R\n");
                    measureRun(space, planner, run, timeLimit);
                    std::string text;
                    for (const auto &kv : run)
                        text += escape(kv.first) + "\t" + escape(kv.second) + "\n";
                    writeAll(out, text + "E\n");
                });
                b.benchmark(ot::Benchmark::Request(timeLimit, 4096.0, runs - next, 0.05, false, false, false));
                ::close(out);
                std::cout.flush();
                std::cerr.flush();
                ::_exit(0);
            }
            ::close(fds[1]);
            enum class Phase
            {
                Setup,
                Planning,
                Measuring
            } phase = Phase::Setup;
            auto since = Clock::now();
            ot::Benchmark::RunProperties run;
            std::string buffer;
            bool killed = false, eof = false;
            const double setupLimit = 120.0, measureLimit = 600.0;
            while (!eof)
            {
                // Lines already read are handled before waiting for more.
                const auto newline = buffer.find('\n');
                if (newline != std::string::npos)
                {
                    const std::string l = buffer.substr(0, newline);
                    buffer.erase(0, newline + 1);
                    if (l == "S")
                    {
                        phase = Phase::Planning;
                        since = Clock::now();
                        run.clear();
                    }
                    else if (l == "R")
                    {
                        phase = Phase::Measuring;
                        since = Clock::now();
                    }
                    else if (l == "E")
                    {
                        run["hung BOOLEAN"] = "0";
                        bench.addRun(run, benchmarks::runProperty<double>(run, "time REAL", 0.0));
                        ++next;
                        phase = Phase::Setup;
                        since = Clock::now();
                    }
                    else
                    {
                        const auto tab = l.find('\t');
                        if (tab != std::string::npos)
                            run[l.substr(0, tab)] = l.substr(tab + 1);
                    }
                    continue;
                }
                const double limit = phase == Phase::Planning ? timeLimit + hangAfter :
                                     phase == Phase::Measuring ? measureLimit : setupLimit;
                const double left = limit - std::chrono::duration<double>(Clock::now() - since).count();
                pollfd p{fds[0], POLLIN, 0};
                const int ready = left > 0.0 ? ::poll(&p, 1, static_cast<int>(std::ceil(1000.0 * left))) : 0;
                if (ready < 0 && errno == EINTR)
                    continue;
                if (ready == 0)
                {
                    // Past its deadline: kill this child (ours, by its pid) and record the run.
                    const double elapsed = std::chrono::duration<double>(Clock::now() - since).count();
                    ::kill(pid, SIGKILL);
                    killed = true;
                    ot::Benchmark::RunProperties hung;
                    hung["time REAL"] = toString(phase == Phase::Planning ? elapsed : timeLimit);
                    hung["status ENUM"] = std::to_string(static_cast<int>(ob::PlannerStatus::CRASH));
                    hung["solved BOOLEAN"] = "0";
                    hung["hung BOOLEAN"] = "1";
                    hung["overrun REAL"] = toString((phase == Phase::Planning ? elapsed : timeLimit) - timeLimit);
                    std::cerr << "   run " << next << " of " << name << " "
                              << (phase == Phase::Planning ? "still planning " + toString(elapsed) + " s after its start: killed" :
                                                             std::string("stuck outside planning: killed"))
                              << std::endl;
                    bench.addRun(hung, elapsed);
                    ++next;
                    break;
                }
                char chunk[4096];
                const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
                if (n < 0 && errno == EINTR)
                    continue;
                if (n <= 0)
                    eof = true;
                else
                    buffer.append(chunk, static_cast<std::size_t>(n));
            }
            ::close(fds[0]);
            int status = 0;
            ::waitpid(pid, &status, 0);
            if (!killed && next < runs)
            {
                std::cerr << "   the child planning " << name << " ended before run " << next << " (status " << status
                          << "): recorded as a crash" << std::endl;
                ot::Benchmark::RunProperties crash;
                crash["time REAL"] = toString(timeLimit);
                crash["status ENUM"] = std::to_string(static_cast<int>(ob::PlannerStatus::CRASH));
                crash["solved BOOLEAN"] = "0";
                crash["hung BOOLEAN"] = "0";
                bench.addRun(crash, 0.0);
                ++next;
            }
        }
    }

    void measureRun(const std::shared_ptr<ob::ConstrainedStateSpace> &space, const ob::PlannerPtr &planner,
                    ot::Benchmark::RunProperties &run, double timeLimit)
    {
        run["overrun REAL"] = toString(benchmarks::runProperty<double>(run, "time REAL", 0.0) - timeLimit);
        if (auto *ours = dynamic_cast<spaces::ContinuousProjectedStateSpace *>(space.get()))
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
        const benchmarks::PathQuality q = benchmarks::measurePath(*space, *path);
        run["max constraint violation REAL"] = toString(q.maxViolation);
        run["max chord violation REAL"] = toString(q.maxChordViolation);
        run["largest step REAL"] = toString(q.largestStep);
        run["branch jumps INTEGER"] = std::to_string(q.jumps);
        run["discontinuities INTEGER"] = std::to_string(q.discontinuities);
        run["unreached edges INTEGER"] = std::to_string(q.unreachedEdges);
        run["densified states INTEGER"] = std::to_string(q.states);
    }

    void usage(const char *program)
    {
        std::cerr << "usage: " << program
                  << " [--runs N] [--time SECONDS] [--out DIR] [--seed S] [--hang-after SECONDS]"
                     " [--problems sphere,chain,ur5,chain5,chain10,chain5_open]\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    unsigned int runs = 50;
    double timeLimit = 5.0, hangAfter = 10.0;
    std::string out = "results";
    unsigned long seed = 1;
    std::string problemList = "sphere,chain,ur5,chain5,chain10";
    for (int i = 1; i < argc; ++i)
    {
        const bool hasValue = i + 1 < argc;
        if (!std::strcmp(argv[i], "--runs") && hasValue)
            runs = static_cast<unsigned int>(std::strtoul(argv[++i], nullptr, 10));
        else if (!std::strcmp(argv[i], "--time") && hasValue)
            timeLimit = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--hang-after") && hasValue)
            hangAfter = std::atof(argv[++i]);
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
    if (runs == 0 || !(timeLimit > 0.0) || !(hangAfter > 0.0))
    {
        std::cerr << "--runs must be positive, --time and --hang-after positive numbers of seconds\n";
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
        else if (tag == "chain5")
            problems.push_back(benchmarks::chainMazeProblem(5));
        else if (tag == "chain10")
            problems.push_back(benchmarks::chainMazeProblem(10));
        else if (tag == "chain5_open")
            problems.push_back(benchmarks::chainOpenProblem());
        else
        {
            std::cerr << "unknown problem '" << tag << "' (expected sphere, chain, ur5, chain5, chain10 or chain5_open)\n";
            return 2;
        }
        tags.push_back(tag);
    }

    // No simplification: the measured path is the planner's own solution.
    std::vector<std::string> logs;
    std::vector<std::pair<std::string, std::array<Summary, 2>>> table;
    for (std::size_t p = 0; p < problems.size(); ++p)
    {
        const auto &problem = problems[p];
        std::array<Setup, 2> setups = {makeSetup(problem, SpaceKind::Projected),
                                       makeSetup(problem, SpaceKind::ContinuousProjected)};
        IsolatedBenchmark first(*setups[0].ss, problem.name);
        IsolatedBenchmark second(*setups[1].ss, problem.name);
        std::array<IsolatedBenchmark *, 2> benches = {&first, &second};
        for (std::size_t k = 0; k < 2; ++k)
        {
            benches[k]->addPlanner(setups[k].planner);
            benches[k]->addExperimentParameter("delta", "REAL", toString(problem.delta));
            benches[k]->addExperimentParameter("lambda", "REAL", toString(problem.lambda));
            benches[k]->addExperimentParameter("tolerance", "REAL", toString(problem.constraint->getTolerance()));
            std::cerr << "== " << problem.name << ": RRTConnect on " << kindName(SpaceKind(k)) << "StateSpace, "
                      << runs << " runs of at most " << timeLimit << " s" << std::endl;
            // The experiment as OMPL records it (setup, planner parameters), with no run yet ...
            benches[k]->record(timeLimit, 4096.0);
            // ... and the runs, each planned in a child process.
            runIsolated(setups[k], problem.name, runs, timeLimit, hangAfter, *benches[k]);
        }
        std::array<Summary, 2> summaries = {summarize(first.getRecordedExperimentData().planners.at(0), timeLimit),
                                            summarize(second.getRecordedExperimentData().planners.at(0), timeLimit)};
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
    ompl_manip::cli::writeStatisticsDatabase(logs, db, std::cerr);

    // The table.
    std::cout << std::left << std::setw(14) << "problem" << std::setw(31) << "space" << std::right << std::setw(9)
              << "success" << std::setw(11) << "median s" << std::setw(13) << "max overrun" << std::setw(6) << "hung"
              << std::setw(12) << "max |F|" << std::setw(12) << "chord |F|" << std::setw(11) << "max step"
              << std::setw(7) << "jumps" << std::setw(9) << "discont" << std::setw(15) << "refused"
              << "\n";
    std::array<std::vector<double>, 2> times;
    std::array<std::size_t, 2> solved = {0, 0}, total = {0, 0}, jumps = {0, 0}, discontinuous = {0, 0}, hung = {0, 0};
    std::array<double, 2> maxOverrun = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    std::ostringstream perProblem;
    perProblem << std::setprecision(6);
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
            hung[k] += s.hung;
            maxOverrun[k] = std::max(maxOverrun[k], s.maxOverrun);
            std::ostringstream refused;
            if (k == 1)
                refused << s.refused << "/" << s.geodesics;
            else
                refused << "-";
            const double success = s.runs.empty() ? 0.0 : double(ok) / s.runs.size();
            std::cout << std::left << std::setw(14) << row.first << std::setw(31)
                      << (std::string(kindName(SpaceKind(k))) + "StateSpace") << std::right << std::fixed
                      << std::setprecision(2) << std::setw(9) << success << std::setprecision(4) << std::setw(11)
                      << benchmarks::median(t) << std::setw(13) << s.maxOverrun << std::setw(6) << s.hung
                      << std::scientific << std::setprecision(2) << std::setw(12) << s.maxViolation << std::setw(12)
                      << s.maxChordViolation << std::fixed << std::setprecision(4) << std::setw(11) << s.largestStep
                      << std::setw(7) << withJump << std::setw(9) << withDiscontinuity << std::setw(15) << refused.str()
                      << "\n";
            const std::string key = row.first + (k == 1 ? "_ours" : "_ompl");
            perProblem << ", \"" << key << "_success\": " << success << ", \"" << key
                       << "_median_s\": " << benchmarks::median(t) << ", \"" << key << "_max_overrun_s\": " << s.maxOverrun
                       << ", \"" << key << "_hung\": " << s.hung << ", \"" << key << "_branch_jumps\": " << withJump;
        }
    std::cout << "(success: fraction of runs with an exact solution; median s: solve time of every run (a hung run\n"
                 " counts with the time it was killed at); max overrun: largest time - limit of a run (goal <= 0.1 s);\n"
                 " hung: runs killed --hang-after s past the limit; max |F|, chord |F|, max step: over the densified\n"
                 " solutions; jumps: runs with a step whose dense continuation leaves its branch; discont: runs with a\n"
                 " step that does not refine by bisection; refused: geodesics the projector refused / computed)\n";

    auto fraction = [](std::size_t a, std::size_t b) { return b ? double(a) / double(b) : 0.0; };
    std::ostringstream json;
    json << std::setprecision(6) << "{\"ours_success\": " << fraction(solved[1], total[1])
         << ", \"ompl_success\": " << fraction(solved[0], total[0]) << ", \"ours_median_s\": " << benchmarks::median(times[1])
         << ", \"ompl_median_s\": " << benchmarks::median(times[0]) << ", \"ours_branch_jumps\": " << jumps[1]
         << ", \"ompl_branch_jumps\": " << jumps[0] << ", \"ours_discontinuities\": " << discontinuous[1]
         << ", \"ompl_discontinuities\": " << discontinuous[0] << ", \"ours_max_overrun_s\": " << maxOverrun[1]
         << ", \"ompl_max_overrun_s\": " << maxOverrun[0] << ", \"ours_hung\": " << hung[1] << ", \"ompl_hung\": " << hung[0]
         << perProblem.str() << ", \"runs\": " << runs << ", \"time_limit_s\": " << timeLimit
         << ", \"problems\": " << problems.size() << "}";
    std::ofstream(out + "/bench_constrained_planning.json") << json.str() << "\n";
    std::cout << json.str() << std::endl;
    return 0;
}
