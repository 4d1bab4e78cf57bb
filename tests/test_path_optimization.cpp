/* Manipulation path optimization and time parameterization (issue 16), on planned paths of the
 * main scenario (ur5_ball_in_box), the pick-and-place scenario and the 7-DoF arm's pick-and-place,
 * several seeds each.
 *
 * Optimized paths go through the independent path checker (tests/support/PathChecker: its own
 * URDF, FK, constraint residuals and FCL), both as ManipulationPath::writeJson writes them and as
 * OMPL's PathGeometric of the optimized segments after PathGeometric::interpolate(); no optimized
 * path is longer than its input; every optimized segment lies on one leaf; the way-point
 * configurations (pre-grasp, grasp, pre-placement, …) of the input are all still there, in order.
 *
 * Trajectories: sampled at 1 ms, velocities within the URDF limits (read here with urdfdom, not
 * through the library) and finite-difference accelerations within the scenario's limit at every
 * sample; the trajectory passes through every knot (the densified path); the robot stands still
 * at every transition between segments; no segment takes less time than its largest joint
 * displacement allows at the velocity limit; the sampled trajectory passes the checker too.
 *
 * The optimizer runs under a generous termination condition: it stops on its own (stall count),
 * so a run does not depend on the machine's speed.
 */
#include "PathChecker.h"
#include "ScenarioPlanning.h"

#include <ompl_manip/graph/GraphStateSpace.h>
#include <ompl_manip/planners/ManipulationPathGeometric.h>
#include <ompl_manip/planners/ManipulationPathOptimizer.h>
#include <ompl_manip/planners/TimeParameterization.h>

#include <ompl/util/Console.h>

#include <urdf_parser/urdf_parser.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

using namespace ompl_manip;
namespace pc = path_checker;

namespace
{
    struct Case
    {
        std::string scenario;
        unsigned int seed;
    };

    void PrintTo(const Case &c, std::ostream *out)
    {
        *out << c.scenario << " seed " << c.seed;
    }

    std::string caseName(const testing::TestParamInfo<Case> &info)
    {
        return info.param.scenario + "_seed" + std::to_string(info.param.seed);
    }

    std::vector<Case> cases()
    {
        std::vector<Case> c;
        for (const char *s : {"ur5_ball_in_box", "ur5_ball_pick_and_place", "arm7_pick_and_place"})
            for (unsigned int seed : {1u, 2u, 3u})
                c.push_back({s, seed});
        return c;
    }

    /** The junctions of the way-point chains that take a path from one state to another: runs of
        segments joined at configurations that lie in a way-point state (pre-grasp, pre-placement, …)
        which both segments' transitions enter or leave, such that the motion before the run lies in
        another state than the motion after it; in order. */
    std::vector<Eigen::VectorXd> chainJunctions(const planners::ManipulationPath &path)
    {
        const auto &g = path.space()->graph();
        constraints::FunctionWorkspace fws;
        const auto &segments = path.segments();
        const std::size_t n = segments.size();
        std::vector<bool> junction(n, false);
        for (std::size_t k = 0; k + 1 < n; ++k)
        {
            const auto &A = g.transition(segments[k].transition), &B = g.transition(segments[k + 1].transition);
            for (int W : {A.origin, A.destination})
                if (g.state(W).waypoint && (B.origin == W || B.destination == W) &&
                    g.contains(W, segments[k].last(), fws, 1e-4))
                    junction[k] = true;
        }
        std::vector<Eigen::VectorXd> out;
        for (std::size_t k = 0; k + 1 < n;)
        {
            if (!junction[k])
            {
                ++k;
                continue;
            }
            std::size_t m = k;
            while (m + 1 < n && junction[m])
                ++m;
            const auto state = [&](std::size_t i) { return g.transition(segments[i].transition).state; };
            if ((k > 0 ? state(k - 1) : state(k)) != (m + 1 < n ? state(m + 1) : state(m)))
                for (std::size_t j = k; j < m; ++j)
                    out.push_back(segments[j].last());
            k = m;
        }
        return out;
    }

    /** The OMPL route: the PathGeometric of the optimized segments, interpolate()d to about kPathStep. */
    std::vector<pc::PathState> omplStates(const ompl::base::SpaceInformationPtr &si, const planners::ManipulationPath &path)
    {
        planners::ManipulationPathGeometric mp(si, path, 0.0);
        EXPECT_TRUE(mp.check());
        ompl::geometric::PathGeometric p(mp);
        p.interpolate(static_cast<unsigned int>(std::ceil(p.length() / ompl_manip_tests::kPathStep)) + p.getStateCount());
        const auto space = std::dynamic_pointer_cast<graph::GraphStateSpace>(si->getStateSpace());
        std::vector<pc::PathState> out;
        for (std::size_t i = 0; i < p.getStateCount(); ++i)
        {
            pc::PathState ps;
            ps.q = space->configuration(p.getState(i));
            const int g = p.getState(i)->as<graph::GraphStateSpace::StateType>()->graphState;
            ps.state = g >= 0 ? space->graph().state(g).name : "free";
            out.push_back(std::move(ps));
        }
        return out;
    }
}  // namespace

class PathOptimization : public testing::TestWithParam<Case>
{
};

TEST_P(PathOptimization, OptimizedPathsAreValidShorterAndKeepTheirWaypoints)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Case &c = GetParam();
    const std::string file = ompl_manip_tests::scenarioFile(c.scenario + ".yaml");
    const auto planned = ompl_manip_tests::plan(file, affordance::Guidance::Waypoints, c.seed);
    ASSERT_TRUE(planned.solved) << planned.statistics;
    ASSERT_TRUE(planned.path);
    const planners::ManipulationPath &raw = *planned.path;
    const ompl::base::SpaceInformationPtr &si = planned.setup->getSpaceInformation();

    planners::ManipulationPathOptimizer optimizer(si);
    optimizer.setSeed(c.seed);
    planners::PathOptimizationStatistics stats;
    const planners::ManipulationPath out =
        optimizer.optimize(raw, ompl::base::timedPlannerTerminationCondition(120.0), &stats);
    EXPECT_FALSE(stats.interrupted);
    EXPECT_LE(out.length(), raw.length());
    EXPECT_LT(out.length(), raw.length()) << "nothing was shortened:\n" << planned.summary;
    EXPECT_DOUBLE_EQ(stats.outputLength, out.length());
    EXPECT_DOUBLE_EQ(stats.inputLength, raw.length());

    // Endpoints exactly the input's; the way-point configurations all kept, in order.
    const auto a = raw.interpolationPoints(), b = out.interpolationPoints();
    ASSERT_FALSE(b.empty());
    EXPECT_TRUE(a.front().q == b.front().q);
    EXPECT_TRUE(a.back().q == b.back().q);
    // Every chain junction of the input is still a junction between two segments, in order.
    const auto wa = chainJunctions(raw);
    std::size_t next = 0;
    for (std::size_t k = 0; k + 1 < out.segments().size() && next < wa.size(); ++k)
        if (out.segments()[k].last() == wa[next])
            ++next;
    std::ostringstream os;
    out.printSummary(os);
    EXPECT_EQ(next, wa.size()) << "way-point chain junction " << next << " of " << wa.size() << " lost:\n"
                               << planned.summary << "\n" << os.str();

    // Every segment on one leaf of its transition, consecutive segments joined.
    const auto &g = raw.space()->graph();
    constraints::FunctionWorkspace fws;
    for (std::size_t k = 0; k < out.segments().size(); ++k)
    {
        const auto &s = out.segments()[k];
        for (const auto &q : s.points)
            EXPECT_TRUE(g.onLeaf(s.transition, s.leaf, q, fws, 2e-4)) << "segment " << k << " (" << s.name << ")";
        if (k > 0)
        {
            EXPECT_TRUE(out.segments()[k - 1].last() == s.first()) << "segment " << k;
        }
    }

    // The independent checker, on the file form and on the OMPL form.
    pc::World checker(file);
    std::ostringstream json;
    out.writeJson(json, ompl_manip_tests::kPathStep);
    std::ostringstream summary;
    out.printSummary(summary);
    EXPECT_TRUE(ompl_manip_tests::passesChecker(checker.check(pc::readPathJson(json.str())), summary.str()));
    EXPECT_TRUE(ompl_manip_tests::passesChecker(checker.check(omplStates(si, out)), summary.str()));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, PathOptimization, testing::ValuesIn(cases()), caseName);

TEST(PathOptimization, ReplacesTheSolutionOfTheProblemDefinition)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto planned =
        ompl_manip_tests::plan(ompl_manip_tests::scenarioFile("ur5_ball_in_box.yaml"), affordance::Guidance::Waypoints, 4);
    ASSERT_TRUE(planned.solved);
    const auto pdef = planned.setup->getProblemDefinition();
    const double before = pdef->getSolutionPath()->length();
    planners::PathOptimizationStatistics stats;
    ASSERT_TRUE(planners::optimizeSolutionPath(pdef, ompl::base::timedPlannerTerminationCondition(120.0), &stats));
    auto mp = std::dynamic_pointer_cast<planners::ManipulationPathGeometric>(pdef->getSolutionPath());
    ASSERT_TRUE(mp);
    EXPECT_TRUE(mp->matchesSegments());
    EXPECT_TRUE(mp->check());
    EXPECT_TRUE(pdef->hasExactSolution());
    EXPECT_LE(mp->length(), before);
    EXPECT_NEAR(mp->length(), stats.outputLength, 1e-9 * before);
    // The same through SimpleSetup: its solution path is the optimized one.
    EXPECT_NEAR(planned.setup->getSolutionPath().length(), mp->length(), 1e-12);

    // A problem definition without a manipulation path is left alone.
    auto other = std::make_shared<ompl::base::ProblemDefinition>(planned.setup->getSpaceInformation());
    EXPECT_FALSE(planners::optimizeSolutionPath(other, ompl::base::timedPlannerTerminationCondition(1.0)));
}

TEST(PathOptimization, HonoursItsTerminationCondition)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto planned = ompl_manip_tests::plan(ompl_manip_tests::scenarioFile("ur5_ball_pick_and_place.yaml"),
                                                affordance::Guidance::Waypoints, 5);
    ASSERT_TRUE(planned.solved);
    planners::ManipulationPathOptimizer optimizer(planned.setup->getSpaceInformation());
    planners::PathOptimizationStatistics stats;
    // Already true: at most the first merge pass's own checks, then the input's segments.
    const planners::ManipulationPath out =
        optimizer.optimize(*planned.path, ompl::base::PlannerTerminationCondition([] { return true; }), &stats);
    EXPECT_TRUE(stats.interrupted);
    EXPECT_EQ(stats.attempts, 0u);
    EXPECT_LE(out.length(), planned.path->length());
    // A path on another space is refused.
    const auto other = ompl_manip_tests::plan(ompl_manip_tests::scenarioFile("ur5_ball_in_box.yaml"),
                                              affordance::Guidance::Waypoints, 5);
    ASSERT_TRUE(other.solved);
    EXPECT_THROW(optimizer.optimize(*other.path, 1.0), std::invalid_argument);
}

namespace
{
    /** URDF velocity limits of a model file, by joint name, through urdfdom. */
    std::map<std::string, double> urdfVelocityLimits(const std::string &file)
    {
        std::map<std::string, double> out;
        const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
        if (!model)
            return out;
        for (const auto &[name, joint] : model->joints_)
            if (joint->limits)
                out[name] = joint->limits->velocity;
        return out;
    }
}  // namespace

class TimeParameterization : public testing::TestWithParam<Case>
{
};

TEST_P(TimeParameterization, LimitsHoldAtEverySampleAndTheRobotStopsAtTransitions)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Case &c = GetParam();
    const std::string file = ompl_manip_tests::scenarioFile(c.scenario + ".yaml");
    const auto planned = ompl_manip_tests::plan(file, affordance::Guidance::Waypoints, c.seed);
    ASSERT_TRUE(planned.solved);
    planners::ManipulationPathOptimizer optimizer(planned.setup->getSpaceInformation());
    const planners::ManipulationPath path = optimizer.optimize(*planned.path, 120.0);
    const auto &cs = path.space()->configurationSpace();

    // Limits: the URDF's for the arm's joints (read with urdfdom here), the default elsewhere.
    const double acceleration = 2.0, defaultVelocity = 0.8;
    const auto limits = planners::TimingLimits::fromDevice(*planned.device, acceleration, defaultVelocity);
    const std::string arm = c.scenario.rfind("arm7", 0) == 0 ? "arm7" : "ur5";
    const auto urdf = urdfVelocityLimits(std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/" + arm + ".urdf");
    ASSERT_FALSE(urdf.empty());
    std::size_t armJoints = 0;
    for (const auto &j : planned.device->joints())
    {
        if (j.nv == 0)
            continue;
        const std::string prefix = arm + "/";
        const bool ofArm = j.name.compare(0, prefix.size(), prefix) == 0;
        const double expected = ofArm ? urdf.at(j.name.substr(prefix.size())) : defaultVelocity;
        armJoints += ofArm;
        for (int i = 0; i < j.nv; ++i)
            EXPECT_DOUBLE_EQ(limits.velocity[j.iv + i], expected) << j.name;
    }
    EXPECT_GE(armJoints, 6u);
    EXPECT_TRUE((limits.acceleration.array() == acceleration).all());

    const double step = 0.01;
    const planners::Trajectory trajectory = planners::timeParameterize(path, limits, step);
    ASSERT_GT(trajectory.duration(), 0.0);

    // Knots: the densified path, passed through at the knot times.
    const auto dense = path.densify(step);
    ASSERT_FALSE(trajectory.knots().empty());
    EXPECT_LE(trajectory.knots().size(), dense.size());
    std::size_t d = 0;
    for (const auto &k : trajectory.knots())
    {
        while (d < dense.size() && !(dense[d].q == k.q))
            ++d;
        ASSERT_LT(d, dense.size()) << "a knot is not a configuration of the densified path";
        const auto s = trajectory.at(k.time);
        EXPECT_LT(cs.distance(s.q, dense[d].q), 1e-9);
    }
    EXPECT_TRUE(trajectory.knots().front().q == dense.front().q);
    EXPECT_TRUE(trajectory.knots().back().q == dense.back().q);

    // Every sample: velocity within its limit, acceleration (finite differences of the velocities)
    // within its limit, and the joints' displacement between samples within what the velocity limit
    // allows (mean value).
    const double dt = 1e-3;
    const auto samples = trajectory.sample(dt);
    ASSERT_GT(samples.size(), 10u);
    double peakV = 0.0, peakA = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i)
    {
        const auto &s = samples[i];
        for (int j = 0; j < s.v.size(); ++j)
            peakV = std::max(peakV, std::abs(s.v[j]) / limits.velocity[j]);
        if (i == 0)
            continue;
        const auto &p = samples[i - 1];
        const double h = s.time - p.time;
        ASSERT_GT(h, 0.0);
        for (int j = 0; j < s.v.size(); ++j)
            peakA = std::max(peakA, std::abs(s.v[j] - p.v[j]) / h / limits.acceleration[j]);
        for (const auto &joint : planned.device->joints())
            if (joint.type == model::JointType::Revolute || joint.type == model::JointType::Prismatic)
            {
                EXPECT_LE(std::abs(s.q[joint.iq] - p.q[joint.iq]), limits.velocity[joint.iv] * h * (1 + 1e-6) + 1e-12)
                    << joint.name << " at t = " << s.time;
            }
    }
    EXPECT_LE(peakV, 1.0 + 1e-9);
    EXPECT_LE(peakA, 1.0 + 1e-6);
    double exactV = 0.0, exactA = 0.0;
    trajectory.peakRatios(exactV, exactA);
    EXPECT_LE(exactV, 1.0);
    EXPECT_LE(exactA, 1.0);
    EXPECT_GT(exactV, 0.2) << "a trajectory far below its limits everywhere is too slow";

    // Stops: at the end of every segment (a sample there, with zero velocity).
    ASSERT_EQ(trajectory.stops().size(), path.segments().size() + 1);
    for (std::size_t k = 0; k < path.segments().size(); ++k)
    {
        const Eigen::VectorXd &end = path.segments()[k].last();
        bool found = false;
        for (const auto &s : samples)
            if (cs.distance(s.q, end) < 1e-12)
            {
                found = true;
                EXPECT_EQ(s.v.norm(), 0.0) << "moving at the end of segment " << k;
            }
        EXPECT_TRUE(found) << "no sample at the end of segment " << k;
    }

    // No segment faster than the velocity limit allows: each takes at least max_i |Δq_i| / v_max,i.
    double lowerBound = 0.0;
    Eigen::VectorXd delta(cs.nv());
    for (const auto &s : path.segments())
    {
        cs.difference(s.first(), s.last(), delta);
        lowerBound += (delta.array().abs() / limits.velocity.array()).maxCoeff();
    }
    EXPECT_GE(trajectory.duration(), lowerBound);

    // The samples (every 4 ms: well within the checker's 1 cm step) pass the independent checker.
    std::vector<pc::PathState> states;
    for (const auto &s : trajectory.sample(4e-3))
    {
        pc::PathState ps;
        ps.q = s.q;
        ps.transition = path.space()->graph().transition(s.transition).name;
        states.push_back(std::move(ps));
    }
    pc::World checker(file);
    EXPECT_TRUE(ompl_manip_tests::passesChecker(checker.check(states)));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, TimeParameterization,
                         testing::Values(Case{"ur5_ball_in_box", 1}, Case{"ur5_ball_pick_and_place", 2},
                                         Case{"arm7_pick_and_place", 3}),
                         caseName);

TEST(TimeParameterization, RejectsBadLimits)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto planned =
        ompl_manip_tests::plan(ompl_manip_tests::scenarioFile("ur5_ball_in_box.yaml"), affordance::Guidance::Waypoints, 1);
    ASSERT_TRUE(planned.solved);
    EXPECT_THROW(planners::TimingLimits::fromDevice(*planned.device, 0.0, 1.0), std::invalid_argument);
    EXPECT_THROW(planners::TimingLimits::fromDevice(*planned.device, 1.0, std::nan("")), std::invalid_argument);
    auto limits = planners::TimingLimits::fromDevice(*planned.device, 1.0, 1.0);
    limits.velocity[2] = -1.0;
    EXPECT_THROW(planners::timeParameterize(*planned.path, limits), std::invalid_argument);
    limits = planners::TimingLimits::fromDevice(*planned.device, 1.0, 1.0);
    limits.acceleration.conservativeResize(limits.acceleration.size() - 1);
    EXPECT_THROW(planners::timeParameterize(*planned.path, limits), std::invalid_argument);
    EXPECT_THROW(planners::timeParameterize(*planned.path, planners::TimingLimits::fromDevice(*planned.device, 1.0, 1.0), 0.0),
                 std::invalid_argument);
}

namespace
{
    /** A validity checker that also refuses a ball of configurations (an obstacle the planner never saw). */
    class BallObstacle : public ompl::base::StateValidityChecker
    {
    public:
        BallObstacle(const ompl::base::SpaceInformationPtr &si, ompl::base::StateValidityCheckerPtr inner,
                     Eigen::VectorXd centre, double radius)
          : ompl::base::StateValidityChecker(si), inner_(std::move(inner)), centre_(std::move(centre)), radius_(radius)
        {
        }
        bool isValid(const ompl::base::State *state) const override
        {
            const auto *space = si_->getStateSpace()->as<graph::GraphStateSpace>();
            return inner_->isValid(state) && space->configurationSpace().distance(space->configuration(state), centre_) >= radius_;
        }

    private:
        ompl::base::StateValidityCheckerPtr inner_;
        Eigen::VectorXd centre_;
        double radius_;
    };
}  // namespace

TEST(PathOptimization, CertifiesEveryMotionAgainstTheValidityChecker)
{
    // The optimized path's largest departure from the raw path becomes an obstacle (a ball of
    // configurations around it, the raw path outside); optimized again, the path must go around it.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto planned = ompl_manip_tests::plan(ompl_manip_tests::scenarioFile("ur5_ball_pick_and_place.yaml"),
                                                affordance::Guidance::Waypoints, 2);
    ASSERT_TRUE(planned.solved);
    const planners::ManipulationPath &raw = *planned.path;
    const auto &si = planned.setup->getSpaceInformation();
    const auto &cs = raw.space()->configurationSpace();
    planners::ManipulationPathOptimizer first(si);
    first.setSeed(7);
    const planners::ManipulationPath free = first.optimize(raw, 120.0);
    const auto rawDense = raw.densify(0.005), freeDense = free.densify(0.005);
    Eigen::VectorXd centre;
    double farthest = 0.0;
    for (const auto &c : freeDense)
    {
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto &r : rawDense)
            nearest = std::min(nearest, cs.distance(c.q, r.q));
        if (nearest > farthest)
        {
            farthest = nearest;
            centre = c.q;
        }
    }
    const double radius = 0.5 * farthest;
    ASSERT_GT(radius, 0.1) << "the optimization did not depart from the raw path";
    const auto inner = si->getStateValidityChecker();
    si->setStateValidityChecker(std::make_shared<BallObstacle>(si, inner, centre, radius));
    planners::ManipulationPathOptimizer second(si);
    second.setSeed(7);
    const planners::ManipulationPath around = second.optimize(raw, 120.0);
    si->setStateValidityChecker(inner);
    EXPECT_LE(around.length(), raw.length());
    // At most one collision step (0.02 here) inside the ball's surface, where the walk's samples fall.
    double closest = std::numeric_limits<double>::infinity();
    for (const auto &c : around.densify(0.005))
        closest = std::min(closest, cs.distance(c.q, centre));
    EXPECT_GT(closest, radius - 0.02) << "the optimized path crosses the obstacle (radius " << radius << ")";
}

TEST(PathOptimization, SegmentsThatGoNowhereAreNoMotions)
{
    // A loop segment of zero length (two equal IPs, as a connection between equal configurations
    // makes) inside a planned path: the OMPL path of the IPs has no motion of zero length (which
    // GraphMotionValidator refuses), PathGeometric::check() holds, and the optimizer drops it.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto planned =
        ompl_manip_tests::plan(ompl_manip_tests::scenarioFile("ur5_ball_in_box.yaml"), affordance::Guidance::Waypoints, 2);
    ASSERT_TRUE(planned.solved);
    const planners::ManipulationPath &raw = *planned.path;
    const auto &g = raw.space()->graph();
    planners::ManipulationPath path(raw.space());
    const int loop = g.findTransition("loop | free");
    ASSERT_GE(loop, 0);
    // At the start (in the free state): the loop of the free state, going nowhere, then the path.
    const Eigen::VectorXd start = raw.segments().front().first();
    constraints::FunctionWorkspace fws;
    const bool inserted = g.contains(g.transition(loop).state, start, fws);
    planners::ManipulationSegment still;
    still.transition = loop;
    still.name = g.transition(loop).name;
    still.points = {start, start};
    still.leaf = g.leafOf(loop, start, fws);
    path.append(still);
    for (const auto &s : raw.segments())
        path.append(s);
    ASSERT_TRUE(inserted);
    ASSERT_EQ(path.segments().size(), raw.segments().size() + 1);
    const auto &si = planned.setup->getSpaceInformation();
    const auto ips = path.interpolationPoints();
    for (std::size_t i = 1; i < ips.size(); ++i)
        EXPECT_FALSE(ips[i].q == ips[i - 1].q) << "IP " << i << " repeats the one before";
    planners::ManipulationPathGeometric geometric(si, path, 0.0);
    EXPECT_TRUE(geometric.check());
    planners::ManipulationPathGeometric dense(si, path, 0.02);
    EXPECT_TRUE(dense.check());
    planners::ManipulationPathOptimizer optimizer(si);
    const auto out = optimizer.optimize(path, ompl::base::PlannerTerminationCondition([] { return true; }));
    EXPECT_EQ(out.segments().size(), raw.segments().size());
}

TEST(PathOptimization, FullTurnsKeepTheChainJunctions)
{
    // MRRT's defaults (no local targets) give the UR5 wrist turns of more than half a turn that a full
    // turn shortens. The chain junctions of the input stay junctions of the output, in order, as
    // the same placement of every link (the independent checker's forward kinematics: a junction
    // turned by 2π is the same configuration of the world).
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string file = ompl_manip_tests::scenarioFile("ur5_ball_pick_and_place.yaml");
    pc::World checker(file);
    ompl_manip_tests::PlanOptions defaults;
    defaults.parameters.clear();
    std::size_t turned = 0;
    for (unsigned int seed : {1u, 2u, 3u, 4u})
    {
        const auto planned = ompl_manip_tests::plan(file, affordance::Guidance::Waypoints, seed, defaults);
        ASSERT_TRUE(planned.solved);
        planners::ManipulationPathOptimizer optimizer(planned.setup->getSpaceInformation());
        optimizer.setSeed(seed);
        planners::PathOptimizationStatistics stats;
        const auto out = optimizer.optimize(*planned.path, ompl::base::timedPlannerTerminationCondition(120.0), &stats);
        turned += stats.turnShifts;
        auto samePlacement = [&](const Eigen::VectorXd &a, const Eigen::VectorXd &b) {
            const auto pa = checker.forwardKinematics(a), pb = checker.forwardKinematics(b);
            for (std::size_t l = 0; l < pa.size(); ++l)
                if ((pa[l].translation() - pb[l].translation()).norm() > 1e-7 ||
                    (pa[l].linear() - pb[l].linear()).norm() > 1e-7)
                    return false;
            return true;
        };
        const auto wa = chainJunctions(*planned.path);
        std::size_t next = 0;
        for (std::size_t k = 0; k + 1 < out.segments().size() && next < wa.size(); ++k)
            if (samePlacement(out.segments()[k].last(), wa[next]))
                ++next;
        EXPECT_EQ(next, wa.size()) << "seed " << seed << ": chain junction " << next << " of " << wa.size() << " lost";
        std::ostringstream json;
        out.writeJson(json, ompl_manip_tests::kPathStep);
        EXPECT_TRUE(ompl_manip_tests::passesChecker(checker.check(pc::readPathJson(json.str()))));
    }
    EXPECT_GT(turned, 0u) << "no full turn in four plans: the test shows nothing";
}
