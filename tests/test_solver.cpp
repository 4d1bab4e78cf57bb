/* Tests of constraints/NewtonRaphsonSolver.h:
 *  (a) convergence from 100 random starts on a circle, a sphere and the UR5 "gripper on a
 *      horizontal line with fixed orientation"; every success is checked independently
 *      (error recomputed by hand, bounds) and the success rates are printed;
 *  (b) failure statuses: infeasible (x² + 1 = 0), singular (zero Jacobian), invalid input,
 *      out of bounds;
 *  (c) every step policy solves the circle;
 *  (d) the hierarchy: two compatible levels, a level 1 that conflicts with level 0 (level 0
 *      stays satisfied, level 1 is solved in the least-squares sense in its null space), and a
 *      level 1 that is never evaluated while level 0 is not satisfied;
 *  (e) σ_r and rank against independent computations; the Lipschitz constant. */
#include "DemoScenes.h"

#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/constraints/NewtonRaphsonSolver.h>

#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

using namespace ompl_manip;
using namespace ompl_manip::constraints;
using model::ConfigurationSpace;

namespace
{
    using Vec = Eigen::VectorXd;
    using Mat = Eigen::MatrixXd;
    constexpr int kStarts = 100;

    std::shared_ptr<ConfigurationSpace> box(int n, double lo, double hi)
    {
        auto s = std::make_shared<ConfigurationSpace>();
        s->addRealVector("x", Vec::Constant(n, lo), Vec::Constant(n, hi));
        return s;
    }

    /* ‖x‖² − r² = 0 on Rⁿ, Jacobian 2xᵀ (a Lipschitz constant 2). */
    std::shared_ptr<VectorFunction> sphere(int n, double r = 1.0, double lipschitz = 2.0)
    {
        return std::make_shared<VectorFunction>(
            "sphere" + std::to_string(n), n, 1,
            [r](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x.squaredNorm() - r * r; },
            [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) { J = 2.0 * x.transpose(); }, lipschitz);
    }

    /* A linear function a·x − b on Rⁿ (one row). */
    std::shared_ptr<VectorFunction> linear(const Vec &a, double b, const std::string &name)
    {
        return std::make_shared<VectorFunction>(
            name, static_cast<int>(a.size()), 1,
            [a, b](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = a.dot(x) - b; },
            [a](const Eigen::Ref<const Vec> &, Eigen::Ref<Mat> J) { J = a.transpose(); }, 0.0);
    }

    ConstraintSet single(const DifferentiableFunctionConstPtr &f)
    {
        ConstraintSet set;
        set.add(std::make_shared<Constraint>(f));
        return set;
    }

    struct Rate
    {
        int success{0}, total{0};
        unsigned long iterations{0};  // summed over successes
        double value() const
        {
            return total ? static_cast<double>(success) / total : 0.0;
        }
    };

    void report(const std::string &what, const Rate &r)
    {
        std::printf("[ solver ] %s: %d / %d successes (%.0f%%), %.1f iterations on average\n", what.c_str(),
                    r.success, r.total, 100 * r.value(), r.success ? static_cast<double>(r.iterations) / r.success : 0.0);
        ::testing::Test::RecordProperty(what + " success rate", std::to_string(r.value()));
    }

    /* 100 random starts on the n-sphere of radius 1; returns the rate, checks every success. */
    Rate solveSphereFromRandomStarts(int n, SolverSettings settings, unsigned long seed)
    {
        auto space = box(n, -3.0, 3.0);
        NewtonRaphsonSolver solver(space, single(sphere(n)), settings);
        ompl::RNG rng(seed);
        Rate rate;
        Vec q(n);
        for (int i = 0; i < kStarts; ++i)
        {
            space->sampleUniform(rng, q);
            const SolverStatus status = solver.solve(q);
            ++rate.total;
            EXPECT_TRUE(q.allFinite());
            EXPECT_TRUE(space->satisfiesBounds(q));
            if (status == SolverStatus::Success)
            {
                ++rate.success;
                rate.iterations += solver.iterations();
                EXPECT_LE(std::abs(q.squaredNorm() - 1.0), settings.tolerance) << q.transpose();
                EXPECT_LE(solver.errorNorm(), settings.tolerance);
                EXPECT_LE(solver.iterations(), settings.maxIterations);
            }
        }
        return rate;
    }
}  // namespace

// ==================================================================== (a) convergence

TEST(NewtonRaphson, CircleFromRandomStarts)
{
    const Rate r = solveSphereFromRandomStarts(2, SolverSettings(), 1);
    report("circle x^2 + y^2 = 1", r);
    EXPECT_GE(r.value(), 0.98);
}

TEST(NewtonRaphson, SphereFromRandomStarts)
{
    const Rate r = solveSphereFromRandomStarts(3, SolverSettings(), 2);
    report("unit sphere in R^3", r);
    EXPECT_GE(r.value(), 0.98);
}

TEST(NewtonRaphson, Ur5GripperOnAHorizontalLine)
{
    // Gripper pose in the world with x free: y, z and the orientation of the reference (start) pose.
    const demos::Ur5TableScene scene = demos::makeUr5TableScene();
    const auto &device = scene.device;
    auto pose = std::make_shared<RelativeTransformation>("gripper pose", device, -1, scene.gripperFrame);
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(pose, std::vector<bool>{false, true, true, true, true, true}));
    set.rightHandSideFromConfiguration(scene.start);
    const std::shared_ptr<const ConfigurationSpace> space(device, &device->configurationSpace());
    NewtonRaphsonSolver solver(space, set);
    const double eps = solver.settings().tolerance;

    model::DeviceData data(*device);
    device->forwardKinematics(scene.start, data);
    const model::Transform ref = data.framePoses[scene.gripperFrame];

    const auto independentError = [&](const Vec &q) {
        device->forwardKinematics(q, data);
        const model::Transform &G = data.framePoses[scene.gripperFrame];
        const Eigen::AngleAxisd aa(G.R * ref.R.transpose());
        Eigen::Matrix<double, 5, 1> e;
        e << G.p.y() - ref.p.y(), G.p.z() - ref.p.z(), aa.angle() * aa.axis();
        return e.norm();
    };
    EXPECT_LE(independentError(scene.start), 1e-12);
    Vec e(5);
    solver.error(scene.start, e);
    EXPECT_LE(e.norm(), 1e-12);

    ompl::RNG rng(3);
    Vec q(device->nq());
    Rate uniform, near;
    double xMin = 1e9, xMax = -1e9;
    for (int i = 0; i < 2 * kStarts; ++i)
    {
        const bool isNear = i >= kStarts;
        if (isNear)  // starts within ±0.5 rad per joint of the reference
            space->sampleUniformNear(rng, scene.start, 0.5, q);
        else
            space->sampleUniform(rng, q);
        const SolverStatus status = solver.solve(q);
        Rate &rate = isNear ? near : uniform;
        ++rate.total;
        EXPECT_TRUE(q.allFinite());
        EXPECT_TRUE(space->satisfiesBounds(q)) << space->boundsViolation(q);
        if (status == SolverStatus::Success)
        {
            ++rate.success;
            rate.iterations += solver.iterations();
            EXPECT_LE(independentError(q), eps) << solverStatusName(status) << " q = " << q.transpose();
            EXPECT_TRUE(solver.isSatisfied(q));
            device->forwardKinematics(q, data);
            xMin = std::min(xMin, data.framePoses[scene.gripperFrame].p.x());
            xMax = std::max(xMax, data.framePoses[scene.gripperFrame].p.x());
        }
    }
    report("UR5 gripper on a line, uniform starts", uniform);
    report("UR5 gripper on a line, starts within 0.5 rad of the reference", near);
    std::printf("[ solver ] UR5 solutions: gripper x in [%.3f, %.3f] (y = %.3f, z = %.3f fixed)\n", xMin, xMax,
                ref.p.y(), ref.p.z());
    EXPECT_GE(uniform.value(), 0.8);
    EXPECT_GE(near.value(), 0.95);
    EXPECT_GT(xMax - xMin, 0.05) << "x is free: solutions should spread along the line";
}

TEST(NewtonRaphson, InequalityRows)
{
    // The circle and x ≥ 0.8 (an inequality row, active only when violated): every solution is
    // on the arc x ≥ 0.8 within ε; starts already on that arc do not move.
    auto space = box(2, -3, 3);
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(sphere(2)));
    set.add(std::make_shared<Constraint>(linear(Vec::Unit(2, 0), 0.8, "x >= 0.8"), std::vector<bool>{},
                                         ComparisonType::GreaterOrEqual));
    NewtonRaphsonSolver solver(space, set);
    const double eps = solver.settings().tolerance;
    ompl::RNG rng(10);
    Rate rate;
    Vec q(2);
    for (int i = 0; i < kStarts; ++i)
    {
        space->sampleUniform(rng, q);
        ++rate.total;
        if (solver.solve(q) != SolverStatus::Success)
            continue;
        ++rate.success;
        rate.iterations += solver.iterations();
        EXPECT_LE(std::abs(q.squaredNorm() - 1.0), eps);
        EXPECT_GE(q[0], 0.8 - eps);
    }
    report("circle with x >= 0.8", rate);
    EXPECT_GE(rate.value(), 0.9);
    q << 0.9, std::sqrt(1 - 0.81);
    const Vec before = q;
    EXPECT_EQ(solver.solve(q), SolverStatus::Success);
    EXPECT_EQ(solver.iterations(), 0u);
    EXPECT_EQ((q - before).norm(), 0.0);
}

TEST(NewtonRaphson, EmptySetIsSatisfiedEverywhere)
{
    NewtonRaphsonSolver solver(box(2, -1, 1), ConstraintSet());
    Vec q(2);
    q << 5.0, 0.5;
    EXPECT_EQ(solver.solve(q), SolverStatus::Success);
    EXPECT_EQ(q[0], 1.0);  // brought into the bounds
    EXPECT_TRUE(solver.isSatisfied(q));
}

// ==================================================================== (b) failure statuses

TEST(NewtonRaphson, InfeasibleEndsInMaxIterationsOrDiverged)
{
    // x² + 1 = 0 has no real solution.
    auto f = std::make_shared<VectorFunction>(
        "x^2 + 1", 1, 1, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x[0] * x[0] + 1.0; },
        [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) { J(0, 0) = 2.0 * x[0]; });
    auto space = box(1, -1e3, 1e3);
    ompl::RNG rng(4);
    for (StepPolicy policy : {StepPolicy::LineSearch, StepPolicy::Constant, StepPolicy::Sequence})
    {
        SolverSettings settings;
        settings.stepPolicy = policy;
        NewtonRaphsonSolver solver(space, single(f), settings);
        for (int i = 0; i < 20; ++i)
        {
            Vec q = Vec::Constant(1, rng.uniformReal(-10, 10));
            const SolverStatus status = solver.solve(q);
            EXPECT_TRUE(status == SolverStatus::MaxIterations || status == SolverStatus::Diverged)
                << solverStatusName(status) << " policy " << static_cast<int>(policy);
            EXPECT_TRUE(q.allFinite());
            EXPECT_GE(solver.errorNorm(), 1.0);
        }
    }
}

TEST(NewtonRaphson, ZeroJacobianIsSingular)
{
    NewtonRaphsonSolver solver(box(2, -3, 3), single(sphere(2)));
    Vec q = Vec::Zero(2);
    EXPECT_EQ(solver.solve(q), SolverStatus::Singular);
    EXPECT_TRUE(q.allFinite());
    EXPECT_EQ(q.norm(), 0.0);
    EXPECT_NEAR(solver.errorNorm(), 1.0, 1e-15);
}

TEST(NewtonRaphson, InvalidInput)
{
    NewtonRaphsonSolver solver(box(2, -3, 3), single(sphere(2)));
    Vec q(2);
    q << std::numeric_limits<double>::quiet_NaN(), 0.5;
    EXPECT_EQ(solver.solve(q), SolverStatus::InvalidInput);
    q << std::numeric_limits<double>::infinity(), 0.5;
    EXPECT_EQ(solver.solve(q), SolverStatus::InvalidInput);
    Vec wrong = Vec::Constant(3, 0.5);
    EXPECT_EQ(solver.solve(wrong), SolverStatus::InvalidInput);
    // A configuration with a NaN or infinite coordinate satisfies no constraint (its error is NaN:
    // every projector's "q0 must satisfy the constraints" check relies on this).
    q << std::numeric_limits<double>::quiet_NaN(), 0.5;
    EXPECT_FALSE(solver.isSatisfied(q));
    q << std::numeric_limits<double>::infinity(), 0.5;
    EXPECT_FALSE(solver.isSatisfied(q));
    EXPECT_STRNE(solverStatusName(SolverStatus::InvalidInput), solverStatusName(SolverStatus::Singular));
    // Bad construction.
    EXPECT_THROW(NewtonRaphsonSolver(box(3, -1, 1), single(sphere(2))), std::invalid_argument);
    EXPECT_THROW(NewtonRaphsonSolver(nullptr, single(sphere(2))), std::invalid_argument);
    SolverSettings bad;
    bad.tolerance = 0.0;
    EXPECT_THROW(NewtonRaphsonSolver(box(2, -1, 1), single(sphere(2)), bad), std::invalid_argument);
}

TEST(NewtonRaphson, BoundsAreRespected)
{
    // x = 2 with x ∈ [0, 1]: unreachable within bounds.
    auto f = linear(Vec::Ones(1), 2.0, "x = 2");
    auto space = box(1, 0.0, 1.0);
    for (StepPolicy policy : {StepPolicy::LineSearch, StepPolicy::Constant, StepPolicy::Sequence})
    {
        SolverSettings settings;
        settings.stepPolicy = policy;
        NewtonRaphsonSolver solver(space, single(f), settings);
        for (double start : {0.0, 0.5, 1.0})
        {
            Vec q = Vec::Constant(1, start);
            EXPECT_EQ(solver.solve(q), SolverStatus::OutOfBounds) << start << " policy " << static_cast<int>(policy);
            EXPECT_GE(q[0], 0.0);
            EXPECT_LE(q[0], 1.0);
            EXPECT_NEAR(q[0], 1.0, 1e-12);  // as close as the bounds allow
        }
        // A start out of bounds is brought in first.
        Vec q = Vec::Constant(1, -5.0);
        EXPECT_EQ(solver.solve(q), SolverStatus::OutOfBounds);
        EXPECT_NEAR(q[0], 1.0, 1e-12);
    }
    // Without bounds the same problem is solved.
    SolverSettings free;
    free.respectBounds = false;
    NewtonRaphsonSolver solver(space, single(f), free);
    Vec q = Vec::Constant(1, 0.5);
    EXPECT_EQ(solver.solve(q), SolverStatus::Success);
    EXPECT_NEAR(q[0], 2.0, 1e-12);
    // A reachable target inside the bounds is solved with bounds on.
    NewtonRaphsonSolver inside(space, single(linear(Vec::Ones(1), 0.25, "x = 0.25")));
    q[0] = 0.9;
    EXPECT_EQ(inside.solve(q), SolverStatus::Success);
    EXPECT_NEAR(q[0], 0.25, 1e-12);
}

TEST(NewtonRaphson, CoordinatesOnABoundAreFrozen)
{
    // x − y = −1 with x ∈ [0, 1], y ∈ [−10, 10]. From (0, 0) the least-norm step (−½, ½) leaves
    // x's lower bound; clamping it coordinate-wise would halve the error per iteration (about 30
    // iterations to 1e-9). With x frozen on its bound the step is (0, 1): solved exactly, at
    // (0, 1), in one step, for every step policy. From (0.5, 0) the first step stops on the bound
    // (maxStepWithinBounds) at (0, 0.5), the second is (0, 0.5).
    auto f = linear(Eigen::Vector2d(1.0, -1.0), -1.0, "x - y = -1");
    auto space = std::make_shared<ConfigurationSpace>();
    space->addRealVector("xy", Eigen::Vector2d(0.0, -10.0), Eigen::Vector2d(1.0, 10.0));
    for (StepPolicy policy : {StepPolicy::LineSearch, StepPolicy::Constant})
    {
        SolverSettings settings;
        settings.stepPolicy = policy;
        NewtonRaphsonSolver solver(space, single(f), settings);
        Vec q = Eigen::Vector2d(0.0, 0.0);
        EXPECT_EQ(solver.solve(q), SolverStatus::Success) << static_cast<int>(policy);
        EXPECT_NEAR(q[0], 0.0, 1e-12);
        EXPECT_NEAR(q[1], 1.0, 1e-12);
        EXPECT_EQ(solver.iterations(), 1u);
        q = Eigen::Vector2d(0.5, 0.0);
        EXPECT_EQ(solver.solve(q), SolverStatus::Success) << static_cast<int>(policy);
        EXPECT_NEAR(q[0], 0.0, 1e-12);
        EXPECT_NEAR(q[1], 1.0, 1e-12);
        EXPECT_EQ(solver.iterations(), 2u);
    }
    // A step into the bounds is not frozen: x + y = 1 from (0, 0) is the least-norm (½, ½).
    NewtonRaphsonSolver inward(space, single(linear(Eigen::Vector2d(1.0, 1.0), 1.0, "x + y = 1")));
    Vec q = Eigen::Vector2d(0.0, 0.0);
    EXPECT_EQ(inward.solve(q), SolverStatus::Success);
    EXPECT_NEAR(q[0], 0.5, 1e-12);
    EXPECT_NEAR(q[1], 0.5, 1e-12);
    // Every coordinate frozen and the level unsatisfied: out of bounds, not singular. x = 2 and
    // y = 20 from the corner (1, 10).
    ConstraintSet both;
    both.add(std::make_shared<Constraint>(linear(Eigen::Vector2d(1.0, 0.0), 2.0, "x = 2")));
    both.add(std::make_shared<Constraint>(linear(Eigen::Vector2d(0.0, 1.0), 20.0, "y = 20")));
    NewtonRaphsonSolver corner(space, both);
    q = Eigen::Vector2d(1.0, 10.0);
    EXPECT_EQ(corner.solve(q), SolverStatus::OutOfBounds);
    EXPECT_EQ(q, Vec(Eigen::Vector2d(1.0, 10.0)));
    // In a hierarchy, a frozen coordinate is frozen in every level: level 0 x + y = 1, level 1
    // x = −1 (below x's bound). From (0, 1) level 0 holds; level 1 pushes x out of its bound in
    // level 0's null space (−½, ½): frozen, the null space of level 0 with x fixed is {0}: level
    // 1 cannot be reduced, and the solver stops with level 0 still satisfied.
    ConstraintSet levels;
    levels.add(std::make_shared<Constraint>(linear(Eigen::Vector2d(1.0, 1.0), 1.0, "x + y = 1")), 0);
    levels.add(std::make_shared<Constraint>(linear(Eigen::Vector2d(1.0, 0.0), -1.0, "x = -1")), 1);
    NewtonRaphsonSolver stack(space, levels);
    q = Eigen::Vector2d(0.0, 1.0);
    EXPECT_EQ(stack.solve(q), SolverStatus::OutOfBounds);
    EXPECT_NEAR(q[0] + q[1], 1.0, 1e-12);
    EXPECT_GE(q[0], 0.0);
}

// ==================================================================== (c) step policies

TEST(NewtonRaphson, EveryStepPolicySolvesTheCircle)
{
    const std::pair<StepPolicy, const char *> policies[] = {
        {StepPolicy::Constant, "Constant"}, {StepPolicy::LineSearch, "LineSearch"}, {StepPolicy::Sequence, "Sequence"}};
    for (const auto &p : policies)
    {
        SolverSettings settings;
        settings.stepPolicy = p.first;
        const Rate r = solveSphereFromRandomStarts(2, settings, 5);
        report(std::string("circle, step policy ") + p.second, r);
        EXPECT_GE(r.value(), 0.95) << p.second;
    }
    // A constant step below 1 converges too (linearly), given iterations.
    SolverSettings half;
    half.stepPolicy = StepPolicy::Constant;
    half.alpha = 0.5;
    half.maxIterations = 100;
    EXPECT_GE(solveSphereFromRandomStarts(2, half, 6).value(), 0.95);
    // maxStep limits every step: from (3, 0) with steps of 0.1 the circle needs ≥ 20 iterations.
    SolverSettings shortSteps;
    shortSteps.maxStep = 0.1;
    shortSteps.maxIterations = 100;
    NewtonRaphsonSolver solver(box(2, -3, 3), single(sphere(2)), shortSteps);
    Vec q(2);
    q << 3.0, 0.0;
    EXPECT_EQ(solver.solve(q), SolverStatus::Success);
    EXPECT_GE(solver.iterations(), 20u);
    EXPECT_NEAR(q[0], 1.0, 1e-4);
}

// ==================================================================== (d) hierarchy

TEST(NewtonRaphson, TwoCompatibleLevels)
{
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(linear(Vec::Unit(2, 0), 0.3, "x = 0.3")), 0);
    set.add(std::make_shared<Constraint>(linear(Vec::Unit(2, 1), 0.5, "y = 0.5")), 1);
    auto space = box(2, -3, 3);
    NewtonRaphsonSolver solver(space, set);
    ompl::RNG rng(7);
    Vec q(2);
    for (int i = 0; i < 20; ++i)
    {
        space->sampleUniform(rng, q);
        ASSERT_EQ(solver.solve(q), SolverStatus::Success);
        EXPECT_NEAR(q[0], 0.3, 1e-4);
        EXPECT_NEAR(q[1], 0.5, 1e-4);
    }
    // Nonlinear: on the circle (level 0), y = 0.5 (level 1).
    ConstraintSet circle;
    circle.add(std::make_shared<Constraint>(sphere(2)), 0);
    circle.add(std::make_shared<Constraint>(linear(Vec::Unit(2, 1), 0.5, "y = 0.5")), 1);
    NewtonRaphsonSolver solver2(space, circle);
    int ok = 0;
    for (int i = 0; i < 20; ++i)
    {
        space->sampleUniform(rng, q);
        if (solver2.solve(q) != SolverStatus::Success)
            continue;
        ++ok;
        EXPECT_LE(std::abs(q.squaredNorm() - 1.0), 1e-4);
        EXPECT_LE(std::abs(q[1] - 0.5), 1e-4);
    }
    EXPECT_GE(ok, 18);
}

TEST(NewtonRaphson, ConflictingLevelKeepsLevelZero)
{
    // Level 0: x = 0.3. Level 1: x + y = 0 and x = 1, which cannot both hold (nor x = 1 at all
    // with level 0): level 0 must stay satisfied, and in its null space (y) the best level-1
    // least-squares fit is y = −0.3.
    auto level1 = std::make_shared<VectorFunction>(
        "x + y = 0, x = 1", 2, 2,
        [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v << x[0] + x[1], x[0] - 1.0; },
        [](const Eigen::Ref<const Vec> &, Eigen::Ref<Mat> J) { J << 1, 1, 1, 0; }, 0.0);
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(linear(Vec::Unit(2, 0), 0.3, "x = 0.3")), 0);
    set.add(std::make_shared<Constraint>(level1), 1);
    auto space = box(2, -3, 3);
    ompl::RNG rng(8);
    Vec q(2);
    for (StepPolicy policy : {StepPolicy::LineSearch, StepPolicy::Constant, StepPolicy::Sequence})
    {
        SolverSettings settings;
        settings.stepPolicy = policy;
        NewtonRaphsonSolver solver(space, set, settings);
        for (int i = 0; i < 10; ++i)
        {
            space->sampleUniform(rng, q);
            const SolverStatus status = solver.solve(q);
            EXPECT_NE(status, SolverStatus::Success);
            EXPECT_NEAR(q[0], 0.3, 1e-4) << solverStatusName(status);
            EXPECT_NEAR(q[1], -0.3, 1e-4) << solverStatusName(status);
            EXPECT_GT(solver.errorNorm(), 0.5);  // level 1 stays violated by |x − 1| = 0.7
        }
    }
    // A level 1 entirely in conflict (x = 1 only): no direction in level 0's null space.
    ConstraintSet fully;
    fully.add(std::make_shared<Constraint>(linear(Vec::Unit(2, 0), 0.3, "x = 0.3")), 0);
    fully.add(std::make_shared<Constraint>(linear(Vec::Unit(2, 0), 1.0, "x = 1")), 1);
    NewtonRaphsonSolver solver(space, fully);
    q << 2.0, 1.0;
    EXPECT_EQ(solver.solve(q), SolverStatus::Singular);
    EXPECT_NEAR(q[0], 0.3, 1e-4);
    EXPECT_NEAR(q[1], 1.0, 1e-12);  // nothing moves y
}

TEST(NewtonRaphson, LowerLevelNotEvaluatedWhileUpperFails)
{
    auto valueCalls = std::make_shared<int>(0), jacobianCalls = std::make_shared<int>(0);
    auto counted = std::make_shared<VectorFunction>(
        "counted y = 0.5", 2, 1,
        [valueCalls](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) {
            ++*valueCalls;
            v[0] = x[1] - 0.5;
        },
        [jacobianCalls](const Eigen::Ref<const Vec> &, Eigen::Ref<Mat> J) {
            ++*jacobianCalls;
            J << 0, 1;
        },
        0.0);
    auto infeasible = std::make_shared<VectorFunction>(
        "x^2 + 1 = 0", 2, 1, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x[0] * x[0] + 1.0; },
        [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) { J << 2.0 * x[0], 0.0; });
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(infeasible), 0);
    set.add(std::make_shared<Constraint>(counted), 1);
    NewtonRaphsonSolver solver(box(2, -1e3, 1e3), set);
    Vec q(2);
    q << 1.3, 0.2;
    const SolverStatus status = solver.solve(q);
    EXPECT_TRUE(status == SolverStatus::MaxIterations || status == SolverStatus::Diverged) << solverStatusName(status);
    EXPECT_EQ(*valueCalls, 0);
    EXPECT_EQ(*jacobianCalls, 0);
    EXPECT_FALSE(solver.isSatisfied(q));
    EXPECT_EQ(*valueCalls, 0);

    // Positive control: a satisfiable level 0 lets level 1 be evaluated (and solved).
    ConstraintSet ok;
    ok.add(std::make_shared<Constraint>(linear(Vec::Unit(2, 0), 0.3, "x = 0.3")), 0);
    ok.add(std::make_shared<Constraint>(counted), 1);
    NewtonRaphsonSolver solver2(box(2, -3, 3), ok);
    q << 1.3, 0.2;
    EXPECT_EQ(solver2.solve(q), SolverStatus::Success);
    EXPECT_GT(*valueCalls, 0);
    EXPECT_GT(*jacobianCalls, 0);
    EXPECT_NEAR(q[1], 0.5, 1e-4);
}

TEST(NewtonRaphson, LowerLevelOnlyEvaluatedWhereUpperLevelsHold)
{
    // Level 0: the circle; level 1: y = 0.9, evaluated by a function that records every
    // configuration it sees. Steps in the circle's null space (its tangent) leave the circle to
    // second order, so line-search candidates do break level 0: level 1 must not be evaluated
    // there either (a stability criterion below a contact constraint is only defined in contact).
    const double eps = SolverSettings().tolerance;
    auto seenOffCircle = std::make_shared<int>(0), seen = std::make_shared<int>(0);
    auto counted = std::make_shared<VectorFunction>(
        "y = 0.9 (recording)", 2, 1,
        [seen, seenOffCircle, eps](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) {
            ++*seen;
            if (std::abs(x.squaredNorm() - 1.0) > eps)
                ++*seenOffCircle;
            v[0] = x[1] - 0.9;
        },
        [](const Eigen::Ref<const Vec> &, Eigen::Ref<Mat> J) { J << 0, 1; }, 0.0);
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(sphere(2)), 0);
    set.add(std::make_shared<Constraint>(counted), 1);
    auto space = box(2, -3, 3);
    ompl::RNG rng(9);
    for (StepPolicy policy : {StepPolicy::LineSearch, StepPolicy::Constant, StepPolicy::Sequence})
    {
        SolverSettings settings;
        settings.stepPolicy = policy;
        NewtonRaphsonSolver solver(space, set, settings);
        int ok = 0;
        unsigned long iterations = 0;
        Vec q(2);
        for (int i = 0; i < 20; ++i)
        {
            q << 1.0, 0.0;  // on the circle, far from y = 0.9
            if (i > 0)
                space->sampleUniform(rng, q);
            if (solver.solve(q) == SolverStatus::Success)
            {
                ++ok;
                iterations += solver.iterations();
                EXPECT_LE(std::abs(q.squaredNorm() - 1.0), eps);
                EXPECT_LE(std::abs(q[1] - 0.9), eps);
            }
        }
        std::printf("[ solver ] circle | y = 0.9, policy %d: %d / 20 successes, %.1f iterations on average\n",
                    static_cast<int>(policy), ok, ok ? static_cast<double>(iterations) / ok : 0.0);
        EXPECT_GE(ok, 18) << static_cast<int>(policy);
    }
    EXPECT_GT(*seen, 0);
    EXPECT_EQ(*seenOffCircle, 0) << "level 1 evaluated " << *seenOffCircle << " times (of " << *seen
                                 << ") where level 0 was not satisfied";
}

// ==================================================================== (e) σ_r, rank, Lipschitz

TEST(NewtonRaphson, SigmaAndRank)
{
    NewtonRaphsonSolver circle(box(2, -3, 3), single(sphere(2)));
    EXPECT_NEAR(circle.sigma((Vec(2) << 1.0, 0.0).finished()), 2.0, 1e-12);  // J = (2x, 2y)
    EXPECT_EQ(circle.rank(), 1);
    EXPECT_NEAR(circle.sigma((Vec(2) << 0.6, -0.8).finished()), 2.0, 1e-12);
    EXPECT_NEAR(circle.sigma((Vec(2) << 0.3, 0.4).finished()), 1.0, 1e-12);
    EXPECT_EQ(circle.sigma(Vec::Zero(2)), 0.0);
    EXPECT_EQ(circle.rank(), 0);

    // A hand-built 2×3 Jacobian A: σ_min² is the smaller eigenvalue of A Aᵀ (closed form).
    Mat A(2, 3);
    A << 1, 2, 3, 4, 5, 6;
    auto fA = std::make_shared<VectorFunction>(
        "A x", 3, 2, [A](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v = A * x; },
        [A](const Eigen::Ref<const Vec> &, Eigen::Ref<Mat> J) { J = A; }, 0.0);
    NewtonRaphsonSolver sA(box(3, -3, 3), single(fA));
    const Mat G = A * A.transpose();  // [[14, 32], [32, 77]]
    const double tr = G.trace(), det = G.determinant();
    const double lambdaMin = (tr - std::sqrt(tr * tr - 4 * det)) / 2;
    EXPECT_NEAR(sA.sigma(Vec::Zero(3)), std::sqrt(lambdaMin), 1e-12);
    EXPECT_NEAR(sA.sigma(Vec::Zero(3)), std::sqrt((91 - std::sqrt(8065.0)) / 2), 1e-12);
    EXPECT_EQ(sA.rank(), 2);

    // Rank 1: the second row is twice the first; σ_r is then the only non-zero singular value ‖A‖_F.
    Mat B(2, 3);
    B << 1, 2, 3, 2, 4, 6;
    auto fB = std::make_shared<VectorFunction>(
        "B x", 3, 2, [B](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v = B * x; },
        [B](const Eigen::Ref<const Vec> &, Eigen::Ref<Mat> J) { J = B; }, 0.0);
    NewtonRaphsonSolver sB(box(3, -3, 3), single(fB));
    EXPECT_NEAR(sB.sigma(Vec::Zero(3)), std::sqrt(70.0), 1e-12);
    EXPECT_EQ(sB.rank(), 1);

    // Levels are stacked: x = 0.3 over y = 0.5 on R² → J = I, σ = 1, rank 2.
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(linear(2.0 * Vec::Unit(2, 0), 0.3, "2x = 0.3")), 0);
    set.add(std::make_shared<Constraint>(linear(Vec::Unit(2, 1), 0.5, "y = 0.5")), 1);
    NewtonRaphsonSolver two(box(2, -3, 3), set);
    EXPECT_NEAR(two.sigma(Vec::Zero(2)), 1.0, 1e-12);
    EXPECT_EQ(two.rank(), 2);
}

TEST(NewtonRaphson, LipschitzConstant)
{
    // Known: the function's own constant.
    NewtonRaphsonSolver known(box(2, -3, 3), single(sphere(2, 1.0, 2.0)));
    EXPECT_EQ(known.lipschitzConstant(), 2.0);
    // Unknown: estimated by sampling, 1.5 × the largest ‖ΔJ‖/‖Δq‖ = 1.5 × 2 for J = 2xᵀ.
    NewtonRaphsonSolver unknown(box(2, -3, 3), single(sphere(2, 1.0, -1.0)));
    EXPECT_NEAR(unknown.lipschitzConstant(), 3.0, 1e-6);
    // Two constraints: √(Σ Kᵢ²).
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(sphere(2, 1.0, 3.0)));
    set.add(std::make_shared<Constraint>(sphere(2, 2.0, 4.0)), 1);
    NewtonRaphsonSolver both(box(2, -3, 3), set);
    EXPECT_NEAR(both.lipschitzConstant(), 5.0, 1e-12);
}
