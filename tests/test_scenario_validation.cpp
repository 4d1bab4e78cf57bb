/* Issue 12, scenario side: every value of a scenario that the planner will use is checked when it is
 * loaded (loadScenario, or ScenarioWorld for what needs the world), with a message naming the file,
 * the key path, the line and the value. The malformed scenarios are made here from
 * tests/data/tiny_ball.yaml by replacing one line (or appending one section). */
#include <ompl_manip/tools/ManipulationProblem.h>
#include <ompl_manip/tools/ScenarioPlanners.h>
#include <ompl_manip/tools/ScenarioWorld.h>

#include <ompl/util/Console.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace ompl_manip;
using testing::AllOf;
using testing::HasSubstr;

namespace
{
    const std::string dataDir = OMPL_MANIP_SOURCE_DIR "/tests/data";
    const std::string source = "validation.yaml";

    std::string tinyBall()
    {
        std::ifstream in(dataDir + "/tiny_ball.yaml");
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    /** tiny_ball with the first occurrence of `from` replaced by `to` (the test fails if absent). */
    std::string replaced(const std::string &from, const std::string &to)
    {
        std::string yaml = tinyBall();
        const auto at = yaml.find(from);
        EXPECT_NE(at, std::string::npos) << "tiny_ball.yaml has no \"" << from << "\"";
        if (at != std::string::npos)
            yaml.replace(at, from.size(), to);
        return yaml;
    }

    std::string appended(const std::string &section)
    {
        return tinyBall() + section;
    }

    /** The 1-based line of the first line of `yaml` that starts with `prefix`. */
    int lineStarting(const std::string &yaml, const std::string &prefix)
    {
        std::istringstream in(yaml);
        int n = 0;
        for (std::string line; std::getline(in, line);)
        {
            ++n;
            if (line.compare(0, prefix.size(), prefix) == 0)
                return n;
        }
        ADD_FAILURE() << "no line starts with " << prefix;
        return -1;
    }

    std::string lineText(int line)
    {
        return "(line " + std::to_string(line) + ")";
    }

    /** The ScenarioError message of loading (world: and of building the world), or a marker. */
    std::string errorOf(const std::string &yaml, bool world = false)
    {
        try
        {
            tools::Scenario s = tools::loadScenarioString(yaml, source, dataDir);
            if (world)
                tools::ScenarioWorld w(std::move(s));
            else
                tools::checkScenarioPlanners(s);
        }
        catch (const tools::ScenarioError &e)
        {
            return e.what();
        }
        catch (const std::exception &e)
        {
            return std::string("not a ScenarioError: ") + e.what();
        }
        return "no error";
    }

    class ScenarioValidation : public testing::Test
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    };
}  // namespace

TEST_F(ScenarioValidation, TheBaseScenarioLoads)
{
    EXPECT_EQ(errorOf(tinyBall(), true), "no error");
}

TEST_F(ScenarioValidation, CollisionStepOutsideItsRange)
{
    // Too large to be read at all (OMPL's fraction step / extent would be >= 1).
    for (const std::string v : {"100", "1e300", "10.5"})
    {
        const std::string yaml = appended("graph: {collision_step: " + v + "}\n");
        EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": graph.collision_step: "), HasSubstr("at most 10"),
                                         HasSubstr("\"" + v + "\""), HasSubstr(lineText(lineStarting(yaml, "graph:")))))
            << v;
    }
    // Readable but too small for this world: a motion across it would take more than 1e6 checks
    // (tiny_ball's extent is about 29: the least step is about 2.9e-5).
    for (const std::string v : {"1e-12", "1e-10", "1e-05"})
    {
        const std::string yaml = appended("graph: {collision_step: " + v + "}\n");
        EXPECT_EQ(errorOf(yaml), "no error") << v;
        EXPECT_THAT(errorOf(yaml, true), AllOf(HasSubstr(source + ": graph.collision_step: "), HasSubstr("too small"),
                                               HasSubstr("\"" + v + "\""), HasSubstr("extent"),
                                               HasSubstr(lineText(lineStarting(yaml, "graph:")))))
            << v;
    }
    // Inside the range: loads (the default 0.02 is covered by TheBaseScenarioLoads).
    for (const std::string v : {"3e-5", "0.5", "9"})
        EXPECT_EQ(errorOf(appended("graph: {collision_step: " + v + "}\n"), true), "no error") << v;
}

TEST_F(ScenarioValidation, CollisionStepNotBelowTheExtentOfASmallWorld)
{
    // The ball alone, floating in a box of 2 cm: the extent is its few centimetres of translation
    // and its rotations (a few units), well below 9, which the reader accepts.
    const std::string yaml = "name: small\n"
                             "models:\n"
                             "  - {name: ball, urdf: ../../demos/models/ball.urdf, root_joint: floating,\n"
                             "     bounds: {lower: [0, 0, 0], upper: [0.02, 0.02, 0.02]}}\n"
                             "graph: {collision_step: 9}\n"
                             "start: {objects: {ball: {xyz: [0.01, 0.01, 0.01]}}}\n"
                             "goal: {objects: {ball: {xyz: [0.01, 0.01, 0.01]}}}\n"
                             "planners: [{name: p, type: RRTConnect}]\n";
    EXPECT_EQ(errorOf(yaml), "no error");
    EXPECT_THAT(errorOf(yaml, true), AllOf(HasSubstr(source + ": graph.collision_step: "), HasSubstr("not below the extent"),
                                           HasSubstr("\"9\""), HasSubstr("(line 5)")));
}

TEST_F(ScenarioValidation, ASetupRefusesAStepOmplCannotUse)
{
    // Beyond the scenario: a problem built by hand with a step at or beyond the extent is an error
    // of makeGraphSetup (it was clamped to the fraction 1, which OMPL then refused without a name).
    tools::ScenarioWorld world(tools::loadScenarioString(tinyBall(), source, dataDir));
    tools::ManipulationProblem problem = world.problem(affordance::Guidance::None);
    EXPECT_NO_THROW(tools::makeGraphSetup(problem));
    problem.collisionStep = 1e3;
    try
    {
        tools::makeGraphSetup(problem);
        ADD_FAILURE() << "no error";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_THAT(e.what(), AllOf(HasSubstr("collision step 1000"), HasSubstr("below the extent")));
    }
}

TEST_F(ScenarioValidation, BoundsPosesAndJointValuesOutsideTheirPhysicalRange)
{
    struct Case
    {
        std::string from, to, key, value, line;
    };
    const std::vector<Case> cases{
        {"upper: [0.9, 0.8, 1.6]", "upper: [1e308, 0.8, 1.6]", "models[2].bounds.upper[0]", "1e308", "    bounds:"},
        {"lower: [-0.6, -0.8, 0.7]", "lower: [-0.6, -1e308, 0.7]", "models[2].bounds.lower[1]", "-1e308", "    bounds:"},
        {"lower: [-0.6, -0.8, 0.7]", "lower: [-0.6, -0.8, .nan]", "models[2].bounds.lower[2]", ".nan", "    bounds:"},
        {"pose: {xyz: [0.2, 0, 0.75]", "pose: {xyz: [0.2, 0, 1001]", "models[0].pose.xyz[2]", "1001", "    pose: {xyz: [0.2"},
        {"rpy: [0, 0, 3.14159265]", "rpy: [0, 0, 1e300]", "models[1].pose.rpy[2]", "1e300", "    pose: {xyz: [-0.25"},
        {"rpy: [0, 0, 3.14159265]", "rpy: [-101, 0, 0]", "models[1].pose.rpy[0]", "-101", "    pose: {xyz: [-0.25"},
        {"ball: {xyz: [0.3, -0.3, 0.792]", "ball: {xyz: [1e300, -0.3, 0.792]", "start.objects.ball.xyz[0]", "1e300",
         "    ball: {xyz: [1e300"},
        {"ball: {xyz: [0.3, 0.3, 0.792], rpy: [0, 0, 0]", "ball: {xyz: [0.3, 0.3, 0.792], rpy: [0, .inf, 0]",
         "goal.objects.ball.rpy[1]", ".inf", "    ball: {xyz: [0.3, 0.3"},
        {"ur5/wrist_3_joint: 0}", "ur5/wrist_3_joint: 1e308}", "start.joints.ur5/wrist_3_joint", "1e308",
         "           ur5/wrist_1_joint"},
    };
    for (const Case &c : cases)
    {
        const std::string yaml = replaced(c.from, c.to);
        EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": " + c.key + ": "), HasSubstr("\"" + c.value + "\""),
                                         HasSubstr(lineText(lineStarting(yaml, c.line)))))
            << c.to;
    }
    // Inside the ranges: a pose 900 m away, an angle of 20 rad.
    EXPECT_EQ(errorOf(replaced("rpy: [0, 0, 3.14159265]", "rpy: [0, 0, 15.70796327]")), "no error");
    EXPECT_EQ(errorOf(replaced("pose: {xyz: [0.2, 0, 0.75]", "pose: {xyz: [900, 0, 0.75]")), "no error");
}

TEST_F(ScenarioValidation, TimeRunsMarginAndInterpolationDensity)
{
    struct Case
    {
        std::string yamlText, key, value;
        bool append;
    };
    const std::vector<Case> cases{
        {"time_limit: 1e300", "time_limit", "1e300", false},
        {"time_limit: 1000001", "time_limit", "1000001", false},
        {"runs: 1000001", "runs", "1000001", false},
        {"runs: 0x10", "runs", "0x10", false},
        {"runs: +2", "runs", "+2", false},
        {"runs: 99999999999999999999999", "runs", "99999999999999999999999", false},
        {"graph: {placement_margin: 1.5}\n", "graph.placement_margin", "1.5", true},
        {"graph: {max_points_per_unit_length: 0.5}\n", "graph.max_points_per_unit_length", "0.5", true},
        {"graph: {max_points_per_unit_length: 1e7}\n", "graph.max_points_per_unit_length", "1e7", true},
        {"optimize: -1\n", "optimize", "-1", true},
        {"optimize: 2000000\n", "optimize", "2000000", true},
        {"timing: {acceleration: 0}\n", "timing.acceleration", "0", true},
        {"timing: {velocity: -2}\n", "timing.velocity", "-2", true},
        {"timing: {period: .nan}\n", "timing.period", ".nan", true},
        {"timing: {jerk: 1}\n", "timing", "jerk", true},
    };
    for (const Case &c : cases)
    {
        std::string yaml;
        if (c.append)
            yaml = appended(c.yamlText);
        else
            yaml = replaced(c.key + ": " + (c.key == "runs" ? "2" : "1"), c.yamlText);
        EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": " + c.key + ": "), HasSubstr("\"" + c.value + "\""),
                                         HasSubstr(lineText(lineStarting(yaml, c.key.substr(0, c.key.find('.')) + ":")))))
            << c.yamlText;
    }
    const tools::Scenario s = tools::loadScenarioString(
        replaced("runs: 2", "runs: 1000000\ngraph: {placement_margin: 1, max_points_per_unit_length: 1e6}"), source, dataDir);
    EXPECT_EQ(s.runs, 1000000u);
    EXPECT_EQ(s.placementMargin, 1.0);
    EXPECT_EQ(s.maxPointsPerUnitLength, 1e6);
    EXPECT_EQ(s.optimizeTime, 1.0);  // the default
    const tools::Scenario t = tools::loadScenarioString(
        appended("optimize: 0\ntiming: {acceleration: 3.5, velocity: 0.5, period: 0.02}\n"), source, dataDir);
    EXPECT_EQ(t.optimizeTime, 0.0);
    EXPECT_EQ(t.timing.acceleration, 3.5);
    EXPECT_EQ(t.timing.velocity, 0.5);
    EXPECT_EQ(t.timing.period, 0.02);
}

TEST_F(ScenarioValidation, SeedsAreDecimalIntegersOfTheFullRange)
{
    const int line = lineStarting(tinyBall(), "seed:");
    for (const std::string bad : {"0x1", "+1", "1.5", "-1", "\"\"", "0", "007", "4294967296", "1e3", "[1]", "99999999999999999999"})
    {
        const std::string yaml = replaced("seed: 1", "seed: " + bad);
        const std::string shown = bad == "\"\"" ? "\"\"" : bad == "[1]" ? "\"[1]\"" : "\"" + bad + "\"";
        const std::string msg = errorOf(yaml);
        EXPECT_THAT(msg, AllOf(HasSubstr(source + ": seed: "), HasSubstr(shown), HasSubstr("4294967295"),
                               HasSubstr(lineText(line))))
            << bad;
    }
    for (const unsigned long seed : {1ul, 999999999ul, 1000000000ul, 3000000000ul, 4294967295ul})
    {
        const tools::Scenario s =
            tools::loadScenarioString(replaced("seed: 1", "seed: " + std::to_string(seed)), source, dataDir);
        EXPECT_EQ(s.seed, seed);
        EXPECT_EQ(tools::parseSeed(std::to_string(seed)), std::optional<unsigned int>(static_cast<unsigned int>(seed)));
    }
    EXPECT_EQ(tools::loadScenario(dataDir + "/tiny_ball.yaml").seed, 1u);
    EXPECT_FALSE(tools::parseSeed(" 1"));
    EXPECT_FALSE(tools::parseSeed("1 "));
}

TEST_F(ScenarioValidation, ASecondYamlDocumentIsAnError)
{
    const std::string yaml = tinyBall() + "---\nname: other\n";
    EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": a second YAML document"), HasSubstr("\"name\""),
                                     HasSubstr(lineText(lineStarting(yaml, "name: other")))));
    EXPECT_THAT(errorOf(tinyBall() + "---\n- 1\n"), HasSubstr("a second YAML document"));
    // One document, with its optional markers, loads.
    EXPECT_EQ(errorOf("---\n" + tinyBall() + "...\n"), "no error");
}

TEST_F(ScenarioValidation, RulePatternsAreBoundedInSizeAndNesting)
{
    const std::string rule = "  - {gripper: \"ur5/gripper\", handle: \"ball/handle\", allow: true}";
    auto withGripperPattern = [&](const std::string &pattern) {
        return replaced(rule, "  - {gripper: \"" + pattern + "\", handle: \"ball/handle\", allow: true}");
    };
    const int line = lineStarting(tinyBall(), "  - {gripper: \"ur5/gripper\"");
    // 20,000 nested groups used to overflow the stack in std::regex's compiler.
    const std::string deep = std::string(20000, '(') + "ur5/gripper" + std::string(20000, ')');
    EXPECT_THAT(errorOf(withGripperPattern(deep)),
                AllOf(HasSubstr(source + ": rules[0].gripper: "), HasSubstr("40011 characters"), HasSubstr("at most 1000"),
                      HasSubstr("\"((((("), HasSubstr(lineText(line))));
    const std::string nested = std::string(33, '(') + "ur5/gripper" + std::string(33, ')');
    EXPECT_THAT(errorOf(withGripperPattern(nested)),
                AllOf(HasSubstr(source + ": rules[0].gripper: "), HasSubstr("33 nested groups"), HasSubstr(lineText(line))));
    EXPECT_THAT(errorOf(withGripperPattern("ur5/" + std::string(1000, 'x'))), HasSubstr("1004 characters"));
    // At the bounds, and parentheses that open no group (escaped, in a class), load.
    EXPECT_EQ(errorOf(withGripperPattern(std::string(32, '(') + "ur5/gripper" + std::string(32, ')')), true), "no error");
    EXPECT_EQ(errorOf(withGripperPattern("ur5/[" + std::string(40, '(') + "]*gripper")), "no error");
    std::string escaped = "ur5/";
    for (int i = 0; i < 40; ++i)
        escaped += "\\\\(";  // in YAML's double quotes "\\(" is the regex \( (a literal parenthesis)
    EXPECT_EQ(errorOf(withGripperPattern(escaped)), "no error");
}

TEST_F(ScenarioValidation, PlannerParametersAreCheckedWhenLoaded)
{
    const std::string mrrt = "{name: MRRT_waypoint, type: MRRT, graph: waypoint}";
    auto withParameters = [&](const std::string &params) {
        return replaced(mrrt, "{name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: " + params + "}");
    };
    const int line = lineStarting(tinyBall(), "  - {name: MRRT_waypoint");
    const std::string key = source + ": planners[0].parameters.transition_weights: ";
    // The syntax when read, by MRRT's own parser.
    EXPECT_THAT(errorOf(withParameters("{transition_weights: \"loop | free\"}")),
                AllOf(HasSubstr(key), HasSubstr("\"loop | free\""), HasSubstr("not name=weight"), HasSubstr(lineText(line))));
    EXPECT_THAT(errorOf(withParameters("{transition_weights: \"loop | free=heavy\"}")),
                AllOf(HasSubstr(key), HasSubstr("the weight 'heavy'"), HasSubstr(lineText(line))));
    EXPECT_THAT(errorOf(withParameters("{transition_weights: \"loop | free=-1\"}")), HasSubstr("the weight '-1'"));
    EXPECT_THAT(errorOf(withParameters("{transition_weights: \"loop | free=2x\"}")), HasSubstr("the weight '2x'"));
    // The names against the graph of the planner's guidance, by ScenarioWorld (so `graph` sees it).
    const std::string unknown = withParameters("{transition_weights: \"loop | free=2;teleport=1\"}");
    EXPECT_EQ(errorOf(unknown), "no error");
    EXPECT_THAT(errorOf(unknown, true), AllOf(HasSubstr(key), HasSubstr("unknown transition 'teleport'"),
                                              HasSubstr("loop | free"), HasSubstr(lineText(line))));
    EXPECT_EQ(errorOf(withParameters("{transition_weights: \"loop | free=2;loop | ur5/gripper > ball/handle=0.5\"}"), true),
              "no error");
    // Numbers below the lower end 0 of their range suggestion, fractions above 1.
    EXPECT_THAT(errorOf(withParameters("{range: -1}")),
                AllOf(HasSubstr(source + ": planners[0].parameters.range: "), HasSubstr("\"-1\""), HasSubstr(">= 0")));
    EXPECT_THAT(errorOf(replaced("{name: RRTConnect_none, type: RRTConnect, graph: none}",
                                 "{name: RRT_none, type: RRT, graph: none, parameters: {goal_bias: 1.5}}")),
                AllOf(HasSubstr(source + ": planners[1].parameters.goal_bias: "), HasSubstr("\"1.5\""),
                      HasSubstr("between 0 and 1")));
    EXPECT_EQ(errorOf(replaced("{name: RRTConnect_none, type: RRTConnect, graph: none}",
                               "{name: RRT_none, type: RRT, graph: none, parameters: {goal_bias: 1, range: 1e3}}")),
              "no error");
}

TEST_F(ScenarioValidation, UnusableNamesAreRefused)
{
    for (const std::string bad : {"ba>ll", "ba/ll", "ba|ll", "\"ba\\nll\"", "ba ll"})
    {
        const std::string yaml = replaced("  - name: ball\n", "  - name: " + bad + "\n");
        EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": models[2].name: "), HasSubstr("invalid model name"),
                                         HasSubstr(lineText(lineStarting(yaml, "  - name: " + bad)))))
            << bad;
    }
    const std::string longName(101, 'b');
    EXPECT_THAT(errorOf(replaced("  - name: ball\n", "  - name: " + longName + "\n")),
                AllOf(HasSubstr("models[2].name: invalid model name"), HasSubstr("1 to 100")));
    EXPECT_THAT(errorOf(replaced("name: tiny_ball", "name: " + longName)), HasSubstr(source + ": name: "));
    EXPECT_THAT(errorOf(replaced("{name: RRTConnect_none,", "{name: \"RRT|none\",")),
                AllOf(HasSubstr(source + ": planners[1].name: "), HasSubstr("\"RRT|none\"")));
    EXPECT_THAT(errorOf(replaced("{name: RRTConnect_none,", "{name: \"RRT>none\",")), HasSubstr("planners[1].name"));
}
