/* spaces::ContinuousProjectedStateSpace as a drop-in for ompl::base::ProjectedStateSpace: OMPL's
 * own sanity checks, OMPL's constrained workflow (ConstrainedSpaceInformation, setDelta,
 * setLambda, the constraint's tolerance and iteration limit, registerProjection, clear()),
 * RRTConnect and other planners on a sphere with an obstacle band and on a planar chain, and
 * the point of it all: a straight path whose projection jumps between solution branches is
 * refused where ProjectedStateSpace silently takes it. */
#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/constraints/OmplConstraint.h>
#include <ompl_manip/spaces/ContinuousProjectedStateSpace.h>

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

using namespace ompl_manip;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using spaces::ContinuousProjectedStateSpace;

namespace
{
    /** ‖x‖ − 1 in R³, written as an OMPL user writes it. */
    class Sphere : public ob::Constraint
    {
    public:
        Sphere() : ob::Constraint(3, 1)
        {
        }
        void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override
        {
            out[0] = x.norm() - 1.0;
        }
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override
        {
            out = x.transpose().normalized();
        }
    };

    /** y² − r² in R²: two branches y = ±r, and a singular Jacobian on y = 0 between them. */
    class TwoBranches : public ob::Constraint
    {
    public:
        explicit TwoBranches(double r) : ob::Constraint(2, 1), r_(r)
        {
        }
        void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override
        {
            out[0] = x[1] * x[1] - r_ * r_;
        }
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override
        {
            out(0, 0) = 0.0;
            out(0, 1) = 2.0 * x[1];
        }

    private:
        double r_;
    };

    /** Tip height of a planar chain with link lengths l (base at the origin, relative joint angles). */
    class ChainTipHeight : public ob::Constraint
    {
    public:
        ChainTipHeight(std::vector<double> lengths, double height)
          : ob::Constraint(static_cast<unsigned int>(lengths.size()), 1), l_(std::move(lengths)), h_(height)
        {
        }
        void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override
        {
            double phi = 0.0, y = 0.0;
            for (std::size_t k = 0; k < l_.size(); ++k)
                y += l_[k] * std::sin(phi += x[static_cast<Eigen::Index>(k)]);
            out[0] = y - h_;
        }
        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override
        {
            double phi = x.sum(), sum = 0.0;
            for (Eigen::Index k = static_cast<Eigen::Index>(l_.size()) - 1; k >= 0; --k)
            {
                sum += l_[static_cast<std::size_t>(k)] * std::cos(phi);
                out(0, k) = sum;
                phi -= x[k];
            }
        }
        /** Joint positions (n + 1 points). */
        std::vector<Eigen::Vector2d> joints(const Eigen::Ref<const Eigen::VectorXd> &x) const
        {
            std::vector<Eigen::Vector2d> p(1, Eigen::Vector2d::Zero());
            double phi = 0.0;
            for (std::size_t k = 0; k < l_.size(); ++k)
            {
                phi += x[static_cast<Eigen::Index>(k)];
                p.push_back(p.back() + l_[k] * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
            }
            return p;
        }

    private:
        std::vector<double> l_;
        double h_;
    };

    std::shared_ptr<ob::RealVectorStateSpace> box(unsigned int n, double low, double high)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(n);
        space->setBounds(low, high);
        return space;
    }

    const Eigen::Map<Eigen::VectorXd> &vec(const ob::State *state)
    {
        return *state->as<ob::ConstrainedStateSpace::StateType>();
    }

    void setVector(ob::State *state, const Eigen::VectorXd &x)
    {
        state->as<ob::ConstrainedStateSpace::StateType>()->copy(x);
    }

    /** Our own obstacle: a band |z| < 0.1 around the equator, open only where x > 0 and |y| < 0.1. */
    bool equatorBand(const ob::State *state)
    {
        const auto &x = vec(state);
        return std::abs(x[2]) >= 0.1 || (x[0] > 0.0 && std::abs(x[1]) < 0.1);
    }

    /** The sphere problem of OMPL's constrained planning tutorial with our band, on space S. */
    template <typename S>
    struct SphereProblem
    {
        std::shared_ptr<Sphere> constraint = std::make_shared<Sphere>();
        std::shared_ptr<S> space;
        std::shared_ptr<ob::ConstrainedSpaceInformation> si;
        std::unique_ptr<og::SimpleSetup> ss;

        SphereProblem()
        {
            space = std::make_shared<S>(box(3, -2.0, 2.0), constraint);
            si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
            ss = std::make_unique<og::SimpleSetup>(si);
            ss->setStateValidityChecker(equatorBand);
            ob::ScopedState<> start(space), goal(space);
            setVector(start.get(), Eigen::Vector3d(0.0, 0.0, -1.0));
            setVector(goal.get(), Eigen::Vector3d(0.0, 0.0, 1.0));
            ss->setStartAndGoalStates(start, goal);
        }
    };

    /** Every state satisfies the constraint within its tolerance, is valid, and consecutive states are
        at most lambda * delta apart. */
    void expectContinuousConstrainedPath(const ob::ConstrainedStateSpace &space, const ob::SpaceInformation &si,
                                         const og::PathGeometric &path)
    {
        const ob::Constraint &c = *space.getConstraint();
        const double bound = space.getLambda() * space.getDelta();
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            EXPECT_LE(c.distance(path.getState(i)), c.getTolerance()) << "state " << i;
            EXPECT_TRUE(si.isValid(path.getState(i))) << "state " << i;
            if (i > 0)
            {
                EXPECT_LE(space.distance(path.getState(i - 1), path.getState(i)), bound) << "step " << i;
            }
        }
    }

    /** A projection for KPIECE on the sphere: (longitude, height). */
    class LongitudeHeight : public ob::ProjectionEvaluator
    {
    public:
        explicit LongitudeHeight(const ob::StateSpacePtr &space) : ob::ProjectionEvaluator(space)
        {
        }
        unsigned int getDimension() const override
        {
            return 2;
        }
        void defaultCellSizes() override
        {
            cellSizes_ = {0.1, 0.1};
        }
        void project(const ob::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
        {
            const auto &x = vec(state);
            projection << std::atan2(x[1], x[0]), x[2];
        }
    };

    constexpr unsigned int allConstrainedChecks =
        ob::ConstrainedStateSpace::CONSTRAINED_STATESPACE_SAMPLERS |
        ob::ConstrainedStateSpace::CONSTRAINED_STATESPACE_GEODESIC_SATISFY |
        ob::ConstrainedStateSpace::CONSTRAINED_STATESPACE_GEODESIC_CONTINUITY |
        ob::ConstrainedStateSpace::CONSTRAINED_STATESPACE_GEODESIC_INTERPOLATE |
        ob::ConstrainedStateSpace::CONSTRAINED_STATESPACE_JACOBIAN;
}  // namespace

TEST(ContinuousProjectedStateSpace, PassesOmplConstrainedSanityChecksOnTheSphere)
{
    ompl::RNG::setSeed(11);
    SphereProblem<ContinuousProjectedStateSpace> p;
    p.ss->setup();
    EXPECT_NO_THROW(p.space->constrainedSanityChecks(allConstrainedChecks));
    EXPECT_NO_THROW(p.space->sanityChecks());
    EXPECT_GT(p.space->getGeodesicCount(), 0u);
    EXPECT_LE(p.space->getLargestStep(), p.space->getLambda() * p.space->getDelta());
}

TEST(ContinuousProjectedStateSpace, PassesOmplConstrainedSanityChecksOnAChain)
{
    ompl::RNG::setSeed(12);
    auto constraint = std::make_shared<ChainTipHeight>(std::vector<double>(4, 0.5), 0.8);
    auto space = std::make_shared<ContinuousProjectedStateSpace>(box(4, -M_PI, M_PI), constraint);
    auto si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    EXPECT_NO_THROW(space->constrainedSanityChecks(allConstrainedChecks));
    EXPECT_NO_THROW(space->sanityChecks());
}

TEST(ContinuousProjectedStateSpace, SamplersReturnSatisfyingStatesWithTheConstraintsTolerance)
{
    ompl::RNG::setSeed(13);
    SphereProblem<ContinuousProjectedStateSpace> p;
    p.constraint->setTolerance(1e-8);
    p.constraint->setMaxIterations(80);
    p.ss->setup();
    auto sampler = p.space->allocStateSampler();
    ob::ScopedState<> s(p.space), near(p.space);
    setVector(near.get(), Eigen::Vector3d(1.0, 0.0, 0.0));
    for (int i = 0; i < 200; ++i)
    {
        sampler->sampleUniform(s.get());
        ASSERT_LE(p.constraint->distance(s.get()), 1e-8);
        ASSERT_TRUE(p.space->satisfiesBounds(s.get()));
        sampler->sampleUniformNear(s.get(), near.get(), 0.3);
        ASSERT_LE(p.constraint->distance(s.get()), 1e-8);
        sampler->sampleGaussian(s.get(), near.get(), 0.3);
        ASSERT_LE(p.constraint->distance(s.get()), 1e-8);
    }
    // The geodesic honours the tolerance too.
    ob::ScopedState<> a(p.space), b(p.space);
    setVector(a.get(), Eigen::Vector3d(1.0, 0.0, 0.0));
    setVector(b.get(), Eigen::Vector3d(0.0, 1.0, 0.0));
    std::vector<ob::State *> geodesic;
    EXPECT_TRUE(p.space->discreteGeodesic(a.get(), b.get(), true, &geodesic));
    for (ob::State *g : geodesic)
    {
        EXPECT_LE(p.constraint->distance(g), 1e-8);
        p.space->freeState(g);
    }
}

TEST(ContinuousProjectedStateSpace, GeodesicFollowsOmplsConventions)
{
    ompl::RNG::setSeed(14);
    SphereProblem<ContinuousProjectedStateSpace> p;
    p.space->setDelta(0.02);
    p.space->setLambda(3.0);
    p.ss->setup();
    ob::ScopedState<> a(p.space), b(p.space), blocked(p.space), m(p.space);
    setVector(a.get(), Eigen::Vector3d(1.0, 0.0, 0.5).normalized());
    setVector(b.get(), Eigen::Vector3d(0.0, 1.0, 0.5).normalized());
    setVector(blocked.get(), Eigen::Vector3d(0.0, 1.0, -0.5).normalized());  // across the band, off the gap

    std::vector<ob::State *> geodesic;
    ASSERT_TRUE(p.space->discreteGeodesic(a.get(), b.get(), false, &geodesic));
    ASSERT_GE(geodesic.size(), 3u);
    EXPECT_TRUE(p.space->equalStates(geodesic.front(), a.get()));
    EXPECT_TRUE(p.space->equalStates(geodesic.back(), b.get()));
    double length = 0.0;
    for (std::size_t i = 1; i < geodesic.size(); ++i)
    {
        const double step = p.space->distance(geodesic[i - 1], geodesic[i]);
        EXPECT_LE(step, 0.02 + 1e-12) << "states are at most delta apart";
        length += step;
    }
    EXPECT_LE(length, 3.0 * p.space->distance(a.get(), b.get()));
    for (ob::State *g : geodesic)
        p.space->freeState(g);
    geodesic.clear();

    // Validity is checked unless interpolating; the walk stops before the first invalid state.
    EXPECT_FALSE(p.space->discreteGeodesic(a.get(), blocked.get(), false, &geodesic));
    ASSERT_FALSE(geodesic.empty());
    for (ob::State *g : geodesic)
    {
        EXPECT_TRUE(equatorBand(g));
        EXPECT_GT(vec(g)[2], 0.0);
        p.space->freeState(g);
    }
    geodesic.clear();
    EXPECT_TRUE(p.space->discreteGeodesic(a.get(), blocked.get(), true, &geodesic));
    for (ob::State *g : geodesic)
        p.space->freeState(g);
    EXPECT_FALSE(p.si->checkMotion(a.get(), blocked.get()));
    EXPECT_TRUE(p.si->checkMotion(a.get(), b.get()));

    // A start off the manifold: nothing but a copy of it.
    ob::ScopedState<> off(p.space);
    setVector(off.get(), Eigen::Vector3d(1.5, 0.0, 0.0));
    geodesic.clear();
    EXPECT_FALSE(p.space->discreteGeodesic(off.get(), b.get(), true, &geodesic));
    ASSERT_EQ(geodesic.size(), 1u);
    p.space->freeState(geodesic[0]);

    // interpolate: t = 0 is `from`, t = 1 `to` (reached), and every t on the manifold.
    p.space->interpolate(a.get(), b.get(), 0.0, m.get());
    EXPECT_TRUE(p.space->equalStates(m.get(), a.get()));
    p.space->interpolate(a.get(), b.get(), 1.0, m.get());
    EXPECT_TRUE(p.space->equalStates(m.get(), b.get()));
    double previous = 0.0;
    for (double t : {0.1, 0.3, 0.5, 0.7, 0.9})
    {
        p.space->interpolate(a.get(), b.get(), t, m.get());
        EXPECT_LE(p.constraint->distance(m.get()), p.constraint->getTolerance());
        const double d = p.space->distance(a.get(), m.get());
        EXPECT_GT(d, previous) << "t = " << t;
        previous = d;
    }
}

TEST(ContinuousProjectedStateSpace, RRTConnectSolvesTheSphereOnBothSpaces)
{
    ompl::RNG::setSeed(15);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    {
        SphereProblem<ob::ProjectedStateSpace> omplProblem;
        omplProblem.ss->setPlanner(std::make_shared<og::RRTConnect>(omplProblem.si));
        EXPECT_EQ(omplProblem.ss->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    }
    SphereProblem<ContinuousProjectedStateSpace> p;
    p.ss->setPlanner(std::make_shared<og::RRTConnect>(p.si));
    p.ss->setup();
    p.ss->getPlanner()->clear();
    p.space->clear();  // what OMPL's benchmarks do before every run
    ASSERT_EQ(p.ss->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(p.space->getGeodesicCount(), 0u);
    og::PathGeometric path = p.ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    path.interpolate();
    ASSERT_GT(path.getStateCount(), 10u);
    expectContinuousConstrainedPath(*p.space, *p.si, path);
    // The path crosses the band through its gap.
    bool crossed = false;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        crossed |= std::abs(vec(path.getState(i))[2]) < 0.1;
    EXPECT_TRUE(crossed);
    EXPECT_LE(p.space->getLargestStep(), p.space->getLambda() * p.space->getDelta());
}

TEST(ContinuousProjectedStateSpace, OtherPlannersWorkAsOnProjectedStateSpace)
{
    ompl::RNG::setSeed(16);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (int which = 0; which < 4; ++which)
    {
        SphereProblem<ContinuousProjectedStateSpace> p;
        // As OMPL's constrained demos do for projection-based planners.
        p.space->registerProjection("sphere", std::make_shared<LongitudeHeight>(p.space));
        ob::PlannerPtr planner;
        switch (which)
        {
            case 0:
                planner = std::make_shared<og::RRT>(p.si);
                break;
            case 1:
            {
                auto kpiece = std::make_shared<og::KPIECE1>(p.si);
                kpiece->setProjectionEvaluator("sphere");
                planner = kpiece;
                break;
            }
            case 2:
                planner = std::make_shared<og::PRM>(p.si);
                break;
            default:
                planner = std::make_shared<og::RRTstar>(p.si);
        }
        p.ss->setPlanner(planner);
        const ob::PlannerStatus status =
            which >= 2 ? p.ss->solve(ob::timedPlannerTerminationCondition(1.0)) : p.ss->solve(30.0);
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << planner->getName();
        og::PathGeometric path = p.ss->getSolutionPath();
        path.interpolate();
        expectContinuousConstrainedPath(*p.space, *p.si, path);
    }
}

TEST(ContinuousProjectedStateSpace, RRTConnectSolvesAPlanarChainWithItsTipOnALine)
{
    ompl::RNG::setSeed(17);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // 5 links of 0.4, the tip on y = 1; a disc above the line and one under each arc; the chain
    // turns over from leaning left to leaning right (its mirror image).
    auto constraint = std::make_shared<ChainTipHeight>(std::vector<double>(5, 0.4), 1.0);
    auto space = std::make_shared<ContinuousProjectedStateSpace>(box(5, -M_PI, M_PI), constraint);
    auto si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
    og::SimpleSetup ss(si);
    const std::vector<Eigen::Vector3d> discs = {{0.0, 1.3, 0.2}, {-0.65, 0.45, 0.15}, {0.65, 0.45, 0.15}};
    ss.setStateValidityChecker([constraint, discs, space](const ob::State *state) {
        if (!space->satisfiesBounds(state))
            return false;
        const auto p = constraint->joints(vec(state));
        for (std::size_t k = 0; k + 1 < p.size(); ++k)
            for (const auto &d : discs)
            {
                const Eigen::Vector2d ab = p[k + 1] - p[k], c(d.x(), d.y());
                const double t = std::clamp((c - p[k]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
                if ((p[k] + t * ab - c).norm() < d.z())
                    return false;
            }
        return true;
    });
    Eigen::VectorXd start(5), goal(5);
    start << 1.9, 0.4, 0.3, 0.3, 0.189;
    ASSERT_TRUE(constraint->project(start));
    goal << M_PI - start[0], -start.tail(4);
    ob::ScopedState<> s(space), g(space);
    setVector(s.get(), start);
    setVector(g.get(), goal);
    ss.setStartAndGoalStates(s, g);
    ss.setPlanner(std::make_shared<og::RRTConnect>(si));
    ASSERT_EQ(ss.solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    og::PathGeometric path = ss.getSolutionPath();
    path.interpolate();
    expectContinuousConstrainedPath(*space, *si, path);
    EXPECT_TRUE(space->equalStates(path.getState(path.getStateCount() - 1), g.get()));
    EXPECT_NEAR(constraint->joints(goal).back().x(), -constraint->joints(start).back().x(), 1e-9);
}

TEST(ContinuousProjectedStateSpace, RefusesABranchJumpThatProjectedStateSpaceTakes)
{
    // y² = r²: from (0, r) toward (1, -r) the straight path crosses the singular line y = 0. With
    // OMPL's delta = 0.05 and lambda = 2 the projected steps of ProjectedStateSpace cross from the
    // branch y = r to y = -r (the branches are 2r = 0.06 apart, less than lambda * delta) and it
    // reports success. The projection of that straight path is not continuous: our space refuses.
    // (r² must be well above the tolerance 1e-4, or y = 0 itself "satisfies" the constraint. With
    // y² = 1 the branches are 2 apart, beyond OMPL's lambda * delta: both spaces just fail.)
    const double r = 0.03;
    auto run = [r](auto space, std::vector<Eigen::Vector2d> &states) {
        auto si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        ob::ScopedState<> a(space), b(space);
        setVector(a.get(), Eigen::Vector2d(0.0, r));
        setVector(b.get(), Eigen::Vector2d(1.0, -r));
        std::vector<ob::State *> geodesic;
        const bool reached = space->discreteGeodesic(a.get(), b.get(), false, &geodesic);
        for (ob::State *g : geodesic)
        {
            states.push_back(vec(g));
            space->freeState(g);
        }
        return reached;
    };
    auto signChanges = [](const std::vector<Eigen::Vector2d> &states) {
        int n = 0;
        for (std::size_t i = 1; i < states.size(); ++i)
            n += states[i - 1].y() * states[i].y() < 0.0;
        return n;
    };

    std::vector<Eigen::Vector2d> omplStates, ourStates;
    auto omplSpace = std::make_shared<ob::ProjectedStateSpace>(box(2, -2.0, 2.0), std::make_shared<TwoBranches>(r));
    EXPECT_TRUE(run(omplSpace, omplStates)) << "OMPL takes the jump";
    EXPECT_GE(signChanges(omplStates), 1);

    auto ours = std::make_shared<ContinuousProjectedStateSpace>(box(2, -2.0, 2.0), std::make_shared<TwoBranches>(r));
    EXPECT_FALSE(run(ours, ourStates));
    EXPECT_EQ(signChanges(ourStates), 0);
    for (const auto &x : ourStates)
        EXPECT_GT(x.y(), 0.0);
    EXPECT_EQ(ours->getGeodesicCount(), 1u);
    EXPECT_EQ(ours->getRefusedGeodesicCount(), 1u);

    // y² = 1, from (0, 1) to (1, -1): no space jumps, ours refuses and stays on y = 1.
    std::vector<Eigen::Vector2d> far;
    auto wide = std::make_shared<ContinuousProjectedStateSpace>(box(2, -2.0, 2.0), std::make_shared<TwoBranches>(1.0));
    auto si = std::make_shared<ob::ConstrainedSpaceInformation>(wide);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    ob::ScopedState<> a(wide), b(wide);
    setVector(a.get(), Eigen::Vector2d(0.0, 1.0));
    setVector(b.get(), Eigen::Vector2d(1.0, -1.0));
    std::vector<ob::State *> geodesic;
    EXPECT_FALSE(wide->discreteGeodesic(a.get(), b.get(), false, &geodesic));
    for (ob::State *g : geodesic)
    {
        EXPECT_NEAR(vec(g).y(), 1.0, 1e-3);
        wide->freeState(g);
    }
}

TEST(ContinuousProjectedStateSpace, EveryProjectorCanBeChosen)
{
    ompl::RNG::setSeed(20);
    for (auto type : {projection::ProjectorType::Pointwise, projection::ProjectorType::Progressive,
                      projection::ProjectorType::Global, projection::ProjectorType::RecursiveHermite})
    {
        SphereProblem<ContinuousProjectedStateSpace> p;
        p.space->setProjector(type);
        EXPECT_EQ(p.space->getProjector(), type);
        p.ss->setup();
        ob::ScopedState<> a(p.space), b(p.space);
        setVector(a.get(), Eigen::Vector3d(1.0, 0.0, 0.5).normalized());
        setVector(b.get(), Eigen::Vector3d(-0.2, 1.0, 0.6).normalized());
        std::vector<ob::State *> geodesic;
        EXPECT_TRUE(p.space->discreteGeodesic(a.get(), b.get(), false, &geodesic)) << projection::projectorTypeName(type);
        for (std::size_t i = 0; i < geodesic.size(); ++i)
        {
            EXPECT_LE(p.constraint->distance(geodesic[i]), p.constraint->getTolerance());
            if (i > 0)
            {
                EXPECT_LE(p.space->distance(geodesic[i - 1], geodesic[i]), p.space->getDelta() + 1e-12);
            }
        }
        for (ob::State *g : geodesic)
            p.space->freeState(g);
    }
}

TEST(ContinuousProjectedStateSpace, UsesTheAnalyticLipschitzConstantOfAnOmplConstraint)
{
    auto r3 = std::make_shared<model::ConfigurationSpace>();
    r3->addRealVector("x", Eigen::Vector3d::Constant(-2.0), Eigen::Vector3d::Constant(2.0));
    // The unit circle in the plane z = 0 (two rows): K of the Jacobian (2x, 2y, 0; 0, 0, 1) is 2.
    auto circle = std::make_shared<constraints::VectorFunction>(
        "circle", 3, 2,
        [](const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) {
            out << x[0] * x[0] + x[1] * x[1] - 1.0, x[2];
        },
        [](const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) {
            out << 2.0 * x[0], 2.0 * x[1], 0.0, 0.0, 0.0, 1.0;
        },
        2.0);
    constraints::ConstraintSet set;
    set.add(std::make_shared<constraints::Constraint>(circle));
    auto constraint = std::make_shared<constraints::OmplConstraint>(r3, set);
    auto space = std::make_shared<ContinuousProjectedStateSpace>(box(3, -2.0, 2.0), constraint);
    EXPECT_DOUBLE_EQ(space->getLipschitzConstant(), 2.0);
    EXPECT_EQ(space->getManifoldDimension(), 1u);
    EXPECT_EQ(space->constraintSet().describe(), set.describe());

    // A plain OMPL constraint gets a sampled estimate, and a user value wins over both.
    auto sphere = std::make_shared<ContinuousProjectedStateSpace>(box(3, -2.0, 2.0), std::make_shared<Sphere>());
    EXPECT_GT(sphere->getLipschitzConstant(), 0.0);
    projection::ProjectorSettings settings = sphere->getProjectorSettings();
    settings.lipschitz = 3.5;
    sphere->setProjectorSettings(settings);
    EXPECT_DOUBLE_EQ(sphere->getLipschitzConstant(), 3.5);

    ompl::RNG::setSeed(18);
    auto si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    EXPECT_NO_THROW(space->constrainedSanityChecks(allConstrainedChecks));
    ob::ScopedState<> a(space), b(space);
    setVector(a.get(), Eigen::Vector3d(1.0, 0.0, 0.0));
    setVector(b.get(), Eigen::Vector3d(0.0, -1.0, 0.0));
    EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
}

TEST(ContinuousProjectedStateSpace, GeodesicsAreThreadSafe)
{
    ompl::RNG::setSeed(19);
    SphereProblem<ContinuousProjectedStateSpace> p;
    p.ss->setup();
    auto sampler = p.space->allocStateSampler();
    const int n = 40;
    std::vector<ob::State *> from(n), to(n);
    for (int i = 0; i < n; ++i)
    {
        from[i] = p.space->allocState();
        to[i] = p.space->allocState();
        sampler->sampleUniform(from[i]);
        sampler->sampleUniform(to[i]);
    }
    auto geodesics = [&](std::vector<std::size_t> &sizes, std::vector<int> &reached) {
        for (int i = 0; i < n; ++i)
        {
            std::vector<ob::State *> g;
            reached[i] = p.space->discreteGeodesic(from[i], to[i], true, &g);
            sizes[i] = g.size();
            for (ob::State *s : g)
                p.space->freeState(s);
        }
    };
    std::vector<std::size_t> serial(n), a(n), b(n);
    std::vector<int> rs(n), ra(n), rb(n);
    geodesics(serial, rs);
    std::thread t1([&] { geodesics(a, ra); });
    std::thread t2([&] { geodesics(b, rb); });
    t1.join();
    t2.join();
    EXPECT_EQ(serial, a);
    EXPECT_EQ(serial, b);
    EXPECT_EQ(rs, ra);
    EXPECT_EQ(rs, rb);
    EXPECT_EQ(p.space->getGeodesicCount(), 3u * n);
    for (int i = 0; i < n; ++i)
    {
        p.space->freeState(from[i]);
        p.space->freeState(to[i]);
    }
}

TEST(ContinuousProjectedStateSpace, RejectsAmbientSpacesItCannotModel)
{
    // SE(2) is not a vector space (and its values are not what the constraint sees as R³).
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-1.0);
    bounds.setHigh(1.0);
    se2->setBounds(bounds);
    EXPECT_THROW(ContinuousProjectedStateSpace(se2, std::make_shared<Sphere>()), ompl::Exception);
    // The constraint's ambient dimension must match (OMPL's own check or ours).
    EXPECT_THROW(ContinuousProjectedStateSpace(box(4, -1.0, 1.0), std::make_shared<Sphere>()), ompl::Exception);
}

/* Drop-in behaviour of ProjectedStateSpace: discreteGeodesic clears the caller's vector before filling
   it, and interpolate() returns a state of that geodesic (not a fresh projection of a chord point). */
TEST(ContinuousProjectedStateSpace, GeodesicIsClearedAndInterpolationLiesOnIt)
{
    auto constraint = std::make_shared<ChainTipHeight>(std::vector<double>(4, 0.5), 0.8);
    auto space = std::make_shared<ContinuousProjectedStateSpace>(box(4, -M_PI, M_PI), constraint);
    auto si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto sampler = space->allocStateSampler();
    ob::ScopedState<> a(space), b(space), mid(space);
    ob::State *stale = space->allocState();
    int compared = 0;
    for (int k = 0; k < 20; ++k)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniformNear(b.get(), a.get(), 0.5);
        std::vector<ob::State *> geodesic{stale};  // a state the caller still owns
        space->discreteGeodesic(a.get(), b.get(), true, &geodesic);
        ASSERT_FALSE(geodesic.empty());
        EXPECT_NE(geodesic.front(), stale) << "the geodesic was appended to, not cleared";
        EXPECT_TRUE(space->equalStates(geodesic.front(), a.get()));
        for (double t : {0.25, 0.5, 0.75})
        {
            space->interpolate(a.get(), b.get(), t, mid.get());
            bool onGeodesic = false;
            for (const ob::State *g : geodesic)
                onGeodesic = onGeodesic || space->equalStates(g, mid.get());
            EXPECT_TRUE(onGeodesic) << "interpolate(t = " << t << ") is not a state of the geodesic";
            ++compared;
        }
        for (ob::State *g : geodesic)
            if (g != stale)
                space->freeState(g);
    }
    space->freeState(stale);
    EXPECT_EQ(compared, 60);
}
