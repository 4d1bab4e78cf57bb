/* The independent path checker (tests/support/PathChecker.h) and what it says about the paths the
 * planner returns.
 *
 *  - Consistency: the checker's own FK against the library's model::Device on random
 *    configurations of the scenario worlds (the one place the library's kinematics is used, to
 *    catch a configuration-layout mistake), and its collision-pair rule against CollisionScene's.
 *  - Planned paths: the scenario files planned with MRRT on each guidance and a few seeds; the
 *    ManipulationPath JSON (densified every 0.005) and the OMPL route (the solution PathGeometric,
 *    interpolate()d, graph states from each state's graphState) must pass the checker: residuals
 *    <= 1e-3 (the solver's tolerance is 1e-4 on its own function values; see CheckerTolerances),
 *    no collision deeper than 1 mm, no step over 1 cm, start and goal the scenario's.
 *  - Mutations: a valid path corrupted in one way each must be reported, the unmodified one not.
 */
#include "PathChecker.h"
#include "ScenarioPlanning.h"

#include <ompl_manip/collision/CollisionChecker.h>
#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/tools/ScenarioPlanners.h>
#include <ompl_manip/tools/ScenarioWorld.h>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <chrono>
#include <iomanip>
#include <sstream>
#include <tuple>

using namespace ompl_manip;
namespace pc = path_checker;

namespace ompl_manip
{
    namespace affordance
    {
        // Readable test parameters.
        void PrintTo(Guidance g, std::ostream *out)
        {
            *out << guidanceName(g);
        }
    }  // namespace affordance
}  // namespace ompl_manip

namespace
{
    const std::string kMainScenario = "ur5_ball_in_box.yaml";
    const std::string kPickAndPlace = "ur5_ball_pick_and_place.yaml";

    using ompl_manip_tests::Planned;
    using ompl_manip_tests::scenarioFile;
    /** Densification of the written path, and the per-solve budget: two million polls of the
        termination condition (PollBudget.h; about 10-15 s of planning on pick-and-place in Release on
        this project's 2-core machine, ten times that under AddressSanitizer), so that which runs
        solve does not depend on the machine or its load. */
    constexpr double kStep = ompl_manip_tests::kPathStep;
    constexpr std::size_t kPollBudget = 2000000;

    /** One MRRT solve of a scenario file (local targets, range 0.35; up to four seeds). */
    Planned plan(const std::string &scenario, affordance::Guidance guidance, unsigned int seed)
    {
        ompl_manip_tests::PlanOptions options;
        options.pollBudget = kPollBudget;
        return ompl_manip_tests::plan(scenarioFile(scenario), guidance, seed, options);
    }

    std::string describe(const pc::CheckReport &r)
    {
        return r.message;
    }

    /** Where a problem of the OMPL route is, in the library's own terms: the step from state i-1 to i,
        its configuration-space distance, whether its ends are states of the solution before
        interpolate() (IPs), and how many states before i-1 are copies of it. */
    std::string stepDiagnosis(const Planned &p, int i, const std::string &what)
    {
        if (i <= 0 || !p.device)
            return "";
        const auto &cs = p.device->configurationSpace();
        const Eigen::VectorXd &a = p.ompl[static_cast<std::size_t>(i - 1)].q, &b = p.ompl[static_cast<std::size_t>(i)].q;
        auto ip = [&](const Eigen::VectorXd &q) {
            for (std::size_t k = 0; k < p.omplBefore.size(); ++k)
                if (cs.distance(q, p.omplBefore[k]) < 1e-9)
                    return "solution state " + std::to_string(k);
            return std::string("an interpolated state");
        };
        int copies = 0;
        for (int j = i - 2; j >= 0 && cs.distance(p.ompl[static_cast<std::size_t>(j)].q, a) < 1e-9; --j)
            ++copies;
        std::ostringstream out;
        out << what << ": states " << i - 1 << " (" << ip(a) << ", \"" << p.ompl[static_cast<std::size_t>(i - 1)].state
            << "\") -> " << i << " (" << ip(b) << ", \"" << p.ompl[static_cast<std::size_t>(i)].state
            << "\"), library configuration-space distance " << cs.distance(a, b) << " (interpolated to ~" << kStep
            << "); the " << copies << " states before state " << i - 1 << " are copies of it\n";
        return out.str();
    }}  // namespace

// ------------------------------------------------------------------------------- consistency

class CheckerConsistency : public testing::TestWithParam<std::string>
{
};

TEST_P(CheckerConsistency, ForwardKinematicsMatchesTheLibrary)
{
    const std::string file = scenarioFile(GetParam());
    tools::ScenarioWorld world(tools::loadScenario(file));
    const model::Device &device = *world.device();
    const pc::World checker(file);
    ASSERT_EQ(checker.nq(), device.nq());
    for (const auto &jc : checker.jointCoordinates())
    {
        const int j = device.findJoint(jc.first);
        ASSERT_GE(j, 0) << jc.first;
        EXPECT_EQ(device.joints()[static_cast<std::size_t>(j)].iq, jc.second) << jc.first;
    }
    int libraryJoints = 0;
    for (const auto &j : device.joints())
        libraryJoints += j.nq > 0 ? 1 : 0;
    EXPECT_EQ(static_cast<int>(checker.jointCoordinates().size()), libraryJoints);

    EXPECT_GE(checker.contactNames().size(), 2u);
    std::mt19937 rng(20261217);
    model::DeviceData data(device);
    double worst = 0.0;
    for (int k = 0; k < 300; ++k)
    {
        Eigen::VectorXd q = checker.randomConfiguration(rng);
        const std::vector<pc::Pose> poses = checker.forwardKinematics(q);
        device.forwardKinematics(q, data);
        for (std::size_t l = 0; l < checker.linkNames().size(); ++l)
        {
            const std::string &name = checker.linkNames()[l];
            const int li = device.findLink(name);
            ASSERT_GE(li, 0) << name;
            const model::Transform &T = data.linkPoses[static_cast<std::size_t>(li)];
            const double e = std::max((T.p - poses[l].translation()).norm(), (T.R - poses[l].linear()).norm());
            worst = std::max(worst, e);
            ASSERT_LT(e, 1e-9) << name << " at sample " << k;
        }
        for (const std::string &frame : checker.frameNames())
        {
            const int f = device.findFrame(frame);
            ASSERT_GE(f, 0) << frame;
            const model::Transform &T = data.framePoses[static_cast<std::size_t>(f)];
            const pc::Pose P = checker.framePose(poses, frame);
            ASSERT_LT(std::max((T.p - P.translation()).norm(), (T.R - P.linear()).norm()), 1e-9) << frame;
        }
        // Contact polygons: the library's frame has its origin at the centroid and X along the normal.
        for (const std::string &contact : checker.contactNames())
        {
            const int f = device.findFrame(contact);
            ASSERT_GE(f, 0) << contact;
            const model::Transform &T = data.framePoses[static_cast<std::size_t>(f)];
            Eigen::Vector3d c, n;
            checker.contactPlane(poses, contact, c, n);
            ASSERT_LT((T.p - c).norm(), 1e-9) << contact;
            ASSERT_LT((T.R.col(0) - n).norm(), 1e-9) << contact;
        }
    }
    EXPECT_LT(worst, 1e-9);
}

TEST(CheckerKinematics, EveryJointTypeAndABranchingTreeMatchTheLibrary)
{
    // The same world built with the library's Device by hand (tests/data/checker_kinematics.yaml).
    const std::string dir = std::string(OMPL_MANIP_SOURCE_DIR) + "/tests/data/";
    const std::string models = std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/";
    const pc::World checker(dir + "checker_kinematics.yaml");
    model::DeviceBuilder builder;
    using model::Transform;
    builder.addUrdfModel("table", models + "table.urdf", model::RootJoint::fixed(Transform::fromXyzRpy({0.2, 0, 0.75}, {0, 0, 0})));
    builder.addUrdfModel("planar3", models + "planar3.urdf",
                        model::RootJoint::fixed(Transform::fromXyzRpy({0, 0.3, 1.0}, {0.2, -0.1, 0.5})));
    builder.addUrdfModel("tree", dir + "checker_tree.urdf",
                        model::RootJoint::floating({-0.5, -0.6, -0.2}, {0.7, 0.4, 0.8},
                                                   Transform::fromXyzRpy({0.1, -0.2, 0.9}, {0, 0.3, -1.0})));
    builder.addUrdfModel("disc", models + "disc.urdf",
                        model::RootJoint::planar({-0.5, -0.4}, {0.5, 0.4}, Transform::fromXyzRpy({0, 0, 0.76}, {0, 0, 0.3})));
    const model::DeviceConstPtr built = builder.build();
    const model::Device &device = *built;
    ASSERT_EQ(checker.nq(), device.nq());
    std::set<model::JointType> types;
    for (const auto &jc : checker.jointCoordinates())
    {
        const int j = device.findJoint(jc.first);
        ASSERT_GE(j, 0) << jc.first;
        EXPECT_EQ(device.joints()[static_cast<std::size_t>(j)].iq, jc.second) << jc.first;
        types.insert(device.joints()[static_cast<std::size_t>(j)].type);
    }
    EXPECT_EQ(types.size(), 5u) << "revolute, continuous, prismatic, planar and floating joints";
    std::mt19937 rng(7);
    model::DeviceData data(device);
    for (int k = 0; k < 300; ++k)
    {
        const Eigen::VectorXd q = checker.randomConfiguration(rng);
        ASSERT_TRUE(device.configurationSpace().satisfiesBounds(q)) << q.transpose();
        const std::vector<pc::Pose> poses = checker.forwardKinematics(q);
        device.forwardKinematics(q, data);
        for (std::size_t l = 0; l < checker.linkNames().size(); ++l)
        {
            const int li = device.findLink(checker.linkNames()[l]);
            ASSERT_GE(li, 0) << checker.linkNames()[l];
            const model::Transform &T = data.linkPoses[static_cast<std::size_t>(li)];
            ASSERT_LT(std::max((T.p - poses[l].translation()).norm(), (T.R - poses[l].linear()).norm()), 1e-9)
                << checker.linkNames()[l] << " at sample " << k;
        }
    }
}

TEST_P(CheckerConsistency, CollisionPairsMatchTheLibrary)
{
    const std::string file = scenarioFile(GetParam());
    tools::ScenarioWorld world(tools::loadScenario(file));
    const pc::World checker(file);
    std::set<std::pair<std::string, std::string>> library;
    const auto &scene = *world.collision();
    const auto &links = world.device()->links();
    for (const auto &pair : scene.pairs())
    {
        std::string a = links[static_cast<std::size_t>(scene.geometries()[static_cast<std::size_t>(pair.first)].link)].name;
        std::string b = links[static_cast<std::size_t>(scene.geometries()[static_cast<std::size_t>(pair.second)].link)].name;
        if (b < a)
            std::swap(a, b);
        library.emplace(a, b);
    }
    const auto ours = checker.testedLinkPairs();
    for (const auto &p : library)
        EXPECT_TRUE(ours.count(p)) << "the library tests " << p.first << " | " << p.second << ", the checker does not";
    for (const auto &p : ours)
        EXPECT_TRUE(library.count(p)) << "the checker tests " << p.first << " | " << p.second << ", the library does not";
}

TEST_P(CheckerConsistency, StartAndGoalOfTheScenarioPass)
{
    const std::string file = scenarioFile(GetParam());
    tools::ScenarioWorld world(tools::loadScenario(file));
    const pc::World checker(file);
    // The two-state "path" start -> goal is a jump, but start, goal, residuals and collisions are right.
    const std::vector<pc::PathState> path{{world.start(), "free", "", -1},
                                          {world.goals().front(), GetParam() == kMainScenario ? "ur5/gripper > ball/handle" : "free", "", -1}};
    const pc::CheckReport r = checker.check(path);
    EXPECT_TRUE(r.startOk) << describe(r);
    EXPECT_TRUE(r.goalOk) << describe(r);
    EXPECT_EQ(r.collisionStates, 0) << describe(r);
    for (const auto &kv : r.residuals)
        EXPECT_LE(kv.second.max, 1e-6) << kv.first << "\n" << describe(r);
    EXPECT_GT(r.jumps, 0) << describe(r);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, CheckerConsistency, testing::Values(kMainScenario, kPickAndPlace),
                         [](const testing::TestParamInfo<std::string> &info) {
                             return info.param == kMainScenario ? std::string("BallInBox") : std::string("PickAndPlace");
                         });

TEST(PathCheckerTolerances, TouchingIsNotCollidingPenetratingIs)
{
    // The ball resting on the table top (a mesh) and on the box floor (a box), 2 mm above them
    // (the placement margin), then lowered: 0.5 mm into the surface is within the 1 mm tolerance,
    // 2 mm into it is a collision.
    for (const std::string &scenario : {kPickAndPlace, kMainScenario})
    {
        const std::string file = scenarioFile(scenario);
        tools::ScenarioWorld world(tools::loadScenario(file));
        const pc::World checker(file);
        int z = -1;
        for (const auto &jc : checker.jointCoordinates())
            if (jc.first == "ball/root_joint")
                z = jc.second + 2;
        ASSERT_GE(z, 0);
        Eigen::VectorXd q = world.start();
        std::string pair;
        EXPECT_EQ(checker.penetration(q, &pair), 0.0) << scenario << ": " << pair;
        q[z] -= 0.0025;
        EXPECT_GT(checker.penetration(q, &pair), 0.0) << scenario;
        EXPECT_LT(checker.penetration(q, &pair), 1e-3) << scenario;
        q[z] -= 0.0015;
        EXPECT_GT(checker.penetration(q, &pair), 1e-3) << scenario;
        EXPECT_NEAR(checker.penetration(q, &pair), 0.002, 2e-4) << scenario;
        EXPECT_NE(pair.find(scenario == kMainScenario ? "open_box/base_link" : "table/base_link"), std::string::npos) << pair;
        EXPECT_NE(pair.find("ball/base_link"), std::string::npos) << pair;
    }
}

TEST(PathCheckerJson, StateKeyWinsOverTheTransitionName)
{
    const std::string file = scenarioFile(kMainScenario);
    tools::ScenarioWorld world(tools::loadScenario(file));
    const pc::World checker(file);
    std::ostringstream q;
    q << "[";
    for (int i = 0; i < world.start().size(); ++i)
        q << (i ? ", " : "") << std::setprecision(17) << world.start()[i];
    q << "]";
    auto json = [&](const std::string &stateKey) {
        return "{\"segments\": [], \"states\": [{\"transition\": \"loop | free\", \"segment\": 0, \"q\": " + q.str() +
               stateKey + "}]}";
    };
    const auto derived = pc::readPathJson(json(""));
    ASSERT_EQ(derived.size(), 1u);
    EXPECT_TRUE(derived[0].state.empty());
    const pc::CheckReport free = checker.check(derived);
    EXPECT_TRUE(free.startOk) << free.message;
    for (const auto &kv : free.residuals)
        EXPECT_LE(kv.second.max, 1e-6) << kv.first << "\n" << free.message;
    // The same configuration said to hold the ball: the grasp is far from satisfied at the start.
    const auto labelled = pc::readPathJson(json(", \"state\": \"ur5/gripper > ball/handle\""));
    ASSERT_EQ(labelled.size(), 1u);
    EXPECT_EQ(labelled[0].state, "ur5/gripper > ball/handle");
    const pc::CheckReport held = checker.check(labelled);
    EXPECT_FALSE(held.ok);
    EXPECT_EQ(held.residuals.at("grasp").firstViolation, 0) << held.message;
    EXPECT_THROW(pc::readPathJson("{\"states\": [{\"q\": [1, 2}]}"), std::runtime_error);
}

TEST(PathCheckerNames, StatesOfTransitionsAndStateNames)
{
    EXPECT_EQ(pc::stateOfTransition("loop | free").name(), "free");
    EXPECT_EQ(pc::stateOfTransition("loop | ur5/gripper > ball/handle").name(), "ur5/gripper > ball/handle");
    EXPECT_EQ(pc::stateOfTransition("ur5/gripper > ball/handle").name(), "free");
    EXPECT_EQ(pc::stateOfTransition("ur5/gripper > ball/handle (cf)").name(), "free");
    EXPECT_EQ(pc::stateOfTransition("ur5/gripper < ball/handle (cf)").name(), "ur5/gripper > ball/handle");
    EXPECT_EQ(pc::stateOfTransition("ur5/gripper > ball/handle | 12").name(), "free");
    EXPECT_EQ(pc::stateOfTransition("ur5/gripper > ball/handle | 23").name(), "ur5/gripper > ball/handle");
    EXPECT_EQ(pc::stateOfTransition("ur5/gripper < ball/handle | 43 (cf)").name(), "ur5/gripper > ball/handle");
    EXPECT_EQ(pc::stateOfTransition("ur5/gripper < ball/handle | 10").name(), "free");
    EXPECT_EQ(pc::stateOfTransition("a/g > b/h | 23 : c/g > d/h").name(), "a/g > b/h, c/g > d/h");
    EXPECT_EQ(pc::stateOfTransition("a/g > b/h : c/g > d/h").name(), "c/g > d/h");
    const pc::StateSpec pre = pc::parseStateName("ur5/gripper > ball/handle | pregrasp");
    EXPECT_EQ(pre.waypoint, pc::StateSpec::Waypoint::Pregrasp);
    EXPECT_TRUE(pre.grasps.empty());
    const pc::StateSpec place = pc::parseStateName("ur5/gripper > ball/handle | preplace");
    EXPECT_EQ(place.waypoint, pc::StateSpec::Waypoint::Preplace);
    EXPECT_EQ(place.grasps.size(), 1u);
    EXPECT_EQ(pc::parseStateName("a/g > b/h | intersec : c/g > d/h").name(), "a/g > b/h | intersec : c/g > d/h");
    EXPECT_THROW(pc::parseStateName("ur5/gripper >> ball"), std::invalid_argument);
    EXPECT_THROW(pc::stateOfTransition("ur5/gripper > ball/handle | 99"), std::invalid_argument);
}

// ------------------------------------------------------------------------------- planned paths

using PlanParam = std::tuple<std::string, affordance::Guidance, unsigned int>;

class PlannedPath : public testing::TestWithParam<PlanParam>
{
};

TEST_P(PlannedPath, ManipulationPathJsonPassesTheChecker)
{
    const auto [scenario, guidance, seed] = GetParam();
    const Planned p = plan(scenario, guidance, seed);
    ASSERT_TRUE(p.solved) << "no exact solution within " << kPollBudget << " polls of the termination condition";
    const pc::World checker(scenarioFile(scenario));
    const std::vector<pc::PathState> states = pc::readPathJson(p.json);
    const pc::CheckReport r = checker.check(states);
    std::cout << "[ checker ] " << p.seconds << " s to solve; " << r.message << std::endl;
    for (const auto &kv : r.residuals)
        EXPECT_LE(kv.second.max, 1e-3) << kv.first << " residual\n" << r.message << "\n" << p.summary;
    EXPECT_LE(r.leaf.max, 1e-3) << r.message << "\n" << p.summary;
    EXPECT_EQ(r.collisionStates, 0) << r.message << "\n" << p.summary;
    EXPECT_LE(r.maxJump, 0.01) << r.message << "\n" << p.summary;
    EXPECT_TRUE(r.startOk) << r.message;
    EXPECT_TRUE(r.goalOk) << r.message;
    EXPECT_TRUE(r.ok) << r.message << "\n" << p.summary;
}

TEST_P(PlannedPath, InterpolatedOmplSolutionPassesTheChecker)
{
    const auto [scenario, guidance, seed] = GetParam();
    const Planned p = plan(scenario, guidance, seed);
    ASSERT_TRUE(p.solved) << "no exact solution within " << kPollBudget << " polls of the termination condition";
    ASSERT_GT(p.ompl.size(), p.omplStatesBefore);
    const pc::World checker(scenarioFile(scenario));
    const pc::CheckReport r = checker.check(p.ompl);
    std::cout << "[ checker ] OMPL route, " << p.omplStatesBefore << " states interpolated to " << p.ompl.size()
              << "; " << r.message << "\n"
              << stepDiagnosis(p, r.jumpIndex, "largest step") << stepDiagnosis(p, r.leaf.firstViolation, "first leaf violation")
              << std::endl;
    for (const auto &kv : r.residuals)
        EXPECT_LE(kv.second.max, 1e-3) << kv.first << " residual\n" << r.message << "\n" << p.summary;
    EXPECT_LE(r.leaf.max, 1e-3) << r.message << "\n" << p.summary;
    EXPECT_EQ(r.collisionStates, 0) << r.message << "\n" << p.summary;
    EXPECT_LE(r.maxJump, 0.01) << r.message << "\n" << p.summary;
    EXPECT_TRUE(r.startOk) << r.message;
    EXPECT_TRUE(r.goalOk) << r.message;
    EXPECT_TRUE(r.ok) << r.message << "\n" << p.summary;
}

// Two seeds per scenario and guidance. Pick-and-place on the "states" graph solves about 4 runs in
// 10 of 10 s (`ompl-manip benchmark`); under the poll budget, seeds 1-10 were tried and 3 and 10 solve
// at their first attempt (1, 4, 8 and 9 at a later one, 6 and 7 at none). Which seeds solve is
// deterministic, so a change of the planner that changes it shows here on every machine. A run that
// does not solve has no path to check and fails on its ASSERT (the planner's, not the checker's,
// limitation).
std::vector<PlanParam> plannedRuns()
{
    using G = affordance::Guidance;
    return {{kMainScenario, G::None, 3u},     {kMainScenario, G::None, 4u},     {kMainScenario, G::States, 1u},
            {kMainScenario, G::States, 3u},   {kMainScenario, G::Waypoints, 1u}, {kMainScenario, G::Waypoints, 2u},
            {kPickAndPlace, G::None, 1u},     {kPickAndPlace, G::None, 3u},     {kPickAndPlace, G::States, 3u},
            {kPickAndPlace, G::States, 10u},   {kPickAndPlace, G::Waypoints, 1u}, {kPickAndPlace, G::Waypoints, 2u}};
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, PlannedPath, testing::ValuesIn(plannedRuns()), [](const testing::TestParamInfo<PlanParam> &info) {
        return std::string(std::get<0>(info.param) == kMainScenario ? "BallInBox_" : "PickAndPlace_") +
               affordance::guidanceName(std::get<1>(info.param)) + "_seed" + std::to_string(std::get<2>(info.param));
    });

// ------------------------------------------------------------------------------- mutations

class Mutations : public testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        const Planned p = plan(kMainScenario, affordance::Guidance::Waypoints, 1);
        ASSERT_TRUE(p.solved);
        path_ = new std::vector<pc::PathState>(pc::readPathJson(p.json));
        checker_ = new pc::World(scenarioFile(kMainScenario));
        world_ = new tools::ScenarioWorld(tools::loadScenario(scenarioFile(kMainScenario)));
    }
    static void TearDownTestSuite()
    {
        delete path_;
        delete checker_;
        delete world_;
        path_ = nullptr;
        checker_ = nullptr;
        world_ = nullptr;
    }

    /** The middle state of the longest run whose (derived) graph state is `state`. */
    static int middleOf(const std::string &state)
    {
        int bestStart = -1, bestLength = 0;
        for (int i = 0; i < static_cast<int>(path_->size());)
        {
            int j = i;
            while (j < static_cast<int>(path_->size()) &&
                   pc::stateOfTransition((*path_)[static_cast<std::size_t>(j)].transition).name() == state)
                ++j;
            if (j - i > bestLength)
            {
                bestLength = j - i;
                bestStart = i;
            }
            i = std::max(j, i + 1);
        }
        return bestLength > 2 ? bestStart + bestLength / 2 : -1;
    }
    static int coordinate(const std::string &joint)
    {
        for (const auto &jc : checker_->jointCoordinates())
            if (jc.first == joint)
                return jc.second;
        return -1;
    }

    static std::vector<pc::PathState> *path_;
    static pc::World *checker_;
    static tools::ScenarioWorld *world_;
};
std::vector<pc::PathState> *Mutations::path_ = nullptr;
pc::World *Mutations::checker_ = nullptr;
tools::ScenarioWorld *Mutations::world_ = nullptr;

TEST_F(Mutations, UnmodifiedPathPasses)
{
    const pc::CheckReport r = checker_->check(*path_);
    std::cout << "[ checker ] " << r.message << std::endl;
    EXPECT_TRUE(r.ok) << r.message;
}

TEST_F(Mutations, PlacedObjectShiftedBy2cm)
{
    const int i = middleOf("free");
    ASSERT_GE(i, 0);
    std::vector<pc::PathState> path = *path_;
    const int ball = coordinate("ball/root_joint");
    ASSERT_GE(ball, 0);
    path[static_cast<std::size_t>(i)].q[ball + 1] += 0.02;  // along y: still on the box floor
    const pc::CheckReport r = checker_->check(path);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.leaf.firstViolation, i) << r.message;
    EXPECT_NEAR(r.leaf.max, 0.02, 1e-3) << r.message;
    // Still placed: the shift moves the ball within the support polygon.
    EXPECT_LE(r.residuals.at("placement").max, 1e-3) << r.message;
}

TEST_F(Mutations, ArmPushedIntoTheTableOrBox)
{
    const int i = middleOf("free");
    ASSERT_GE(i, 0);
    std::vector<pc::PathState> path = *path_;
    Eigen::VectorXd q = path[static_cast<std::size_t>(i)].q;
    // Lower the arm (shoulder lift, then elbow) until the library's own collision checker sees the
    // table or the box, then 0.1 rad further: a penetration of centimetres.
    collision::CollisionChecker library(world_->collision());
    collision::CollisionReport report;
    bool found = false;
    for (const std::string joint : {"ur5/shoulder_lift_joint", "ur5/elbow_joint"})
        for (double sign : {1.0, -1.0})
        {
            if (found)
                break;
            const int c = coordinate(joint);
            for (double d = 0.02; d < 1.5 && !found; d += 0.02)
            {
                Eigen::VectorXd m = path[static_cast<std::size_t>(i)].q;
                m[c] += sign * d;
                if (!library.isValid(m, &report) && report.inCollision &&
                    (report.firstLink.rfind("table", 0) == 0 || report.secondLink.rfind("table", 0) == 0 ||
                     report.firstLink.rfind("open_box", 0) == 0 || report.secondLink.rfind("open_box", 0) == 0))
                {
                    m[c] += sign * 0.1;
                    q = m;
                    found = true;
                }
            }
        }
    ASSERT_TRUE(found) << "no arm motion from state " << i << " reaches the table or the box";
    path[static_cast<std::size_t>(i)].q = q;
    const pc::CheckReport r = checker_->check(path);
    std::cout << "[ checker ] state " << i << " pushed: " << r.collisionPair << ", " << r.maxPenetration << " m deep"
              << std::endl;
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.firstCollision, i) << r.message;
    EXPECT_EQ(r.collisionStates, 1) << r.message;
    EXPECT_TRUE(r.collisionPair.find("table/") != std::string::npos ||
                r.collisionPair.find("open_box/") != std::string::npos)
        << r.collisionPair;
}

TEST_F(Mutations, JumpToAFarConfigurationOfTheSameState)
{
    const int i = middleOf("free");
    ASSERT_GE(i, 0);
    std::vector<pc::PathState> path = *path_;
    // The configuration of the same graph state farthest (in the workspace) from state i.
    const auto here = checker_->forwardKinematics(path[static_cast<std::size_t>(i)].q);
    int far = -1;
    double farthest = 0.0;
    for (std::size_t j = 0; j < path.size(); ++j)
    {
        if (pc::stateOfTransition(path[j].transition).name() != "free")
            continue;
        const auto there = checker_->forwardKinematics(path[j].q);
        double d = 0.0;
        for (std::size_t l = 0; l < here.size(); ++l)
            d = std::max(d, (here[l].translation() - there[l].translation()).norm());
        if (d > farthest)
        {
            farthest = d;
            far = static_cast<int>(j);
        }
    }
    ASSERT_GE(far, 0);
    ASSERT_GT(farthest, 0.05);
    path[static_cast<std::size_t>(i)].q = path[static_cast<std::size_t>(far)].q;
    const pc::CheckReport r = checker_->check(path);
    EXPECT_FALSE(r.ok);
    EXPECT_GE(r.jumps, 1) << r.message;
    EXPECT_GT(r.maxJump, 0.05) << r.message;
    EXPECT_TRUE(r.jumpIndex == i || r.jumpIndex == i + 1) << r.message;
    // Only the jump: that configuration is valid in its state.
    for (const auto &kv : r.residuals)
        EXPECT_LE(kv.second.max, 1e-3) << kv.first << "\n" << r.message;
    EXPECT_EQ(r.collisionStates, 0) << r.message;
}

TEST_F(Mutations, HeldObjectRotatedAboutAFixedAxis)
{
    const int i = middleOf("ur5/gripper > ball/handle");
    ASSERT_GE(i, 0);
    const int ball = coordinate("ball/root_joint");
    auto rotated = [&](const Eigen::Vector3d &axisInBall, const Eigen::Vector3d &pointInBall) {
        std::vector<pc::PathState> path = *path_;
        Eigen::VectorXd &q = path[static_cast<std::size_t>(i)].q;
        const Eigen::Quaterniond quat(q[ball + 6], q[ball + 3], q[ball + 4], q[ball + 5]);
        // Turn the ball by 0.1 rad about an axis through a point of it (both in the ball frame).
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.1, axisInBall));
        const Eigen::Vector3d p = q.segment<3>(ball);
        const Eigen::Vector3d pivot = p + quat * pointInBall;
        const Eigen::Quaterniond next = (quat * turn).normalized();
        q.segment<3>(ball) = pivot - next * pointInBall;
        q.segment<4>(ball + 3) = next.coeffs();
        return checker_->check(path);
    };
    // The ball's handle is axial: its free axis is the handle's Z = the ball's X through
    // (0, 0, 0.015) (ball.srdf). About the ball's Y the grasp breaks.
    const pc::CheckReport r = rotated(Eigen::Vector3d::UnitY(), Eigen::Vector3d::Zero());
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.residuals.at("grasp").firstViolation, i) << r.message;
    EXPECT_GT(r.residuals.at("grasp").max, 0.05) << r.message;
    // About the free axis the grasp still holds, but the held ball moved in the gripper: the leaf.
    const pc::CheckReport free = rotated(Eigen::Vector3d::UnitX(), Eigen::Vector3d(0, 0, 0.015));
    EXPECT_FALSE(free.ok);
    EXPECT_LE(free.residuals.at("grasp").max, 1e-3) << free.message;
    EXPECT_EQ(free.leaf.firstViolation, i) << free.message;
}

TEST_F(Mutations, WrongStart)
{
    std::vector<pc::PathState> path = *path_;
    path.front().q[coordinate("ur5/shoulder_pan_joint")] += 0.01;
    const pc::CheckReport r = checker_->check(path);
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.startOk) << r.message;
    EXPECT_TRUE(r.goalOk) << r.message;
    // A NaN never passes.
    std::vector<pc::PathState> nan = *path_;
    nan[nan.size() / 2].q[0] = std::numeric_limits<double>::quiet_NaN();
    const pc::CheckReport rn = checker_->check(nan);
    EXPECT_FALSE(rn.ok) << rn.message;
    EXPECT_EQ(rn.bounds.firstViolation, static_cast<int>(nan.size() / 2)) << rn.message;
    // And a wrong goal: the ball released where it is.
    std::vector<pc::PathState> path2 = *path_;
    path2.back().q[coordinate("ball/root_joint") + 2] += 0.01;
    const pc::CheckReport r2 = checker_->check(path2);
    EXPECT_FALSE(r2.goalOk) << r2.message;
}

TEST(PathCheckerArticulated, ADrawerNotHeldStaysStillTheBoxOnItMovesWithIt)
{
    // The drawer scenario's start, and the drawer pulled 5 cm in 5 mm steps with the box on its
    // bottom carried along (box x = start − d, the cabinet being turned by pi). In "free" nobody
    // holds the drawer: the checker must refuse the motion, naming the cabinet, and accept the
    // path that keeps the drawer still. A fixed-root object's root never moves: only its links
    // show it.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string file = scenarioFile("drawer.yaml");
    tools::ScenarioWorld world(tools::loadScenario(file));
    const pc::World checker(file);
    const Eigen::VectorXd start = world.start();
    const int drawer = world.device()->joints()[static_cast<std::size_t>(world.device()->findJoint("cabinet/drawer_joint"))].iq;
    const int box = world.device()->joints()[static_cast<std::size_t>(world.device()->findJoint("handle_box/root_joint"))].iq;
    std::vector<pc::PathState> moved, still;
    for (int k = 0; k <= 10; ++k)
    {
        Eigen::VectorXd q = start;
        q[drawer] += 0.005 * k;
        q[box] -= 0.005 * k;
        moved.push_back({q, "free", "loop | free", 0});
        still.push_back({start, "free", "loop | free", 0});
    }
    const pc::CheckReport bad = checker.check(moved);
    EXPECT_FALSE(bad.ok);
    EXPECT_NEAR(bad.leaf.max, 0.05, 1e-9) << bad.message;
    EXPECT_NE(bad.leaf.what.find("cabinet (not held)"), std::string::npos) << bad.leaf.what;
    EXPECT_EQ(bad.residuals.at("placement").firstViolation, -1) << bad.message;  // the box still rests on it
    const pc::CheckReport good = checker.check(still);
    EXPECT_EQ(good.leaf.max, 0.0) << good.message;
}
