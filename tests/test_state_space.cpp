/* OMPL glue: ConfigurationStateSpace passes OMPL's own sanity checks on every joint type,
 * copyToReals/serialization round trips, and RRTConnect plans the UR5 demo problem. */
#include "DemoScenes.h"

#include <ompl_manip/spaces/CollisionValidityChecker.h>
#include <ompl_manip/spaces/ConfigurationStateSpace.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <gtest/gtest.h>

using namespace ompl_manip;

namespace
{
    std::shared_ptr<model::ConfigurationSpace> mixedSpace()
    {
        auto cs = std::make_shared<model::ConfigurationSpace>();
        cs->addRealVector("revolute", Eigen::VectorXd::Constant(1, -2.0), Eigen::VectorXd::Constant(1, 2.5));
        cs->addSO2("continuous");
        cs->addRealVector("prismatic", Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 0.3));
        cs->addPlanar("planar", Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 2));
        cs->addSE3("floating", Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 1));
        cs->addSO3("ball");
        return cs;
    }
}  // namespace

TEST(ConfigurationStateSpace, PassesOmplSanityChecks)
{
    auto space = std::make_shared<spaces::ConfigurationStateSpace>(mixedSpace());
    space->setup();
    EXPECT_EQ(space->getDimension(), 1u + 1u + 1u + 3u + 6u + 3u);
    EXPECT_NO_THROW(space->sanityChecks());
}

TEST(ConfigurationStateSpace, RealsAndSerializationRoundTrip)
{
    auto cs = mixedSpace();
    auto space = std::make_shared<spaces::ConfigurationStateSpace>(cs);
    space->setup();
    ompl::base::ScopedState<> a(space), b(space);
    a.random();
    std::vector<double> reals;
    space->copyToReals(reals, a.get());
    ASSERT_EQ(reals.size(), static_cast<std::size_t>(cs->nq()));
    for (int i = 0; i < cs->nq(); ++i)
        EXPECT_EQ(reals[i], space->configuration(a.get())[i]);
    space->copyFromReals(b.get(), reals);
    EXPECT_TRUE(space->equalStates(a.get(), b.get()));

    std::vector<unsigned char> buffer(space->getSerializationLength());
    ompl::base::ScopedState<> c(space);
    space->serialize(buffer.data(), a.get());
    space->deserialize(c.get(), buffer.data());
    EXPECT_EQ((space->configuration(a.get()) - space->configuration(c.get())).norm(), 0.0);
}

TEST(ConfigurationStateSpace, DistanceAndInterpolateAreTheLieGroupOnes)
{
    auto cs = mixedSpace();
    auto space = std::make_shared<spaces::ConfigurationStateSpace>(cs);
    ompl::base::ScopedState<> a(space), b(space), m(space);
    a.random();
    b.random();
    EXPECT_DOUBLE_EQ(space->distance(a.get(), b.get()),
                     cs->distance(space->configuration(a.get()), space->configuration(b.get())));
    space->interpolate(a.get(), b.get(), 0.5, m.get());
    const double d = space->distance(a.get(), b.get());
    EXPECT_NEAR(space->distance(a.get(), m.get()), 0.5 * d, 1e-9);
    EXPECT_NEAR(space->distance(m.get(), b.get()), 0.5 * d, 1e-9);
}

TEST(ConfigurationStateSpace, RRTConnectPlansTheUr5Demo)
{
    ompl::RNG::setSeed(7);
    auto scene = demos::makeUr5TableScene(false);
    auto setup = demos::makeSimpleSetup(scene);
    auto &ss = *setup;
    auto space = ss.getStateSpace()->as<spaces::ConfigurationStateSpace>();
    const auto &cs = scene.device->configurationSpace();
    ss.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(ss.getSpaceInformation()));
    ASSERT_EQ(ss.solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION);

    auto path = ss.getSolutionPath();
    ASSERT_GE(path.getStateCount(), 2u);
    EXPECT_LT(cs.distance(space->configuration(path.getState(0)), scene.start), 1e-12);
    EXPECT_LT(cs.distance(space->configuration(path.getState(path.getStateCount() - 1)), scene.goal), 1e-12);
    // The straight start-goal motion is blocked by the pillar: the planner had to go around.
    collision::CollisionChecker validator(scene.collision);
    EXPECT_FALSE(validator.isPathValid(scene.start, scene.goal, 0.005));
    // Every state of the densified path is valid, checked independently of OMPL's motion validator.
    path.interpolate(500);
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        collision::CollisionReport report;
        ASSERT_TRUE(validator.isValid(space->configuration(path.getState(i)), &report)) << i << ": " << report.message;
        ASSERT_TRUE(validator.isPathValid(space->configuration(path.getState(i)),
                                          space->configuration(path.getState(i + 1)), 0.005))
            << "segment " << i;
    }
}
