/* util::InterruptScope and planners::Interruptible: the termination condition of the planner that
 * runs on a thread, polled by the path projectors and the motion walks that planner's calls start.
 *  - the scope: seen on its own thread only, nested scopes, restored when it ends;
 *  - a projector under a condition that holds stops before its first point projection (only the
 *    start is validated), and under one that does not hold gives what it gives without a scope;
 *  - on a FoliatedStateSpace, interpolate() under a holding condition does not move and the motion
 *    validator refuses a valid motion;
 *  - Interruptible<RRTConnect>: once its condition holds (here: after K interpolations, counted by
 *    the space — no clock), no later interpolation moves and no motion is accepted, so RRTConnect's
 *    connect loop, which does not poll the condition, ends; stock RRTConnect keeps extending;
 *    ContinuousRRT opens the same scope itself.
 * Nothing here measures time.
 */
#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/planners/ContinuousRRT.h>
#include <ompl_manip/planners/Interruptible.h>
#include <ompl_manip/projection/PathProjector.h>
#include <ompl_manip/spaces/FoliatedStateSpace.h>
#include <ompl_manip/util/Interrupt.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <atomic>
#include <iostream>
#include <thread>

using namespace ompl_manip;

namespace
{
    /* The surface z = x² + 3y² of R³ (f = z − x² − 3y², Hessian norm 6). */
    constraints::ConstraintSet bowlConstraint()
    {
        constraints::ConstraintSet set;
        set.add(std::make_shared<constraints::Constraint>(std::make_shared<constraints::VectorFunction>(
            "bowl", 3, 1,
            [](const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::Ref<Eigen::VectorXd> v) {
                v[0] = q[2] - q[0] * q[0] - 3.0 * q[1] * q[1];
            },
            [](const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::Ref<Eigen::MatrixXd> J) {
                J(0, 0) = -2.0 * q[0];
                J(0, 1) = -6.0 * q[1];
                J(0, 2) = 1.0;
            },
            6.0)));
        return set;
    }

    std::shared_ptr<model::ConfigurationSpace> cube()
    {
        auto cs = std::make_shared<model::ConfigurationSpace>();
        cs->addRealVector("xyz", Eigen::Vector3d(-2.0, -2.0, -1.0), Eigen::Vector3d(2.0, 2.0, 16.0));
        return cs;
    }

    Eigen::VectorXd onBowl(double x, double y)
    {
        return Eigen::Vector3d(x, y, x * x + 3.0 * y * y);
    }

    /* A FoliatedStateSpace that counts its interpolations, and those that moved once `stopped` holds. */
    class CountingSpace : public spaces::FoliatedStateSpace
    {
    public:
        using spaces::FoliatedStateSpace::FoliatedStateSpace;
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override
        {
            const bool after = stopped && stopped();
            const Eigen::VectorXd q = configuration(from);
            spaces::FoliatedStateSpace::interpolate(from, to, t, state);
            ++calls;
            if (after && configurationSpace().distance(q, configuration(state)) > 1e-9)
                ++movedAfter;
        }
        std::function<bool()> stopped;
        mutable std::atomic<int> calls{0}, movedAfter{0};
    };

    class CountingValidator : public spaces::FoliatedMotionValidator
    {
    public:
        CountingValidator(ompl::base::SpaceInformation *si, std::function<bool()> stopped)
          : spaces::FoliatedMotionValidator(si), stopped_(std::move(stopped))
        {
        }
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            const bool after = stopped_();
            const bool ok = spaces::FoliatedMotionValidator::checkMotion(s1, s2);
            if (after && ok)
                ++acceptedAfter;
            return ok;
        }
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override
        {
            const bool after = stopped_();
            const bool ok = spaces::FoliatedMotionValidator::checkMotion(s1, s2, lastValid);
            if (after && ok)
                ++acceptedAfter;
            return ok;
        }
        mutable std::atomic<int> acceptedAfter{0};

    private:
        std::function<bool()> stopped_;
    };
}  // namespace

TEST(InterruptScope, HoldsOnItsThreadOnlyNestsAndEnds)
{
    EXPECT_FALSE(util::interruptRequested());
    bool flag = false;
    {
        util::InterruptScope outer([&]() { return flag; });
        EXPECT_FALSE(util::interruptRequested());
        flag = true;
        EXPECT_TRUE(util::interruptRequested());
        bool seenElsewhere = true;
        std::thread([&]() { seenElsewhere = util::interruptRequested(); }).join();
        EXPECT_FALSE(seenElsewhere) << "a scope lives on its own thread";
        {
            util::InterruptScope inner([]() { return false; });
            EXPECT_TRUE(util::interruptRequested()) << "the enclosing condition still interrupts";
            flag = false;
            EXPECT_FALSE(util::interruptRequested());
        }
        flag = true;
        EXPECT_TRUE(util::interruptRequested());
    }
    EXPECT_FALSE(util::interruptRequested());
}

TEST(InterruptScope, AProjectorStopsWhenTheConditionHoldsAndIsUnchangedOtherwise)
{
    projection::ProgressiveProjector projector(cube(), bowlConstraint());
    const Eigen::VectorXd a = onBowl(-1.0, 0.5), b = onBowl(1.2, -0.6);
    projection::PathProjection free, open, stopped;
    ASSERT_TRUE(projector.project(a, b, free));
    ASSERT_GT(free.points.size(), 3u);
    {
        util::InterruptScope scope([]() { return false; });
        EXPECT_TRUE(projector.project(a, b, open));
    }
    ASSERT_EQ(open.points.size(), free.points.size());
    for (std::size_t i = 0; i < free.points.size(); ++i)
        EXPECT_EQ(open.points[i], free.points[i]);
    {
        util::InterruptScope scope([]() { return true; });
        EXPECT_FALSE(projector.project(a, b, stopped));
    }
    ASSERT_EQ(stopped.points.size(), 1u);  // the start only: nothing beyond it was validated
    EXPECT_EQ(stopped.points.front(), a);
}

TEST(InterruptScope, FoliatedSpaceDoesNotMoveAndRefusesMotionsOnceTheConditionHolds)
{
    auto space = std::make_shared<spaces::FoliatedStateSpace>(cube(), bowlConstraint());
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker([](const ompl::base::State *) { return true; });
    spaces::FoliatedStateSpace::installMotionValidator(si);
    si->setup();
    ompl::base::ScopedState<> a(space), b(space), m(space), n(space);
    space->setConfiguration(a.get(), onBowl(-1.0, 0.5));
    space->setConfiguration(b.get(), onBowl(1.2, -0.6));
    space->interpolate(a.get(), b.get(), 0.5, m.get());
    ASSERT_TRUE(si->checkMotion(a.get(), b.get()));
    ASSERT_TRUE(si->checkMotion(a.get(), m.get()));
    {
        util::InterruptScope scope([]() { return true; });
        space->interpolate(a.get(), b.get(), 0.5, n.get());
        EXPECT_EQ(space->configuration(n.get()), space->configuration(a.get()));
        EXPECT_LT(n->as<spaces::FoliatedStateSpace::StateType>()->motionParameter, 0.0);
        EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
        EXPECT_FALSE(si->checkMotion(a.get(), m.get())) << "a piece of a recorded motion too";
        std::pair<ompl::base::State *, double> lastValid(n.get(), 1.0);
        EXPECT_FALSE(si->checkMotion(a.get(), b.get(), lastValid));
        EXPECT_EQ(lastValid.second, 0.0);
    }
    space->interpolate(a.get(), b.get(), 0.5, n.get());
    EXPECT_EQ(space->configuration(n.get()), space->configuration(m.get()));
}

/* RRTConnect on the bowl, from one rim to the other across a wall (x ∈ [-0.1, 0.1] blocked unless
   y > 1.2), short steps so that its connect loops take many of them. The condition holds once the
   space has made K interpolations. */
TEST(Interruptible, RRTConnectStopsExtendingOnceItsConditionHolds)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    for (const bool wrapped : {true, false})
        for (const int K : {5, 20, 60, 150})
        {
            SCOPED_TRACE(std::string(wrapped ? "Interruptible<RRTConnect>" : "RRTConnect") + ", K = " +
                         std::to_string(K));
            auto space = std::make_shared<CountingSpace>(cube(), bowlConstraint());
            auto stopped = [s = space.get(), K]() { return s->calls >= K; };
            space->stopped = stopped;
            auto ss = std::make_shared<ompl::geometric::SimpleSetup>(space);
            auto si = ss->getSpaceInformation();
            ss->setStateValidityChecker([space](const ompl::base::State *st) {
                const auto q = space->configuration(st);
                return std::abs(q[0]) > 0.1 || q[1] > 1.2;
            });
            si->setStateValidityCheckingResolution(0.005);
            auto validator = std::make_shared<CountingValidator>(si.get(), stopped);
            si->setMotionValidator(validator);
            ompl::base::ScopedState<> start(space), goal(space);
            space->setConfiguration(start.get(), onBowl(-1.5, -0.5));
            space->setConfiguration(goal.get(), onBowl(1.5, -0.5));
            ss->setStartAndGoalStates(start, goal);
            std::shared_ptr<ompl::geometric::RRTConnect> planner;
            if (wrapped)
                planner = std::make_shared<planners::Interruptible<ompl::geometric::RRTConnect>>(si);
            else
                planner = std::make_shared<ompl::geometric::RRTConnect>(si);
            planner->setRange(0.05);
            ss->setPlanner(planner);
            ss->setup();
            const ompl::base::PlannerStatus status =
                planner->solve(ompl::base::PlannerTerminationCondition(stopped));
            ASSERT_GE(space->calls.load(), K) << "the condition held during the run (" << status.asString() << ")";
            if (wrapped)
            {
                EXPECT_EQ(space->movedAfter.load(), 0) << "an interpolation moved after the condition held";
                EXPECT_EQ(validator->acceptedAfter.load(), 0) << "a motion was accepted after the condition held";
            }
            else
                std::cout << "[ stock  ] K = " << K << ": " << space->movedAfter.load() << " interpolations moved, " << validator->acceptedAfter.load() << " motions accepted after the condition held" << std::endl;
        }
}

/* ContinuousRRT opens the same scope in its solve(): once its condition holds (after K interpolations),
   the extension in flight is refused rather than finished. */
TEST(Interruptible, ContinuousRRTAcceptsNoMotionOnceItsConditionHolds)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    for (const int K : {3, 10, 40, 120})
    {
        SCOPED_TRACE("K = " + std::to_string(K));
        auto space = std::make_shared<CountingSpace>(cube(), bowlConstraint());
        auto stopped = [s = space.get(), K]() { return s->calls >= K; };
        space->stopped = stopped;
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        si->setStateValidityChecker([space](const ompl::base::State *st) {
            const auto q = space->configuration(st);
            return std::abs(q[0]) > 0.1 || q[1] > 1.2;
        });
        si->setStateValidityCheckingResolution(0.005);
        auto validator = std::make_shared<CountingValidator>(si.get(), stopped);
        si->setMotionValidator(validator);
        si->setup();
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        ompl::base::ScopedState<> start(space), goal(space);
        space->setConfiguration(start.get(), onBowl(-1.5, -0.5));
        space->setConfiguration(goal.get(), onBowl(1.5, -0.5));
        pdef->setStartAndGoalStates(start, goal);
        auto planner = std::make_shared<planners::ContinuousRRT>(si);
        planner->setRange(0.05);
        planner->setProblemDefinition(pdef);
        planner->setup();
        planner->solve(ompl::base::PlannerTerminationCondition(stopped));
        ASSERT_GE(space->calls.load(), K);
        EXPECT_EQ(validator->acceptedAfter.load(), 0) << "a motion was accepted after the condition held";
        EXPECT_EQ(space->movedAfter.load(), 0) << "an interpolation moved after the condition held";
    }
}
