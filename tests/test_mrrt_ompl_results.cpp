/* MRRT's results through OMPL's own interfaces, with no helper of this project's tools layer:
 *  - a plain ompl::tools::Benchmark of MRRT on the planar disc problem (demos/scenes) writes MRRT's
 *    PlannerData properties (totals and per-transition counters) into its log, and OMPL's
 *    ompl_benchmark_statistics puts them into the `runs` table; the values agree with the planner's
 *    own counters (read by a post-run event of the test) and with OMPL's own "graph states" column
 *    (the PlannerData vertex count);
 *  - the progress properties, sampled by Benchmark from its collector thread, fill the `progress`
 *    table with counters that only grow within a run and never exceed the run's final values;
 *  - pdef->getSolutionPath() is a ManipulationPathGeometric whose segments are transitions of the
 *    graph from the start to a goal, whose states lie, in order, on the segments' curves (sampled
 *    independently by ManipulationPath::densify at a fine step), and which tells when its states
 *    were changed (reverse(), interpolate()) while copies keep the record;
 *  - setNearestNeighbors<NN>() makes every component's structure an NN (a counting linear one
 *    here) and MRRT still solves.
 * Planning in the non-Benchmark tests is bounded by polls of the termination condition
 * (PollBudget.h), not by time; the Benchmark runs are bounded by Benchmark's time limit, and no
 * check depends on whether a run solved.
 */
#include "ManipulationProblems.h"
#include "PollBudget.h"

#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/planners/ManipulationPathGeometric.h>

#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "TestFiles.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace ompl_manip;
namespace ob = ompl::base;
namespace fs = std::filesystem;
using ompl_manip_tests::haveCommand;
using ompl_manip_tests::lines;
using ompl_manip_tests::readFile;

namespace
{
    constexpr std::size_t kPollBudget = 2000000;

    std::string quote(const std::string &text)
    {
        std::string q = "'";
        for (char c : text)
            q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return q + "'";
    }




    std::vector<std::string> split(const std::string &line, char sep)
    {
        std::vector<std::string> out;
        std::stringstream ss(line);
        std::string item;
        while (std::getline(ss, item, sep))
            out.push_back(item);
        return out;
    }

    /* Rows of an SQL query on an SQLite file, columns joined by '|' (Python's sqlite3 module: the
       interpreter ompl_benchmark_statistics runs on). */
    std::vector<std::string> query(const fs::path &db, const std::string &sql)
    {
        const fs::path result = db.string() + ".query.txt";
        const std::string command = "/usr/bin/python3 -c " +
                                    quote("import sqlite3,sys\nfor row in sqlite3.connect(sys.argv[1]).execute(sys.argv[2]):\n"
                                          "    print('|'.join(str(v) for v in row))") +
                                    " " + quote(db.string()) + " " + quote(sql) + " > " + quote(result.string());
        EXPECT_EQ(std::system(command.c_str()), 0) << command;
        return lines(readFile(result));
    }

    long long toInt(const std::string &s)
    {
        return std::stoll(s);
    }

    /* What the test's post-run event reads from the planner after each run. */
    struct RunRecord
    {
        std::size_t nodes{0}, components{0};
        std::vector<planners::TransitionStatistics> statistics;
    };

    const char *const kCounters[] = {"attempts",   "successes",  "projection_failures", "path_projection_failures",
                                     "collisions", "connections"};

    std::size_t counter(const planners::TransitionStatistics &s, const std::string &name)
    {
        if (name == "attempts")
            return s.attempts;
        if (name == "successes")
            return s.successes;
        if (name == "projection_failures")
            return s.projectionFailures;
        if (name == "path_projection_failures")
            return s.pathProjectionFailures;
        if (name == "collisions")
            return s.collisions;
        return s.connections;
    }
}  // namespace

/* One plain OMPL benchmark of MRRT (3 runs), its log and its database, shared by the tests below. */
class MrrtBenchmark : public ::testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        dir_ = fs::temp_directory_path() / ("ompl_manip_mrrt_results_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        problem_ = std::make_unique<demos::ManipulationProblem>(demos::makePlanarDiscProblem());
        ss_ = demos::makeGraphSetup(*problem_);
        auto mrrt = std::make_shared<planners::MRRT>(ss_->getSpaceInformation());
        mrrt->setLocalSeed(4242);
        ss_->setPlanner(mrrt);
        ss_->setup();
        stems_ = planners::MRRT::transitionPropertyStems(
            std::dynamic_pointer_cast<graph::GraphStateSpace>(ss_->getStateSpace())->graph());

        ompl::tools::Benchmark b(*ss_, "mrrt_results");
        b.addPlanner(mrrt);
        // The test's own post-run event: the planner's counters after each run, to compare with the
        // columns (the planner keeps its roadmap until the next run's clear()).
        b.setPostRunEvent([](const ob::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &) {
            auto m = std::dynamic_pointer_cast<planners::MRRT>(planner);
            ASSERT_TRUE(m);
            records_.push_back({m->nodeCount(), m->componentCount(), m->transitionStatistics()});
        });
        // maxTime, maxMem, runs, timeBetweenUpdates (progress samples every 2 ms), displayProgress,
        // saveConsoleOutput, simplify (off: MrrtOmplResults simplifies a solution).
        ompl::tools::Benchmark::Request request(10.0, 4096.0, kRuns, 0.002, false, false, false);
        b.benchmark(request);
        log_ = dir_ / "mrrt.log";
        b.saveResultsToFile(log_.string().c_str());
        haveStatistics_ = haveCommand("ompl_benchmark_statistics");
        if (haveStatistics_)
        {
            db_ = dir_ / "mrrt.db";
            statisticsStatus_ = std::system(("ompl_benchmark_statistics " + quote(log_.string()) + " -d " +
                                             quote(db_.string()) + " > /dev/null 2>&1")
                                                .c_str());
        }
    }

    static void TearDownTestSuite()
    {
        std::error_code ec;
        fs::remove_all(dir_, ec);
        ss_.reset();
        problem_.reset();
    }

    void SetUp() override
    {
        ASSERT_EQ(records_.size(), kRuns);
        ASSERT_TRUE(fs::exists(log_));
    }

    void requireDatabase()
    {
        if (!haveStatistics_)
            GTEST_SKIP() << "ompl_benchmark_statistics (Debian package ompl-demos) is not installed";
        ASSERT_EQ(statisticsStatus_, 0);
        ASSERT_TRUE(fs::exists(db_));
    }

    /* The run property names MRRT's PlannerData gives, without type. */
    static std::vector<std::string> mrrtColumns()
    {
        std::vector<std::string> c{"mrrt_nodes",         "mrrt_components",          "mrrt_iterations",
                                   "mrrt_attempts",      "mrrt_projection_failures", "mrrt_path_projection_failures",
                                   "mrrt_collisions",    "mrrt_extension_successes", "mrrt_connections"};
        for (const auto &stem : stems_)
        {
            if (stem.empty())
                continue;
            for (const char *k : kCounters)
                c.push_back(std::string("mrrt_") + k + "_" + stem);
            c.push_back("mrrt_extension_time_" + stem);
        }
        return c;
    }

    static constexpr unsigned int kRuns = 3;
    static fs::path dir_, log_, db_;
    static std::unique_ptr<demos::ManipulationProblem> problem_;
    static ompl::geometric::SimpleSetupPtr ss_;
    static std::vector<std::string> stems_;
    static std::vector<RunRecord> records_;
    static bool haveStatistics_;
    static int statisticsStatus_;
};

fs::path MrrtBenchmark::dir_, MrrtBenchmark::log_, MrrtBenchmark::db_;
std::unique_ptr<demos::ManipulationProblem> MrrtBenchmark::problem_;
ompl::geometric::SimpleSetupPtr MrrtBenchmark::ss_;
std::vector<std::string> MrrtBenchmark::stems_;
std::vector<RunRecord> MrrtBenchmark::records_;
bool MrrtBenchmark::haveStatistics_ = false;
int MrrtBenchmark::statisticsStatus_ = -1;

TEST_F(MrrtBenchmark, LogListsMrrtRunAndProgressProperties)
{
    const std::vector<std::string> log = lines(readFile(log_));
    auto has = [&](const std::string &line) { return std::find(log.begin(), log.end(), line) != log.end(); };
    for (const auto &c : mrrtColumns())
    {
        const bool real = c.rfind("mrrt_extension_time_", 0) == 0;
        EXPECT_TRUE(has(c + (real ? " REAL" : " INTEGER"))) << c;
    }
    EXPECT_TRUE(has("6 progress properties for each run"));
    for (const char *p : {"time REAL", "iterations INTEGER", "nodes INTEGER", "components INTEGER",
                          "extension attempts INTEGER", "connections INTEGER"})
        EXPECT_TRUE(has(p)) << p;
}

TEST_F(MrrtBenchmark, RunsTableHasMrrtColumnsMatchingThePlannersCounters)
{
    requireDatabase();
    const std::vector<std::string> columns = query(db_, "SELECT name FROM pragma_table_info('runs')");
    for (const auto &c : mrrtColumns())
        EXPECT_NE(std::find(columns.begin(), columns.end(), c), columns.end()) << c;
    ASSERT_EQ(query(db_, "SELECT COUNT(*) FROM runs"), std::vector<std::string>{std::to_string(kRuns)});

    const auto &g = std::dynamic_pointer_cast<graph::GraphStateSpace>(ss_->getStateSpace())->graph();
    ASSERT_EQ(stems_.size(), g.transitionCount());
    // Every column of every run in one query.
    std::vector<std::string> wanted = mrrtColumns();
    wanted.push_back("graph_states");
    std::string select;
    for (const auto &c : wanted)
        select += (select.empty() ? "" : ", ") + c;
    const std::vector<std::string> rows = query(db_, "SELECT " + select + " FROM runs ORDER BY id");
    ASSERT_EQ(rows.size(), kRuns);
    for (unsigned int run = 0; run < kRuns; ++run)
    {
        SCOPED_TRACE("run " + std::to_string(run));
        const RunRecord &r = records_[run];
        const std::vector<std::string> fields = split(rows[run], '|');
        ASSERT_EQ(fields.size(), wanted.size()) << rows[run];
        std::map<std::string, std::string> row;
        for (std::size_t i = 0; i < wanted.size(); ++i)
            row[wanted[i]] = fields[i];
        auto value = [&](const std::string &column) { return toInt(row.at(column)); };
        // OMPL's own count of the PlannerData vertices, and the planner's counters.
        EXPECT_GT(r.nodes, 0u);
        EXPECT_EQ(value("mrrt_nodes"), value("graph_states"));
        EXPECT_EQ(value("mrrt_nodes"), static_cast<long long>(r.nodes));
        EXPECT_EQ(value("mrrt_components"), static_cast<long long>(r.components));
        std::map<std::string, long long> totals;
        for (std::size_t t = 0; t < stems_.size(); ++t)
            for (const char *k : kCounters)
            {
                if (stems_[t].empty())
                    continue;
                const long long v = value(std::string("mrrt_") + k + "_" + stems_[t]);
                EXPECT_EQ(v, static_cast<long long>(counter(r.statistics[t], k))) << k << " of " << g.transition(int(t)).name;
                totals[k] += v;
            }
        EXPECT_GT(totals["attempts"], 0);
        EXPECT_EQ(value("mrrt_attempts"), totals["attempts"]);
        EXPECT_EQ(value("mrrt_extension_successes"), totals["successes"]);
        EXPECT_EQ(value("mrrt_projection_failures"), totals["projection_failures"]);
        EXPECT_EQ(value("mrrt_path_projection_failures"), totals["path_projection_failures"]);
        EXPECT_EQ(value("mrrt_collisions"), totals["collisions"]);
        EXPECT_EQ(value("mrrt_connections"), totals["connections"]);
        // At least one iteration per extension round; every round extends at most every component.
        EXPECT_GT(value("mrrt_iterations"), 0);
    }
}

TEST_F(MrrtBenchmark, ProgressTableGrowsWithinEachRun)
{
    requireDatabase();
    const std::vector<std::string> columns = query(db_, "SELECT name FROM pragma_table_info('progress')");
    for (const char *c : {"runid", "time", "iterations", "nodes", "components", "extension_attempts", "connections"})
        EXPECT_NE(std::find(columns.begin(), columns.end(), c), columns.end()) << c;
    const std::vector<std::string> runIds = query(db_, "SELECT id FROM runs ORDER BY id");
    ASSERT_EQ(runIds.size(), kRuns);
    long long largestNodes = 0;
    for (unsigned int run = 0; run < kRuns; ++run)
    {
        SCOPED_TRACE("run " + std::to_string(run));
        const std::string id = runIds[run];
        const auto final = split(query(db_, "SELECT mrrt_iterations, mrrt_nodes, mrrt_attempts, mrrt_connections "
                                            "FROM runs WHERE id = " + id)
                                     .at(0),
                                 '|');
        ASSERT_EQ(final.size(), 4u);
        // A run lasts hundreds of milliseconds, the collector samples every 2 ms.
        const auto samples = query(db_, "SELECT iterations, nodes, extension_attempts, connections, components "
                                        "FROM progress WHERE runid = " + id + " ORDER BY time");
        ASSERT_FALSE(samples.empty());
        std::vector<long long> previous(4, 0);
        for (const auto &row : samples)
        {
            const auto v = split(row, '|');
            ASSERT_EQ(v.size(), 5u) << row;
            for (std::size_t k = 0; k < 4; ++k)
            {
                const long long x = toInt(v[k]);
                EXPECT_GE(x, previous[k]) << "counter " << k << " decreased: " << row;
                EXPECT_LE(x, toInt(final[k])) << "counter " << k << " above the run's final value: " << row;
                previous[k] = x;
            }
            EXPECT_LE(toInt(v[4]), toInt(v[1]) + 1) << "more components than nodes: " << row;
            largestNodes = std::max(largestNodes, toInt(v[1]));
        }
    }
    EXPECT_GT(largestNodes, 0) << "the progress counters never moved";
}

TEST(MrrtOmplResults, TransitionPropertyStemsAreColumnSafeUniqueAndDeterministic)
{
    auto cs = std::make_shared<model::ConfigurationSpace>();
    cs->addRealVector("q", Eigen::VectorXd::Constant(2, -1.0), Eigen::VectorXd::Constant(2, 1.0));
    graph::ConstraintGraph g(cs);
    const int s = g.addState("free");
    for (const char *name : {"a b", "a_b", "A-B", "a_b_1", "x\xE2\x86\x92y", "grasp (cf)", "9"})
        g.addTransition(name, s, s, s);
    const std::vector<std::string> expected{"a_b", "a_b_1", "A_B_2", "a_b_1_3", "x___y", "grasp__cf_", "9"};
    EXPECT_EQ(planners::MRRT::transitionPropertyStems(g), expected);
    EXPECT_EQ(planners::MRRT::transitionPropertyStems(g), planners::MRRT::transitionPropertyStems(g));

    // The planar problem's names as its graph spells them.
    const auto p = demos::makePlanarDiscProblem();
    const auto stems = planners::MRRT::transitionPropertyStems(*p.graph);
    const int cf = p.graph->findTransition("approach (cf)");
    ASSERT_GE(cf, 0);
    EXPECT_EQ(stems[static_cast<std::size_t>(cf)], "approach__cf_");
}

TEST(MrrtOmplResults, LargeGraphsReportPerKindColumns)
{
    auto cs = std::make_shared<model::ConfigurationSpace>();
    cs->addRealVector("q", Eigen::VectorXd::Constant(2, -1.0), Eigen::VectorXd::Constant(2, 1.0));
    graph::ConstraintGraph g(cs);
    const int a = g.addState("a"), b = g.addState("b");
    for (std::size_t i = 0; i < planners::MRRT::maxTransitionColumns; ++i)
        g.addTransition("t" + std::to_string(i), a, a, a);
    g.addTransition("to b", a, b, a);
    g.addTransition("back", b, a, b);
    auto stems = planners::MRRT::transitionPropertyStems(g);
    ASSERT_EQ(stems.size(), planners::MRRT::maxTransitionColumns + 2);
    EXPECT_EQ(stems[0], "kind_loop");
    EXPECT_EQ(stems.back(), "kind_change");
    // At the limit, each transition has its own.
    graph::ConstraintGraph small(cs);
    const int s = small.addState("s");
    small.addTransition("kind_loop", s, s, s);  // a transition may not take a kind's stem
    for (std::size_t i = 1; i < planners::MRRT::maxTransitionColumns; ++i)
        small.addTransition("t" + std::to_string(i), s, s, s);
    stems = planners::MRRT::transitionPropertyStems(small);
    EXPECT_EQ(stems[0], "kind_loop_0");
    EXPECT_EQ(stems[1], "t1");
}

namespace
{
    struct Solved
    {
        demos::ManipulationProblem problem;
        ompl::geometric::SimpleSetupPtr ss;
        std::shared_ptr<planners::MRRT> mrrt;
        graph::GraphStateSpacePtr space;
        ob::PlannerStatus status;
    };

    template <typename Configure>
    Solved solvePlanar(std::uint_fast32_t seed, Configure configure)
    {
        Solved s;
        s.problem = demos::makePlanarDiscProblem();
        s.ss = demos::makeGraphSetup(s.problem);
        s.space = std::dynamic_pointer_cast<graph::GraphStateSpace>(s.ss->getStateSpace());
        s.mrrt = std::make_shared<planners::MRRT>(s.ss->getSpaceInformation());
        s.mrrt->setLocalSeed(seed);
        configure(*s.mrrt);
        s.ss->setPlanner(s.mrrt);
        s.ss->setup();
        s.status = s.ss->solve(ompl_manip_tests::pollBudget(kPollBudget));
        return s;
    }

    /* Every state of `path`, in order, within `tol` of a point of the segments' curves (sampled at
       `step` by ManipulationPath::densify), the matched points never going backwards. */
    void expectOnCurvesInOrder(const ompl::geometric::PathGeometric &path, const planners::ManipulationPath &mp,
                               const graph::GraphStateSpace &space, double step, double tol, const std::string &what)
    {
        const auto curve = mp.densify(step);
        const auto &cs = space.configurationSpace();
        std::size_t at = 0;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const Eigen::VectorXd q = space.configuration(path.getState(i));
            std::size_t best = curve.size();
            double bestDistance = tol;
            // The nearest curve point from the last match on (a state may sit between two samples).
            for (std::size_t j = at; j < curve.size(); ++j)
            {
                const double d = cs.distance(q, curve[j].q);
                if (d <= bestDistance)
                {
                    bestDistance = d;
                    best = j;
                }
            }
            ASSERT_LT(best, curve.size()) << what << ": state " << i << " of " << path.getStateCount()
                                          << " is farther than " << tol << " from the curves after point " << at;
            at = best;
        }
    }
}  // namespace

TEST(MrrtOmplResults, SolutionPathCarriesTheManipulationSegments)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const Solved s = solvePlanar(77, [](planners::MRRT &) {});
    ASSERT_EQ(s.status, ob::PlannerStatus::EXACT_SOLUTION);
    const ob::PathPtr solution = s.ss->getProblemDefinition()->getSolutionPath();
    const auto mp = std::dynamic_pointer_cast<planners::ManipulationPathGeometric>(solution);
    ASSERT_TRUE(mp) << "the solution is not a ManipulationPathGeometric";
    EXPECT_TRUE(mp->matchesSegments());

    const auto &g = s.space->graph();
    const auto &cs = s.space->configurationSpace();
    const auto &segments = mp->segments();
    ASSERT_FALSE(segments.empty());
    for (std::size_t k = 0; k < segments.size(); ++k)
    {
        const auto &seg = segments[k];
        ASSERT_GE(seg.transition, 0);
        ASSERT_LT(static_cast<std::size_t>(seg.transition), g.transitionCount());
        EXPECT_EQ(seg.name, g.transition(seg.transition).name);
        ASSERT_GE(seg.points.size(), 2u);
        if (k + 1 < segments.size())
        {
            EXPECT_LT(cs.distance(seg.last(), segments[k + 1].first()), 1e-9) << "segments " << k << ", " << k + 1;
        }
    }
    EXPECT_LT(cs.distance(segments.front().first(), s.problem.start), 1e-9);
    double toGoal = 1e9;
    for (const auto &goal : s.problem.goals)
        toGoal = std::min(toGoal, cs.distance(segments.back().last(), goal));
    EXPECT_LT(toGoal, 1e-9);
    // The same segments as the planner's own.
    ASSERT_TRUE(s.mrrt->manipulationPath());
    ASSERT_EQ(s.mrrt->manipulationPath()->segments().size(), segments.size());

    // The states: the IPs (step 0) from the start to the goal, on the curves in order, labelled with
    // their segment's transition.
    EXPECT_LE(mp->step(), 0.0);
    ASSERT_EQ(mp->madeStates().size(), mp->getStateCount());
    ASSERT_GE(mp->getStateCount(), 2u);
    EXPECT_LT(cs.distance(s.space->configuration(mp->getState(0)), s.problem.start), 1e-9);
    EXPECT_LT(cs.distance(s.space->configuration(mp->getState(mp->getStateCount() - 1)), segments.back().last()), 1e-9);
    int lastSegment = 0;
    for (std::size_t i = 0; i < mp->getStateCount(); ++i)
    {
        const auto &made = mp->madeStates()[i];
        EXPECT_GE(made.segment, lastSegment);
        lastSegment = made.segment;
        EXPECT_EQ(made.transition, segments[static_cast<std::size_t>(made.segment)].transition);
        EXPECT_EQ(mp->getState(i)->as<graph::GraphStateSpace::StateType>()->transition, made.transition);
    }
    const double step = 0.01;
    expectOnCurvesInOrder(*mp, mp->manipulationPath(), *s.space, step, step, "as returned");

    // Copies keep the record; a change of the states is told.
    planners::ManipulationPathGeometric copy(*mp);
    EXPECT_TRUE(copy.matchesSegments());
    EXPECT_EQ(copy.segments().size(), segments.size());
    copy.reverse();
    EXPECT_FALSE(copy.matchesSegments()) << "reversed states still said to match";
    copy = *mp;
    EXPECT_TRUE(copy.matchesSegments());
    EXPECT_EQ(copy.getStateCount(), mp->getStateCount());

    // interpolate() densifies along the segments (GraphStateSpace::interpolate follows the labels): the
    // states are no longer the made ones, but still lie on the carried segments' curves, in order.
    planners::ManipulationPathGeometric dense(*mp);
    dense.interpolate();
    EXPECT_GT(dense.getStateCount(), mp->getStateCount());
    EXPECT_FALSE(dense.matchesSegments());
    expectOnCurvesInOrder(dense, dense.manipulationPath(), *s.space, step, 2.0 * step, "after interpolate()");
    // The original is untouched.
    EXPECT_TRUE(mp->matchesSegments());

    // SimpleSetup's simplifier works on the same object, in place.
    s.ss->simplifySolution();
    const auto after = std::dynamic_pointer_cast<planners::ManipulationPathGeometric>(
        s.ss->getProblemDefinition()->getSolutionPath());
    ASSERT_TRUE(after);
    if (after->getStateCount() != after->madeStates().size())
    {
        EXPECT_FALSE(after->matchesSegments());
    }
}

TEST(MrrtOmplResults, ProgressPropertiesAndPlannerDataAgreeWithTheRoadmap)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const Solved s = solvePlanar(78, [](planners::MRRT &) {});
    ASSERT_EQ(s.status, ob::PlannerStatus::EXACT_SOLUTION);
    const auto &progress = s.mrrt->getPlannerProgressProperties();
    auto read = [&](const std::string &name) {
        const auto it = progress.find(name);
        EXPECT_NE(it, progress.end()) << name;
        return it == progress.end() ? -1LL : toInt(it->second());
    };
    ob::PlannerData data(s.ss->getSpaceInformation());
    s.mrrt->getPlannerData(data);
    auto property = [&](const std::string &name) {
        const auto it = data.properties.find(name);
        EXPECT_NE(it, data.properties.end()) << name;
        return it == data.properties.end() ? -1LL : toInt(it->second);
    };
    EXPECT_EQ(read("nodes INTEGER"), static_cast<long long>(s.mrrt->nodeCount()));
    EXPECT_EQ(read("nodes INTEGER"), static_cast<long long>(data.numVertices()));
    EXPECT_EQ(read("components INTEGER"), static_cast<long long>(s.mrrt->componentCount()));
    EXPECT_EQ(read("iterations INTEGER"), property("mrrt_iterations INTEGER"));
    EXPECT_GT(read("iterations INTEGER"), 0);
    long long attempts = 0, connections = 0;
    for (const auto &t : s.mrrt->transitionStatistics())
    {
        attempts += static_cast<long long>(t.attempts);
        connections += static_cast<long long>(t.connections);
    }
    EXPECT_EQ(read("extension attempts INTEGER"), attempts);
    EXPECT_EQ(read("connections INTEGER"), connections);
    EXPECT_EQ(property("mrrt_attempts INTEGER"), attempts);
    EXPECT_EQ(property("mrrt_nodes INTEGER"), static_cast<long long>(data.numVertices()));

    s.mrrt->clear();
    for (const char *name : {"iterations INTEGER", "nodes INTEGER", "components INTEGER", "extension attempts INTEGER",
                             "connections INTEGER"})
        EXPECT_EQ(read(name), 0) << name << " after clear()";
}

namespace
{
    std::atomic<std::size_t> countingAdds{0};

    /* OMPL's linear structure, counting the nodes added to any instance. */
    template <typename T>
    class CountingNearestNeighbors : public ompl::NearestNeighborsLinear<T>
    {
    public:
        void add(const T &data) override
        {
            ++countingAdds;
            ompl::NearestNeighborsLinear<T>::add(data);
        }
        void add(const std::vector<T> &data) override
        {
            countingAdds += data.size();
            ompl::NearestNeighborsLinear<T>::add(data);
        }
    };
}  // namespace

TEST(MrrtOmplResults, SetNearestNeighborsChangesTheStructureAndStillSolves)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    countingAdds = 0;
    const Solved s = solvePlanar(79, [](planners::MRRT &m) { m.setNearestNeighbors<CountingNearestNeighbors>(); });
    ASSERT_EQ(s.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(std::dynamic_pointer_cast<planners::ManipulationPathGeometric>(
        s.ss->getProblemDefinition()->getSolutionPath()));
    // Every visible node goes into its component's structure (and again when components merge).
    EXPECT_GT(countingAdds.load(), 0u);

    // OMPL's linear structure itself; setting it after a solve clears the roadmap, as OMPL's planners do.
    s.mrrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    EXPECT_EQ(s.mrrt->nodeCount(), 0u);
    s.ss->getProblemDefinition()->clearSolutionPaths();
    const std::size_t before = countingAdds.load();
    EXPECT_EQ(s.ss->solve(ompl_manip_tests::pollBudget(kPollBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(countingAdds.load(), before) << "the counting structure is still in use";
    EXPECT_GT(s.mrrt->nodeCount(), 0u);
}
