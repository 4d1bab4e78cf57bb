/* Tests of constraints/OmplConstraint.h:
 *  (a) OmplConstraint on a sphere ConstraintSet in R³: function/jacobian are our error and its
 *      Jacobian; project() gives points that OMPL's own Constraint::isSatisfied accepts, and
 *      follows setTolerance / setMaxIterations; concurrent project() calls;
 *  (b) inside OMPL: a ProjectedStateSpace with ConstrainedSpaceInformation samples states on the
 *      sphere (the space's sampler and ConstrainedValidStateSampler), and geodesics stay on it;
 *  (c) OmplFunction: an ompl::base::Constraint written for OMPL (the tutorial's sphere) solved
 *      by our NewtonRaphsonSolver;
 *  (d) a configuration space with an SO(2) component is refused with a message saying why. */
#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/constraints/OmplConstraint.h>

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using namespace ompl_manip;
using namespace ompl_manip::constraints;
using model::ConfigurationSpace;
using testing::HasSubstr;

namespace
{
    using Vec = Eigen::VectorXd;
    using Mat = Eigen::MatrixXd;
    namespace ob = ompl::base;

    std::shared_ptr<ConfigurationSpace> r3(double lo = -3.0, double hi = 3.0)
    {
        auto s = std::make_shared<ConfigurationSpace>();
        s->addRealVector("x", Vec::Constant(3, lo), Vec::Constant(3, hi));
        return s;
    }

    /* ‖x‖² − 1 on R³. */
    ConstraintSet sphereSet()
    {
        auto f = std::make_shared<VectorFunction>(
            "sphere", 3, 1, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x.squaredNorm() - 1.0; },
            [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) { J = 2.0 * x.transpose(); }, 2.0);
        ConstraintSet set;
        set.add(std::make_shared<Constraint>(f));
        return set;
    }

    Vec randomPoint(ompl::RNG &rng, double lo, double hi)
    {
        Vec x(3);
        for (int i = 0; i < 3; ++i)
            x[i] = rng.uniformReal(lo, hi);
        return x;
    }

    /* A point at distance [r0, r1] from the origin in a random direction. */
    Vec randomPointAtDistance(ompl::RNG &rng, double r0, double r1)
    {
        Vec x(3);
        for (int i = 0; i < 3; ++i)
            x[i] = rng.gaussian01();
        return rng.uniformReal(r0, r1) * x.normalized();
    }

    /* The OMPL tutorial's sphere: F(x) = ‖x‖ − 1, J = xᵀ/‖x‖. */
    class OmplSphere : public ob::Constraint
    {
    public:
        OmplSphere() : ob::Constraint(3, 1)
        {
        }
        void function(const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> out) const override
        {
            out[0] = x.norm() - 1;
        }
        void jacobian(const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> out) const override
        {
            out = x.transpose().normalized();
        }
    };

    /* The same sphere without an analytic Jacobian (OMPL's numerical default). */
    class OmplSphereNumerical : public ob::Constraint
    {
    public:
        OmplSphereNumerical() : ob::Constraint(3, 1)
        {
        }
        void function(const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> out) const override
        {
            out[0] = x.norm() - 1;
        }
    };
}  // namespace

// ==================================================================== (a) OmplConstraint

TEST(OmplConstraint, FunctionAndJacobianAreOurs)
{
    const ConstraintSet set = sphereSet();
    OmplConstraint c(r3(), set);
    EXPECT_EQ(c.getAmbientDimension(), 3u);
    EXPECT_EQ(c.getCoDimension(), 1u);
    EXPECT_EQ(c.getManifoldDimension(), 2u);
    EXPECT_EQ(c.getTolerance(), SolverSettings().tolerance);
    EXPECT_EQ(c.getMaxIterations(), SolverSettings().maxIterations);
    EXPECT_EQ(c.constraints().describe(), "sphere");

    ompl::RNG rng(1);
    FunctionWorkspace ws;
    for (int i = 0; i < 50; ++i)
    {
        const Vec x = randomPoint(rng, -3, 3);
        Vec ours(1), theirs(1);
        Mat Jours(1, 3), Jtheirs(1, 3);
        Eigen::Ref<Mat> r(Jours);
        set.error(x, ws, ours, &r);
        c.function(x, theirs);
        c.jacobian(x, Jtheirs);
        EXPECT_EQ(theirs[0], ours[0]);
        EXPECT_EQ(theirs[0], x.squaredNorm() - 1.0);
        EXPECT_EQ((Jtheirs - Jours).norm(), 0.0);
        EXPECT_EQ((Jtheirs - 2.0 * x.transpose()).norm(), 0.0);
        EXPECT_EQ(c.isSatisfied(x), std::abs(x.squaredNorm() - 1.0) <= c.getTolerance());
    }
}

TEST(OmplConstraint, ProjectSatisfiesOmplsIsSatisfied)
{
    OmplConstraint c(r3(), sphereSet());
    ompl::RNG rng(2);
    int ok = 0;
    for (int i = 0; i < 100; ++i)
    {
        Vec x = randomPoint(rng, -3, 3);
        const bool projected = c.project(x);
        ok += projected;
        if (projected)
        {
            EXPECT_TRUE(c.ob::Constraint::isSatisfied(x)) << x.transpose();
            EXPECT_LE(std::abs(x.norm() - 1.0), c.getTolerance());
            EXPECT_LE(c.distance(x), c.getTolerance());
        }
    }
    std::printf("[ ompl ] project() from random points of [-3, 3]^3: %d / 100 successes\n", ok);
    EXPECT_GE(ok, 98);
}

TEST(OmplConstraint, ProjectFollowsToleranceAndIterations)
{
    OmplConstraint c(r3(-100, 100), sphereSet());
    ompl::RNG rng(3);
    // Tolerance: every result within it; a tight tolerance yields tighter results.
    for (double tol : {1e-2, 1e-6, 1e-12})
    {
        c.setTolerance(tol);
        double worst = 0.0;
        for (int i = 0; i < 50; ++i)
        {
            Vec x = randomPointAtDistance(rng, 0.5, 3.0);
            ASSERT_TRUE(c.project(x)) << tol;
            const double e = std::abs(x.squaredNorm() - 1.0);
            EXPECT_LE(e, tol);
            EXPECT_TRUE(c.isSatisfied(x));
            worst = std::max(worst, e);
        }
        std::printf("[ ompl ] tolerance %g: worst |f| after project() %.3g\n", tol, worst);
        if (tol == 1e-2)
        {
            EXPECT_GT(worst, 1e-12) << "a loose tolerance should stop before full convergence";
        }
    }
    // Iterations: from far away (‖x‖ ∈ [20, 50]) one Newton step is not enough, 40 are.
    c.setTolerance(1e-4);
    int ok[2] = {0, 0};
    const unsigned int budgets[2] = {1, 40};
    for (int b = 0; b < 2; ++b)
    {
        c.setMaxIterations(budgets[b]);
        ompl::RNG rng2(4);
        for (int i = 0; i < 50; ++i)
        {
            Vec x = randomPointAtDistance(rng2, 20.0, 50.0);
            const bool projected = c.project(x);
            ok[b] += projected;
            EXPECT_EQ(projected, c.isSatisfied(x));
        }
    }
    std::printf("[ ompl ] from ||x|| in [20, 50]: %d / 50 with 1 iteration, %d / 50 with 40\n", ok[0], ok[1]);
    EXPECT_LT(ok[0], ok[1]);
    EXPECT_EQ(ok[0], 0);
    EXPECT_EQ(ok[1], 50);
}

TEST(OmplConstraint, ConcurrentProjections)
{
    OmplConstraint c(r3(), sphereSet());
    std::atomic<int> failures{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 2; ++t)
        threads.emplace_back([&c, &failures, t] {
            ompl::RNG rng(10 + t);
            for (int i = 0; i < 200; ++i)
            {
                Vec x = randomPointAtDistance(rng, 0.2, 3.0);
                if (!c.project(x) || !c.isSatisfied(x))
                    ++failures;
            }
        });
    for (auto &th : threads)
        th.join();
    EXPECT_EQ(failures.load(), 0);
}

// ==================================================================== (b) inside OMPL

TEST(OmplConstraint, ProjectedStateSpaceSamplesAreOnTheSphere)
{
    auto ambient = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds bounds(3);
    bounds.setLow(-3);
    bounds.setHigh(3);
    ambient->setBounds(bounds);
    auto constraint = std::make_shared<OmplConstraint>(r3(), sphereSet());
    auto css = std::make_shared<ob::ProjectedStateSpace>(ambient, constraint);
    auto csi = std::make_shared<ob::ConstrainedSpaceInformation>(css);
    csi->setStateValidityChecker([](const ob::State *) { return true; });
    csi->setup();
    EXPECT_EQ(css->getAmbientDimension(), 3u);
    EXPECT_EQ(css->getManifoldDimension(), 2u);

    const auto onSphere = [&](const ob::State *s) {
        const auto &x = *s->as<ob::ConstrainedStateSpace::StateType>();
        return constraint->isSatisfied(x) && std::abs(x.norm() - 1.0) <= 1e-4;
    };

    // The space's own sampler (sample in the ambient space, then project()).
    auto sampler = css->allocStateSampler();
    std::vector<ob::State *> states;
    for (int i = 0; i < 50; ++i)
    {
        states.push_back(css->allocState());
        sampler->sampleUniform(states.back());
        EXPECT_TRUE(onSphere(states.back())) << i;
    }
    // ConstrainedValidStateSampler (installed by ConstrainedSpaceInformation).
    auto valid = csi->allocValidStateSampler();
    ob::State *s = css->allocState();
    int sampled = 0;
    for (int i = 0; i < 20; ++i)
        if (valid->sample(s))
        {
            ++sampled;
            EXPECT_TRUE(onSphere(s));
        }
    EXPECT_GE(sampled, 18);
    css->freeState(s);

    // Geodesics between samples stay on the sphere (each step projected by our solver).
    int geodesics = 0;
    for (std::size_t i = 0; i + 1 < states.size(); i += 2)
    {
        std::vector<ob::State *> path;
        if (css->discreteGeodesic(states[i], states[i + 1], true, &path))
            ++geodesics;
        for (ob::State *p : path)
        {
            EXPECT_TRUE(onSphere(p));
            css->freeState(p);
        }
    }
    EXPECT_GE(geodesics, 15);
    for (ob::State *st : states)
        css->freeState(st);
}

// ==================================================================== (c) OmplFunction

TEST(OmplFunction, OmplConstraintThroughOurSolver)
{
    for (int numerical = 0; numerical < 2; ++numerical)
    {
        std::shared_ptr<const ob::Constraint> sphere;
        if (numerical)
            sphere = std::make_shared<OmplSphereNumerical>();
        else
            sphere = std::make_shared<OmplSphere>();
        auto f = std::make_shared<OmplFunction>(sphere, "ompl sphere");
        EXPECT_EQ(f->inputSize(), 3);
        EXPECT_EQ(f->inputDerivativeSize(), 3);
        EXPECT_EQ(f->outputSize(), 1);
        EXPECT_EQ(f->name(), "ompl sphere");
        EXPECT_LT(f->lipschitzConstant(), 0.0);  // unknown

        ompl::RNG rng(20 + numerical);
        // Values and Jacobians are the OMPL constraint's.
        for (int i = 0; i < 10; ++i)
        {
            const Vec x = randomPoint(rng, -2, 2);
            Vec v(1), expected(1);
            Mat J(1, 3), expectedJ(1, 3);
            sphere->function(x, expected);
            sphere->jacobian(x, expectedJ);
            FunctionWorkspace ws;
            Eigen::Ref<Mat> r(J);
            f->compute(x, ws, v, &r);
            EXPECT_EQ(v[0], expected[0]);
            EXPECT_EQ((J - expectedJ).norm(), 0.0);
            EXPECT_LE((J - x.transpose() / x.norm()).norm(), numerical ? 1e-6 : 1e-15);
        }

        ConstraintSet set;
        set.add(std::make_shared<Constraint>(f));
        NewtonRaphsonSolver solver(r3(), set);
        int ok = 0;
        for (int i = 0; i < 100; ++i)
        {
            Vec x = randomPointAtDistance(rng, 0.1, 3.0);
            if (solver.solve(x) == SolverStatus::Success)
            {
                ++ok;
                EXPECT_LE(std::abs(x.norm() - 1.0), solver.settings().tolerance);
                EXPECT_TRUE(sphere->isSatisfied(x));
            }
        }
        std::printf("[ ompl ] OmplFunction (%s Jacobian) through NewtonRaphsonSolver: %d / 100\n",
                    numerical ? "numerical" : "analytic", ok);
        EXPECT_EQ(ok, 100);
        // Our solver's sampled Lipschitz estimate for it is finite and positive.
        const double K = solver.lipschitzConstant();
        EXPECT_TRUE(std::isfinite(K));
        EXPECT_GT(K, 0.0);
    }
}

TEST(OmplFunction, RoundTripThroughOmplConstraint)
{
    // OMPL sphere → OmplFunction → ConstraintSet → OmplConstraint: the same function again.
    auto sphere = std::make_shared<OmplSphere>();
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(std::make_shared<OmplFunction>(sphere)));
    OmplConstraint c(r3(), set);
    ompl::RNG rng(30);
    for (int i = 0; i < 10; ++i)
    {
        Vec x = randomPoint(rng, -2, 2);
        Vec a(1), b(1);
        sphere->function(x, a);
        c.function(x, b);
        EXPECT_EQ(a[0], b[0]);
        ASSERT_TRUE(c.project(x));
        EXPECT_TRUE(sphere->isSatisfied(x));
    }
}

// ==================================================================== (d) bad input

TEST(OmplConstraint, RefusesANonVectorSpace)
{
    // The planar arm's first joint is continuous: an SO(2) component (q = cos θ, sin θ).
    model::DeviceBuilder builder;
    builder.addUrdfModel("p", std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/planar3.urdf");
    const auto device = builder.build();
    ASSERT_FALSE(device->configurationSpace().isVectorSpace());
    ConstraintSet set;
    set.add(std::make_shared<Constraint>(
        std::make_shared<RelativePosition>("hand", device, -1, device->frameIndex("p/hand")),
        std::vector<bool>{true, true, false}));
    const std::shared_ptr<const ConfigurationSpace> space(device, &device->configurationSpace());
    EXPECT_THROW(OmplConstraint(space, set), ompl::Exception);
    try
    {
        OmplConstraint c(space, set);
        FAIL() << "no exception";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("vector"));
        EXPECT_THAT(e.what(), HasSubstr("OmplConstraint"));
    }

    // Sizes that do not match are refused too.
    try
    {
        OmplConstraint c(std::make_shared<ConfigurationSpace>(*r3()), [] {
            auto f = std::make_shared<VectorFunction>(
                "plane", 2, 1, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x[0]; },
                [](const Eigen::Ref<const Vec> &, Eigen::Ref<Mat> J) { J << 1, 0; });
            ConstraintSet s;
            s.add(std::make_shared<Constraint>(f));
            return s;
        }());
        FAIL() << "no exception";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("2 coordinates"));
        EXPECT_THAT(e.what(), HasSubstr("3"));
    }
    EXPECT_THROW(OmplConstraint(nullptr, sphereSet()), ompl::Exception);
}
