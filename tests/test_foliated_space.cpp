/* FoliatedStateSpace and ContinuousRRT: a free-floating box (SE(3) root) kept on the table plane
 * by a placement constraint, planned around a pillar by stock OMPL planners and by ContinuousRRT. */
#include "DemoScenes.h"

#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/planners/ContinuousRRT.h>
#include <ompl_manip/spaces/CollisionValidityChecker.h>
#include <ompl_manip/spaces/FoliatedStateSpace.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <gtest/gtest.h>

using namespace ompl_manip;

namespace
{
    constexpr double tableHeight = 0.75;
    constexpr double boxHalf = 0.03;

    struct BoxOnTable
    {
        model::DeviceConstPtr device;
        collision::CollisionScenePtr scene;
        std::shared_ptr<const model::ConfigurationSpace> cs;
        constraints::ConstraintSet placement;
        Eigen::VectorXd start, goal;
        int boxJoint;

        BoxOnTable()
        {
            const std::string dir = demos::modelDirectory();
            model::DeviceBuilder builder;
            builder.addUrdfModel("table", dir + "/table.urdf",
                                 model::RootJoint::fixed(model::Transform::fromXyzRpy({0, 0, tableHeight}, {0, 0, 0})));
            builder.addUrdfModel("pillar", dir + "/pillar.urdf",
                                 model::RootJoint::fixed(model::Transform::fromXyzRpy({0, 0, tableHeight}, {0, 0, 0})));
            builder.addUrdfModel("box", dir + "/box.urdf",
                                 model::RootJoint::floating({-0.6, -0.4, 0.5}, {0.6, 0.4, 1.2}));
            device = builder.build();
            scene = std::make_shared<collision::CollisionScene>(device);
            cs = std::shared_ptr<const model::ConfigurationSpace>(device, &device->configurationSpace());
            boxJoint = device->jointIndex("box/root_joint");
            // Placement: height and tilt of the box fixed (x, y and yaw free): mask of the world pose.
            auto pose = std::make_shared<constraints::RelativeTransformation>("box placement", device, -1,
                                                                              device->frameIndex("box/base_link"));
            placement.add(std::make_shared<constraints::Constraint>(
                pose, std::vector<bool>{false, false, true, true, true, false}));
            start = at(-0.3, 0.0, 0.3);
            goal = at(0.3, 0.05, -1.0);
            placement.rightHandSideFromConfiguration(start);  // the leaf: 1 mm above the table, upright
        }

        Eigen::VectorXd at(double x, double y, double yaw) const
        {
            Eigen::VectorXd q = cs->neutral();
            const int iq = device->joints()[boxJoint].iq;
            q.segment<3>(iq) << x, y, tableHeight + boxHalf + 0.001;
            q.segment<4>(iq + 3) = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())).coeffs();
            return q;
        }

        /* Height and tilt error of q, computed by hand from the box pose (independent of the solver). */
        double placementError(const Eigen::VectorXd &q) const
        {
            const int iq = device->joints()[boxJoint].iq;
            const Eigen::Quaterniond r(q[iq + 6], q[iq + 3], q[iq + 4], q[iq + 5]);
            const Eigen::Vector3d up = r.toRotationMatrix().col(2);
            return std::max(std::abs(q[iq + 2] - (tableHeight + boxHalf + 0.001)), std::acos(std::min(1.0, up.z())));
        }
    };

    ompl::geometric::SimpleSetup makeSetup(const BoxOnTable &p, std::shared_ptr<spaces::FoliatedStateSpace> &space)
    {
        space = std::make_shared<spaces::FoliatedStateSpace>(p.cs, p.placement);
        ompl::geometric::SimpleSetup ss(space);
        ss.setStateValidityChecker(std::make_shared<spaces::CollisionValidityChecker>(ss.getSpaceInformation(), p.scene));
        spaces::FoliatedStateSpace::installMotionValidator(ss.getSpaceInformation());
        ss.getSpaceInformation()->setStateValidityCheckingResolution(0.002);
        ompl::base::ScopedState<> s(space), g(space);
        space->setConfiguration(s.get(), p.start);
        space->setConfiguration(g.get(), p.goal);
        ss.setStartAndGoalStates(s, g);
        return ss;
    }

    void checkSolution(const BoxOnTable &p, ompl::geometric::SimpleSetup &ss,
                       const std::shared_ptr<spaces::FoliatedStateSpace> &space)
    {
        auto path = ss.getSolutionPath();
        path.interpolate(400);
        collision::CollisionChecker checker(p.scene);
        double worst = 0.0, largestStep = 0.0;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const Eigen::VectorXd q = space->configuration(path.getState(i));
            worst = std::max(worst, p.placementError(q));
            collision::CollisionReport report;
            EXPECT_TRUE(checker.isValid(q, &report)) << "state " << i << ": " << report.message;
            if (i > 0)
                largestStep = std::max(largestStep, p.cs->distance(space->configuration(path.getState(i - 1)), q));
        }
        EXPECT_LT(worst, 2e-4) << "placement violated along the path";
        // The straight motion is blocked by the pillar: the box went around it.
        EXPECT_FALSE(checker.isPathValid(p.start, p.goal, 0.005));
        EXPECT_LT(largestStep, 0.1) << "a jump in the densified path";
    }
}  // namespace

TEST(FoliatedStateSpace, SamplesSatisfyTheLeafAndSe3IsAmbient)
{
    BoxOnTable p;
    auto space = std::make_shared<spaces::FoliatedStateSpace>(p.cs, p.placement);
    space->setup();
    auto sampler = space->allocDefaultStateSampler();
    ompl::base::ScopedState<> s(space);
    for (int i = 0; i < 50; ++i)
    {
        sampler->sampleUniform(s.get());
        EXPECT_LT(p.placementError(space->configuration(s.get())), 2e-4);
        EXPECT_TRUE(space->satisfiesBounds(s.get()));
    }
    // States carry the graph state and leaf, copied and serialized with q.
    s->as<spaces::FoliatedStateSpace::StateType>()->graphState = 3;
    s->as<spaces::FoliatedStateSpace::StateType>()->leaf = 7;
    ompl::base::ScopedState<> c(space);
    space->copyState(c.get(), s.get());
    EXPECT_EQ(c->as<spaces::FoliatedStateSpace::StateType>()->graphState, 3);
    std::vector<unsigned char> buffer(space->getSerializationLength());
    space->serialize(buffer.data(), s.get());
    ompl::base::ScopedState<> d(space);
    space->deserialize(d.get(), buffer.data());
    EXPECT_EQ(d->as<spaces::FoliatedStateSpace::StateType>()->leaf, 7);
    EXPECT_TRUE(space->equalStates(s.get(), d.get()));
}

TEST(FoliatedStateSpace, InterpolateStaysOnTheLeaf)
{
    BoxOnTable p;
    auto space = std::make_shared<spaces::FoliatedStateSpace>(p.cs, p.placement);
    ompl::base::ScopedState<> a(space), b(space), m(space);
    space->setConfiguration(a.get(), p.at(-0.4, 0.2, 0.0));
    space->setConfiguration(b.get(), p.at(-0.1, -0.3, 2.0));
    for (double t : {0.0, 0.25, 0.5, 0.9, 1.0})
    {
        space->interpolate(a.get(), b.get(), t, m.get());
        EXPECT_LT(p.placementError(space->configuration(m.get())), 2e-4) << t;
    }
    space->interpolate(a.get(), b.get(), 1.0, m.get());
    EXPECT_LT(space->distance(m.get(), b.get()), 1e-6);
}

namespace
{
    /* The surface z = x² + 3y² of R³ (f = z − x² − 3y², J = (−2x, −6y, 1), Hessian norm 6): the projection of
       a chord is a curve of the surface that depends on the chord, so the projection of the chord a → s,
       s on the curve of a → b, is another curve than the piece of a → b up to s. */
    std::shared_ptr<spaces::FoliatedStateSpace> bowl()
    {
        auto cs = std::make_shared<model::ConfigurationSpace>();
        cs->addRealVector("xyz", Eigen::Vector3d::Constant(-3.0), Eigen::Vector3d::Constant(12.0));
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
        return std::make_shared<spaces::FoliatedStateSpace>(cs, set);
    }

    Eigen::VectorXd onBowl(double x, double y)
    {
        return Eigen::Vector3d(x, y, x * x + 3.0 * y * y);
    }
}  // namespace

/* A state that interpolate() puts on a motion records it; the pieces of that motion (prefix, suffix,
   reversed, a piece of a piece) are interpolated and validated on the motion's own curve, a record is
   copied and serialized with the state and ignored once the state's configuration is changed. */
TEST(FoliatedStateSpace, PiecesOfAMotionFollowItsCurve)
{
    auto space = bowl();
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    // Valid: x ≤ 0.4 (the motion a → b crosses it).
    si->setStateValidityChecker([&](const ompl::base::State *st) { return space->configuration(st)[0] <= 0.4; });
    si->setStateValidityCheckingResolution(0.002);
    spaces::FoliatedStateSpace::installMotionValidator(si);
    si->setup();
    ompl::base::ScopedState<> a(space), b(space), s(space), x(space), y(space), c(space), free(space);
    space->setConfiguration(a.get(), onBowl(-1.0, 0.5));
    space->setConfiguration(b.get(), onBowl(0.2, -0.4));
    auto same = [&](const ompl::base::State *from, const ompl::base::State *to, double t, const ompl::base::State *q) {
        space->interpolate(from, to, t, y.get());
        return space->distance(q, y.get()) < 1e-9;
    };
    ASSERT_TRUE(si->checkMotion(a.get(), b.get()));
    // One curve both ways (OMPL's simplifier checks s0 → s1 and may keep s1 → s0).
    EXPECT_TRUE(si->checkMotion(b.get(), a.get()));
    for (const double t : {0.2, 0.6})
    {
        space->interpolate(b.get(), a.get(), t, x.get());
        EXPECT_TRUE(same(a.get(), b.get(), 1.0 - t, x.get())) << "b → a at " << t;
    }
    for (const double t : {0.3, 0.7})
    {
        space->interpolate(a.get(), b.get(), t, s.get());
        EXPECT_GE(s->as<spaces::FoliatedStateSpace::StateType>()->motionParameter, 0.0);
        EXPECT_TRUE(si->checkMotion(a.get(), s.get()));
        EXPECT_TRUE(si->checkMotion(s.get(), b.get()));
        EXPECT_TRUE(si->checkMotion(s.get(), a.get()));
        for (const double t2 : {0.25, 0.5})
        {
            space->interpolate(a.get(), s.get(), t2, x.get());
            EXPECT_TRUE(same(a.get(), b.get(), t * t2, x.get())) << t << " " << t2;
            space->interpolate(s.get(), b.get(), t2, x.get());
            EXPECT_TRUE(same(a.get(), b.get(), t + t2 * (1.0 - t), x.get())) << t << " " << t2;
            space->interpolate(b.get(), s.get(), t2, x.get());
            EXPECT_TRUE(same(a.get(), b.get(), 1.0 - t2 * (1.0 - t), x.get())) << t << " " << t2;
            // A piece of a piece.
            space->interpolate(x.get(), s.get(), 0.5, c.get());
            EXPECT_TRUE(same(a.get(), b.get(), 0.5 * (1.0 - t2 * (1.0 - t)) + 0.5 * t, c.get())) << t << " " << t2;
        }
    }
    // The state alone, without its record, is an ordinary state: the chord a → s is projected anew, another
    // curve (what this space did for every piece before it recorded motions).
    space->interpolate(a.get(), b.get(), 0.7, s.get());
    space->copyState(free.get(), s.get());
    space->clearMotion(free.get());
    space->interpolate(a.get(), s.get(), 0.5, x.get());
    space->interpolate(a.get(), free.get(), 0.5, c.get());
    EXPECT_GT(space->distance(x.get(), c.get()), 1e-4);
    EXPECT_TRUE(space->equalStates(s.get(), free.get()));  // the record is not part of the state's identity

    // Copied and serialized with the state.
    std::vector<unsigned char> buffer(space->getSerializationLength());
    space->serialize(buffer.data(), s.get());
    space->deserialize(c.get(), buffer.data());
    space->interpolate(a.get(), c.get(), 0.5, y.get());
    EXPECT_EQ(space->configuration(y.get()), space->configuration(x.get()));
    space->copyState(c.get(), s.get());
    space->interpolate(a.get(), c.get(), 0.5, y.get());
    EXPECT_EQ(space->configuration(y.get()), space->configuration(x.get()));
    // A state moved after its record was made: the record no longer holds and is ignored.
    space->configuration(c.get()) = onBowl(-0.2, 0.3);
    space->configuration(free.get()) = onBowl(-0.2, 0.3);
    space->interpolate(a.get(), c.get(), 0.5, x.get());
    space->interpolate(a.get(), free.get(), 0.5, y.get());
    EXPECT_EQ(space->configuration(x.get()), space->configuration(y.get()));
    // Samples record nothing.
    auto sampler = space->allocDefaultStateSampler();
    space->copyState(c.get(), s.get());
    sampler->sampleUniform(c.get());
    EXPECT_LT(c->as<spaces::FoliatedStateSpace::StateType>()->motionParameter, 0.0);

    // The last valid state of a motion through the wall x > 0.4 lies on its curve: the motion to it is the
    // valid piece, and its fraction is the parameter interpolate() gives it.
    space->setConfiguration(b.get(), onBowl(1.0, -0.4));
    std::pair<ompl::base::State *, double> lastValid(x.get(), 0.0);
    EXPECT_FALSE(si->checkMotion(a.get(), b.get(), lastValid));
    EXPECT_FALSE(si->checkMotion(b.get(), a.get()));
    // The start is checked too (OMPL lets a validator assume it valid): both ways alike, even for a
    // start just behind the wall whose motion is valid everywhere else.
    space->setConfiguration(c.get(), onBowl(0.4 + 1e-4, 0.0));
    EXPECT_FALSE(si->checkMotion(c.get(), a.get()));
    EXPECT_FALSE(si->checkMotion(a.get(), c.get()));
    ASSERT_GT(lastValid.second, 0.0);
    EXPECT_LE(space->configuration(x.get())[0], 0.4);
    EXPECT_TRUE(si->checkMotion(a.get(), x.get()));
    EXPECT_FALSE(si->checkMotion(x.get(), b.get()));
    space->interpolate(a.get(), b.get(), lastValid.second, y.get());
    EXPECT_LT(space->distance(x.get(), y.get()), 1e-6);
    space->interpolate(a.get(), x.get(), 0.5, c.get());
    EXPECT_TRUE(same(a.get(), b.get(), 0.5 * lastValid.second, c.get()));
}

class StockPlannerOnLeaf : public testing::TestWithParam<std::string>
{
};

TEST_P(StockPlannerOnLeaf, SolvesTheBoxAroundThePillar)
{
    ompl::RNG::setSeed(11);
    BoxOnTable p;
    std::shared_ptr<spaces::FoliatedStateSpace> space;
    auto ss = makeSetup(p, space);
    auto si = ss.getSpaceInformation();
    const std::string name = GetParam();
    if (name == "RRTConnect")
        ss.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(si));
    else if (name == "RRT")
        ss.setPlanner(std::make_shared<ompl::geometric::RRT>(si));
    else if (name == "PRM")
        ss.setPlanner(std::make_shared<ompl::geometric::PRM>(si));
    else if (name == "KPIECE1")
        ss.setPlanner(std::make_shared<ompl::geometric::KPIECE1>(si));
    else
        ss.setPlanner(std::make_shared<planners::ContinuousRRT>(si));
    ASSERT_EQ(ss.solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << name;
    checkSolution(p, ss, space);
}

INSTANTIATE_TEST_SUITE_P(Planners, StockPlannerOnLeaf,
                         testing::Values("RRTConnect", "RRT", "PRM", "KPIECE1", "ContinuousRRT"));

TEST(ContinuousRRT, InvalidStartWhenOffTheLeaf)
{
    BoxOnTable p;
    std::shared_ptr<spaces::FoliatedStateSpace> space;
    auto ss = makeSetup(p, space);
    Eigen::VectorXd off = p.start;
    off[p.device->joints()[p.boxJoint].iq + 2] += 0.05;  // 5 cm above the leaf
    ompl::base::ScopedState<> s(space), g(space);
    space->setConfiguration(s.get(), off);
    space->setConfiguration(g.get(), p.goal);
    ss.setStartAndGoalStates(s, g);
    ss.setPlanner(std::make_shared<planners::ContinuousRRT>(ss.getSpaceInformation()));
    EXPECT_EQ(ss.solve(1.0), ompl::base::PlannerStatus::INVALID_START);
}

TEST(ContinuousRRT, DeclaresItsParameters)
{
    BoxOnTable p;
    std::shared_ptr<spaces::FoliatedStateSpace> space;
    auto ss = makeSetup(p, space);
    planners::ContinuousRRT planner(ss.getSpaceInformation());
    EXPECT_TRUE(planner.params().hasParam("range"));
    EXPECT_TRUE(planner.params().setParam("range", "0.25"));
    EXPECT_DOUBLE_EQ(planner.getRange(), 0.25);
}
