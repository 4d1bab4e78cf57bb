/* Tests of the scenario layer (tools/Scenario.h): the YAML syntax checks of loadScenario, the world
 * checks of ScenarioWorld, the problems it hands out and makePlanner. The world is a UR5 next to a
 * table with an open box on it and a ball resting in the box (demos/models). */
#include <ompl_manip/collision/CollisionChecker.h>
#include <ompl_manip/graph/GraphStateSpace.h>
#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/tools/ScenarioPlanners.h>
#include <ompl_manip/tools/ScenarioWorld.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

using namespace ompl_manip;
using testing::AllOf;
using testing::HasSubstr;
using testing::Not;

namespace
{
    const std::string modelDir = OMPL_MANIP_SOURCE_DIR "/demos/models";
    const std::string source = "test_scenario.yaml";

    /* Heights: the table top at 0.75, the box floor's top face 1 cm higher; the ball (radius 0.04)
       rests on it with the placement margin 0.002. */
    constexpr double boxFloor = 0.76;
    constexpr double ballRest = boxFloor + 0.04 + 0.002;

    /* The UR5 "ready" pose (upper arm up, forearm horizontal, gripper pointing down). */
    const std::string readyJoints =
        "{ur5/shoulder_pan_joint: 0, ur5/shoulder_lift_joint: -1.5707963, ur5/elbow_joint: 1.5707963, "
        "ur5/wrist_1_joint: -1.5707963, ur5/wrist_2_joint: -1.5707963, ur5/wrist_3_joint: 0}";

    /* The sections of the test scenario, in file order; a test replaces or drops (empty) some. */
    using Sections = std::vector<std::pair<std::string, std::string>>;

    Sections defaultSections()
    {
        return {
            {"name", "name: ball_in_box\n"},
            {"models", "models:\n"
                       "  - name: table\n"
                       "    urdf: table.urdf\n"
                       "    documentation: table.srdf\n"
                       "    pose: {xyz: [0.2, 0, 0.75]}\n"
                       "  - name: ur5\n"
                       "    urdf: ur5.urdf\n"
                       "    documentation: ur5.srdf\n"
                       "    root_joint: fixed\n"
                       "    pose: {xyz: [-0.25, 0, 0.75], rpy: [0, 0, 3.14159265]}\n"
                       "  - name: open_box\n"
                       "    urdf: open_box.urdf\n"
                       "    documentation: open_box.srdf\n"
                       "    pose: {xyz: [0.35, 0, 0.76]}\n"
                       "  - name: ball\n"
                       "    urdf: ball.urdf\n"
                       "    documentation: ball.srdf\n"
                       "    root_joint: floating\n"
                       "    bounds: {lower: [-0.6, -0.8, 0.7], upper: [0.9, 0.8, 1.6]}\n"},
            {"start", "start:\n"
                      "  joints: " + readyJoints + "\n"
                      "  objects:\n"
                      "    ball: {xyz: [0.35, 0, 0.802]}\n"},
            {"goal", "goal:\n"
                     "  joints: " + readyJoints + "\n"
                     "  objects:\n"
                     "    ball: {grasp: \"ur5/gripper > ball/handle\"}\n"},
            {"planners", "planners:\n"
                         "  - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {range: 0.5}}\n"
                         "  - name: RRTConnect_states\n"
                         "    type: RRTConnect\n"
                         "    graph: states\n"},
            {"rest", "time_limit: 5\n"
                     "runs: 3\n"
                     "seed: 7\n"
                     "output: results/ball_in_box\n"},
        };
    }

    std::string compose(const Sections &sections)
    {
        std::string yaml;
        for (const auto &s : sections)
            yaml += s.second;
        return yaml;
    }

    /* The default scenario with some sections replaced ("" drops one). */
    std::string scenarioWith(const std::map<std::string, std::string> &changes)
    {
        Sections sections = defaultSections();
        for (const auto &c : changes)
        {
            bool found = false;
            for (auto &s : sections)
                if (s.first == c.first)
                {
                    s.second = c.second;
                    found = true;
                }
            EXPECT_TRUE(found) << "no section " << c.first;
        }
        return compose(sections);
    }

    tools::Scenario load(const std::string &yaml)
    {
        return tools::loadScenarioString(yaml, source, modelDir);
    }

    /* The message of the ScenarioError that loading (and, if world, building the world) throws.
       OMPL_MANIP_PRINT_ERRORS=1 prints every message (to review their wording). */
    std::string errorOf(const std::string &yaml, bool world = false)
    {
        try
        {
            tools::Scenario s = load(yaml);
            if (world)
                tools::ScenarioWorld w(std::move(s));
            else
                tools::checkScenarioPlanners(s);
        }
        catch (const tools::ScenarioError &e)
        {
            if (std::getenv("OMPL_MANIP_PRINT_ERRORS"))
                std::cout << "    " << e.what() << std::endl;
            return e.what();
        }
        catch (const std::exception &e)
        {
            return std::string("not a ScenarioError: ") + e.what();
        }
        return "no error";
    }

    std::string worldErrorOf(const std::string &yaml)
    {
        return errorOf(yaml, true);
    }

    class ScenarioTest : public testing::Test
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    };

    const model::Joint &jointNamed(const model::Device &d, const std::string &name)
    {
        return d.joints()[static_cast<std::size_t>(d.jointIndex(name))];
    }
}  // namespace

// ------------------------------------------------------------------------------------- syntax

TEST_F(ScenarioTest, LoadsTheDefaultScenario)
{
    const tools::Scenario s = load(scenarioWith({}));
    EXPECT_EQ(s.file, source);
    EXPECT_EQ(s.name, "ball_in_box");
    ASSERT_EQ(s.models.size(), 4u);
    EXPECT_EQ(s.models[0].name, "table");
    EXPECT_TRUE(std::filesystem::path(s.models[0].urdf).is_absolute());
    EXPECT_TRUE(std::filesystem::exists(s.models[0].urdf));
    EXPECT_EQ(std::filesystem::path(s.models[0].urdf).filename(), "table.urdf");
    EXPECT_EQ(std::filesystem::path(s.models[1].documentation).filename(), "ur5.srdf");
    EXPECT_EQ(s.models[1].rootJoint, model::JointType::Fixed);
    EXPECT_NEAR(s.models[1].pose.p.x(), -0.25, 1e-12);
    EXPECT_NEAR(s.models[1].pose.R(0, 0), -1.0, 1e-12);  // yaw π
    EXPECT_EQ(s.models[3].rootJoint, model::JointType::Floating);
    EXPECT_DOUBLE_EQ(s.models[3].lower.z(), 0.7);
    EXPECT_DOUBLE_EQ(s.models[3].upper.x(), 0.9);
    EXPECT_TRUE(s.models[0].lower.isApprox(Eigen::Vector3d(-2, -2, -2)));  // default bounds
    ASSERT_EQ(s.start.joints.size(), 6u);
    EXPECT_NEAR(s.start.joints.at("ur5/elbow_joint"), 1.5707963, 1e-12);
    ASSERT_EQ(s.start.objects.count("ball"), 1u);
    ASSERT_TRUE(s.start.objects.at("ball").pose.has_value());
    EXPECT_NEAR(s.start.objects.at("ball").pose->p.z(), ballRest, 1e-12);
    EXPECT_EQ(s.start.key, "start");
    ASSERT_EQ(s.goals.size(), 1u);
    EXPECT_EQ(s.goals[0].key, "goal");
    EXPECT_FALSE(s.goals[0].objects.at("ball").pose.has_value());
    EXPECT_EQ(s.goals[0].objects.at("ball").grasp, "ur5/gripper > ball/handle");
    ASSERT_EQ(s.planners.size(), 2u);
    EXPECT_EQ(s.planners[0].name, "MRRT_waypoint");
    EXPECT_EQ(s.planners[0].type, "MRRT");
    EXPECT_EQ(s.planners[0].graph, affordance::Guidance::Waypoints);
    EXPECT_EQ(s.planners[0].parameters.at("range"), "0.5");
    EXPECT_EQ(s.planners[0].key, "planners[0]");
    EXPECT_EQ(s.planners[1].graph, affordance::Guidance::States);
    EXPECT_TRUE(s.planners[1].parameters.empty());
    EXPECT_DOUBLE_EQ(s.timeLimit, 5.0);
    EXPECT_EQ(s.runs, 3u);
    EXPECT_EQ(s.seed, 7u);
    EXPECT_EQ(s.output, "results/ball_in_box");
    // Defaults of the optional sections.
    EXPECT_TRUE(s.crossedFoliation);
    EXPECT_DOUBLE_EQ(s.placementMargin, 0.002);
    EXPECT_DOUBLE_EQ(s.collisionStep, 0.02);
    EXPECT_DOUBLE_EQ(s.maxPointsPerUnitLength, 20.0);
    EXPECT_TRUE(s.rules.empty());
    EXPECT_TRUE(s.disabledCollisions.empty());
    // Lines of the keys (1-based).
    EXPECT_EQ(s.lines.at("name"), 1);
    EXPECT_EQ(s.lines.at("models"), 2);
    EXPECT_EQ(s.lines.at("models[1].urdf"), 8);
}

TEST_F(ScenarioTest, DefaultsOfTheOptionalTopLevelKeys)
{
    const tools::Scenario s = load(scenarioWith({{"rest", ""}}));
    EXPECT_DOUBLE_EQ(s.timeLimit, 10.0);
    EXPECT_EQ(s.runs, 10u);
    EXPECT_EQ(s.seed, 1u);
    EXPECT_EQ(s.output, "");
}

TEST_F(ScenarioTest, ReadsTheOptionalSections)
{
    const tools::Scenario s = load(scenarioWith({{"rest", "disable_collisions:\n"
                                                          "  - [ur5/left_finger_link, ball/base_link]\n"
                                                          "rules:\n"
                                                          "  - {gripper: \"ur5/.*\", handle: \"ball/.*\", allow: false}\n"
                                                          "  - {handle: \"box/.*\"}\n"
                                                          "graph:\n"
                                                          "  crossed_foliation: false\n"
                                                          "  placement_margin: 0.003\n"
                                                          "  collision_step: 0.01\n"
                                                          "  max_points_per_unit_length: 50\n"}}));
    ASSERT_EQ(s.disabledCollisions.size(), 1u);
    EXPECT_EQ(s.disabledCollisions[0].first, "ur5/left_finger_link");
    EXPECT_EQ(s.disabledCollisions[0].second, "ball/base_link");
    ASSERT_EQ(s.rules.size(), 2u);
    EXPECT_EQ(s.rules[0].gripper, "ur5/.*");
    EXPECT_EQ(s.rules[0].handle, "ball/.*");
    EXPECT_FALSE(s.rules[0].allow);
    EXPECT_EQ(s.rules[1].gripper, ".*");
    EXPECT_TRUE(s.rules[1].allow);
    EXPECT_FALSE(s.crossedFoliation);
    EXPECT_DOUBLE_EQ(s.placementMargin, 0.003);
    EXPECT_DOUBLE_EQ(s.collisionStep, 0.01);
    EXPECT_DOUBLE_EQ(s.maxPointsPerUnitLength, 50.0);
}

TEST_F(ScenarioTest, GoalAsAList)
{
    const tools::Scenario s = load(scenarioWith({{"goal", "goal:\n"
                                                          "  - joints: " + readyJoints + "\n"
                                                          "    objects: {ball: {grasp: \"ur5/gripper > ball/handle\"}}\n"
                                                          "  - objects:\n"
                                                          "      ball: {xyz: [0.3, 0.1, 0.802], rpy: [0, 0, 1]}\n"}}));
    ASSERT_EQ(s.goals.size(), 2u);
    EXPECT_EQ(s.goals[0].key, "goal[0]");
    EXPECT_EQ(s.goals[1].key, "goal[1]");
    EXPECT_EQ(s.goals[0].joints.size(), 6u);
    EXPECT_TRUE(s.goals[1].joints.empty());
    ASSERT_TRUE(s.goals[1].objects.at("ball").pose.has_value());
    EXPECT_NEAR(s.goals[1].objects.at("ball").pose->p.y(), 0.1, 1e-12);
    EXPECT_NEAR(std::atan2(s.goals[1].objects.at("ball").pose->R(1, 0), s.goals[1].objects.at("ball").pose->R(0, 0)),
                1.0, 1e-12);
}

TEST_F(ScenarioTest, GraspTextIsNormalized)
{
    const tools::Scenario s =
        load(scenarioWith({{"goal", "goal:\n  objects: {ball: {grasp: \"  ur5/gripper>ball/handle \"}}\n"}}));
    EXPECT_EQ(s.goals[0].objects.at("ball").grasp, "ur5/gripper > ball/handle");
}

class MissingRequiredKey : public ScenarioTest, public testing::WithParamInterface<std::string>
{
};

TEST_P(MissingRequiredKey, IsAnError)
{
    const std::string key = GetParam();
    const std::string msg = errorOf(scenarioWith({{key, ""}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": " + key + ": "), HasSubstr("missing")));
}

INSTANTIATE_TEST_SUITE_P(Scenario, MissingRequiredKey, testing::Values("name", "models", "start", "goal", "planners"));

TEST_F(ScenarioTest, MissingRequiredKeyInsideAModel)
{
    std::string yaml = scenarioWith({});
    const std::string line = "    urdf: open_box.urdf\n";
    yaml.erase(yaml.find(line), line.size());
    EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": models[2].urdf: "), HasSubstr("missing")));

    const std::string msg = errorOf(scenarioWith({{"planners", "planners:\n  - {name: a}\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": planners[0].type: "), HasSubstr("missing")));
}

TEST_F(ScenarioTest, EmptyListsAreErrors)
{
    EXPECT_THAT(errorOf(scenarioWith({{"models", "models: []\n"}})),
                AllOf(HasSubstr(source + ": models: "), HasSubstr("at least one"), HasSubstr("\"[]\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"planners", "planners: []\n"}})),
                AllOf(HasSubstr(source + ": planners: "), HasSubstr("at least one")));
    EXPECT_THAT(errorOf(scenarioWith({{"goal", "goal: []\n"}})), AllOf(HasSubstr(source + ": goal: "), HasSubstr("at least one")));
}

TEST_F(ScenarioTest, UnknownTopLevelKey)
{
    const std::string msg = errorOf(scenarioWith({{"rest", "time_limt: 5\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": "), HasSubstr("unknown key \"time_limt\""), HasSubstr("time_limit"),
                           HasSubstr("(line 34)")));
}

TEST_F(ScenarioTest, UnknownNestedKeys)
{
    std::string yaml = scenarioWith({});
    yaml.replace(yaml.find("    pose: {xyz: [0.35"), 9, "    poses:");
    EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": models[2]: "), HasSubstr("unknown key \"poses\"")));

    EXPECT_THAT(errorOf(scenarioWith({{"planners", "planners:\n  - {name: a, type: MRRT, parameter: {range: 1}}\n"}})),
                AllOf(HasSubstr(source + ": planners[0]: "), HasSubstr("unknown key \"parameter\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"start", "start:\n  objects:\n    ball: {xyz: [0, 0, 1], rpz: [0, 0, 0]}\n"}})),
                AllOf(HasSubstr(source + ": start.objects.ball: "), HasSubstr("unknown key \"rpz\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"start", "start:\n  joint: {ur5/elbow_joint: 1}\n"}})),
                AllOf(HasSubstr(source + ": start: "), HasSubstr("unknown key \"joint\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "graph: {colision_step: 0.1}\n"}})),
                AllOf(HasSubstr(source + ": graph: "), HasSubstr("unknown key \"colision_step\"")));
}

TEST_F(ScenarioTest, DuplicateKey)
{
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "runs: 3\nruns: 4\n"}})),
                AllOf(HasSubstr(source + ": "), HasSubstr("duplicate key \"runs\"")));
}

TEST_F(ScenarioTest, WrongTypes)
{
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "runs: many\n"}})),
                AllOf(HasSubstr(source + ": runs: "), HasSubstr("integer"), HasSubstr("\"many\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "runs: 2.5\n"}})), AllOf(HasSubstr(source + ": runs: "), HasSubstr("\"2.5\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "time_limit: [1, 2]\n"}})),
                AllOf(HasSubstr(source + ": time_limit: "), HasSubstr("number"), HasSubstr("\"[1, 2]\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "time_limit: .nan\n"}})),
                AllOf(HasSubstr(source + ": time_limit: "), HasSubstr("finite")));
    EXPECT_THAT(errorOf(scenarioWith({{"models", "models: {name: ur5}\n"}})),
                AllOf(HasSubstr(source + ": models: "), HasSubstr("expected a list"), HasSubstr("\"{name: ur5}\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"name", "name: [a, b]\n"}})),
                AllOf(HasSubstr(source + ": name: "), HasSubstr("string"), HasSubstr("\"[a, b]\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"start", "start:\n  objects:\n    ball: {xyz: [0.35, 0]}\n"}})),
                AllOf(HasSubstr(source + ": start.objects.ball.xyz: "), HasSubstr("3 numbers"), HasSubstr("\"[0.35, 0]\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"start", "start:\n  objects:\n    ball: {xyz: [0.35, zero, 0.8]}\n"}})),
                AllOf(HasSubstr(source + ": start.objects.ball.xyz[1]: "), HasSubstr("\"zero\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"start", "start:\n  joints: {ur5/elbow_joint: up}\n"}})),
                AllOf(HasSubstr(source + ": start.joints.ur5/elbow_joint: "), HasSubstr("number"), HasSubstr("\"up\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "graph: {crossed_foliation: maybe}\n"}})),
                AllOf(HasSubstr(source + ": graph.crossed_foliation: "), HasSubstr("true or false"), HasSubstr("\"maybe\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"start", "start: 3\n"}})),
                AllOf(HasSubstr(source + ": start: "), HasSubstr("expected a map"), HasSubstr("\"3\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "disable_collisions: [[a, b, c]]\n"}})),
                AllOf(HasSubstr(source + ": disable_collisions[0]: "), HasSubstr("pair"), HasSubstr("\"[a, b, c]\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"planners", "planners:\n  - {name: a, type: MRRT, parameters: {range: [1]}}\n"}})),
                AllOf(HasSubstr(source + ": planners[0].parameters.range: "), HasSubstr("\"[1]\"")));
}

TEST_F(ScenarioTest, BadValues)
{
    EXPECT_THAT(errorOf(scenarioWith({{"name", "name: ball in box\n"}})),
                AllOf(HasSubstr(source + ": name: "), HasSubstr("\"ball in box\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "seed: 0\n"}})), AllOf(HasSubstr(source + ": seed: "), HasSubstr("\"0\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "graph: {collision_step: 0}\n"}})),
                AllOf(HasSubstr(source + ": graph.collision_step: "), HasSubstr("> 0"), HasSubstr("\"0\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "graph: {placement_margin: -0.1}\n"}})),
                AllOf(HasSubstr(source + ": graph.placement_margin: "), HasSubstr("\"-0.1\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "rules: [{gripper: \"ur5/(\"}]\n"}})),
                AllOf(HasSubstr(source + ": rules[0].gripper: "), HasSubstr("regular expression"), HasSubstr("\"ur5/(\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"goal", "goal:\n  objects: {ball: {grasp: \"ur5/gripper\"}}\n"}})),
                AllOf(HasSubstr(source + ": goal.objects.ball.grasp: "), HasSubstr("\"ur5/gripper\"")));
    // A pose and a grasp together: a goal's object held at that pose; never a start's.
    EXPECT_THAT(errorOf(scenarioWith({{"start", "start:\n  objects: {ball: {grasp: \"a > b\", xyz: [0, 0, 1], rpy: [0, 0, 0]}}\n"}})),
                AllOf(HasSubstr(source + ": start.objects.ball: "), HasSubstr("a pose or a grasp, not both")));
    EXPECT_THAT(errorOf(scenarioWith({{"goal", "goal:\n  objects: {ball: {grasp: \"a > b\", xyz: [0, 0, 1], size: 2}}\n"}})),
                AllOf(HasSubstr(source + ": goal.objects.ball: "), HasSubstr("\"size\"")));
    EXPECT_EQ(errorOf(scenarioWith({{"goal", "goal:\n  objects: {ball: {grasp: \"a > b\", xyz: [0, 0, 1], rpy: [0, 0, 0]}}\n"}})),
              "no error");
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "disable_collisions: [[ur5/base_link, ur5/base_link]]\n"}})),
                AllOf(HasSubstr(source + ": disable_collisions[0]: "), HasSubstr("\"ur5/base_link\"")));
}

TEST_F(ScenarioTest, BadModels)
{
    std::string yaml = scenarioWith({});
    yaml.replace(yaml.find("name: open_box"), 14, "name: table");
    EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": models[2].name: "), HasSubstr("duplicate"), HasSubstr("\"table\"")));

    yaml = scenarioWith({});
    yaml.replace(yaml.find("name: open_box"), 14, "name: open/box");
    EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": models[2].name: "), HasSubstr("\"open/box\"")));

    yaml = scenarioWith({});
    yaml.replace(yaml.find("pose: {xyz: [0.2, 0, 0.75]}"), 27, "bounds: {lower: [0, 0, 0]}");
    EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": models[0].bounds: "), HasSubstr("fixed")));

    yaml = scenarioWith({});
    yaml.replace(yaml.find("upper: [0.9, 0.8, 1.6]"), 22, "upper: [0.9, 0.8, 0.5]");
    EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": models[3].bounds: "), HasSubstr("lower"), HasSubstr("0.5")));
}

TEST_F(ScenarioTest, BadRootJoint)
{
    std::string yaml = scenarioWith({});
    yaml.replace(yaml.find("root_joint: floating"), 20, "root_joint: hinge");
    const std::string msg = errorOf(yaml);
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": models[3].root_joint: "), HasSubstr("\"hinge\""), HasSubstr("floating"),
                           HasSubstr("(line 19)")));
}

TEST_F(ScenarioTest, MissingUrdfFile)
{
    std::string yaml = scenarioWith({});
    yaml.replace(yaml.find("urdf: ball.urdf"), 15, "urdf: no_such_ball.urdf");
    EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": models[3].urdf: "), HasSubstr("no such file"),
                                     HasSubstr("\"no_such_ball.urdf\""), HasSubstr(modelDir + "/no_such_ball.urdf")));

    yaml = scenarioWith({});
    yaml.replace(yaml.find("documentation: ur5.srdf"), 23, "documentation: ur6.srdf");
    EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(source + ": models[1].documentation: "), HasSubstr("\"ur6.srdf\"")));
}

TEST_F(ScenarioTest, MalformedYaml)
{
    const std::string msg = errorOf("name: x\nmodels: [a, b\nstart: {}\n");
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": malformed YAML"), HasSubstr("line")));
    EXPECT_THAT(errorOf(""), AllOf(HasSubstr(source + ": "), HasSubstr("empty")));
    EXPECT_THAT(errorOf("- a\n- b\n"), AllOf(HasSubstr(source + ": "), HasSubstr("expected a map")));
}

TEST_F(ScenarioTest, DuplicatePlannerName)
{
    const std::string msg = errorOf(scenarioWith({{"planners", "planners:\n"
                                                               "  - {name: p, type: MRRT}\n"
                                                               "  - {name: q, type: RRT}\n"
                                                               "  - {name: p, type: RRTConnect}\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": planners[2].name: "), HasSubstr("duplicate"), HasSubstr("\"p\""),
                           HasSubstr("planners[0]")));
}

TEST_F(ScenarioTest, BadGraphName)
{
    const std::string msg = errorOf(scenarioWith({{"planners", "planners:\n"
                                                               "  - {name: p, type: MRRT}\n"
                                                               "  - {name: q, type: MRRT, graph: waypoints_please}\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": planners[1].graph: "), HasSubstr("\"waypoints_please\""),
                           HasSubstr("none, states or waypoint")));
}

TEST_F(ScenarioTest, UnknownPlannerType)
{
    const std::string msg = errorOf(scenarioWith({{"planners", "planners:\n  - {name: p, type: RRTconnect}\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": planners[0].type: "), HasSubstr("\"RRTconnect\"")));
    for (const auto &type : tools::plannerTypes())
        EXPECT_THAT(msg, HasSubstr(type));
}

TEST_F(ScenarioTest, UnknownPlannerParameter)
{
    const std::string msg = errorOf(scenarioWith({{"planners", "planners:\n  - {name: p, type: MRRT, parameters: {rnage: 1}}\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": planners[0].parameters.rnage: "), HasSubstr("planner 'p' (MRRT)"),
                           HasSubstr("\"rnage\""), HasSubstr("range"), HasSubstr("(line ")));
}

TEST_F(ScenarioTest, RejectedPlannerParameterValue)
{
    EXPECT_THAT(errorOf(scenarioWith({{"planners", "planners:\n  - {name: p, type: MRRT, parameters: {range: far}}\n"}})),
                AllOf(HasSubstr(source + ": planners[0].parameters.range: "), HasSubstr("planner 'p'"), HasSubstr("\"far\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"planners", "planners:\n  - {name: p, type: MRRT, parameters: {range: 0.5m}}\n"}})),
                AllOf(HasSubstr(source + ": planners[0].parameters.range: "), HasSubstr("\"0.5m\"")));
    EXPECT_THAT(
        errorOf(scenarioWith({{"planners", "planners:\n  - {name: p, type: MRRT, parameters: {crossed_foliation: perhaps}}\n"}})),
        AllOf(HasSubstr(source + ": planners[0].parameters.crossed_foliation: "), HasSubstr("\"perhaps\"")));
    EXPECT_THAT(errorOf(scenarioWith(
                    {{"planners", "planners:\n  - {name: p, type: MRRT, parameters: {connection_attempts: -1}}\n"}})),
                AllOf(HasSubstr(source + ": planners[0].parameters.connection_attempts: "), HasSubstr("\"-1\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"planners", "planners:\n  - {name: p, type: MRRT, parameters: {projector: magic}}\n"}})),
                AllOf(HasSubstr(source + ": planners[0].parameters.projector: "), HasSubstr("\"magic\"")));
    EXPECT_THAT(
        errorOf(scenarioWith({{"planners", "planners:\n  - {name: k, type: KPIECE1, parameters: {border_fraction: 2}}\n"}})),
        AllOf(HasSubstr(source + ": planners[0].parameters.border_fraction: "), HasSubstr("planner 'k' (KPIECE1)"),
              HasSubstr("\"2\"")));
}

TEST_F(ScenarioTest, NonPositiveTimeLimit)
{
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "time_limit: 0\n"}})),
                AllOf(HasSubstr(source + ": time_limit: "), HasSubstr("> 0"), HasSubstr("\"0\""), HasSubstr("(line 34)")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "time_limit: -2.5\n"}})),
                AllOf(HasSubstr(source + ": time_limit: "), HasSubstr("\"-2.5\"")));
}

TEST_F(ScenarioTest, ZeroRuns)
{
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "runs: 0\n"}})), AllOf(HasSubstr(source + ": runs: "), HasSubstr("\"0\"")));
    EXPECT_THAT(errorOf(scenarioWith({{"rest", "runs: -3\n"}})), AllOf(HasSubstr(source + ": runs: "), HasSubstr("\"-3\"")));
}

TEST_F(ScenarioTest, LoadsAFileWithPathsRelativeToIt)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ompl_manip_test_scenario";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / "scenario.yaml";
    // Paths relative to the file: demos/models seen from the temporary directory.
    auto relativePaths = [&](std::string yaml) {
        for (const std::string name : {"table", "ur5", "open_box", "ball"})
            for (const std::string ext : {".urdf", ".srdf"})
            {
                const std::string from = ": " + name + ext + "\n";
                const std::string to = ": " + std::filesystem::relative(modelDir + "/" + name + ext, dir).string() + "\n";
                yaml.replace(yaml.find(from), from.size(), to);
            }
        return yaml;
    };
    std::ofstream(file) << relativePaths(scenarioWith({}));
    const tools::Scenario s = tools::loadScenario(file.string());
    EXPECT_EQ(s.file, file.string());
    EXPECT_TRUE(std::filesystem::equivalent(s.models[1].urdf, modelDir + "/ur5.urdf"));

    std::ofstream(file) << relativePaths(scenarioWith({{"rest", "runs: 0\n"}}));
    try
    {
        tools::loadScenario(file.string());
        ADD_FAILURE() << "no error";
    }
    catch (const tools::ScenarioError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr(file.string() + ": runs: "));
    }
    try
    {
        tools::loadScenario((dir / "missing.yaml").string());
        ADD_FAILURE() << "no error";
    }
    catch (const tools::ScenarioError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("missing.yaml"));
    }
    std::filesystem::remove_all(dir);
}

// -------------------------------------------------------------------------------------- world

TEST_F(ScenarioTest, UnknownJointInStart)
{
    const std::string msg = worldErrorOf(scenarioWith({{"start", "start:\n"
                                                                 "  joints: {ur5/elbow: 0.3}\n"
                                                                 "  objects: {ball: {xyz: [0.35, 0, 0.802]}}\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": start.joints: "), HasSubstr("unknown joint \"ur5/elbow\"")));
    EXPECT_THAT(msg, Not(HasSubstr("shoulder_pan_joint")));  // lists nothing else
}

TEST_F(ScenarioTest, JointOutOfBoundsOrWithoutValue)
{
    EXPECT_THAT(worldErrorOf(scenarioWith({{"start", "start:\n  joints: {ur5/elbow_joint: 4}\n"}})),
                AllOf(HasSubstr(source + ": start.joints.ur5/elbow_joint: "), HasSubstr("bounds"), HasSubstr("\"4\"")));
    EXPECT_THAT(worldErrorOf(scenarioWith({{"start", "start:\n  joints: {ball/root_joint: 0}\n"}})),
                AllOf(HasSubstr(source + ": start.joints.ball/root_joint: "), HasSubstr("floating")));
}

TEST_F(ScenarioTest, UnknownObject)
{
    const std::string msg = worldErrorOf(scenarioWith({{"start", "start:\n"
                                                                 "  objects: {bal: {xyz: [0.35, 0, 0.802]}}\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": start.objects: "), HasSubstr("unknown object \"bal\"")));

    // A model that exists but whose root is fixed.
    EXPECT_THAT(worldErrorOf(scenarioWith({{"start", "start:\n  objects: {open_box: {xyz: [0.35, 0, 0.76]}}\n"}})),
                AllOf(HasSubstr(source + ": start.objects.open_box: "), HasSubstr("fixed"), HasSubstr("\"open_box\"")));
}

TEST_F(ScenarioTest, UnknownGripperOrHandleInGraspGoal)
{
    const std::string gripper = worldErrorOf(
        scenarioWith({{"goal", "goal:\n  joints: " + readyJoints + "\n  objects: {ball: {grasp: \"ur5/grip > ball/handle\"}}\n"}}));
    EXPECT_THAT(gripper, AllOf(HasSubstr(source + ": goal.objects.ball.grasp: "), HasSubstr("unknown gripper \"ur5/grip\""),
                               HasSubstr("ur5/gripper")));
    const std::string handle = worldErrorOf(
        scenarioWith({{"goal", "goal:\n  joints: " + readyJoints + "\n  objects: {ball: {grasp: \"ur5/gripper > ball/knob\"}}\n"}}));
    EXPECT_THAT(handle, AllOf(HasSubstr(source + ": goal.objects.ball.grasp: "), HasSubstr("unknown handle \"ball/knob\"")));
}

TEST_F(ScenarioTest, StartOffEveryContactSurface)
{
    const std::string msg = worldErrorOf(scenarioWith({{"start", "start:\n"
                                                                 "  joints: " + readyJoints + "\n"
                                                                 "  objects: {ball: {xyz: [0.35, 0, 1.3]}}\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": start: "), HasSubstr("start satisfies no state of the graph"),
                           HasSubstr("object 'ball' is off every contact surface (placement error")));
}

TEST_F(ScenarioTest, GoalPoseOffEveryContactSurface)
{
    const std::string msg = worldErrorOf(scenarioWith({{"goal", "goal:\n"
                                                               "  joints: " + readyJoints + "\n"
                                                               "  objects: {ball: {xyz: [0.0, 0.3, 1.2]}}\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": goal.objects.ball: pose"), HasSubstr("[0, 0.3, 1.2]"),
                           HasSubstr("is off every contact surface"), HasSubstr("(line ")));

    // Second goal of a list.
    const std::string second = worldErrorOf(scenarioWith({{"goal", "goal:\n"
                                                                  "  - joints: " + readyJoints + "\n"
                                                                  "    objects: {ball: {xyz: [0.3, 0.05, 0.802]}}\n"
                                                                  "  - joints: " + readyJoints + "\n"
                                                                  "    objects: {ball: {xyz: [0.3, 0.05, 0.9]}}\n"}}));
    EXPECT_THAT(second, AllOf(HasSubstr(source + ": goal[1].objects.ball: pose"), HasSubstr("is off every contact surface")));
}

TEST_F(ScenarioTest, StartInCollision)
{
    // Every arm joint at 0: the arm lies stretched over the table, through the box.
    const std::string msg = worldErrorOf(scenarioWith({{"start", "start:\n"
                                                                 "  objects: {ball: {xyz: [0.35, 0, 0.802]}}\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": start: "), HasSubstr("start is in collision"), HasSubstr("\"ur5/")));
}

TEST_F(ScenarioTest, UnknownLinkInDisableCollisions)
{
    const std::string msg =
        worldErrorOf(scenarioWith({{"rest", "disable_collisions:\n  - [ur5/left_finger_link, ball/base]\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": disable_collisions[0]: "), HasSubstr("unknown link \"ball/base\""),
                           HasSubstr("(line 35)")));
}

TEST_F(ScenarioTest, PoseOutsideTheRootJointBounds)
{
    EXPECT_THAT(worldErrorOf(scenarioWith({{"start", "start:\n  objects: {ball: {xyz: [1.5, 0, 0.802]}}\n"}})),
                AllOf(HasSubstr(source + ": start.objects.ball: "), HasSubstr("bounds"), HasSubstr("[1.5, 0, 0.802]")));
}

TEST_F(ScenarioTest, PlanarRootPoseMustLieInItsPlane)
{
    std::string yaml = scenarioWith({{"start", "start:\n"
                                               "  joints: " + readyJoints + "\n"
                                               "  objects:\n"
                                               "    ball: {xyz: [0.35, 0, 0.802]}\n"
                                               "    disc: {xyz: [0.5, 0.2, 0.1], rpy: [0, 0, 0.5]}\n"}});
    yaml.replace(yaml.find("start:"), 0,
                 "  - {name: disc, urdf: disc.urdf, root_joint: planar, bounds: {lower: [-1, -1], upper: [1, 1]}}\n");
    EXPECT_THAT(worldErrorOf(yaml), AllOf(HasSubstr(source + ": start.objects.disc: "), HasSubstr("planar"),
                                          HasSubstr("[0.5, 0.2, 0.1]")));
}

TEST_F(ScenarioTest, InvalidUrdfOrDocumentation)
{
    std::string yaml = scenarioWith({});
    yaml.replace(yaml.find("urdf: ball.urdf"), 15, "urdf: ball.srdf");
    EXPECT_THAT(worldErrorOf(yaml), AllOf(HasSubstr(source + ": models[3].urdf: "), HasSubstr("cannot load"),
                                          HasSubstr("ball.srdf\""), HasSubstr("(line 17)")));

    // The UR5's documentation on the ball: written for another robot (its name is the URDF's).
    yaml = scenarioWith({});
    yaml.replace(yaml.find("documentation: ball.srdf"), 24, "documentation: ur5.srdf");
    EXPECT_THAT(worldErrorOf(yaml), AllOf(HasSubstr(source + ": models[3].documentation: "), HasSubstr("ur5.srdf\""),
                                          HasSubstr("the robot name \"ur5\" is not the URDF's robot name \"ball\"")));
}

TEST_F(ScenarioTest, StartWithoutObjectPose)
{
    // The ball keeps its neutral root coordinates (clamped into its bounds): in the air.
    const std::string msg = worldErrorOf(scenarioWith({{"start", "start:\n  joints: " + readyJoints + "\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": start: start satisfies no state of the graph"),
                           HasSubstr("object 'ball' is off every contact surface"), HasSubstr("its pose is not given")));
}

TEST_F(ScenarioTest, RulesForbiddingTheGoalGrasp)
{
    const std::string msg =
        worldErrorOf(scenarioWith({{"rest", "rules: [{gripper: \"ur5/.*\", handle: \"ball/.*\", allow: false}]\n"}}));
    EXPECT_THAT(msg, AllOf(HasSubstr(source + ": goal.objects.ball.grasp: "), HasSubstr("rules forbid"),
                           HasSubstr("\"ur5/gripper > ball/handle\"")));
}

TEST_F(ScenarioTest, HandBuiltScenarioIsCheckedToo)
{
    tools::Scenario s = load(scenarioWith({}));
    s.file = "built.yaml";
    s.lines.clear();
    s.start.key.clear();
    s.start.joints["ur5/wrist_9_joint"] = 0.0;
    try
    {
        tools::ScenarioWorld w(s);
        ADD_FAILURE() << "no error";
    }
    catch (const tools::ScenarioError &e)
    {
        EXPECT_STREQ(e.what(), "built.yaml: start.joints: unknown joint \"ur5/wrist_9_joint\"");
    }
    s = load(scenarioWith({}));
    s.goals.clear();
    EXPECT_THROW(tools::ScenarioWorld{s}, tools::ScenarioError);
}

// ----------------------------------------------------------------------------- positive checks

TEST_F(ScenarioTest, StartLiesInTheFreeStateAndTheGraspGoalIsExact)
{
    tools::ScenarioWorld world(load(scenarioWith({})));
    const model::Device &d = *world.device();
    ASSERT_EQ(world.start().size(), d.nq());
    ASSERT_EQ(world.goals().size(), 1u);

    // The ball's root coordinates at the start: the given world pose (its root joint frame is the world's).
    const model::Joint &root = jointNamed(d, "ball/root_joint");
    EXPECT_NEAR(world.start()[root.iq], 0.35, 1e-12);
    EXPECT_NEAR(world.start()[root.iq + 2], ballRest, 1e-12);
    EXPECT_NEAR(world.start()[root.iq + 6], 1.0, 1e-12);  // identity quaternion (w last)
    EXPECT_NEAR(world.start()[jointNamed(d, "ur5/elbow_joint").iq], 1.5707963, 1e-12);

    // Grasp goal: the handle frame coincides with the gripper frame.
    model::DeviceData data(d);
    const Eigen::VectorXd &goal = world.goals()[0];
    EXPECT_NEAR(Eigen::Vector4d(goal.segment<4>(root.iq + 3)).norm(), 1.0, 1e-12);
    d.forwardKinematics(goal, data);
    const model::Transform &gripper = data.framePoses[static_cast<std::size_t>(d.frameIndex("ur5/gripper"))];
    const model::Transform &handle = data.framePoses[static_cast<std::size_t>(d.frameIndex("ball/handle"))];
    EXPECT_LT((gripper.p - handle.p).norm(), 1e-9);
    EXPECT_LT((gripper.R - handle.R).norm(), 1e-9);
    // The robot joints are those of the goal (the ready pose).
    EXPECT_NEAR(goal[jointNamed(d, "ur5/shoulder_lift_joint").iq], -1.5707963, 1e-12);

    // Graph states.
    auto problem = world.problem(affordance::Guidance::Waypoints);
    constraints::FunctionWorkspace ws;
    const int startState = problem.graph->stateOf(world.start(), ws);
    ASSERT_GE(startState, 0);
    EXPECT_EQ(problem.graph->state(startState).name, "free");
    const int goalState = problem.graph->stateOf(goal, ws);
    ASSERT_GE(goalState, 0);
    EXPECT_EQ(problem.graph->state(goalState).name, "ur5/gripper > ball/handle");

    // Both collision-free.
    collision::CollisionChecker checker(world.collision());
    EXPECT_TRUE(checker.isValid(world.start()));
    EXPECT_TRUE(checker.isValid(goal));

    // The documentation's disable_collisions pairs, with the model prefix.
    EXPECT_TRUE(world.collision()->isDisabled(d.linkIndex("ur5/gripper_link"), d.linkIndex("ur5/left_finger_link")));
    EXPECT_TRUE(world.collision()->isDisabled(d.linkIndex("ur5/gripper_link"), d.linkIndex("ur5/right_finger_link")));
    EXPECT_FALSE(world.collision()->isDisabled(d.linkIndex("ur5/left_finger_link"), d.linkIndex("ball/base_link")));
}

TEST_F(ScenarioTest, SeveralGoalsAndDisabledPairs)
{
    tools::ScenarioWorld world(load(scenarioWith({{"goal", "goal:\n"
                                                           "  - joints: " + readyJoints + "\n"
                                                           "    objects: {ball: {grasp: \"ur5/gripper > ball/handle\"}}\n"
                                                           "  - joints: " + readyJoints + "\n"
                                                           "    objects: {ball: {xyz: [0.3, 0.05, 0.802], rpy: [0, 0, 1]}}\n"},
                                                  {"rest", "disable_collisions: [[ur5/left_finger_link, ball/base_link]]\n"}})));
    ASSERT_EQ(world.goals().size(), 2u);
    const model::Device &d = *world.device();
    EXPECT_TRUE(world.collision()->isDisabled(d.linkIndex("ur5/left_finger_link"), d.linkIndex("ball/base_link")));
    constraints::FunctionWorkspace ws;
    const auto &g = *world.problem(affordance::Guidance::Waypoints).graph;
    EXPECT_EQ(g.state(g.stateOf(world.goals()[0], ws)).name, "ur5/gripper > ball/handle");
    EXPECT_EQ(g.state(g.stateOf(world.goals()[1], ws)).name, "free");
}

TEST_F(ScenarioTest, ObjectPosesAreWorldPosesOfTheRootLink)
{
    // The ball's root joint frame 0.7 m up and turned by 90° about z: the start pose (world) is
    // converted into joint coordinates relative to that frame.
    std::string yaml = scenarioWith({{"start", "start:\n"
                                               "  joints: " + readyJoints + "\n"
                                               "  objects: {ball: {xyz: [0.35, 0.02, 0.802], rpy: [0, 0, 0.3]}}\n"}});
    const std::string bounds = "    bounds: {lower: [-0.6, -0.8, 0.7], upper: [0.9, 0.8, 1.6]}\n";
    yaml.replace(yaml.find(bounds), bounds.size(),
                 "    pose: {xyz: [0, 0, 0.7], rpy: [0, 0, 1.5707963267948966]}\n"
                 "    bounds: {lower: [-0.8, -0.9, 0], upper: [0.8, 0.6, 0.9]}\n");
    tools::ScenarioWorld world(load(yaml));
    const model::Device &d = *world.device();
    const model::Joint &root = jointNamed(d, "ball/root_joint");
    const Eigen::VectorXd &q = world.start();
    // In the joint frame: x' = y, y' = -x, z' = z - 0.7; yaw 0.3 - π/2.
    EXPECT_NEAR(q[root.iq], 0.02, 1e-9);
    EXPECT_NEAR(q[root.iq + 1], -0.35, 1e-9);
    EXPECT_NEAR(q[root.iq + 2], ballRest - 0.7, 1e-9);
    model::DeviceData data(d);
    d.forwardKinematics(q, data);
    const model::Transform &ball = data.linkPoses[static_cast<std::size_t>(d.linkIndex("ball/base_link"))];
    EXPECT_LT((ball.p - Eigen::Vector3d(0.35, 0.02, ballRest)).norm(), 1e-9);
    EXPECT_NEAR(std::atan2(ball.R(1, 0), ball.R(0, 0)), 0.3, 1e-9);
}

TEST_F(ScenarioTest, ProblemsOfEachGuidance)
{
    tools::ScenarioWorld world(load(scenarioWith({{"rest", "graph: {collision_step: 0.01, max_points_per_unit_length: 60}\n"}})));
    auto waypoint = world.problem(affordance::Guidance::Waypoints);
    EXPECT_EQ(waypoint.name, "ball_in_box");
    EXPECT_EQ(waypoint.device, world.device());
    EXPECT_EQ(waypoint.collision, world.collision());
    ASSERT_TRUE(waypoint.graph);
    EXPECT_GT(waypoint.graph->stateCount(), 0u);
    EXPECT_GT(waypoint.graph->transitionCount(), 0u);
    EXPECT_GE(waypoint.graph->findState("free"), 0);
    EXPECT_GE(waypoint.graph->findState("ur5/gripper > ball/handle"), 0);
    EXPECT_GE(waypoint.graph->findTransition("ur5/gripper > ball/handle"), 0);
    EXPECT_TRUE(waypoint.graph->transition(waypoint.graph->findTransition("ur5/gripper > ball/handle")).isWaypoint());
    EXPECT_TRUE(waypoint.start.isApprox(world.start()));
    ASSERT_EQ(waypoint.goals.size(), 1u);
    EXPECT_DOUBLE_EQ(waypoint.collisionStep, 0.01);
    EXPECT_DOUBLE_EQ(waypoint.projectorSettings.maxPointsPerUnitLength, 60.0);
    // Built once per guidance.
    EXPECT_EQ(world.problem(affordance::Guidance::Waypoints).graph, waypoint.graph);
    auto none = world.problem(affordance::Guidance::None);
    EXPECT_NE(none.graph, waypoint.graph);
    EXPECT_GT(none.graph->transitionCount(), 0u);
    EXPECT_LT(none.graph->stateCount(), waypoint.graph->stateCount());  // no way-point states
    auto states = world.problem(affordance::Guidance::States);
    EXPECT_EQ(states.graph->stateCount(), waypoint.graph->stateCount());
    // The setup of OMPL accepts the problem.
    auto ss = tools::makeGraphSetup(waypoint);
    ss->setup();
    EXPECT_EQ(ss->getProblemDefinition()->getStartStateCount(), 1u);
}

TEST_F(ScenarioTest, MakePlannerSetsNamesAndParameters)
{
    tools::Scenario s = load(scenarioWith({{"planners", "planners:\n"
                                                        "  - name: MRRT_fast\n"
                                                        "    type: MRRT\n"
                                                        "    parameters: {range: 0.25, crossed_foliation: false, projector: global}\n"
                                                        "  - {name: RRTC, type: RRTConnect, graph: none, parameters: {range: 0.3}}\n"
                                                        "  - {name: KP, type: KPIECE1, parameters: {goal_bias: 0.2}}\n"}}));
    tools::ScenarioWorld world(s);
    auto ss = tools::makeGraphSetup(world.problem(affordance::Guidance::Waypoints));
    const auto si = ss->getSpaceInformation();

    auto mrrt = tools::makePlanner(s.planners[0], si, s.file);
    EXPECT_EQ(mrrt->getName(), "MRRT_fast");
    ASSERT_TRUE(std::dynamic_pointer_cast<planners::MRRT>(mrrt));
    std::string value;
    ASSERT_TRUE(mrrt->params().getParam("range", value));
    EXPECT_DOUBLE_EQ(std::stod(value), 0.25);
    ASSERT_TRUE(mrrt->params().getParam("crossed_foliation", value));
    EXPECT_EQ(value, "0");
    ASSERT_TRUE(mrrt->params().getParam("projector", value));
    EXPECT_EQ(value, "global");

    auto rrtc = tools::makePlanner(s.planners[1], si, s.file);
    EXPECT_EQ(rrtc->getName(), "RRTC");
    ASSERT_TRUE(rrtc->params().getParam("range", value));
    EXPECT_DOUBLE_EQ(std::stod(value), 0.3);
    auto kp = tools::makePlanner(s.planners[2], si, s.file);
    ASSERT_TRUE(kp->params().getParam("goal_bias", value));
    EXPECT_DOUBLE_EQ(std::stod(value), 0.2);

    // Errors of makePlanner itself (specs not from a file).
    tools::PlannerSpec bad;
    bad.name = "x";
    bad.type = "Dijkstra";
    try
    {
        tools::makePlanner(bad, si, "f.yaml");
        ADD_FAILURE() << "no error";
    }
    catch (const tools::ScenarioError &e)
    {
        EXPECT_THAT(e.what(), AllOf(HasSubstr("f.yaml: "), HasSubstr("\"Dijkstra\""), HasSubstr("RRTConnect")));
    }
    bad.type = "MRRT";
    bad.parameters["range"] = "wide";
    try
    {
        tools::makePlanner(bad, si, "f.yaml");
        ADD_FAILURE() << "no error";
    }
    catch (const tools::ScenarioError &e)
    {
        EXPECT_THAT(e.what(), AllOf(HasSubstr("f.yaml: "), HasSubstr("planner 'x' (MRRT)"), HasSubstr("range"),
                                    HasSubstr("\"wide\"")));
    }
    bad.parameters = {{"width", "1"}};
    try
    {
        tools::makePlanner(bad, si, "f.yaml");
        ADD_FAILURE() << "no error";
    }
    catch (const tools::ScenarioError &e)
    {
        EXPECT_THAT(e.what(), AllOf(HasSubstr("planner 'x'"), HasSubstr("\"width\"")));
    }
}

TEST_F(ScenarioTest, EveryPlannerTypeRunsOnTheGraphSpace)
{
    tools::ScenarioWorld world(load(scenarioWith({})));
    auto ss = tools::makeGraphSetup(world.problem(affordance::Guidance::Waypoints));
    ss->setup();
    for (const auto &type : tools::plannerTypes())
    {
        SCOPED_TRACE(type);
        tools::PlannerSpec spec;
        spec.name = type + "_test";
        spec.type = type;
        ompl::base::PlannerPtr planner;
        ASSERT_NO_THROW(planner = tools::makePlanner(spec, ss->getSpaceInformation()));
        EXPECT_EQ(planner->getName(), spec.name);
        planner->setProblemDefinition(ss->getProblemDefinition());
        EXPECT_NO_THROW(planner->setup());
#ifdef __SANITIZE_ADDRESS__
        // Debian's OMPL 1.5 LazyPRM::solve leaks the states it clones (ompl/ompl#833, fixed upstream
        // after 1.5), and LazyPRMstar is a LazyPRM: not ours, and LeakSanitizer would fail the suite.
        if (type == "LazyPRM" || type == "LazyPRMstar")
            continue;
#endif
        ompl::base::PlannerStatus status;
        EXPECT_NO_THROW(status = planner->solve(0.05));
        EXPECT_NE(status, ompl::base::PlannerStatus::CRASH);
        EXPECT_NE(status, ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
        EXPECT_NE(status, ompl::base::PlannerStatus::INVALID_START);
        ss->getProblemDefinition()->clearSolutionPaths();
    }
}

TEST_F(ScenarioTest, TheScenarioFilesOfTheRepositoryLoad)
{
    for (const std::string file : {"/benchmarks/scenarios/ur5_ball_in_box.yaml", "/tests/data/tiny_ball.yaml"})
    {
        SCOPED_TRACE(file);
        const std::string path = OMPL_MANIP_SOURCE_DIR + file;
        if (!std::filesystem::exists(path))
            continue;
        try
        {
            tools::ScenarioWorld world(tools::loadScenario(path));
            EXPECT_FALSE(world.goals().empty());
            for (const auto &planner : world.scenario().planners)
                EXPECT_GT(world.problem(planner.graph).graph->stateCount(), 0u);
        }
        catch (const std::exception &e)
        {
            ADD_FAILURE() << e.what();
        }
    }
}
