/* Hang regressions: calls that must return, whatever their input.
 *
 * A user's RRTConnect on ContinuousProjectedStateSpace with a stock ompl::base::Constraint on a
 * planar kinematic chain never finished its first 10 s run (README, "Hang of RRTConnect on
 * chains"): RRTConnect's connect loop (`while (gsc == ADVANCED)`, OMPL 1.5) does not poll the
 * termination condition, and ContinuousProjectedStateSpace::interpolate returned, again and
 * again, a state farther from the target than the state it started from (the last interpolation
 * point of a refused Progressive projection that had stalled), which RRTConnect adds as an
 * ADVANCED step, forever. Around it, inputs that make a projector's loop never end or refuse what
 * it should accept: an inequality-only constraint set whose rows are all inactive (σ = 0, and
 * with a linear function a zero Lipschitz constant: λ = 0 · d / 0), a singular Jacobian on the
 * constraint set (a chain stretched to its full reach), NaN and infinite coordinates, an empty
 * constraint set, states off the constraint set or out of bounds — through every projector type
 * (projection::makeProjector) and through ContinuousProjectedStateSpace::interpolate and
 * discreteGeodesic.
 *
 * Every call runs under a watchdog (callReturns): if it has not returned after a generous delay
 * (20 s for a projection that takes milliseconds, the time limit + 20 s for a planner), the test
 * prints what hung and ends the process with a failure (a running computation cannot be
 * interrupted). CTest's TIMEOUT on every test of this suite (tests/CMakeLists.txt) is the
 * second line of defence. Nothing here measures speed.
 */
#include "ChainMazeProblems.h"

#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/constraints/OmplConstraint.h>
#include <ompl_manip/projection/PathProjector.h>
#include <ompl_manip/spaces/ContinuousProjectedStateSpace.h>

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <future>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using namespace ompl_manip;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using projection::ProjectorType;
using spaces::ContinuousProjectedStateSpace;

namespace
{
    using Vec = Eigen::VectorXd;
    using Mat = Eigen::MatrixXd;

    const ProjectorType kAll[] = {ProjectorType::Pointwise, ProjectorType::Progressive, ProjectorType::Global,
                                  ProjectorType::RecursiveHermite};
    constexpr double kCallSeconds = 20.0;  // a projection takes milliseconds: 20 s means it hangs
    const double kNaN = std::numeric_limits<double>::quiet_NaN();
    const double kInf = std::numeric_limits<double>::infinity();

    /** Run f on its own thread and wait at most `seconds` for it; if it is still running then, say
        what hung and end the process with a failure (the computation cannot be stopped). */
    template <class F>
    auto callReturns(const std::string &what, double seconds, F f) -> decltype(f())
    {
        auto future = std::async(std::launch::async, std::move(f));
        if (future.wait_for(std::chrono::duration<double>(seconds)) != std::future_status::ready)
        {
            std::cerr << "HANG: " << what << " did not return within " << seconds << " s" << std::endl;
            ADD_FAILURE() << "HANG: " << what;
            std::_Exit(3);
        }
        return future.get();
    }

    std::shared_ptr<model::ConfigurationSpace> box(int n, double lo, double hi)
    {
        auto s = std::make_shared<model::ConfigurationSpace>();
        s->addRealVector("x", Vec::Constant(n, lo), Vec::Constant(n, hi));
        return s;
    }

    std::shared_ptr<ob::RealVectorStateSpace> ambient(unsigned int n, double lo, double hi)
    {
        auto s = std::make_shared<ob::RealVectorStateSpace>(n);
        s->setBounds(lo, hi);
        return s;
    }

    constraints::ConstraintSet single(const std::string &name, int n, constraints::VectorFunction::Value value,
                                      constraints::VectorFunction::Jacobian jacobian, double K,
                                      constraints::ComparisonType comparison = constraints::ComparisonType::Equal)
    {
        constraints::ConstraintSet set;
        set.add(std::make_shared<constraints::Constraint>(
            std::make_shared<constraints::VectorFunction>(name, n, 1, std::move(value), std::move(jacobian), K),
            std::vector<bool>{}, comparison));
        return set;
    }

    /** x₀ − 1 ≤ 0 in R²: linear (K = 0 exactly), inactive on x₀ < 1. */
    constraints::ConstraintSet halfPlane()
    {
        return single(
            "x0 <= 1", 2, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x[0] - 1.0; },
            [](const Eigen::Ref<const Vec> &, Eigen::Ref<Mat> J) {
                J(0, 0) = 1.0;
                J(0, 1) = 0.0;
            },
            0.0, constraints::ComparisonType::LessOrEqual);
    }

    /** x² + y² − 4 ≤ 0 in R²: K = 2√2 (J = 2xᵀ), inactive inside the disc of radius 2. */
    constraints::ConstraintSet disc()
    {
        return single(
            "|x|^2 <= 4", 2, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x.squaredNorm() - 4.0; },
            [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) { J = 2.0 * x.transpose(); }, 2.0 * std::sqrt(2.0),
            constraints::ComparisonType::LessOrEqual);
    }

    /** x² − y² = 0: two lines crossing at the origin, where J = (2x, −2y) vanishes. */
    constraints::ConstraintSet crossing()
    {
        return single(
            "x^2 - y^2", 2, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x[0] * x[0] - x[1] * x[1]; },
            [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) {
                J(0, 0) = 2.0 * x[0];
                J(0, 1) = -2.0 * x[1];
            },
            2.0);
    }

    /** The unit circle (a regular constraint, for the NaN / bounds / off-manifold cases). */
    constraints::ConstraintSet circle()
    {
        return single(
            "circle", 2, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x.squaredNorm() - 1.0; },
            [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) { J = 2.0 * x.transpose(); }, 2.0 * std::sqrt(2.0));
    }

    Vec v2(double x, double y)
    {
        return Eigen::Vector2d(x, y);
    }

    struct Outcome
    {
        bool success{false};
        std::vector<Vec> points;
    };

    /** project(q0, qe) through a fresh projector of `type`, under the watchdog. */
    Outcome projectWith(ProjectorType type, const std::shared_ptr<model::ConfigurationSpace> &space,
                        const constraints::ConstraintSet &set, const Vec &q0, const Vec &qe, const std::string &what)
    {
        auto projector = projection::makeProjector(type, space, set);
        return callReturns(std::string(projection::projectorTypeName(type)) + " projection, " + what, kCallSeconds, [&]() {
            projection::PathProjection result;
            Outcome o;
            o.success = projector->project(q0, qe, result);
            o.points = result.points;
            return o;
        });
    }

    /** Every point of a returned chain satisfies the set (ε = the solver's tolerance). */
    void expectSatisfied(const std::shared_ptr<model::ConfigurationSpace> &space, const constraints::ConstraintSet &set,
                         const std::vector<Vec> &points, const std::string &what)
    {
        constraints::NewtonRaphsonSolver solver(space, set);
        for (std::size_t i = 0; i < points.size(); ++i)
            EXPECT_TRUE(points[i].allFinite() && solver.isSatisfied(points[i])) << what << ": point " << i << " = "
                                                                                << points[i].transpose();
    }

    const Eigen::Map<Eigen::VectorXd> &vec(const ob::State *state)
    {
        return *state->as<ob::ConstrainedStateSpace::StateType>();
    }

    /** A ContinuousProjectedStateSpace set up as OMPL's demos do, with a validity checker that accepts all. */
    struct Space
    {
        std::shared_ptr<ContinuousProjectedStateSpace> space;
        std::shared_ptr<ob::ConstrainedSpaceInformation> si;
    };
    Space makeSpace(const ob::StateSpacePtr &ambientSpace, const ob::ConstraintPtr &constraint)
    {
        Space s;
        s.space = std::make_shared<ContinuousProjectedStateSpace>(ambientSpace, constraint);
        s.si = std::make_shared<ob::ConstrainedSpaceInformation>(s.space);
        s.si->setStateValidityChecker([](const ob::State *) { return true; });
        s.si->setup();
        return s;
    }

    /** interpolate(from, to, t) returns, and gives `from` itself or a state strictly closer to `to`
        (what OMPL's ProjectedStateSpace guarantees and RRTConnect's connect loop relies on). */
    void expectInterpolateReturnsWithProgress(const Space &s, const Vec &from, const Vec &to, double t,
                                              const std::string &what)
    {
        ob::ScopedState<> a(s.space), b(s.space), out(s.space);
        a->as<ob::ConstrainedStateSpace::StateType>()->copy(from);
        b->as<ob::ConstrainedStateSpace::StateType>()->copy(to);
        callReturns("ContinuousProjectedStateSpace::interpolate, " + what, kCallSeconds,
                    [&]() { s.space->interpolate(a.get(), b.get(), t, out.get()); });
        const Vec r = vec(out.get());
        if (!from.allFinite() || !to.allFinite())
            return;  // no distance to compare; returning is what counts
        const bool stayed = (r - from).norm() == 0.0;
        EXPECT_TRUE(stayed || (r - to).norm() < (from - to).norm())
            << what << ": interpolate moved from " << from.transpose() << " to " << r.transpose() << ", "
            << (r - to).norm() << " from the target instead of " << (from - to).norm();
    }

    /** discreteGeodesic(from, to) returns; it reaches `to` only along states that satisfy the constraint. */
    bool geodesicReturns(const Space &s, const Vec &from, const Vec &to, const std::string &what)
    {
        ob::ScopedState<> a(s.space), b(s.space);
        a->as<ob::ConstrainedStateSpace::StateType>()->copy(from);
        b->as<ob::ConstrainedStateSpace::StateType>()->copy(to);
        std::vector<ob::State *> geodesic;
        const bool reached = callReturns("ContinuousProjectedStateSpace::discreteGeodesic, " + what, kCallSeconds,
                                         [&]() { return s.space->discreteGeodesic(a.get(), b.get(), false, &geodesic); });
        for (std::size_t i = 1; reached && i < geodesic.size(); ++i)
            EXPECT_TRUE(s.space->getConstraint()->isSatisfied(geodesic[i])) << what << ": geodesic state " << i;
        for (ob::State *g : geodesic)
            s.space->freeState(g);
        return reached;
    }

    /** The chain of the maze problems with its tip on y = 1 (chain5_open), and two pairs of
        configurations met by RRTConnect's connect loop during the hang (printed to 17 digits). */
    std::shared_ptr<benchmarks::PlanarChainTipConstraint> chainConstraint()
    {
        const benchmarks::ChainMaze chain = benchmarks::chainOpen();
        return std::make_shared<benchmarks::PlanarChainTipConstraint>(chain.lengths, chain.height);
    }
    const double kStallT = 0.92165376042389491;
    Vec stallFrom()
    {
        Vec q(5);
        q << -0.035471199958917898, -0.256326297424882, 1.8719246007929511, -1.9688967569110978, 1.1672968731091689;
        return q;
    }
    Vec stallTo()
    {
        Vec q(5);
        q << -2.1489758262867458, -1.817408612577682, 0.68259073421529992, -2.764250652347636, 0.58068049716249659;
        return q;
    }
    /** The tests below that run once per projector type (makeProjector, or setProjector of the space). */
    class EveryProjector : public testing::TestWithParam<ProjectorType>
    {
    protected:
        ProjectorType type() const
        {
            return GetParam();
        }
        std::string name() const
        {
            return projection::projectorTypeName(GetParam());
        }
    };
}  // namespace

INSTANTIATE_TEST_SUITE_P(HangRegression, EveryProjector, testing::ValuesIn(kAll),
                         [](const testing::TestParamInfo<ProjectorType> &info) {
                             std::string n = projection::projectorTypeName(info.param);
                             n[0] = static_cast<char>(std::toupper(n[0]));
                             return n;
                         });

// ------------------------------------------------------------------ the reported hang

TEST(HangRegression, RRTConnectOnTheChain5MazeReturns)
{
    ompl::RNG::setSeed(31);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const benchmarks::ConstrainedProblem problem = benchmarks::chainMazeProblem(5);
    auto space = std::make_shared<ContinuousProjectedStateSpace>(problem.makeAmbientSpace(), problem.constraint);
    auto si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
    og::SimpleSetup ss(si);
    ss.setStateValidityChecker(problem.makeValidityChecker(si));
    ob::ScopedState<> start(space), goal(space);
    start->as<ob::ConstrainedStateSpace::StateType>()->copy(problem.start);
    goal->as<ob::ConstrainedStateSpace::StateType>()->copy(problem.goal);
    ss.setStartAndGoalStates(start, goal);
    ss.setPlanner(std::make_shared<og::RRTConnect>(si));
    ss.setup();
    for (int run = 0; run < 3; ++run)
    {
        ss.clear();
        const ob::PlannerStatus status = callReturns("RRTConnect::solve(3 s) on chain5_maze, run " + std::to_string(run),
                                                     3.0 + kCallSeconds, [&]() { return ss.solve(3.0); });
        EXPECT_NE(status, ob::PlannerStatus::CRASH);
    }
}

namespace
{
    /** RRTConnect::solve(2 s) on chain5_open, on one of the two spaces. */
    void solveOpenChain(bool ours)
    {
        // chain5_open: the goal is not reached within the limit, so the planner explores free space
        // for its whole limit; this is the configuration of the reported hang.
        ompl::RNG::setSeed(33);  // hangs after ~0.5 s of planning (seed 32 overran a 3 s limit by 2 s)
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const benchmarks::ConstrainedProblem problem = benchmarks::chainOpenProblem();
        std::shared_ptr<ob::ConstrainedStateSpace> space;
        if (ours)
            space = std::make_shared<ContinuousProjectedStateSpace>(problem.makeAmbientSpace(), problem.constraint);
        else
            space = std::make_shared<ob::ProjectedStateSpace>(problem.makeAmbientSpace(), problem.constraint);
        auto si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
        og::SimpleSetup ss(si);
        ss.setStateValidityChecker(problem.makeValidityChecker(si));
        ob::ScopedState<> start(space), goal(space);
        start->as<ob::ConstrainedStateSpace::StateType>()->copy(problem.start);
        goal->as<ob::ConstrainedStateSpace::StateType>()->copy(problem.goal);
        ss.setStartAndGoalStates(start, goal);
        ss.setPlanner(std::make_shared<og::RRTConnect>(si));
        ss.setup();
        const std::string name = ours ? "ContinuousProjectedStateSpace" : "ProjectedStateSpace";
        const ob::PlannerStatus status = callReturns("RRTConnect::solve(2 s) on chain5_open, " + name,
                                                     2.0 + kCallSeconds, [&]() { return ss.solve(2.0); });
        EXPECT_NE(status, ob::PlannerStatus::CRASH) << name;
    }
}  // namespace

TEST(HangRegression, RRTConnectOnTheOpenChainReturnsOnProjectedStateSpace)
{
    solveOpenChain(false);
}

TEST(HangRegression, RRTConnectOnTheOpenChainReturnsOnContinuousProjectedStateSpace)
{
    solveOpenChain(true);
}

TEST_P(EveryProjector, InterpolateOnTheChainMovesTowardTheTargetOrStays)
{
    // The pair of the hang: from `from`, the Progressive projection of the straight path toward the
    // point at t stalls (its interpolation points converge to a configuration where the chord is
    // normal to the constraint set) and is refused; its last point is 0.014 from `from` and farther
    // from `to`. RRTConnect took it as progress, every time.
    Space s = makeSpace(ambient(5, -M_PI, M_PI), chainConstraint());
    s.space->setProjector(type());
    expectInterpolateReturnsWithProgress(s, stallFrom(), stallTo(), kStallT, "chain stall pair, " + name());
}

TEST(HangRegression, ProgressiveDoesNotRepeatInterpolationPoints)
{
    // On the stall pair, Progressive appended hundreds of interpolation points that do not move
    // (steps shrinking by ×0.84 each: 469 of its 566 IPs moved less than 1e-9 rad) until its N_max budget ran
    // out: an IP that does not move is no progress, and the projection should be refused there
    // rather than padded.
    auto constraint = chainConstraint();
    Space s = makeSpace(ambient(5, -M_PI, M_PI), constraint);
    auto cs = std::shared_ptr<const model::ConfigurationSpace>(s.space, &s.space->configurationSpace());
    projection::ProjectorSettings settings;
    settings.lipschitz = s.space->getLipschitzConstant();
    settings.maxPointsPerUnitLength = ContinuousProjectedStateSpace::DEFAULT_POINTS_PER_DELTA / s.space->getDelta();
    constraints::SolverSettings solverSettings = s.space->getSolverSettings();
    solverSettings.tolerance = constraint->getTolerance();  // as the space's own projectors
    solverSettings.maxIterations = constraint->getMaxIterations();
    auto projector =
        projection::makeProjector(ProjectorType::Progressive, cs, s.space->constraintSet(), settings, solverSettings);
    const Vec from = stallFrom(), target = from + kStallT * (stallTo() - from);
    projection::PathProjection result;
    callReturns("Progressive projection of the chain stall pair", kCallSeconds,
                [&]() { return projector->project(from, target, result); });
    std::size_t still = 0;
    for (std::size_t i = 1; i < result.points.size(); ++i)
        still += (result.points[i] - result.points[i - 1]).norm() < 1e-9;
    EXPECT_EQ(still, 0u) << "interpolation points within 1e-9 rad of the previous one, of " << result.points.size();
}

// ------------------------------------------------------------------ inequality-only sets: σ = 0

TEST_P(EveryProjector, InactiveLinearInequalityAcceptsTheStraightPath)
{
    // Every row is inactive along the whole segment: nothing to project, the straight path is the
    // projected path. With K = 0 (a linear function) Progressive's step is λ = σ d / change = 0 / 0.
    auto space = box(2, -2.0, 2.0);
    const auto set = halfPlane();
    const Outcome o = projectWith(type(), space, set, v2(0.0, 0.0), v2(0.5, 0.5), "x0 <= 1 inactive (K = 0)");
    EXPECT_TRUE(o.success) << name();
    ASSERT_FALSE(o.points.empty()) << name();
    EXPECT_LT((o.points.back() - v2(0.5, 0.5)).norm(), 1e-12) << name();
    expectSatisfied(space, set, o.points, name());
}

TEST_P(EveryProjector, InactiveNonlinearInequalityAcceptsTheStraightPath)
{
    auto space = box(2, -3.0, 3.0);
    const auto set = disc();
    const Outcome o = projectWith(type(), space, set, v2(0.0, 0.0), v2(0.5, 0.5), "|x|^2 <= 4 inactive");
    EXPECT_TRUE(o.success) << name();
    ASSERT_FALSE(o.points.empty()) << name();
    EXPECT_LT((o.points.back() - v2(0.5, 0.5)).norm(), 1e-12) << name();
}

TEST_P(EveryProjector, InequalityBecomingActiveReturns)
{
    // From inside (σ = 0) to a target beyond the boundary x0 = 1: the projection of the path is the
    // path clamped to x0 <= 1 (continuous); a projector may accept it (ending on x0 = 1) or refuse.
    auto space = box(2, -2.0, 2.0);
    const auto set = halfPlane();
    const Outcome o = projectWith(type(), space, set, v2(0.0, 0.0), v2(1.5, 0.0), "x0 <= 1 becoming active");
    if (o.success)
    {
        expectSatisfied(space, set, o.points, name());
        EXPECT_NEAR(o.points.back()[0], 1.0, 1e-4) << name();
    }
}

TEST_P(EveryProjector, InactiveInequalityThroughTheStateSpace)
{
    for (const bool linear : {true, false})
    {
        auto cs = box(2, -3.0, 3.0);
        auto constraint = std::make_shared<constraints::OmplConstraint>(cs, linear ? halfPlane() : disc());
        Space s = makeSpace(ambient(2, -3.0, 3.0), constraint);
        s.space->setProjector(type());
        const std::string what = std::string(linear ? "x0 <= 1 inactive (K = 0)" : "|x|^2 <= 4 inactive") + ", " + name();
        expectInterpolateReturnsWithProgress(s, v2(0.0, 0.0), v2(0.5, 0.5), 0.5, what);
        EXPECT_TRUE(geodesicReturns(s, v2(0.0, 0.0), v2(0.5, 0.5), what)) << what;
    }
}

// ------------------------------------------------------------------ singular Jacobians

TEST_P(EveryProjector, ChainStretchedToItsFullReachReturns)
{
    // The tip on y = 5 = the chain's reach: the only solution is the chain stretched upward, where
    // the Jacobian ∂y/∂θ_j = Σ_{k≥j} cos φ_k is zero (σ = 0).
    benchmarks::PlanarChainTipConstraint tip(std::vector<double>(5, 1.0), 5.0);
    auto space = box(5, -M_PI, M_PI);
    constraints::ConstraintSet set;
    set.add(std::make_shared<constraints::Constraint>(std::make_shared<constraints::VectorFunction>(
        "tip at full reach", 5, 1, [&tip](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { tip.function(x, v); },
        [&tip](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) { tip.jacobian(x, J); }, -1.0)));
    Vec stretched = Vec::Zero(5);
    stretched[0] = M_PI / 2.0;
    Vec bent = stretched;
    bent[2] = 0.3;
    for (const Vec *target : {&bent, &stretched})
    {
        const Outcome o = projectWith(type(), space, set, stretched, *target,
                                      target == &bent ? "stretched chain toward a bent one" :
                                                        "stretched chain toward itself");
        if (o.success)
            expectSatisfied(space, set, o.points, name());
    }
}

TEST_P(EveryProjector, ChainStretchedToItsFullReachThroughTheStateSpace)
{
    auto constraint = std::make_shared<benchmarks::PlanarChainTipConstraint>(std::vector<double>(5, 1.0), 5.0);
    Vec stretched = Vec::Zero(5);
    stretched[0] = M_PI / 2.0;
    Vec bent = stretched;
    bent[2] = 0.3;
    Space s = makeSpace(ambient(5, -M_PI, M_PI), constraint);
    s.space->setProjector(type());
    const std::string what = std::string("stretched chain, ") + name();
    expectInterpolateReturnsWithProgress(s, stretched, bent, 0.5, what);
    geodesicReturns(s, stretched, bent, what);
}

TEST_P(EveryProjector, ZeroJacobianAtACrossingReturns)
{
    // x² = y²: from the crossing point itself (J = 0 there), and across it from one line to the other.
    auto space = box(2, -2.0, 2.0);
    const auto set = crossing();
    const std::pair<Vec, Vec> segments[] = {{v2(0.0, 0.0), v2(1.0, 1.0)}, {v2(1.0, 1.0), v2(-1.0, 1.0)},
                                            {v2(1.0, 1.0), v2(-1.0, -1.0)}};
    for (const auto &seg : segments)
    {
        const Outcome o = projectWith(type(), space, set, seg.first, seg.second, "x^2 = y^2 through its crossing");
        if (o.success)
            expectSatisfied(space, set, o.points, name());
    }
}

// ------------------------------------------------------------------ NaN and infinite coordinates

TEST_P(EveryProjector, NaNAndInfiniteCoordinatesReturnsFalse)
{
    auto space = box(2, -2.0, 2.0);
    const auto set = circle();
    const Vec good = v2(1.0, 0.0);
    const std::pair<Vec, Vec> segments[] = {{good, v2(kNaN, 0.0)}, {good, v2(kInf, 0.0)}, {good, v2(-kInf, kNaN)},
                                            {v2(kNaN, 0.0), good},  {v2(kInf, 1.0), good}};
    for (const auto &seg : segments)
    {
        const Outcome o = projectWith(type(), space, set, seg.first, seg.second, "NaN / inf coordinates");
        EXPECT_FALSE(o.success) << name() << ": " << seg.first.transpose() << " -> "
                                << seg.second.transpose();
        for (const Vec &p : o.points)
            EXPECT_TRUE(p.allFinite()) << name();
    }
}

TEST_P(EveryProjector, NaNAndInfiniteCoordinatesThroughTheStateSpace)
{
    auto constraint = chainConstraint();
    Vec start = Vec::Zero(5);
    start[4] = M_PI / 2.0;
    Vec nan = start, inf = start;
    nan[2] = kNaN;
    inf[1] = kInf;
    Space s = makeSpace(ambient(5, -M_PI, M_PI), constraint);
    s.space->setProjector(type());
    const std::string what = name();
    for (const Vec *bad : {&nan, &inf})
    {
        expectInterpolateReturnsWithProgress(s, start, *bad, 0.5, "toward a non-finite state, " + what);
        EXPECT_FALSE(geodesicReturns(s, start, *bad, "toward a non-finite state, " + what)) << what;
        expectInterpolateReturnsWithProgress(s, *bad, start, 0.5, "from a non-finite state, " + what);
        EXPECT_FALSE(geodesicReturns(s, *bad, start, "from a non-finite state, " + what)) << what;
    }
}

// ------------------------------------------------------------------ an empty constraint set

TEST_P(EveryProjector, EmptyConstraintSetGivesTheStraightPath)
{
    auto space = box(2, -2.0, 2.0);
    const constraints::ConstraintSet empty;
    const Outcome o = projectWith(type(), space, empty, v2(-1.0, 0.5), v2(1.0, -0.5), "empty constraint set");
    EXPECT_TRUE(o.success) << name();
    ASSERT_FALSE(o.points.empty());
    EXPECT_LT((o.points.back() - v2(1.0, -0.5)).norm(), 1e-12) << name();
    // A target out of bounds ends at its clamped value.
    const Outcome out = projectWith(type(), space, empty, v2(0.0, 0.0), v2(3.0, 0.0), "empty set, target out of bounds");
    ASSERT_FALSE(out.points.empty());
    EXPECT_TRUE(space->satisfiesBounds(out.points.back())) << name();
}

// ------------------------------------------------------------------ off the constraint set, out of bounds

TEST_P(EveryProjector, OffTheConstraintOrOutOfBoundsReturns)
{
    auto space = box(2, -1.5, 1.5);
    const auto set = circle();
    const std::string what = name();
    // A start off the circle: failure with no point (documented).
    const Outcome off = projectWith(type(), space, set, v2(0.5, 0.0), v2(0.0, 1.0), "start off the circle");
    EXPECT_FALSE(off.success) << what;
    EXPECT_TRUE(off.points.empty()) << what;
    // A target off the circle: its projection, or a refusal.
    const Outcome target = projectWith(type(), space, set, v2(1.0, 0.0), v2(0.0, 0.5), "target off the circle");
    if (target.success)
        expectSatisfied(space, set, target.points, what);
    // A target out of bounds: the path stays within them.
    const Outcome out = projectWith(type(), space, set, v2(1.0, 0.0), v2(0.0, 5.0), "target out of bounds");
    for (const Vec &p : out.points)
        EXPECT_TRUE(space->satisfiesBounds(p)) << what << ": " << p.transpose();
    // A start out of bounds that satisfies the constraint (bounds [-0.5, 0.5]² hold no point of it).
    auto small = box(2, -0.5, 0.5);
    projectWith(type(), small, set, v2(1.0, 0.0), v2(0.0, 1.0), "everything out of bounds");
}

TEST_P(EveryProjector, OffTheConstraintOrOutOfBoundsThroughTheStateSpace)
{
    auto constraint = chainConstraint();
    Vec start = Vec::Zero(5);
    start[4] = M_PI / 2.0;
    Vec off = start;
    off[4] = 0.0;  // the tip on y = 0: off the line y = 1
    Vec outside = start;
    outside[0] = 4.0;  // beyond the bounds ±π
    Space s = makeSpace(ambient(5, -M_PI, M_PI), constraint);
    s.space->setProjector(type());
    const std::string what = name();
    expectInterpolateReturnsWithProgress(s, off, start, 0.5, "from a state off the constraint, " + what);
    EXPECT_FALSE(geodesicReturns(s, off, start, "from a state off the constraint, " + what)) << what;
    expectInterpolateReturnsWithProgress(s, start, outside, 0.5, "toward a state out of bounds, " + what);
    EXPECT_FALSE(geodesicReturns(s, start, outside, "toward a state out of bounds, " + what)) << what;
    expectInterpolateReturnsWithProgress(s, start, off, 0.7, "toward a state off the constraint, " + what);
}
