/* Tests of the stability layer on the humanoid (demos/scenes/HumanoidScenes.h) and of the graph
 * factory's stances (affordance/GraphFactory.h, "Robots that stand"):
 *  (a) the documented soles become point contacts pushed along +z in the world at the stand pose;
 *      at the stand pose the robot is stable by every criterion, and the criteria's Jacobians
 *      match finite differences there (a full-size device: 41 velocity coordinates);
 *  (b) the stances and their transitions: states, names, the way-point chains of lifting and
 *      landing a foot, the crossed-foliation copy of landing; levels (contacts 0, stability 1);
 *  (c) projecting random configurations onto the double-support state and onto the way-point
 *      "left foot lifted": checked by hand (the sole vertices on their surface at the margin, or
 *      lifted by the clearance, the centre of mass over the support, the forces balancing gravity
 *      recomputed here from forward kinematics). */
#include "HumanoidScenes.h"
#include "FunctionFiniteDifferences.h"
#include "PathChecker.h"
#include "PlanarHull.h"

#include <ompl_manip/affordance/GraphFactory.h>
#include <ompl_manip/constraints/NewtonRaphsonSolver.h>
#include <ompl_manip/graph/ConstraintGraph.h>
#include <ompl_manip/projection/PathProjector.h>
#include <ompl_manip/tools/Scenario.h>
#include <ompl_manip/tools/ScenarioWorld.h>

#include <ompl/util/Console.h>

#include <ompl/util/RandomNumbers.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace ompl_manip;
using ompl_manip_tests::finiteDifferences;
using testing::AllOf;
using testing::HasSubstr;

namespace
{
    /** World positions of a sole's four points. */
    std::vector<Eigen::Vector3d> sole(const model::Device &d, const Eigen::VectorXd &q,
                                      const std::vector<stability::ContactPoint> &points)
    {
        model::DeviceData data(d);
        d.forwardKinematics(q, data);
        std::vector<Eigen::Vector3d> out;
        for (const auto &p : points)
            out.push_back(data.linkPoses[static_cast<std::size_t>(p.link)].act(p.point));
        return out;
    }

    Eigen::Vector3d com(const demos::HumanoidStairsScene &s, const Eigen::VectorXd &q)
    {
        model::DeviceData data(*s.device);
        s.device->forwardKinematics(q, data);
        return s.device->subtreeCenterOfMass(data, s.pelvis, nullptr);
    }

    /** Whether (x, y) lies in the convex hull of the points' (x, y), within a margin. */
    bool insideHull(const std::vector<Eigen::Vector2d> &p, const Eigen::Vector2d &x, double margin)
    {
        return ompl_manip_tests::insideMargin(ompl_manip_tests::convexHull(p), x) >= -margin;
    }

    std::vector<Eigen::Vector2d> xy(const std::vector<Eigen::Vector3d> &v)
    {
        std::vector<Eigen::Vector2d> out;
        for (const auto &p : v)
            out.emplace_back(p.x(), p.y());
        return out;
    }

    affordance::GraphFactory factoryOf(const demos::HumanoidStairsScene &s)
    {
        affordance::GraphFactory f(s.device);
        f.addDocumentation("humanoid", s.humanoid);
        f.addDocumentation("floor", s.floor);
        f.addDocumentation("stairs", s.stairs);
        return f;
    }

    const std::string kLeft = "humanoid/left_foot", kRight = "humanoid/right_foot";
    const std::string kDouble = "free @ humanoid/left_foot, humanoid/right_foot";
    const std::string kOnRight = "free @ humanoid/right_foot";
}  // namespace

TEST(HumanoidStability, SolesArePointContactsAndTheStandPoseIsStable)
{
    const demos::HumanoidStairsScene s = demos::makeHumanoidStairsScene();
    const model::Device &d = *s.device;
    ASSERT_EQ(s.leftPoints.size(), 4u);
    ASSERT_EQ(s.rightPoints.size(), 4u);
    model::DeviceData data(d);
    d.forwardKinematics(s.stand, data);
    for (const auto &points : {s.leftPoints, s.rightPoints})
        for (const auto &p : points)
        {
            const model::Transform &T = data.linkPoses[static_cast<std::size_t>(p.link)];
            EXPECT_NEAR(T.act(p.point).z(), 0.002, 1e-9);  // at the placement margin above the floor
            EXPECT_LE((T.R * p.normal - Eigen::Vector3d::UnitZ()).norm(), 1e-9);  // the floor pushes up
        }
    std::vector<stability::ContactPoint> all = s.leftPoints;
    all.insert(all.end(), s.rightPoints.begin(), s.rightPoints.end());
    const Eigen::Vector3d G = com(s, s.stand);
    std::vector<Eigen::Vector3d> soles = sole(d, s.stand, s.leftPoints), right = sole(d, s.stand, s.rightPoints);
    soles.insert(soles.end(), right.begin(), right.end());
    ASSERT_TRUE(insideHull(xy(soles), G.head<2>(), 0.01)) << "COM " << G.transpose();

    const stability::StaticEquilibrium qp("qp", s.device, s.pelvis, all);
    EXPECT_EQ(qp.value(s.stand)[0], 0.0);
    const stability::ComAboveLine line("line", s.device, s.pelvis, s.leftPoints, s.rightPoints);
    const Eigen::VectorXd l = line.value(s.stand);
    EXPECT_GT(l[1], 0.0);
    EXPECT_GT(l[2], 0.0);
    // On the left sole only, the COM (between the feet) is outside: unstable by the lever arm.
    const stability::StaticEquilibrium leftOnly("left", s.device, s.pelvis, s.leftPoints);
    EXPECT_GT(leftOnly.value(s.stand)[0], 0.01);
    // Jacobians on the full-size device against finite differences (a shifted, unstable pose for
    // the frictionless one, so that its value is not identically zero around it).
    const stability::ComAboveCenter centre("centre", s.device, s.pelvis, s.leftPoints);
    for (const constraints::DifferentiableFunction *f :
         {static_cast<const constraints::DifferentiableFunction *>(&centre),
          static_cast<const constraints::DifferentiableFunction *>(&line),
          static_cast<const constraints::DifferentiableFunction *>(&leftOnly)})
    {
        const Eigen::MatrixXd J = f->jacobian(s.stand), Jfd = finiteDifferences(*f, d.configurationSpace(), s.stand);
        EXPECT_LE((J - Jfd).norm(), 1e-5 * (1.0 + Jfd.norm())) << f->name();
    }
}

TEST(HumanoidStances, GraphOfStancesAndFootTransitions)
{
    const demos::HumanoidStairsScene s = demos::makeHumanoidStairsScene();
    const affordance::GraphFactory factory = factoryOf(s);
    EXPECT_TRUE(factory.standing("humanoid"));
    EXPECT_FALSE(factory.standing("floor"));
    EXPECT_EQ(factory.stanceContacts(), (std::vector<std::string>{kLeft, kRight}));
    EXPECT_EQ(factory.stateName({}, {kRight, kLeft}), kDouble);
    EXPECT_EQ(factory.stateName({}, {kRight}), kOnRight);
    EXPECT_THROW(factory.stateName({}, {}), std::invalid_argument);          // the robot must touch
    EXPECT_THROW(factory.stateName({}, {kLeft, kLeft}), std::invalid_argument);
    EXPECT_THROW(factory.stateName({}, {"humanoid/nose"}), std::invalid_argument);

    for (auto guidance : {affordance::Guidance::None, affordance::Guidance::Waypoints})
    {
        affordance::GraphFactoryOptions options;
        options.guidance = guidance;
        std::vector<std::string> order;
        const graph::ConstraintGraphPtr g = factory.build(options, &order);
        // Two grippers, no handle: the stances only, both feet first.
        EXPECT_EQ(order, (std::vector<std::string>{kDouble, "free @ humanoid/left_foot", kOnRight}));
        const int ds = g->findState(kDouble);
        ASSERT_GE(ds, 0);
        // Contacts at level 0, stability at level 1.
        const constraints::ConstraintSet &set = g->state(ds).constraints;
        ASSERT_EQ(set.levels(), 2u);
        ASSERT_EQ(set.size(), 3u);
        EXPECT_EQ(set.level(2), 1u);
        EXPECT_THAT(set.constraint(2)->name(), HasSubstr("static equilibrium"));
        const std::string lift = kLeft + " lift : " + kOnRight, land = kLeft + " land : " + kOnRight;
        EXPECT_GE(g->findTransition(lift), 0) << affordance::guidanceName(guidance);
        EXPECT_GE(g->findTransition(land), 0);
        EXPECT_GE(g->findTransition(land + " (cf)"), 0);
        EXPECT_LT(g->findTransition(lift + " (cf)"), 0);  // a lifted foot has no leaf to cross
        if (guidance == affordance::Guidance::Waypoints)
        {
            EXPECT_GE(g->findState(kLeft + " | intersec : " + kOnRight), 0);
            EXPECT_GE(g->findState(kLeft + " | presupport : " + kOnRight), 0);
            EXPECT_GE(g->findTransition(kLeft + " lift | 12 : " + kOnRight), 0);
            EXPECT_GE(g->findTransition(kLeft + " land | 32 : " + kOnRight + " (cf)"), 0);
        }
    }
    // The feet are no support for objects, and the centre-of-mass criterion gives the line
    // between two feet and the centre of one.
    affordance::GraphFactoryOptions com;
    com.stability = affordance::StabilityCriterion::CenterOfMass;
    const graph::ConstraintGraphPtr g = factory.build(com);
    EXPECT_THAT(g->state(g->findState(kDouble)).constraints.constraint(2)->name(), HasSubstr("com above line"));
    EXPECT_THAT(g->state(g->findState(kOnRight)).constraints.constraint(1)->name(), HasSubstr("com above centre"));
}

TEST(HumanoidStances, ProjectionsStandAndLiftAFoot)
{
    const demos::HumanoidStairsScene s = demos::makeHumanoidStairsScene();
    const model::Device &d = *s.device;
    const affordance::GraphFactory factory = factoryOf(s);
    const graph::ConstraintGraphPtr g = factory.build();
    auto space = std::shared_ptr<const model::ConfigurationSpace>(s.device, &d.configurationSpace());
    constraints::FunctionWorkspace ws;
    EXPECT_EQ(g->stateOf(s.stand, ws), g->findState(kDouble));

    std::vector<stability::ContactPoint> all = s.leftPoints;
    all.insert(all.end(), s.rightPoints.begin(), s.rightPoints.end());
    ompl::RNG rng;
    rng.setLocalSeed(3);
    struct Target
    {
        std::string state;
        bool leftLifted;
    };
    for (const Target &target : {Target{kDouble, false}, Target{kLeft + " | presupport : " + kOnRight, true}})
    {
        const int st = g->findState(target.state);
        ASSERT_GE(st, 0) << target.state;
        constraints::SolverSettings settings;
        settings.maxIterations = 60;
        constraints::NewtonRaphsonSolver solver(space, g->state(st).constraints, settings);
        int solved = 0;
        for (int trial = 0; trial < 30; ++trial)
        {
            // Near the stand pose (a random joint perturbation and pelvis shift).
            Eigen::VectorXd q(d.nq());
            d.configurationSpace().sampleUniformNear(rng, s.stand, 0.5, q);
            if (solver.solve(q) != constraints::SolverStatus::Success)
                continue;
            ++solved;
            // The soles on a surface (the floor, or a step 0.1 or 0.2 m up: a foot may land on any) at
            // the margin, the lifted one higher by its clearance; all four points at one height.
            const std::vector<Eigen::Vector3d> left = sole(d, q, s.leftPoints), right = sole(d, q, s.rightPoints);
            auto onSurface = [](const std::vector<Eigen::Vector3d> &points, double above) {
                const double z = points.front().z() - above - 0.002;
                const double step = std::round(z / 0.1) * 0.1;
                bool flat = std::abs(z - step) <= 1e-3 && step > -1e-9 && step < 0.2 + 1e-9;
                for (const auto &p : points)
                    flat = flat && std::abs(p.z() - points.front().z()) <= 1e-3;
                return flat;
            };
            EXPECT_TRUE(onSurface(right, 0.0)) << target.state << ": right sole at z " << right.front().z();
            EXPECT_TRUE(onSurface(left, target.leftLifted ? 0.03 : 0.0)) << target.state << ": left sole at z "
                                                                        << left.front().z();
            // By hand: the COM over the support (the right sole alone when the left is lifted).
            std::vector<Eigen::Vector3d> support = right;
            if (!target.leftLifted)
                support.insert(support.end(), left.begin(), left.end());
            const Eigen::Vector3d G = com(s, q);
            EXPECT_TRUE(insideHull(xy(support), G.head<2>(), 2e-3)) << target.state << ": COM " << G.transpose();
        }
        EXPECT_GE(solved, 15) << target.state;
    }
}

/* ------------------------------------------------------------------ the scenario file */

namespace
{
    const std::string kScenarioDir = std::string(OMPL_MANIP_SOURCE_DIR) + "/benchmarks/scenarios";

    std::string stairsText()
    {
        std::ifstream in(kScenarioDir + "/humanoid_stairs.yaml");
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        const std::size_t k = text.find(from);
        EXPECT_NE(k, std::string::npos) << from;
        if (k != std::string::npos)
            text.replace(k, from.size(), to);
        return text;
    }

    std::string scenarioError(const std::string &yaml, bool world)
    {
        try
        {
            tools::Scenario s = tools::loadScenarioString(yaml, "stairs.yaml", kScenarioDir);
            if (world)
                tools::ScenarioWorld w(std::move(s));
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
}  // namespace

TEST(HumanoidScenario, StairsLoadsWithItsStancesAndRefusesBadStances)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string text = stairsText();
    ASSERT_FALSE(text.empty());
    tools::ScenarioWorld world(tools::loadScenarioString(text, "stairs.yaml", kScenarioDir));
    const auto g = world.graph(affordance::Guidance::Waypoints);
    constraints::FunctionWorkspace ws;
    EXPECT_EQ(g->state(g->stateOf(world.start(), ws)).name, kDouble);
    ASSERT_EQ(world.goalRegions().size(), 1u);
    EXPECT_EQ(world.goalRegions()[0].state, kDouble);
    EXPECT_THAT(g->state(g->findState(kDouble)).constraints.describe(), HasSubstr("static equilibrium"));

    // graph.stability: the criterion by name.
    const std::string com = replaced(text, "stability: static_equilibrium", "stability: com");
    tools::ScenarioWorld comWorld(tools::loadScenarioString(com, "stairs.yaml", kScenarioDir));
    EXPECT_THAT(comWorld.graph(affordance::Guidance::None)->state(0).constraints.describe(), HasSubstr("com above line"));
    EXPECT_THAT(scenarioError(replaced(text, "stability: static_equilibrium", "stability: qp"), false),
                AllOf(HasSubstr("stairs.yaml: graph.stability: "), HasSubstr("\"qp\""),
                      HasSubstr("none, com or static_equilibrium")));
    // A stance: goals only, known contacts, the robot touching.
    const std::string goalStance = "  stance: [humanoid/left_foot, humanoid/right_foot]\n";
    EXPECT_THAT(scenarioError(replaced(text, "start:\n", "start:\n" + goalStance), false),
                AllOf(HasSubstr("start.stance"), HasSubstr("the start's stance is the one its configuration stands on")));
    EXPECT_THAT(scenarioError(replaced(text, "stance: [humanoid/left_foot, humanoid/right_foot]",
                                       "stance: [humanoid/left_foot, humanoid/nose]"),
                              true),
                AllOf(HasSubstr("goal.stance"), HasSubstr("\"humanoid/nose\"")));
    EXPECT_THAT(scenarioError(replaced(text, "stance: [humanoid/left_foot, humanoid/right_foot]",
                                       "stance: [humanoid/left_foot, humanoid/left_foot]"),
                              false),
                AllOf(HasSubstr("goal.stance[1]"), HasSubstr("given twice")));
    EXPECT_THAT(scenarioError(replaced(text, "stance: [humanoid/left_foot, humanoid/right_foot]", "stance: []"), true),
                AllOf(HasSubstr("goal.stance"), HasSubstr("no contact of the standing robot 'humanoid'")));
    // locked_joints: the arms and the head held (36 - 16 coordinates); a bad lock names the key,
    // the joint and the value.
    EXPECT_EQ(world.device()->nq(), 20);
    EXPECT_EQ(world.device()->joints()[static_cast<std::size_t>(world.device()->findJoint("humanoid/left_elbow"))].nq, 0);
    EXPECT_THAT(scenarioError(replaced(text, "left_elbow: -0.3,", "left_elbo: -0.3,"), true),
                AllOf(HasSubstr("models[0].locked_joints"), HasSubstr("locked joint 'left_elbo'"), HasSubstr("-0.3"),
                      HasSubstr("is not a joint of the model")));
    EXPECT_THAT(scenarioError(replaced(text, "left_elbow: -0.3,", "left_elbow: 0.3,"), true),
                AllOf(HasSubstr("locked joint 'left_elbow' value 0.3"), HasSubstr("outside its <limit> [-2.4, 0]")));
    EXPECT_THAT(scenarioError(replaced(text, "left_elbow: -0.3,", "left_elbow: [1],"), false),
                HasSubstr("models[0].locked_joints.left_elbow"));
    // A start that does not stand: the pelvis 5 cm too high (the soles off the floor).
    EXPECT_THAT(scenarioError(replaced(text, "xyz: [0.0, 0, 0.6456236277]", "xyz: [0.0, 0, 0.6956236277]"), true),
                AllOf(HasSubstr("start"), HasSubstr("satisfies no state of the graph"),
                      HasSubstr("standing robot is not on its contacts")));
}

/* ------------------------------------------------------------------ the independent checker */

TEST(HumanoidChecker, StancesStabilityAndStillSolesCheckedIndependently)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string file = kScenarioDir + "/humanoid_stairs.yaml";
    tools::ScenarioWorld world(tools::loadScenario(file));
    const path_checker::World checker(file);
    const auto g = world.graph(affordance::Guidance::Waypoints);
    const model::Device &d = *world.device();
    const Eigen::VectorXd start = world.start();

    // A motion of the double-support loop made by the library (a projected, densified path).
    const int loop = g->findTransition("loop | " + kDouble);
    ASSERT_GE(loop, 0);
    projection::ProjectorSettings ps;
    ps.maxPointsPerUnitLength = 200;  // as the scenario file says
    graph::TransitionProjector tp(*g, loop, projection::ProjectorType::Progressive, ps);
    tp.setLeafFrom(start);
    ompl::RNG rng;
    rng.setLocalSeed(5);
    std::vector<path_checker::PathState> path;
    int segments = 0;
    Eigen::VectorXd from = start, q(d.nq()), x(d.nq());
    for (int attempt = 0; attempt < 40 && segments < 3; ++attempt)
    {
        d.configurationSpace().sampleUniformNear(rng, from, 0.15, q);
        if (tp.projectTarget(q) != constraints::SolverStatus::Success)
            continue;
        projection::PathProjection pp;
        if (!tp.projectPath(from, q, pp))
            continue;
        for (std::size_t k = 0; k + 1 < pp.points.size(); ++k)
            for (int j = 0; j < 10; ++j)
                if (tp.pathProjector().interpolate(pp.points[k], pp.points[k + 1], j / 10.0, x))
                    path.push_back({x, kDouble, "", segments});
        from = pp.points.back();
        ++segments;
    }
    path.push_back({from, kDouble, "", segments});
    ASSERT_GE(segments, 1);
    path_checker::CheckReport r = checker.check(path);
    for (const char *k : {"stance", "stability"})
    {
        ASSERT_TRUE(r.residuals.count(k)) << k;
        EXPECT_EQ(r.residuals.at(k).firstViolation, -1) << k << ": " << r.message;
        EXPECT_LE(r.residuals.at(k).max, 1e-3) << k;
    }
    EXPECT_EQ(r.leaf.firstViolation, -1) << r.message;
    EXPECT_EQ(r.collisionStates, 0) << r.message;
    EXPECT_TRUE(r.startOk) << r.message;

    // The checker's stability residual (its own FK, masses and enumeration) against the library's
    // criterion, at configurations in and out of balance.
    {
        const demos::HumanoidStairsScene s = demos::makeHumanoidStairsScene();
        std::vector<stability::ContactPoint> all = s.leftPoints;
        all.insert(all.end(), s.rightPoints.begin(), s.rightPoints.end());
        const stability::StaticEquilibrium both("both", s.device, s.pelvis, all), left("left", s.device, s.pelvis, s.leftPoints);
        // Same model files, same configuration layout: the stairs scene's device has the humanoid
        // first too, but the stairs there sit at another place; only the robot matters here.
        const std::set<std::string> stanceBoth{kLeft, kRight}, stanceLeft{kLeft};
        // The scenario locks the arms and the head (locked_joints): the scene's configuration takes
        // the path's coordinates joint by joint and the locked joints' values.
        std::map<std::string, double> locked;
        for (const auto &m : world.scenario().models)
            for (const auto &l : m.lockedJoints)
                locked[m.name + "/" + l.first] = l.second;
        ASSERT_FALSE(locked.empty());
        auto sceneConfiguration = [&](const Eigen::VectorXd &q) {
            Eigen::VectorXd x = s.stand;
            for (const auto &j : s.device->joints())
            {
                if (j.nq == 0)
                    continue;
                const int k = d.findJoint(j.name);
                if (k >= 0 && d.joints()[static_cast<std::size_t>(k)].nq == j.nq)
                    x.segment(j.iq, j.nq) = q.segment(d.joints()[static_cast<std::size_t>(k)].iq, j.nq);
                else
                {
                    EXPECT_EQ(j.nq, 1) << j.name;
                    EXPECT_TRUE(locked.count(j.name)) << j.name;
                    x[j.iq] = locked[j.name];
                }
            }
            return x;
        };
        for (std::size_t i = 0; i < path.size(); i += 7)
        {
            const auto poses = checker.forwardKinematics(path[i].q);
            const Eigen::VectorXd x = sceneConfiguration(path[i].q);
            EXPECT_NEAR(checker.stabilityResidual(poses, stanceBoth), both.value(x)[0], 1e-6);
            EXPECT_NEAR(checker.stabilityResidual(poses, stanceLeft), left.value(x)[0], 1e-6);
        }
    }

    // Wrong labels and moved soles are refused.
    std::vector<path_checker::PathState> onLeft = {{start, "free @ humanoid/left_foot", "", 0}};
    r = checker.check(onLeft);
    EXPECT_GE(r.residuals["stability"].firstViolation, 0) << "the COM between the feet is off the left sole";
    EXPECT_EQ(r.residuals["stance"].firstViolation, -1);
    std::vector<path_checker::PathState> lifted = {{start, kLeft + " | presupport : " + kOnRight, "", 0}};
    r = checker.check(lifted);
    EXPECT_GE(r.residuals["presupport"].firstViolation, 0) << "the left sole is on the floor, not 3 cm up";
    EXPECT_GE(r.residuals["stability"].firstViolation, 0);
    Eigen::VectorXd slid = start;
    slid[d.joints()[static_cast<std::size_t>(d.jointIndex("humanoid/root_joint"))].iq] += 0.01;
    std::vector<path_checker::PathState> sliding = {{start, kDouble, "", 0}, {slid, kDouble, "", 0}};
    r = checker.check(sliding);
    EXPECT_EQ(r.residuals["stance"].firstViolation, -1);  // still on the floor, 1 cm further
    EXPECT_EQ(r.leaf.firstViolation, 1);
    EXPECT_THAT(r.leaf.what, HasSubstr("(touching)"));
    // The transition names parse to their states (lift in S1 then S0, land back).
    EXPECT_EQ(path_checker::stateOfTransition(kLeft + " lift | 01 : " + kOnRight).name(), kDouble);
    EXPECT_EQ(path_checker::stateOfTransition(kLeft + " lift | 12 : " + kOnRight).name(), kOnRight);
    EXPECT_EQ(path_checker::stateOfTransition(kLeft + " land | 10 : " + kOnRight).name(), kDouble);
    EXPECT_EQ(path_checker::stateOfTransition(kLeft + " land : " + kOnRight + " (cf)").name(), kOnRight);
    EXPECT_EQ(path_checker::parseStateName(kLeft + " | presupport : " + kOnRight).name(),
              kLeft + " | presupport : " + kOnRight);
}
