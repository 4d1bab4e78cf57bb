/* Tests of the command-line program `ompl-manip` (src/cli/main.cpp) and, through it,
 * of tools::BenchmarkRunner: the built binary is run on tests/data/tiny_ball.yaml, each test in a
 * fresh temporary directory. No assertion on time or on whether a planner succeeds. */
#include <ompl_manip/tools/ScenarioPlanners.h>
#include <ompl_manip/tools/ScenarioWorld.h>

#include <gmock/gmock.h>
#include "TestFiles.h"

#include <gtest/gtest.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#ifndef OMPL_MANIP_CLI
#error "OMPL_MANIP_CLI (path of the ompl-manip executable) is not defined"
#endif

namespace fs = std::filesystem;
using ompl_manip_tests::haveCommand;
using ompl_manip_tests::lines;
using ompl_manip_tests::readFile;
using testing::AllOf;
using testing::HasSubstr;

namespace
{
    const std::string cli = OMPL_MANIP_CLI;
    const std::string tinyScenario = std::string(OMPL_MANIP_SOURCE_DIR) + "/tests/data/tiny_ball.yaml";

    std::string quote(const std::string &text)
    {
        std::string out = "'";
        for (char c : text)
            out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
        return out + "'";
    }




    struct Result
    {
        int status{-1};
        std::string out, err;
    };

    /** A fresh temporary directory per test (kept if the test failed). */
    class CliTest : public testing::Test
    {
    protected:
        void SetUp() override
        {
            static std::atomic<int> counter{0};
            const auto *info = testing::UnitTest::GetInstance()->current_test_info();
            dir_ = fs::temp_directory_path() /
                   ("ompl_manip_test_cli_" + std::string(info->name()) + "_" + std::to_string(::getpid()) + "_" +
                    std::to_string(counter++));
            fs::remove_all(dir_);
            fs::create_directories(dir_);
        }
        void TearDown() override
        {
            if (!HasFailure())
                fs::remove_all(dir_);
            else
                std::cerr << "test outputs kept in " << dir_ << "\n";
        }

        /** Run `ompl-manip ARGS` in the temporary directory; stdout and stderr captured. */
        Result run(const std::string &args)
        {
            const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
            const std::string command = "cd " + quote(dir_.string()) + " && " + quote(cli) + " " + args + " > " +
                                        quote(out.string()) + " 2> " + quote(err.string());
            const int raw = std::system(command.c_str());
            Result r;
            r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
            r.out = readFile(out);
            r.err = readFile(err);
            return r;
        }

        fs::path dir_;
    };

    int countMatches(const std::string &text, const std::regex &re)
    {
        return static_cast<int>(std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
    }
}  // namespace

TEST_F(CliTest, HelpListsEveryVerbAndOption)
{
    for (const std::string args : {"--help", "-h", "help"})
    {
        const Result r = run(args);
        EXPECT_EQ(r.status, 0) << args;
        for (const char *word : {"plan", "benchmark", "graph", "planners", "SCENARIO", "--planner", "--time", "--seed",
                                 "--output", "--runs", "--no-plots", "--guidance", "--plugin-path", "--help", "Scenario.h",
                                 "README"})
            EXPECT_THAT(r.out, HasSubstr(word)) << args;
        for (const char *file : {"_path.json", ".log", ".db", ".png", ".json", ".dot"})
            EXPECT_THAT(r.out, HasSubstr(file)) << args;
    }
    const std::map<std::string, std::vector<std::string>> verbOptions{
        {"plan", {"--planner", "--time", "--seed", "--output"}},
        {"benchmark", {"--runs", "--time", "--seed", "--output", "--no-plots"}},
        {"graph", {"--guidance", "--output"}},
        {"planners", {"--plugin-path", "OMPL_MANIP_PLUGIN_PATH"}}};
    for (const auto &verb : verbOptions)
        for (const std::string &args : {verb.first + " --help", "help " + verb.first})
        {
            const Result r = run(args);
            EXPECT_EQ(r.status, 0) << args;
            EXPECT_THAT(r.out, HasSubstr("usage: ompl-manip " + verb.first)) << args;
            for (const std::string &option : verb.second)
                EXPECT_THAT(r.out, HasSubstr(option)) << args;
        }
}

TEST_F(CliTest, UnknownVerbOrOptionExitsTwo)
{
    Result r = run("frobnicate " + quote(tinyScenario));
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("ompl-manip: "));
    EXPECT_THAT(r.err, HasSubstr("frobnicate"));
    EXPECT_THAT(r.err, HasSubstr("--help"));
    EXPECT_TRUE(r.out.empty());

    r = run("");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("--help"));

    r = run("plan " + quote(tinyScenario) + " --bogus 3");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("--bogus"));
    EXPECT_THAT(r.err, HasSubstr("plan --help"));

    // An option of another verb, a bad number, a missing value, a missing scenario argument.
    for (const std::string &args : std::vector<std::string>{"graph " + quote(tinyScenario) + " --runs 2",
                                   "benchmark " + quote(tinyScenario) + " --runs two",
                                   "benchmark " + quote(tinyScenario) + " --time -1",
                                   "plan " + quote(tinyScenario) + " --seed 0", "plan " + quote(tinyScenario) + " --time",
                                   "graph " + quote(tinyScenario) + " --guidance sideways", "plan"})
    {
        r = run(args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_THAT(r.err, HasSubstr("ompl-manip: ")) << args;
        EXPECT_EQ(lines(r.err).size(), 1u) << args << "\n" << r.err;
    }
}

TEST_F(CliTest, OptionsAreWholeLongOptionsGivenOnce)
{
    // --name=value reads as --name value; an abbreviation, a repeated option and a value for a flag
    // are errors (Boost.Program_options without guessing).
    Result r = run("graph " + quote(tinyScenario) + " --guidance=none --output=eq");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir_ / "eq" / "tiny_ball_none.dot"));
    for (const std::string &args : std::vector<std::string>{"plan " + quote(tinyScenario) + " --plan MRRT_waypoint",
                                                            "plan " + quote(tinyScenario) + " --time 1 --time 2",
                                                            "benchmark " + quote(tinyScenario) + " --no-plots=yes",
                                                            "plan " + quote(tinyScenario) + " -t 1",
                                                            "plan " + quote(tinyScenario) + " " + quote(tinyScenario)})
    {
        r = run(args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_THAT(r.err, HasSubstr("ompl-manip: ")) << args;
        EXPECT_EQ(lines(r.err).size(), 1u) << args << "\n" << r.err;
    }
}

TEST_F(CliTest, PlannersListsTheRegistryWithParametersAndPlugins)
{
    Result r = run("planners");
    ASSERT_EQ(r.status, 0) << r.err;
    // OMPL's planners are built in; MRRT and ContinuousRRT come from the plugin next to the library.
    EXPECT_TRUE(std::regex_search(r.out, std::regex("(^|\n)RRTConnect +OMPL ")));
    EXPECT_TRUE(std::regex_search(r.out, std::regex("(^|\n)MRRT +/\\S*/ompl_manip/plugins/libompl_manip_planners\\.so ")))
        << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("(^|\n)ContinuousRRT +/\\S*libompl_manip_planners\\.so ")));
    // Parameters, indented under their planner: MRRT's range and projector.
    EXPECT_TRUE(std::regex_search(r.out, std::regex("\n  range +0 ")));
    EXPECT_THAT(r.out, HasSubstr("\n  projector "));
    EXPECT_THAT(r.out, HasSubstr("plugins loaded:"));

    // More plugins from --plugin-path; a directory that does not exist is an error naming it.
    r = run("planners --plugin-path " + quote(TEST_PLUGIN_DIR "/good"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("TestPlanner"));
    r = run("planners --plugin-path " + quote((dir_ / "no_such_dir").string()));
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr((dir_ / "no_such_dir").string()));
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    // Two plugins registering one name: an error naming the name and both files.
    r = run("planners --plugin-path " + quote(TEST_PLUGIN_DIR "/same_name"));
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, AllOf(HasSubstr("SameName"), HasSubstr("same_name_a"), HasSubstr("same_name_b")));
    // planners takes no scenario.
    r = run("planners " + quote(tinyScenario));
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("takes no SCENARIO"));
}

TEST_F(CliTest, MissingScenarioFileExitsTwoNamingIt)
{
    const std::string missing = (dir_ / "no_such_dir" / "missing_scenario.yaml").string();
    for (const std::string verb : {"plan", "benchmark", "graph"})
    {
        const Result r = run(verb + " " + quote(missing));
        EXPECT_EQ(r.status, 2) << verb;
        EXPECT_THAT(r.err, HasSubstr("ompl-manip: ")) << verb;
        EXPECT_THAT(r.err, HasSubstr(missing)) << verb;
    }
}

TEST_F(CliTest, BadScenarioExitsTwoWithOneLine)
{
    std::string yaml = readFile(tinyScenario);
    yaml = std::regex_replace(yaml, std::regex("graph: waypoint"), "graph: sideways");
    yaml = std::regex_replace(yaml, std::regex(R"(\.\./\.\./demos/models/)"),
                              std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/");
    const fs::path bad = dir_ / "bad.yaml";
    std::ofstream(bad) << yaml;
    const Result r = run("graph " + quote(bad.string()) + " --output out");
    EXPECT_EQ(r.status, 2);
    ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_THAT(r.err, testing::StartsWith("ompl-manip: "));
    EXPECT_THAT(r.err, HasSubstr("sideways"));
}

TEST_F(CliTest, GraphWritesDotFilesMatchingTheGraphs)
{
    // The graphs, built here independently of the program.
    ompl_manip::tools::ScenarioWorld world(ompl_manip::tools::loadScenario(tinyScenario));
    const std::string name = world.scenario().name;

    Result r = run("graph " + quote(tinyScenario) + " --output out");
    ASSERT_EQ(r.status, 0) << r.err;
    // Default: the guidances of the scenario's planners (waypoint for MRRT, none for RRTConnect).
    EXPECT_TRUE(fs::exists(dir_ / "out" / (name + "_waypoint.dot")));
    EXPECT_TRUE(fs::exists(dir_ / "out" / (name + "_none.dot")));
    EXPECT_FALSE(fs::exists(dir_ / "out" / (name + "_states.dot")));

    r = run("graph " + quote(tinyScenario) + " --guidance all --output all");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::regex node(R"(^\s*s\d+ \[label=)", std::regex::multiline);
    const std::regex edge(R"(^\s*s\d+ -> s\d+ )", std::regex::multiline);
    for (auto guidance : {ompl_manip::affordance::Guidance::None, ompl_manip::affordance::Guidance::States,
                          ompl_manip::affordance::Guidance::Waypoints})
    {
        const std::string g = ompl_manip::affordance::guidanceName(guidance);
        const fs::path dot = dir_ / "all" / (name + "_" + g + ".dot");
        ASSERT_TRUE(fs::exists(dot)) << dot;
        const std::string text = readFile(dot);
        EXPECT_THAT(text, testing::StartsWith("digraph"));
        const auto &graph = *world.problem(guidance).graph;
        EXPECT_EQ(countMatches(text, node), static_cast<int>(graph.stateCount())) << g;
        EXPECT_EQ(countMatches(text, edge), static_cast<int>(graph.transitionCount())) << g;
        EXPECT_THAT(r.out, HasSubstr("graph " + g + ": " + std::to_string(graph.stateCount()) + " states, " +
                                     std::to_string(graph.transitionCount()) + " transitions"));
        if (haveCommand("dot"))
        {
            EXPECT_TRUE(fs::exists(dir_ / "all" / (name + "_" + g + ".png"))) << g;
        }
    }
}

TEST_F(CliTest, PlanRunsOnePlannerAndWritesThePathWhenSolved)
{
    const Result r = run("plan " + quote(tinyScenario) + " --planner RRTConnect_none --time 0.3 --output out");
    ASSERT_TRUE(r.status == 0 || r.status == 1) << r.status << "\n" << r.err;
    EXPECT_THAT(r.out, HasSubstr("RRTConnect_none"));
    EXPECT_THAT(r.out, HasSubstr("status: "));
    EXPECT_THAT(r.out, HasSubstr("time: "));
    const fs::path path = dir_ / "out" / "tiny_ball_path.json";
    EXPECT_EQ(fs::exists(path), r.status == 0);
    if (r.status == 0)
    {
        boost::property_tree::ptree json;
        std::istringstream in(readFile(path));
        EXPECT_NO_THROW(boost::property_tree::read_json(in, json));
    }

    const Result unknown = run("plan " + quote(tinyScenario) + " --planner NoSuchPlanner");
    EXPECT_EQ(unknown.status, 2);
    EXPECT_THAT(unknown.err, HasSubstr("NoSuchPlanner"));
    EXPECT_THAT(unknown.err, HasSubstr("MRRT_waypoint"));
}

TEST_F(CliTest, PlanWritesThePathOfEachPlannerKind)
{
    // The tiny scenario with an easy goal: the ball stays where it is and the arm turns its
    // shoulder, a motion inside the "free" state that both planners find at once.
    std::string yaml = readFile(tinyScenario);
    yaml = std::regex_replace(yaml, std::regex(R"(\.\./\.\./demos/models/)"),
                              std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/");
    const std::size_t goal = yaml.find("\ngoal:");
    ASSERT_NE(goal, std::string::npos);
    std::string tail = yaml.substr(goal);
    tail = std::regex_replace(tail, std::regex("ur5/shoulder_pan_joint: 0,"), "ur5/shoulder_pan_joint: 0.8,",
                              std::regex_constants::format_first_only);
    tail = std::regex_replace(tail, std::regex(R"(xyz: \[0\.3, 0\.3, 0\.792\])"), "xyz: [0.3, -0.3, 0.792]");
    const fs::path scenario = dir_ / "arm_only.yaml";
    std::ofstream(scenario) << yaml.substr(0, goal) << tail;

    for (const std::string planner : {"MRRT_waypoint", "RRTConnect_none"})
    {
        const fs::path out = dir_ / ("out_" + planner);
        const Result r = run("plan " + quote(scenario.string()) + " --planner " + planner + " --time 10 --output " +
                             quote(out.string()));
        ASSERT_EQ(r.status, 0) << planner << "\n" << r.out << r.err;
        EXPECT_THAT(r.out, HasSubstr("status: Exact solution"));
        const fs::path path = out / "tiny_ball_path.json";
        EXPECT_THAT(r.out, HasSubstr(path.string()));
        ASSERT_TRUE(fs::exists(path));
        boost::property_tree::ptree json;
        std::istringstream in(readFile(path));
        ASSERT_NO_THROW(boost::property_tree::read_json(in, json)) << planner;
        // Both kinds list the configurations (13 values: 6 joints, the ball's translation and quaternion).
        const auto &states = json.get_child("states");
        ASSERT_GE(states.size(), 2u);
        EXPECT_EQ(states.front().second.get_child("q").size(), 13u);
        if (planner == "MRRT_waypoint")
        {
            EXPECT_THAT(r.out, HasSubstr("manipulation path: "));
            EXPECT_THAT(r.out, HasSubstr("optimized path: "));
            EXPECT_FALSE(json.get_child("segments").empty());
            // The raw path next to the optimized one, and the optimization's figures.
            EXPECT_FALSE(json.get_child("raw.segments").empty());
            EXPECT_FALSE(json.get_child("raw.states").empty());
            EXPECT_LE(json.get<double>("optimization.length"), json.get<double>("optimization.raw_length"));
            EXPECT_GE(json.get<double>("optimization.length"), json.get<double>("optimization.straight_distance"));
            // The trajectory, as JSON and CSV, from rest to rest.
            const fs::path tj = out / "tiny_ball_trajectory.json", tc = out / "tiny_ball_trajectory.csv";
            ASSERT_TRUE(fs::exists(tj) && fs::exists(tc));
            boost::property_tree::ptree trajectory;
            std::istringstream tin(readFile(tj));
            ASSERT_NO_THROW(boost::property_tree::read_json(tin, trajectory));
            EXPECT_GT(trajectory.get<double>("duration"), 0.0);
            const auto &samples = trajectory.get_child("samples");
            ASSERT_GE(samples.size(), 2u);
            EXPECT_EQ(samples.front().second.get_child("q").size(), 13u);
            EXPECT_EQ(samples.front().second.get_child("v").size(), 12u);
            for (const auto *sample : {&samples.front().second, &samples.back().second})
                for (const auto &v : sample->get_child("v"))
                    EXPECT_EQ(v.second.get_value<double>(), 0.0);
            const std::string csv = readFile(tc);
            EXPECT_EQ(csv.rfind("time,segment,transition,q0,", 0), 0u);
            EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), samples.size() + 1);
            // --optimize 0: no optimization, the raw path is the path.
            const Result raw = run("plan " + quote(scenario.string()) + " --planner " + planner +
                                   " --time 10 --optimize 0 --output " + quote(out.string()));
            ASSERT_EQ(raw.status, 0) << raw.out << raw.err;
            EXPECT_THAT(raw.out, Not(HasSubstr("optimized path: ")));
            const Result bad = run("plan " + quote(scenario.string()) + " --optimize -1");
            EXPECT_EQ(bad.status, 2);
            EXPECT_THAT(bad.err, HasSubstr("--optimize"));
            // --path-step: the states of the file that far apart (configuration distance), at most.
            const Result coarse = run("plan " + quote(scenario.string()) + " --planner " + planner +
                                      " --time 10 --optimize 0 --path-step 0.05 --output " + quote((out / "coarse").string()));
            ASSERT_EQ(coarse.status, 0) << coarse.out << coarse.err;
            boost::property_tree::ptree coarseJson;
            std::istringstream coarseIn(readFile(out / "coarse" / "tiny_ball_path.json"));
            ASSERT_NO_THROW(boost::property_tree::read_json(coarseIn, coarseJson));
            const std::size_t fine = json.get_child("raw.states").size(), few = coarseJson.get_child("states").size();
            EXPECT_LT(few, fine) << "--path-step 0.05 should write fewer states than the default 0.005";
            for (const char *step : {"0", "-1", "x", "11"})
            {
                const Result wrong = run("plan " + quote(scenario.string()) + " --path-step " + step);
                EXPECT_EQ(wrong.status, 2) << step;
                EXPECT_THAT(wrong.err, HasSubstr("--path-step")) << step;
            }
        }
        else
            EXPECT_EQ(states.front().second.get<std::string>("graph_state"), "free");
    }
}

TEST_F(CliTest, BenchmarkWritesLogDatabaseAndJson)
{
    const unsigned int runs = 2;
    const Result r = run("benchmark " + quote(tinyScenario) + " --runs 2 --time 0.5 --output out");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<std::string> plannerNames{"MRRT_waypoint", "RRTConnect_none"};
    const fs::path out = dir_ / "out";
    const fs::path log = out / "tiny_ball.log", db = out / "tiny_ball.db";

    // One progress line per run on stderr.
    EXPECT_EQ(countMatches(r.err, std::regex(R"(\[run \d+/4\] )")), 4) << r.err;
    EXPECT_THAT(r.err, HasSubstr("[run 4/4] RRTConnect_none"));

    // The log is accepted by OMPL's own tool.
    ASSERT_TRUE(fs::exists(log));
    EXPECT_THAT(readFile(log), HasSubstr("Experiment tiny_ball"));
    if (!haveCommand("ompl_benchmark_statistics"))
        std::cerr << "ompl_benchmark_statistics (Debian package ompl-demos) not installed: log and database not checked\n";
    else
    {
        const fs::path check = dir_ / "check.db";
        EXPECT_EQ(std::system(("ompl_benchmark_statistics " + quote(log.string()) + " -d " + quote(check.string()) +
                               " > /dev/null 2>&1")
                                  .c_str()),
                  0);

        // The program's database: runs × planners rows, the planners by name.
        ASSERT_TRUE(fs::exists(db));
        auto query = [&](const std::string &sql) {
            const fs::path result = dir_ / "query.txt";
            const std::string command =
                haveCommand("sqlite3")
                    ? "sqlite3 " + quote(db.string()) + " " + quote(sql) + " > " + quote(result.string())
                    : "/usr/bin/python3 -c " +
                          quote("import sqlite3,sys\nfor row in sqlite3.connect(sys.argv[1]).execute(sys.argv[2]):\n"
                                "    print('|'.join(str(v) for v in row))") +
                          " " + quote(db.string()) + " " + quote(sql) + " > " + quote(result.string());
            EXPECT_EQ(std::system(command.c_str()), 0) << command;
            return lines(readFile(result));
        };
        EXPECT_EQ(query("SELECT COUNT(*) FROM runs"), std::vector<std::string>{std::to_string(runs * plannerNames.size())});
        EXPECT_EQ(query("SELECT name FROM experiments"), std::vector<std::string>{"tiny_ball"});
        EXPECT_EQ(query("SELECT p.name, COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                        "GROUP BY p.name ORDER BY p.name"),
                  (std::vector<std::string>{"geometric_MRRT_waypoint|2", "geometric_RRTConnect_none|2"}));
        // MRRT's own counters and OMPL's node counts are columns of the runs table.
        const std::vector<std::string> columns = query("SELECT name FROM pragma_table_info('runs')");
        for (const char *column : {"graph_states", "mrrt_nodes", "mrrt_attempts", "time", "solved",
                                   "simplified_correct_solution", "simplified_solution_length", "simplification_time"})
            EXPECT_NE(std::find(columns.begin(), columns.end(), column), columns.end()) << column;
        // OMPL's own verdicts on MRRT's solutions (PathGeometric::check() through our motion validator),
        // before and after its PathSimplifier: every solved run is a correct solution, of every planner.
        EXPECT_EQ(query("SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id WHERE "
                        "r.solved = 1 AND (r.correct_solution != 1 OR "
                        "r.simplified_correct_solution != 1)"),
                  std::vector<std::string>{"0"});
        // The optimization (the simplified columns) never lengthens a path, and keeps to its budget of 1 s
        // (plus what one walk or projection in progress takes). OMPL writes solution_length with 6 digits.
        EXPECT_EQ(query("SELECT COUNT(*) FROM runs WHERE simplified_solution_length > solution_length * (1 + 1e-5) "
                        "OR simplification_time > 2"),
                  std::vector<std::string>{"0"});
        // (tiny_ball is seldom solved within 0.5 s: test_ompl_interfaces checks solved paths of the main
        // scenario through the same OMPL calls.)
    }

    // The last line of stdout is the JSON summary.
    const std::vector<std::string> outLines = lines(r.out);
    ASSERT_FALSE(outLines.empty());
    boost::property_tree::ptree json;
    {
        std::istringstream in(outLines.back());
        ASSERT_NO_THROW(boost::property_tree::read_json(in, json)) << outLines.back();
    }
    EXPECT_EQ(json.get<std::string>("scenario"), "tiny_ball");
    std::vector<std::string> names;
    for (const auto &entry : json.get_child("results"))
    {
        const auto &p = entry.second;
        names.push_back(p.get<std::string>("planner"));
        const double success = p.get<double>("success");
        EXPECT_GE(success, 0.0);
        EXPECT_LE(success, 1.0);
        EXPECT_GT(p.get<double>("median_s"), 0.0);
        EXPECT_GE(p.get<double>("mean_nodes"), 0.0);
        EXPECT_LE(p.get<double>("median_optimized_length"), p.get<double>("median_length") + 1e-9);
        EXPECT_GE(p.get<double>("median_optimize_s"), 0.0);
    }
    EXPECT_EQ(json.get<double>("optimize_s"), 1.0);
    EXPECT_EQ(names, plannerNames);
    // The same JSON is in the output directory.
    EXPECT_EQ(lines(readFile(out / "tiny_ball.json")).back(), outLines.back());

    // The plot, if python3 with matplotlib is there.
    if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0)
    {
        EXPECT_TRUE(fs::exists(out / "tiny_ball.png"));
    }
}

// ------------------------------------------------------------------------- issue 12: bad input

namespace
{
    /** tiny_ball.yaml with absolute model paths and `from` replaced by `to` (or `to` appended). */
    std::string tinyBallWith(const std::string &from, const std::string &to)
    {
        std::string yaml = readFile(tinyScenario);
        yaml = std::regex_replace(yaml, std::regex(R"(\.\./\.\./demos/models/)"),
                                  std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/");
        if (from.empty())
            return yaml + to;
        const auto at = yaml.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos)
            yaml.replace(at, from.size(), to);
        return yaml;
    }
}  // namespace

TEST_F(CliTest, SeedOfTheCommandLineAndOfTheScenarioGiveTheSamePath)
{
    // A ten-digit seed used to be applied after OMPL's generator had started (OMPL logged an error,
    // the exit status was 0 and the run differed from --seed with the same value).
    const fs::path scenario = dir_ / "seeded.yaml";
    std::ofstream(scenario) << tinyBallWith("seed: 1", "seed: 3000000000");
    const std::string common = " --planner MRRT_waypoint --time 60";
    const Result fromOption = run("plan " + quote(tinyScenario) + " --seed 3000000000" + common + " --output a");
    const Result fromFile = run("plan " + quote(scenario.string()) + common + " --output b");
    for (const Result *r : {&fromOption, &fromFile})
    {
        ASSERT_EQ(r->status, 0) << r->out << r->err;
        EXPECT_THAT(r->out, HasSubstr(", seed 3000000000\n"));
        EXPECT_EQ(r->err, "");
    }
    const std::string a = readFile(dir_ / "a" / "tiny_ball_path.json"), b = readFile(dir_ / "b" / "tiny_ball_path.json");
    EXPECT_FALSE(a.empty());
    EXPECT_TRUE(a == b) << "the two path files differ";
}

TEST_F(CliTest, MalformedSeedsExitTwoNamingTheSeed)
{
    for (const std::string seed : {"0x1", "+1", "1.5", "-1", "", "007", "0", "4294967296"})
    {
        Result r = run("plan " + quote(tinyScenario) + " --seed " + quote(seed) + " --output out");
        EXPECT_EQ(r.status, 2) << seed;
        ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
        EXPECT_THAT(r.err, AllOf(HasSubstr("--seed"), HasSubstr("'" + seed + "'"), HasSubstr("4294967295"))) << seed;

        const fs::path scenario = dir_ / "bad_seed.yaml";
        std::ofstream(scenario) << tinyBallWith("seed: 1", "seed: \"" + seed + "\"");
        r = run("graph " + quote(scenario.string()) + " --output out");
        EXPECT_EQ(r.status, 2) << seed;
        ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
        EXPECT_THAT(r.err, AllOf(HasSubstr(scenario.string() + ": seed: "), HasSubstr("\"" + seed + "\""),
                                 HasSubstr("(line 38)")))
            << seed;
    }
    // The largest seed is taken, and it is the one OMPL uses.
    const Result r = run("plan " + quote(tinyScenario) + " --seed 4294967295 --planner RRTConnect_none --time 0.01 --output out");
    EXPECT_TRUE(r.status == 0 || r.status == 1) << r.err;
    EXPECT_THAT(r.out, HasSubstr(", seed 4294967295\n"));
    EXPECT_EQ(r.err, "");
}

TEST_F(CliTest, GraphRejectsWhatPlanWouldChokeOn)
{
    struct Case
    {
        std::string from, to, expected;
    };
    const std::vector<Case> cases{
        {"", "graph: {collision_step: 100}\n", "graph.collision_step: must be at most 10"},
        {"", "graph: {collision_step: 1e-12}\n", "graph.collision_step: collision step too small"},
        {"{name: MRRT_waypoint, type: MRRT, graph: waypoint}",
         "{name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {transition_weights: \"nowhere=2\"}}",
         "planners[0].parameters.transition_weights: planner 'MRRT_waypoint' (MRRT) rejects"},
        {"upper: [0.9, 0.8, 1.6]", "upper: [1e308, 0.8, 1.6]", "models[2].bounds.upper[0]: "},
        {"", "---\nname: second\n", "a second YAML document"},
    };
    for (const Case &c : cases)
    {
        const fs::path scenario = dir_ / "bad.yaml";
        std::ofstream(scenario) << tinyBallWith(c.from, c.to);
        for (const std::string verb : {"graph", "plan"})
        {
            const Result r = run(verb + " " + quote(scenario.string()) + " --output out");
            EXPECT_EQ(r.status, 2) << c.to;
            ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
            EXPECT_THAT(r.err, AllOf(testing::StartsWith("ompl-manip: " + scenario.string() + ": "), HasSubstr(c.expected)))
                << c.to;
        }
    }
    for (const std::string option : {"--time 1e300", "--time 2000000"})
    {
        const Result r = run("plan " + quote(tinyScenario) + " " + option);
        EXPECT_EQ(r.status, 2) << option;
        EXPECT_THAT(r.err, AllOf(HasSubstr("--time"), HasSubstr("at most 1000000"))) << option;
    }
    const Result r = run("benchmark " + quote(tinyScenario) + " --runs 1000001");
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, AllOf(HasSubstr("--runs"), HasSubstr("1000001")));
}
