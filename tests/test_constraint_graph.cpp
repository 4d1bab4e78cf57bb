/* The graph layer: ConstraintGraph (states by priority, transitions, validation, leaves,
 * reachability / target sets, DOT export, TransitionProjector), GraphStateSpace and the
 * Manipulation-RRT planner on toy problems stated by equations (VectorFunction constraints on
 * small R^n spaces, no robot), with expected values computed by hand. */
#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/graph/ConstraintGraph.h>
#include <ompl_manip/graph/GraphStateSpace.h>
#include <ompl_manip/planners/MRRT.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <sstream>

using namespace ompl_manip;
namespace ob = ompl::base;
using testing::HasSubstr;
using Vec = Eigen::VectorXd;

namespace
{
    using ConfigurationSpacePtr = std::shared_ptr<model::ConfigurationSpace>;
    using ConstraintPtr = std::shared_ptr<constraints::Constraint>;

    /* R^n with bounds [lo, hi] on every coordinate. */
    ConfigurationSpacePtr box(int n, double lo = -1.0, double hi = 1.0)
    {
        auto s = std::make_shared<model::ConfigurationSpace>();
        s->addRealVector("q", Vec::Constant(n, lo), Vec::Constant(n, hi));
        return s;
    }

    /* f(q) = a·q - b (one row), a linear function: Jacobian a, Lipschitz constant 0. */
    ConstraintPtr linear(const std::string &name, const Vec &a, double b = 0.0,
                         constraints::ComparisonType comparison = constraints::ComparisonType::Equal)
    {
        const int n = static_cast<int>(a.size());
        auto f = std::make_shared<constraints::VectorFunction>(
            name, n, 1, [a, b](const Eigen::Ref<const Vec> &q, Eigen::Ref<Vec> v) { v[0] = a.dot(q) - b; },
            [a](const Eigen::Ref<const Vec> &, Eigen::Ref<Eigen::MatrixXd> J) { J.row(0) = a.transpose(); }, 0.0);
        return std::make_shared<constraints::Constraint>(f, std::vector<bool>{}, comparison);
    }

    /* f(q) = q_i - b. */
    ConstraintPtr coordinate(const std::string &name, int n, int i, double b = 0.0)
    {
        return linear(name, Vec::Unit(n, i), b);
    }

    /* f(q) = ‖q‖² - b: Jacobian 2qᵀ, Lipschitz constant 2. */
    ConstraintPtr squaredNorm(const std::string &name, int n, double b = 0.0)
    {
        auto f = std::make_shared<constraints::VectorFunction>(
            name, n, 1, [b](const Eigen::Ref<const Vec> &q, Eigen::Ref<Vec> v) { v[0] = q.squaredNorm() - b; },
            [](const Eigen::Ref<const Vec> &q, Eigen::Ref<Eigen::MatrixXd> J) { J.row(0) = 2.0 * q.transpose(); },
            2.0);
        return std::make_shared<constraints::Constraint>(f);
    }

    constraints::ConstraintSet setOf(std::initializer_list<ConstraintPtr> list)
    {
        constraints::ConstraintSet s;
        for (const auto &c : list)
            s.add(c);
        return s;
    }

    Vec v2(double x, double y)
    {
        return (Vec(2) << x, y).finished();
    }
    Vec v3(double x, double y, double z)
    {
        return (Vec(3) << x, y, z).finished();
    }
    Vec v4(double x, double y, double z, double w)
    {
        return (Vec(4) << x, y, z, w).finished();
    }

    /* The message of the std::invalid_argument thrown by f ("" and a test failure if none). */
    std::string thrownMessage(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        catch (const std::exception &e)
        {
            ADD_FAILURE() << "expected std::invalid_argument, got another exception: " << e.what();
            return e.what();
        }
        ADD_FAILURE() << "expected std::invalid_argument, nothing thrown";
        return "";
    }

    // ------------------------------------------------------------------ planning toys

    using Validity = std::function<bool(const Vec &)>;

    /* The crossed-foliation toy of the plane: one state (the whole square), two foliations: moves
       "along y" (vertical lines, the leaf is x) and moves "along a diagonal" (direction (1, -1), the
       leaf is x + y), and their crossed-foliation copies. Every iteration projects the same random
       configuration onto a leaf of each component, but the projections onto two different leaves
       of one foliation share no leaf of the other (their x, or their x + y, differ by the
       difference of the leaves): without crossed foliation the start and goal trees almost surely
       never meet. (With axis-aligned foliations they would: the projections of one random point
       onto x = a and x = b share their y.) */
    struct CrossedPlane
    {
        ConfigurationSpacePtr cs = box(2);
        graph::ConstraintGraphPtr graph = std::make_shared<graph::ConstraintGraph>(cs);
        int free, alongY, diagonal, alongYCrossed, diagonalCrossed;

        CrossedPlane()
        {
            free = graph->addState("free");
            alongY = graph->addTransition("along y", free, free, free, setOf({coordinate("x", 2, 0)}));
            diagonal = graph->addTransition("along a diagonal", free, free, free, setOf({linear("x + y", v2(1, 1))}));
            alongYCrossed = graph->addCrossedFoliationTransition("along y to a reached diagonal", alongY, diagonal);
            diagonalCrossed = graph->addCrossedFoliationTransition("along a diagonal to a reached x", diagonal, alongY);
        }
        /* Configurations near the bounds are invalid: a target projection clamped into the bounds
           lands on the boundary, where x = ±1 is a leaf both trees would share. */
        Validity frame = [](const Vec &q) { return q.cwiseAbs().maxCoeff() < 0.9; };
        /* The leaf value a segment of transition t keeps, computed by hand. */
        double kept(int t, const Vec &q) const
        {
            return (t == alongY || t == alongYCrossed) ? q[0] : q[0] + q[1];
        }
    };

    /* S0 = the line y = 0, S1 = the line x = 0.5 (higher priority), W1 = their intersection as a
       way-point state; S0 reaches S1 only through the way-point chain S0 -> W1 -> S1. */
    struct WaypointLines
    {
        ConfigurationSpacePtr cs = box(2);
        graph::ConstraintGraphPtr graph = std::make_shared<graph::ConstraintGraph>(cs);
        ConstraintPtr onY0 = coordinate("y = 0", 2, 1), onX5 = coordinate("x = 0.5", 2, 0, 0.5);
        int s1, s0, w1, loop0, loop1, toW1, toS1, chain;

        WaypointLines()
        {
            s1 = graph->addState("S1", setOf({onX5}));
            s0 = graph->addState("S0", setOf({onY0}));
            w1 = graph->addState("W1", setOf({onY0, onX5}), true);
            loop0 = graph->addTransition("slide on S0", s0, s0, s0);
            loop1 = graph->addTransition("slide on S1", s1, s1, s1);
            toW1 = graph->addTransition("S0 to W1", s0, w1, s0);
            toS1 = graph->addTransition("W1 to S1", w1, s1, s1);
            chain = graph->addWaypointTransition("S0 to S1 through W1", {toW1, toS1});
        }
    };

    struct Planning
    {
        graph::GraphStateSpacePtr space;
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        std::shared_ptr<planners::MRRT> planner;
        Validity valid;
        Vec start, goal;

        Planning(const graph::ConstraintGraphPtr &graph, const Vec &start_, const Vec &goal_,
                 Validity validity = nullptr, bool crossedFoliation = true,
                 constraints::SolverSettings solver = constraints::SolverSettings())
          : valid(validity ? std::move(validity) : Validity([](const Vec &) { return true; }))
          , start(start_)
          , goal(goal_)
        {
            space = std::make_shared<graph::GraphStateSpace>(graph, projection::ProjectorType::Progressive,
                                                             projection::ProjectorSettings(), solver);
            si = std::make_shared<ob::SpaceInformation>(space);
            auto sp = space;
            auto check = valid;
            si->setStateValidityChecker([sp, check](const ob::State *s) { return check(Vec(sp->configuration(s))); });
            graph::GraphStateSpace::installMotionValidator(si);
            si->setup();
            pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<> s(space), g(space);
            space->configuration(s.get()) = start;
            space->configuration(g.get()) = goal;
            pdef->setStartAndGoalStates(s, g);
            planner = std::make_shared<planners::MRRT>(si);
            planner->setCrossedFoliation(crossedFoliation);
            // Unlimited extensions (the thesis's): on these linear toys, fixed-length steps along
            // straight leaves put both trees on one lattice of leaves (x = x0 + k·step), which
            // would connect them without crossed-foliation transitions.
            planner->setRange(1e9);
            planner->setProblemDefinition(pdef);
            planner->setup();
        }

        ob::PlannerStatus solve(double seconds)
        {
            // MRRT overrides solve(ptc) only (as OMPL's planners do): the timed overload is the base's.
            ob::Planner &base = *planner;
            return base.solve(seconds);
        }
    };

    const planners::TransitionEdge *transitionEdge(const ob::PlannerData &data, unsigned int from, unsigned int to)
    {
        return dynamic_cast<const planners::TransitionEdge *>(&data.getEdge(from, to));
    }

    /* Everything a solution of MRRT must be, checked against the graph and by hand:
       - each segment, densified along its own continuous projection, is admitted by its
         transition (Def. 3.3) in generation order (a reversed segment, reversed back);
       - each point of it is collision-free;
       - consecutive segments share their endpoints, the first starts at the start, the last ends
         at the goal;
       - the densified path is continuous and the PathGeometric runs from the start to the goal. */
    void checkSolution(Planning &p, double step = 0.02)
    {
        const auto &g = p.space->graph();
        const auto &cs = p.space->configurationSpace();
        ASSERT_TRUE(p.pdef->hasSolution());
        const auto &mp = p.planner->manipulationPath();
        ASSERT_TRUE(mp);
        ASSERT_FALSE(mp->empty());
        constraints::FunctionWorkspace ws;
        const auto &segments = mp->segments();
        for (std::size_t k = 0; k < segments.size(); ++k)
        {
            const auto &s = segments[k];
            SCOPED_TRACE("segment " + std::to_string(k) + " '" + s.name + "'" + (s.reversed ? " (reversed)" : ""));
            ASSERT_GE(s.transition, 0);
            ASSERT_LT(s.transition, static_cast<int>(g.transitionCount()));
            EXPECT_EQ(s.name, g.transition(s.transition).name);
            EXPECT_FALSE(g.transition(s.transition).isWaypoint()) << "a segment follows a chain, not its parts";
            ASSERT_GE(s.points.size(), 2u);
            // Densify in generation order along the segment's projected path (leaf from its first IP).
            std::vector<Vec> dense{s.points.front()};
            Vec q(cs.nq());
            for (std::size_t i = 1; i < s.points.size(); ++i)
            {
                const int n = std::max(1, static_cast<int>(std::ceil(cs.distance(s.points[i - 1], s.points[i]) / step)));
                for (int j = 1; j < n; ++j)
                {
                    ASSERT_TRUE(p.space->interpolateAlong(s.transition, s.points.front(), s.points[i - 1], s.points[i],
                                                          static_cast<double>(j) / n, q));
                    dense.push_back(q);
                }
                dense.push_back(s.points[i]);
            }
            EXPECT_TRUE(g.admits(s.transition, dense, ws, 2e-4)) << "segment not admitted by its transition";
            // The leaf recorded with the segment is the transition's T.f at the generating start.
            const Vec leaf = g.leafOf(s.transition, s.points.front(), ws);
            ASSERT_EQ(s.leaf.size(), leaf.size());
            EXPECT_LT((s.leaf - leaf).norm(), 1e-9);
            for (std::size_t i = 0; i < dense.size(); ++i)
                EXPECT_TRUE(p.valid(dense[i])) << "point " << i << " in collision: " << dense[i].transpose();
            if (k > 0)
            {
                EXPECT_LT(cs.distance(segments[k - 1].last(), s.first()), 1e-9) << "segments do not join";
            }
        }
        EXPECT_LT(cs.distance(segments.front().first(), p.start), 1e-9);
        EXPECT_LT(cs.distance(segments.back().last(), p.goal), 1e-9);

        // Densified manipulation path: continuous, labelled, collision-free.
        // (One state when the start is a goal: a configuration is not repeated.)
        const auto dense = mp->densify(step);
        ASSERT_GE(dense.size(), 1u);
        EXPECT_LT(cs.distance(dense.front().q, p.start), 1e-9);
        EXPECT_LT(cs.distance(dense.back().q, p.goal), 1e-9);
        for (std::size_t i = 1; i < dense.size(); ++i)
        {
            EXPECT_LT(cs.distance(dense[i - 1].q, dense[i].q), 2.0 * step) << "jump at densified state " << i;
            EXPECT_GE(dense[i].segment, dense[i - 1].segment);
            EXPECT_EQ(dense[i].transition, segments[static_cast<std::size_t>(dense[i].segment)].transition);
        }

        auto *path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        ASSERT_NE(path, nullptr);
        ASSERT_GE(path->getStateCount(), 1u);
        EXPECT_TRUE(path->check());
        EXPECT_LT(cs.distance(p.space->configuration(path->getState(0)), p.start), 1e-9);
        EXPECT_LT(cs.distance(p.space->configuration(path->getState(path->getStateCount() - 1)), p.goal), 1e-9);
        for (std::size_t i = 0; i < path->getStateCount(); ++i)
        {
            EXPECT_TRUE(p.si->isValid(path->getState(i))) << "PathGeometric state " << i;
            EXPECT_GE(p.space->graphStateOf(path->getState(i)), 0) << "PathGeometric state " << i;
        }
    }

    /* Leaves are compared within the solver tolerance: with the default 1e-4, two of the many
       random leaves of two trees soon coincide within it (a birthday problem), and a node lands in
       a point-like state by chance. The linear toys converge to any tolerance: a tight one keeps
       random leaves apart. */
    constraints::SolverSettings exactSolver()
    {
        constraints::SolverSettings s;
        s.tolerance = 1e-10;
        return s;
    }

    /* Fixed seeds; SEED_OFFSET=k in the environment shifts them all, to check by hand that the
       planning tests do not depend on one lucky seed. */
    void seed(unsigned int n)
    {
        ompl::RNG::setSeed(n + (getenv("SEED_OFFSET") ? atoi(getenv("SEED_OFFSET")) : 0));
    }

    class GraphPlanning : public testing::Test
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        }
    };
}  // namespace

// ====================================================================== ConstraintGraph

TEST(ConstraintGraph, StateOfFollowsPriorityAndIgnoresWaypointStates)
{
    auto cs = box(2);
    constraints::FunctionWorkspace ws;
    auto onY0 = coordinate("y = 0", 2, 1), onX0 = coordinate("x = 0", 2, 0), onX5 = coordinate("x = 0.5", 2, 0, 0.5);
    {
        graph::ConstraintGraph g(cs);
        const int horizontal = g.addState("horizontal", setOf({onY0}));
        const int vertical = g.addState("vertical", setOf({onX0}));
        const int waypoint = g.addState("way-point x = 0.5", setOf({onX5}), true);
        EXPECT_EQ(g.stateCount(), 3u);
        EXPECT_EQ(g.findState("vertical"), vertical);
        EXPECT_EQ(g.findState("nowhere"), -1);
        // (0, 0) is in both: the first added wins.
        EXPECT_EQ(g.stateOf(v2(0.0, 0.0), ws), horizontal);
        EXPECT_EQ(g.stateOf(v2(0.7, 0.0), ws), horizontal);
        EXPECT_EQ(g.stateOf(v2(0.0, -0.3), ws), vertical);
        // Within the tolerance, and just outside it.
        EXPECT_EQ(g.stateOf(v2(0.3, 5e-5), ws), horizontal);
        EXPECT_EQ(g.stateOf(v2(0.3, 5e-3), ws), -1);
        EXPECT_EQ(g.stateOf(v2(0.3, 5e-3), ws, 1e-2), horizontal);
        // In no state.
        EXPECT_EQ(g.stateOf(v2(0.2, 0.3), ws), -1);
        // In the way-point state only: contains() says yes, stateOf() ignores it.
        EXPECT_TRUE(g.contains(waypoint, v2(0.5, 0.3), ws));
        EXPECT_EQ(g.stateOf(v2(0.5, 0.3), ws), -1);
        // In the way-point state and a normal one: the normal one.
        EXPECT_EQ(g.stateOf(v2(0.5, 0.0), ws), horizontal);
    }
    {
        // The same states in the other order: the priority follows.
        graph::ConstraintGraph g(cs);
        const int waypoint = g.addState("way-point x = 0", setOf({onX0}), true);
        const int vertical = g.addState("vertical", setOf({onX0}));
        const int horizontal = g.addState("horizontal", setOf({onY0}));
        EXPECT_EQ(g.stateOf(v2(0.0, 0.0), ws), vertical);  // the way-point state, first, is skipped
        EXPECT_NE(g.stateOf(v2(0.0, 0.0), ws), waypoint);
        EXPECT_EQ(g.stateOf(v2(0.4, 0.0), ws), horizontal);
        // A state without constraints contains everything: below the others, it catches the rest.
        const int free = g.addState("free");
        EXPECT_EQ(g.stateOf(v2(0.2, 0.3), ws), free);
        EXPECT_EQ(g.stateOf(v2(0.0, 0.3), ws), vertical);
    }
}

TEST(ConstraintGraph, AddRejectsBadNamesIndicesAndWeights)
{
    auto cs = box(2);
    graph::ConstraintGraph g(cs);
    const int a = g.addState("A");
    g.addState("B");
    EXPECT_THAT(thrownMessage([&] { g.addState("A"); }), HasSubstr("'A' already exists"));
    EXPECT_THAT(thrownMessage([&] { g.addState(""); }), HasSubstr("empty state name"));
    // A dangling state index: the message names the transition, the role and the index.
    std::string m = thrownMessage([&] { g.addTransition("dangling", a, 5, a); });
    EXPECT_THAT(m, HasSubstr("'dangling'"));
    EXPECT_THAT(m, HasSubstr("destination"));
    EXPECT_THAT(m, HasSubstr("state 5"));
    EXPECT_THAT(m, HasSubstr("2 states"));
    m = thrownMessage([&] { g.addTransition("negative", -1, a, a); });
    EXPECT_THAT(m, HasSubstr("'negative' origin"));
    EXPECT_THAT(m, HasSubstr("state -1"));
    m = thrownMessage([&] { g.addTransition("in nowhere", a, a, 2); });
    EXPECT_THAT(m, HasSubstr("'in nowhere' state"));
    EXPECT_THAT(m, HasSubstr("state 2"));
    // By name.
    m = thrownMessage([&] { g.addTransition("by name", "A", "C", "A"); });
    EXPECT_THAT(m, HasSubstr("'by name'"));
    EXPECT_THAT(m, HasSubstr("unknown state 'C'"));
    // Weights.
    m = thrownMessage([&] { g.addTransition("negative weight", a, a, a, {}, -1.0); });
    EXPECT_THAT(m, HasSubstr("'negative weight'"));
    EXPECT_THAT(m, HasSubstr("weight"));
    thrownMessage([&] { g.addTransition("nan weight", a, a, a, {}, std::nan("")); });
    // Nothing was added by the failed calls.
    EXPECT_EQ(g.transitionCount(), 0u);
    const int t = g.addTransition("loop", "A", "A", "A");
    EXPECT_EQ(g.findTransition("loop"), t);
    EXPECT_EQ(g.findTransition("nothing"), -1);
    EXPECT_THAT(thrownMessage([&] { g.addTransition("loop", a, a, a); }), HasSubstr("'loop' already exists"));
    EXPECT_EQ(g.state(a).outgoing, std::vector<int>{t});
    EXPECT_THROW(graph::ConstraintGraph(nullptr), std::invalid_argument);
}

TEST(ConstraintGraph, ValidateNamesTheStateWithoutOutgoingTransition)
{
    auto cs = box(2);
    auto g = std::make_shared<graph::ConstraintGraph>(cs);
    EXPECT_THAT(thrownMessage([&] { g->validate(); }), HasSubstr("no state"));
    const int a = g->addState("A"), b = g->addState("B");
    g->addTransition("A to B", a, b, a);
    std::string m = thrownMessage([&] { g->validate(); });
    EXPECT_THAT(m, HasSubstr("state 'B'"));
    EXPECT_THAT(m, HasSubstr("no outgoing transition"));
    // GraphStateSpace validates the graph it is given.
    EXPECT_THROW(graph::GraphStateSpace space(g), std::invalid_argument);
    g->addTransition("B to A", b, a, b);
    EXPECT_NO_THROW(g->validate());
    EXPECT_NO_THROW(graph::GraphStateSpace space(g));

    // A way-point state may be left by internal transitions (the parts of its chain) only.
    auto h = std::make_shared<graph::ConstraintGraph>(cs);
    const int s = h->addState("S"), w = h->addState("W", {}, true), e = h->addState("E");
    const int sw = h->addTransition("S to W", s, w, s), we = h->addTransition("W to E", w, e, e);
    h->addTransition("E loop", e, e, e);
    h->addWaypointTransition("S to E", {sw, we});
    EXPECT_NO_THROW(h->validate());  // S has the chain; W, a way-point state, may use internal ones
    // Any other state needs a transition a planner can choose: here M's only exit is internal.
    auto m2 = std::make_shared<graph::ConstraintGraph>(cs);
    const int p = m2->addState("P"), mid = m2->addState("M"), q = m2->addState("Q");
    const int pm = m2->addTransition("P to M", p, mid, p), mq = m2->addTransition("M to Q", mid, q, q);
    m2->addTransition("Q loop", q, q, q);
    m2->addWaypointTransition("P to Q", {pm, mq});
    m = thrownMessage([&] { m2->validate(); });
    EXPECT_THAT(m, HasSubstr("state 'M'"));
    EXPECT_THAT(m, HasSubstr("internal"));
}

TEST(ConstraintGraph, ConstraintsOfTheWrongSizeAreRejectedWithTheSizes)
{
    auto cs = box(2);
    graph::ConstraintGraph g(cs);
    auto in3 = coordinate("z of R3", 3, 2);
    // A state constraint taking R^3 configurations in an R^2 graph.
    std::string m = thrownMessage([&] { g.addState("bad state", setOf({in3})); });
    EXPECT_THAT(m, HasSubstr("state 'bad state'"));
    EXPECT_THAT(m, HasSubstr("z of R3"));
    EXPECT_THAT(m, HasSubstr("size 3/3"));
    EXPECT_THAT(m, HasSubstr("2/2"));
    EXPECT_EQ(g.findState("bad state"), -1);
    // A parametrization constraint of the wrong size.
    const int a = g.addState("A");
    m = thrownMessage([&] { g.addTransition("bad transition", a, a, a, setOf({in3})); });
    EXPECT_THAT(m, HasSubstr("transition 'bad transition'"));
    EXPECT_THAT(m, HasSubstr("size 3/3"));
    EXPECT_THAT(m, HasSubstr("2/2"));
    EXPECT_EQ(g.transitionCount(), 0u);
    // The right size is accepted.
    EXPECT_NO_THROW(g.addTransition("good", a, a, a, setOf({coordinate("x", 2, 0)})));
    EXPECT_NO_THROW(g.validate());
}

TEST(ConstraintGraph, BrokenWaypointChainsAndCrossingsAreRejected)
{
    auto cs = box(2);
    graph::ConstraintGraph g(cs);
    const int a = g.addState("A"), w = g.addState("W", {}, true), b = g.addState("B"), c = g.addState("C");
    const int aw = g.addTransition("A to W", a, w, a);
    const int wb = g.addTransition("W to B", w, b, b);
    const int cb = g.addTransition("C to B", c, b, c);
    const int bb = g.addTransition("B loop", b, b, b, setOf({coordinate("x", 2, 0)}));
    // A to W ends in W, C to B starts in C.
    std::string m = thrownMessage([&] { g.addWaypointTransition("broken", {aw, cb}); });
    EXPECT_THAT(m, HasSubstr("'broken'"));
    EXPECT_THAT(m, HasSubstr("'A to W' ends in 'W'"));
    EXPECT_THAT(m, HasSubstr("'C to B' starts in 'C'"));
    m = thrownMessage([&] { g.addWaypointTransition("short", {aw}); });
    EXPECT_THAT(m, HasSubstr("'short'"));
    EXPECT_THAT(m, HasSubstr("at least 2"));
    m = thrownMessage([&] { g.addWaypointTransition("dangling", {aw, 17}); });
    EXPECT_THAT(m, HasSubstr("'dangling' element 1"));
    EXPECT_THAT(m, HasSubstr("transition 17"));
    // Nothing was made internal by the failed calls.
    EXPECT_FALSE(g.transition(aw).internal);
    EXPECT_FALSE(g.transition(cb).internal);
    const int chain = g.addWaypointTransition("A to B through W", {aw, wb});
    EXPECT_TRUE(g.transition(chain).isWaypoint());
    EXPECT_EQ(g.transition(chain).origin, a);
    EXPECT_EQ(g.transition(chain).destination, b);
    EXPECT_EQ(g.transition(chain).chain, (std::vector<int>{aw, wb}));
    EXPECT_TRUE(g.transition(aw).internal);
    EXPECT_TRUE(g.transition(wb).internal);
    m = thrownMessage([&] { g.addWaypointTransition("nested", {chain, bb}); });
    EXPECT_THAT(m, HasSubstr("'A to B through W' is itself a way-point transition"));
    // Crossed foliation: the crossing transition must exist and induce a foliation.
    m = thrownMessage([&] { g.addCrossedFoliationTransition("crossing nothing", bb, 42); });
    EXPECT_THAT(m, HasSubstr("'crossing nothing'"));
    EXPECT_THAT(m, HasSubstr("42"));
    m = thrownMessage([&] { g.addCrossedFoliationTransition("crossing a free move", bb, cb); });
    EXPECT_THAT(m, HasSubstr("'C to B'"));
    EXPECT_THAT(m, HasSubstr("no parametrization"));
    const int crossed = g.addCrossedFoliationTransition("B loop crossing itself", bb, bb);
    EXPECT_TRUE(g.transition(crossed).isCrossedFoliation());
    EXPECT_EQ(g.transition(crossed).crossing, bb);
    EXPECT_EQ(g.transition(crossed).origin, b);
    EXPECT_EQ(g.transition(crossed).state, b);
    g.addTransition("C loop", c, c, c);
    EXPECT_NO_THROW(g.validate());
}

TEST(ConstraintGraph, LeavesOfLinearAndCircularFoliations)
{
    auto cs = box(2);
    graph::ConstraintGraph g(cs);
    constraints::FunctionWorkspace ws;
    const int line = g.addState("on y = 0", setOf({coordinate("y = 0", 2, 1)}));
    const int free = g.addState("free");
    // Horizontal lines: the leaf is y.
    const int alongX = g.addTransition("along x", free, free, free, setOf({coordinate("y", 2, 1)}));
    // Circles around the origin: the leaf is x² + y².
    const int around = g.addTransition("around", line, free, free, setOf({squaredNorm("r2", 2)}));
    // Two parametrization constraints: the leaf is their values, concatenated in order.
    const int fixed = g.addTransition("fixed", free, free, free,
                                      setOf({coordinate("x + 0.1", 2, 0, -0.1), linear("x - 2y", v2(1, -2))}));
    // No parametrization: a single leaf (the empty vector).
    const int slide = g.addTransition("slide", line, line, line);

    Vec leaf = g.leafOf(alongX, v2(0.3, 0.7), ws);
    ASSERT_EQ(leaf.size(), 1);
    EXPECT_NEAR(leaf[0], 0.7, 1e-15);
    leaf = g.leafOf(around, v2(0.3, 0.4), ws);
    ASSERT_EQ(leaf.size(), 1);
    EXPECT_NEAR(leaf[0], 0.25, 1e-15);
    leaf = g.leafOf(fixed, v2(0.3, 0.4), ws);
    ASSERT_EQ(leaf.size(), 2);
    EXPECT_NEAR(leaf[0], 0.4, 1e-15);
    EXPECT_NEAR(leaf[1], 0.3 - 0.8, 1e-15);
    EXPECT_EQ(g.leafOf(slide, v2(0.3, 0.0), ws).size(), 0);

    EXPECT_TRUE(g.sameLeaf(alongX, v2(0.3, 0.7), v2(-0.5, 0.7), ws));
    EXPECT_FALSE(g.sameLeaf(alongX, v2(0.3, 0.7), v2(0.3, 0.6), ws));
    EXPECT_TRUE(g.sameLeaf(around, v2(0.3, 0.4), v2(0.0, -0.5), ws));
    EXPECT_TRUE(g.sameLeaf(around, v2(0.3, 0.4), v2(-0.4, 0.3), ws));
    EXPECT_FALSE(g.sameLeaf(around, v2(0.3, 0.4), v2(0.3, 0.5), ws));
    EXPECT_TRUE(g.sameLeaf(fixed, v2(0.3, 0.4), v2(0.3, 0.4), ws));
    EXPECT_FALSE(g.sameLeaf(fixed, v2(0.3, 0.4), v2(0.3, 0.3), ws));  // only the second value changes
    EXPECT_TRUE(g.sameLeaf(slide, v2(0.3, 0.0), v2(-0.9, 0.0), ws));

    const Vec quarter = (Vec(1) << 0.25).finished();
    EXPECT_TRUE(g.onLeaf(around, quarter, v2(0.0, -0.5), ws));
    EXPECT_TRUE(g.onLeaf(around, quarter, v2(0.0, 0.5 + 1e-6), ws));   // error 1e-6
    EXPECT_FALSE(g.onLeaf(around, quarter, v2(0.0, 0.5 + 1e-3), ws));  // error ≈ 1e-3
    EXPECT_TRUE(g.onLeaf(around, quarter, v2(0.0, 0.5 + 1e-3), ws, 1e-2));
    EXPECT_FALSE(g.onLeaf(around, quarter, v2(0.0, 0.6), ws));
    EXPECT_TRUE(g.onLeaf(fixed, v2(0.4, -0.5), v2(0.3, 0.4), ws));
    EXPECT_FALSE(g.onLeaf(fixed, v2(0.4, -0.4), v2(0.3, 0.4), ws));
    EXPECT_TRUE(g.onLeaf(slide, Vec(0), v2(0.7, 0.0), ws));

    // admits: starts in the origin, stays in the transition's state and on the start's leaf.
    std::vector<Vec> arc, spiral;
    for (int i = 0; i <= 20; ++i)
    {
        const double t = 2.0 * i / 20.0;
        arc.push_back(v2(0.5 * std::cos(t), 0.5 * std::sin(t)));
        spiral.push_back(v2((0.5 + 0.01 * i) * std::cos(t), (0.5 + 0.01 * i) * std::sin(t)));
    }
    EXPECT_TRUE(g.admits(around, arc, ws));
    EXPECT_FALSE(g.admits(around, spiral, ws)) << "the leaf changes along it";
    std::vector<Vec> notFromOrigin(arc.begin() + 1, arc.end());
    EXPECT_FALSE(g.admits(around, notFromOrigin, ws)) << "it does not start on y = 0";
    EXPECT_FALSE(g.admits(around, {}, ws));
    EXPECT_TRUE(g.admits(slide, {v2(-0.5, 0.0), v2(0.0, 0.0), v2(0.6, 0.0)}, ws));
    EXPECT_FALSE(g.admits(slide, {v2(-0.5, 0.0), v2(0.0, 0.1), v2(0.6, 0.0)}, ws)) << "it leaves the state";
    EXPECT_TRUE(g.admits(alongX, {v2(-0.5, 0.2), v2(0.9, 0.2)}, ws));
    EXPECT_FALSE(g.admits(alongX, {v2(-0.5, 0.2), v2(0.9, 0.2 + 1e-3)}, ws));
}

TEST(ConstraintGraph, ReachabilityAndTargetSetsMergeTheSameConstraintObject)
{
    // R^4, q = (x, y, z, w). A = {z = 0}, B = {z = 0, x = 0.5} (the same "z = 0" object).
    auto cs = box(4);
    graph::ConstraintGraph g(cs);
    auto onZ0 = coordinate("z = 0", 4, 2), onX5 = coordinate("x = 0.5", 4, 0, 0.5);
    auto y = coordinate("y", 4, 1), w = coordinate("w", 4, 3);
    const int a = g.addState("A", setOf({onZ0}));
    const int b = g.addState("B", setOf({onZ0, onX5}));
    // A copy of "z = 0" as another object (same function): not recognised as the same constraint.
    const int a2 = g.addState("A copy", setOf({std::make_shared<constraints::Constraint>(onZ0->function())}));
    const int t = g.addTransition("A to B", a, b, a, setOf({y}));
    const int u = g.addTransition("along w", a, a, a, setOf({w}));
    const int tc = g.addCrossedFoliationTransition("A to B at a reached w", t, u);
    const int t2 = g.addTransition("A copy to B", a2, b, a2, setOf({y}));
    g.addTransition("B loop", b, b, b);

    std::vector<std::size_t> param, crossing;
    auto r = g.reachabilitySet(t, &param);
    EXPECT_EQ(r.size(), 2u);  // z = 0, y
    EXPECT_EQ(r.rows(), 2);
    ASSERT_EQ(param.size(), 1u);
    EXPECT_EQ(r.constraint(param[0]), y);

    auto target = g.targetSet(t, &param, &crossing);
    EXPECT_EQ(target.size(), 3u);  // z = 0 (once), x = 0.5, y
    EXPECT_EQ(target.rows(), 3);
    ASSERT_EQ(param.size(), 1u);
    EXPECT_EQ(target.constraint(param[0]), y);
    EXPECT_TRUE(crossing.empty());
    int zCount = 0;
    for (std::size_t i = 0; i < target.size(); ++i)
        zCount += target.constraint(i) == onZ0 ? 1 : 0;
    EXPECT_EQ(zCount, 1);

    target = g.targetSet(tc, &param, &crossing);
    EXPECT_EQ(target.size(), 4u);  // z = 0, x = 0.5, y, w
    EXPECT_EQ(target.rows(), 4);
    ASSERT_EQ(param.size(), 1u);
    ASSERT_EQ(crossing.size(), 1u);
    EXPECT_EQ(target.constraint(param[0]), y);
    EXPECT_EQ(target.constraint(crossing[0]), w);

    target = g.targetSet(t2, &param, &crossing);
    EXPECT_EQ(target.size(), 4u);  // z = 0, x = 0.5, the copy of z = 0, y
    EXPECT_EQ(g.reachabilitySet(u, nullptr).size(), 2u);
    EXPECT_EQ(g.reachabilitySet(g.findTransition("B loop"), &param).size(), 2u);
    EXPECT_TRUE(param.empty());
}

TEST(TransitionProjector, ProjectTargetLandsOnDestinationStateAndLeaf)
{
    // The linear toy above: the target of "A to B" through q0 is {z = 0, x = 0.5, y = y(q0)}.
    auto cs = box(4);
    auto g = std::make_shared<graph::ConstraintGraph>(cs);
    auto onZ0 = coordinate("z = 0", 4, 2), onX5 = coordinate("x = 0.5", 4, 0, 0.5);
    const int a = g->addState("A", setOf({onZ0}));
    const int b = g->addState("B", setOf({onZ0, onX5}));
    const int t = g->addTransition("A to B", a, b, a, setOf({coordinate("y", 4, 1)}));
    const int u = g->addTransition("along w", a, a, a, setOf({coordinate("w", 4, 3)}));
    const int tc = g->addCrossedFoliationTransition("A to B at a reached w", t, u);
    g->addTransition("B loop", b, b, b);
    g->validate();
    constraints::FunctionWorkspace ws;

    const Vec q0 = v4(0.1, 0.3, 0.0, -0.6), qrand = v4(0.9, -0.4, 0.7, 0.2), qcross = v4(0.2, 0.1, 0.0, 0.8);
    {
        graph::TransitionProjector tp(*g, t);
        EXPECT_EQ(tp.transition(), t);
        tp.setLeafFrom(q0);
        Vec q = qrand;
        ASSERT_EQ(tp.projectTarget(q), constraints::SolverStatus::Success);
        // x and z set by B and A, y by the leaf of q0; w is not constrained and does not move.
        const Vec expected = v4(0.5, 0.3, 0.0, 0.2);
        EXPECT_LT((q - expected).norm(), 1e-6) << q.transpose();
        EXPECT_TRUE(g->contains(b, q, ws));
        EXPECT_TRUE(g->contains(a, q, ws));
        EXPECT_TRUE(g->onLeaf(t, g->leafOf(t, q0, ws), q, ws));
        EXPECT_EQ(g->stateOf(q, ws), a);  // A has priority over B
        // Another leaf.
        tp.setLeafFrom(v4(-0.3, -0.7, 0.0, 0.0));
        q = qrand;
        ASSERT_EQ(tp.projectTarget(q), constraints::SolverStatus::Success);
        EXPECT_LT((q - v4(0.5, -0.7, 0.0, 0.2)).norm(), 1e-6) << q.transpose();
    }
    {
        graph::TransitionProjector tp(*g, tc);
        tp.setLeafFrom(q0);
        tp.setCrossingLeafFrom(qcross);
        Vec q = qrand;
        ASSERT_EQ(tp.projectTarget(q), constraints::SolverStatus::Success);
        // The crossing leaf fixes w to the w of qcross.
        EXPECT_LT((q - v4(0.5, 0.3, 0.0, 0.8)).norm(), 1e-6) << q.transpose();
        EXPECT_TRUE(g->onLeaf(u, g->leafOf(u, qcross, ws), q, ws));
        EXPECT_TRUE(g->sameLeaf(t, q0, q, ws));
    }
}

TEST(TransitionProjector, ProjectPathStaysOnTheLeaf)
{
    // The unit sphere foliated by horizontal planes: a leaf is a circle of latitude.
    auto cs = box(3, -1.5, 1.5);
    auto g = std::make_shared<graph::ConstraintGraph>(cs);
    const int sphere = g->addState("sphere", setOf({squaredNorm("|q|^2 = 1", 3, 1.0)}));
    const int t = g->addTransition("along a latitude", sphere, sphere, sphere, setOf({coordinate("z", 3, 2)}));
    g->validate();
    graph::TransitionProjector tp(*g, t);
    constraints::FunctionWorkspace ws;
    const double z = 0.6, r = 0.8, a0 = -1.0, a1 = 1.2;
    const Vec q0 = v3(r * std::cos(a0), r * std::sin(a0), z), q1 = v3(r * std::cos(a1), r * std::sin(a1), z);
    tp.setLeafFrom(q0);

    auto checkOnLeaf = [&](const std::vector<Vec> &points, double lastAngle) {
        double previous = a0 - 1e-9;
        Vec q(3);
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            const Vec &p = points[i];
            EXPECT_NEAR(p.squaredNorm(), 1.0, 2e-4) << "IP " << i;
            EXPECT_NEAR(p[2], z, 2e-4) << "IP " << i;
            const double angle = std::atan2(p[1], p[0]);
            EXPECT_GE(angle, previous - 1e-6) << "IP " << i << " goes back";
            EXPECT_LE(angle, lastAngle + 1e-6);
            previous = angle;
            if (i > 0)
                for (int k = 1; k < 10; ++k)
                {
                    ASSERT_TRUE(tp.pathProjector().interpolate(points[i - 1], p, k / 10.0, q));
                    EXPECT_NEAR(q.squaredNorm(), 1.0, 2e-4);
                    EXPECT_NEAR(q[2], z, 2e-4);
                    EXPECT_TRUE(g->admits(t, {q0, q}, ws, 2e-4));
                }
        }
    };

    projection::PathProjection path;
    ASSERT_TRUE(tp.projectPath(q0, q1, path));
    ASSERT_GE(path.points.size(), 2u);
    EXPECT_LT((path.points.front() - q0).norm(), 1e-12);
    EXPECT_LT((path.points.back() - q1).norm(), 1e-6);
    checkOnLeaf(path.points, a1);
    EXPECT_TRUE(g->admits(t, path.points, ws, 2e-4));

    // Toward a point off the leaf (z = 0): whatever is returned stays on the leaf z = 0.6.
    const Vec off = v3(std::cos(0.5), std::sin(0.5), 0.0);
    projection::PathProjection offPath;
    tp.projectPath(q0, off, offPath);
    ASSERT_GE(offPath.points.size(), 1u);
    checkOnLeaf(offPath.points, 0.5);
}

// ====================================================================== DOT export

TEST(ConstraintGraph, DotExportIsWellFormedAndNamesEverything)
{
    auto cs = box(2);
    graph::ConstraintGraph g(cs);
    const int free = g.addState("free");
    const int held = g.addState("grasp \"box\"", setOf({coordinate("x = 0.5", 2, 0, 0.5)}));
    const int pre = g.addState("pre{grasp}", setOf({coordinate("y = 0", 2, 1)}), true);
    const int tx = g.addTransition("along x", free, free, free, setOf({coordinate("y", 2, 1)}));
    const int ty = g.addTransition("along y", free, free, free, setOf({coordinate("x", 2, 0)}));
    g.addCrossedFoliationTransition("along x crossing", tx, ty);
    const int toPre = g.addTransition("approach", free, pre, free);
    const int grasp = g.addTransition("grasp {it}", pre, held, held);
    g.addWaypointTransition("approach then grasp", {toPre, grasp});
    g.addTransition("hold", held, held, held);
    g.addTransition("release", held, free, held);
    g.validate();

    const std::string dot = g.dot();
    std::ostringstream streamed;
    g.writeDot(streamed);
    EXPECT_EQ(dot, streamed.str());
    EXPECT_EQ(dot.rfind("digraph", 0), 0u) << dot;

    // Braces balanced outside quoted strings (names hold braces and quotes), quotes closed, the
    // graph closed last.
    int depth = 0, closings = 0;
    bool inQuote = false, negative = false;
    std::size_t closeAt = std::string::npos;
    for (std::size_t i = 0; i < dot.size(); ++i)
    {
        const char c = dot[i];
        if (inQuote)
        {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inQuote = false;
            continue;
        }
        if (c == '"')
            inQuote = true;
        else if (c == '{')
            ++depth;
        else if (c == '}' && --depth == 0)
        {
            ++closings;
            closeAt = i;
        }
        negative = negative || depth < 0;
    }
    EXPECT_FALSE(inQuote) << "unterminated quoted string";
    EXPECT_FALSE(negative) << "a '}' without its '{'";
    EXPECT_EQ(depth, 0) << dot;
    EXPECT_EQ(closings, 1) << "the graph is closed before its end";
    ASSERT_NE(closeAt, std::string::npos);
    EXPECT_EQ(dot.find_first_not_of(" \n", closeAt + 1), std::string::npos) << "text after the closing brace";

    // Every state is a node, every transition an edge, names quoted with DOT escapes.
    EXPECT_THAT(dot, HasSubstr("free"));
    EXPECT_THAT(dot, HasSubstr("grasp \\\"box\\\""));
    EXPECT_THAT(dot, HasSubstr("pre{grasp}"));
    for (std::size_t i = 0; i < g.transitionCount(); ++i)
        EXPECT_THAT(dot, HasSubstr(g.transition(static_cast<int>(i)).name));
    std::size_t arrows = 0;
    for (std::size_t at = dot.find("->"); at != std::string::npos; at = dot.find("->", at + 2))
        ++arrows;
    EXPECT_EQ(arrows, g.transitionCount());
    // One node statement per state (s0 [label=...], s1 [...], ...), the way-point state dashed.
    for (std::size_t i = 0; i < g.stateCount(); ++i)
        EXPECT_THAT(dot, HasSubstr("s" + std::to_string(i) + " [label="));
    const auto preLine = dot.substr(dot.find("s" + std::to_string(pre) + " [label="));
    EXPECT_THAT(preLine.substr(0, preLine.find('\n')), HasSubstr("dashed"));
    (void)held;
}

TEST(ConstraintGraph, DotLabelsBreakLinesWithDotEscapes)
{
    // The labels put the constraints of a state (and the state of a transition) on a second line.
    // In DOT, a line break in a label is the two characters \n; an escaped backslash \\n prints a
    // backslash and an n instead.
    // (A regression test: writeDot() once escaped the backslash of its own line breaks.)
    auto cs = box(2);
    graph::ConstraintGraph g(cs);
    const int a = g.addState("A", setOf({coordinate("y = 0", 2, 1)}));
    g.addTransition("loop", a, a, a);
    const std::string dot = g.dot();
    EXPECT_THAT(dot, HasSubstr("\"A\\ny = 0\"")) << dot;
    EXPECT_THAT(dot, testing::Not(HasSubstr("\\\\n"))) << dot;
}

// ====================================================================== GraphStateSpace

TEST_F(GraphPlanning, GraphStateSpaceLabelsStatesAndAdmitsMotionsOfTransitionsOnly)
{
    seed(31);
    CrossedPlane p;
    auto space = std::make_shared<graph::GraphStateSpace>(p.graph);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    graph::GraphStateSpace::installMotionValidator(si);
    si->setup();
    ob::ScopedState<> a(space), b(space), c(space);
    space->configuration(a.get()) = v2(-0.5, 0.2);
    space->configuration(b.get()) = v2(0.3, -0.6);  // same x + y: "along a diagonal"
    space->configuration(c.get()) = v2(0.3, 0.5);   // same x as b: "along y"; shares no leaf with a
    for (auto *s : {a.get(), b.get(), c.get()})
        EXPECT_EQ(space->labelState(s), p.free);
    EXPECT_EQ(space->admittingTransition(a.get(), b.get()), p.diagonal);
    EXPECT_EQ(space->admittingTransition(b.get(), c.get()), p.alongY);
    EXPECT_EQ(space->admittingTransition(a.get(), c.get()), -1);
    EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
    EXPECT_TRUE(si->checkMotion(b.get(), c.get()));
    EXPECT_FALSE(si->checkMotion(a.get(), c.get()));
    ob::ScopedState<> m(space);
    space->interpolate(a.get(), b.get(), 0.5, m.get());
    EXPECT_LT((Vec(space->configuration(m.get())) - v2(-0.1, -0.2)).norm(), 1e-6);

    // Samples lie in the graph state drawn.
    WaypointLines w;
    auto wspace = std::make_shared<graph::GraphStateSpace>(w.graph);
    wspace->setup();
    auto sampler = wspace->allocDefaultStateSampler();
    ob::ScopedState<> s(wspace);
    constraints::FunctionWorkspace ws;
    std::set<int> seen;
    for (int i = 0; i < 60; ++i)
    {
        sampler->sampleUniform(s.get());
        const int gs = s->as<graph::GraphStateSpace::StateType>()->graphState;
        ASSERT_GE(gs, 0);
        seen.insert(gs);
        EXPECT_TRUE(w.graph->contains(gs, wspace->configuration(s.get()), ws))
            << "sample " << i << " not in " << w.graph->state(gs).name;
    }
    EXPECT_EQ(seen.size(), 3u) << "every state, way-point states included, is drawn";
}

/* OMPL takes a motion and its reverse for one motion: PathSimplifier::shortcutPath checks s0 → s1 and,
   when s1 comes first on the path, keeps s1 → s0 without checking it; check() then walks it that way.
   The loop of S0 admits a → b (b, on x = 0.5, is labelled S1, which has no transition lying in S0), and
   no transition leaves S1 to reach a: b → a must still be the same motion, valid and interpolated on the
   same leaf. (A regression test: the validator once refused b → a, and a simplified MRRT path of the
   main job failed check().) */
TEST_F(GraphPlanning, GraphStateSpaceAdmitsTheReverseOfAnAdmittedMotion)
{
    WaypointLines w;
    auto space = std::make_shared<graph::GraphStateSpace>(w.graph);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    graph::GraphStateSpace::installMotionValidator(si);
    si->setup();
    ob::ScopedState<> a(space), b(space), x(space), y(space);
    space->configuration(a.get()) = v2(-0.5, 0.0);
    space->configuration(b.get()) = v2(0.5, 0.0);
    EXPECT_EQ(space->labelState(a.get()), w.s0);
    EXPECT_EQ(space->labelState(b.get()), w.s1);
    ASSERT_GE(space->admittingTransition(a.get(), b.get()), 0);
    EXPECT_EQ(space->admittingTransition(b.get(), a.get()), -1) << "the graph has no transition from S1 into S0";
    EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
    EXPECT_TRUE(si->checkMotion(b.get(), a.get())) << "the reverse of an admitted motion";
    EXPECT_EQ(space->motionTransition(b.get(), a.get()), space->motionTransition(a.get(), b.get()));
    constraints::FunctionWorkspace ws;
    for (const double t : {0.25, 0.5, 0.8})
    {
        space->interpolate(a.get(), b.get(), 1.0 - t, x.get());
        space->interpolate(b.get(), a.get(), t, y.get());
        EXPECT_LT((Vec(space->configuration(x.get())) - Vec(space->configuration(y.get()))).norm(), 1e-9) << t;
        EXPECT_TRUE(w.graph->contains(w.s0, space->configuration(y.get()), ws, 1e-6)) << t;
        EXPECT_TRUE(si->checkMotion(b.get(), y.get())) << t;
        EXPECT_TRUE(si->checkMotion(y.get(), a.get())) << t;
    }
    // As PathSimplifier::shortcutPath leaves it.
    ompl::geometric::PathGeometric path(si);
    path.append(b.get());
    path.append(a.get());
    EXPECT_TRUE(path.check());
}

// ====================================================================== MRRT

TEST_F(GraphPlanning, MrrtNeedsCrossedFoliationToJoinGenericLeaves)
{
    const Vec start = v2(-0.6, -0.4), goal = v2(0.5, 0.7);
    const auto exact = exactSolver();
    {
        seed(41);
        CrossedPlane p;
        Planning pl(p.graph, start, goal, p.frame, false, exact);
        EXPECT_FALSE(pl.planner->getCrossedFoliation());
        EXPECT_EQ(pl.solve(0.3), ob::PlannerStatus::TIMEOUT);
        EXPECT_FALSE(pl.pdef->hasSolution());
        EXPECT_FALSE(pl.planner->manipulationPath());
        const auto &stats = pl.planner->transitionStatistics();
        EXPECT_EQ(stats[static_cast<std::size_t>(p.alongYCrossed)].attempts, 0u);
        EXPECT_EQ(stats[static_cast<std::size_t>(p.diagonalCrossed)].attempts, 0u);
        EXPECT_GT(stats[static_cast<std::size_t>(p.alongY)].successes, 0u);
        EXPECT_GT(stats[static_cast<std::size_t>(p.diagonal)].successes, 0u);
        EXPECT_GE(pl.planner->componentCount(), 2u);
    }
    {
        seed(42);
        CrossedPlane p;
        Planning pl(p.graph, start, goal, p.frame, true, exact);
        // The declared parameter reaches the same switch.
        pl.planner->params().setParam("crossed_foliation", "1");
        EXPECT_TRUE(pl.planner->getCrossedFoliation());
        ASSERT_EQ(pl.solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
        const auto &stats = pl.planner->transitionStatistics();
        EXPECT_GT(stats[static_cast<std::size_t>(p.alongYCrossed)].successes +
                      stats[static_cast<std::size_t>(p.diagonalCrossed)].successes,
                  0u);
        checkSolution(pl);
        // Hand check of the toy: "along y" keeps x, "along a diagonal" keeps x + y (crossed copies too).
        bool crossedSegment = false;
        for (const auto &s : pl.planner->manipulationPath()->segments())
        {
            crossedSegment = crossedSegment || s.transition == p.alongYCrossed || s.transition == p.diagonalCrossed;
            for (const auto &q : s.points)
                EXPECT_NEAR(p.kept(s.transition, q), p.kept(s.transition, s.points.front()), 1e-6) << s.name;
        }
        EXPECT_TRUE(crossedSegment) << "solved without a crossed-foliation segment";
    }
}

namespace
{
    /* R^3, A = the plane z = 0 with moves along x (leaf y), along y (leaf x) and "along x to a
       reached x" crossing "along y". The goal is the only node of its component and can never
       move (its state has one transition that fixes everything; no transition leads to it):
       - goalInA: the goal's state is the point (0.5, 0.5, 0), inside A, so the goal's component
         has reached exactly one leaf of "along y": x = 0.5;
       - otherwise: the goal's state is a point of z = 0.5, outside A: the goal's component has
         reached no leaf of "along y". */
    struct CrossingRule
    {
        ConfigurationSpacePtr cs = box(3);
        graph::ConstraintGraphPtr graph = std::make_shared<graph::ConstraintGraph>(cs);
        int goalState, plane, alongX, alongY, crossed, stay;
        Vec start = v3(-0.5, -0.5, 0.0), goal;

        explicit CrossingRule(bool goalInA)
        {
            goal = goalInA ? v3(0.5, 0.5, 0.0) : v3(0.5, 0.5, 0.5);
            goalState = graph->addState("goal point", setOf({coordinate("x = 0.5", 3, 0, 0.5),
                                                             coordinate("y = 0.5", 3, 1, 0.5),
                                                             coordinate("z = goal", 3, 2, goal[2])}));
            plane = graph->addState("z = 0", setOf({coordinate("z = 0", 3, 2)}));
            alongX = graph->addTransition("along x", plane, plane, plane, setOf({coordinate("y", 3, 1)}));
            alongY = graph->addTransition("along y", plane, plane, plane, setOf({coordinate("x", 3, 0)}));
            crossed = graph->addCrossedFoliationTransition("along x to a reached x", alongX, alongY);
            stay = graph->addTransition("stay", goalState, goalState, goalState);
        }
    };
}  // namespace

TEST_F(GraphPlanning, MrrtCrossedFoliationDrawsOnlyLeavesOfOtherComponents)
{
    {
        // The other component has no leaf of the crossing foliation: every crossed-foliation
        // extension fails, although the start's own component has reached many leaves.
        seed(51);
        CrossingRule r(false);
        Planning pl(r.graph, r.start, r.goal, nullptr, true, exactSolver());
        pl.planner->setTransitionWeights("along x=1;along y=1;along x to a reached x=2");
        EXPECT_EQ(pl.solve(0.3), ob::PlannerStatus::TIMEOUT);
        const auto &st = pl.planner->transitionStatistics()[static_cast<std::size_t>(r.crossed)];
        EXPECT_GT(st.attempts, 0u);
        EXPECT_EQ(st.projectionFailures, st.attempts);
        EXPECT_EQ(st.successes, 0u);
        ob::PlannerData data(pl.si);
        pl.planner->getPlannerData(data);
        std::set<double> ownLeaves;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
            if (data.getVertex(i).getTag() == r.plane)
                ownLeaves.insert(pl.space->configuration(data.getVertex(i).getState())[0]);
        EXPECT_GT(ownLeaves.size(), 2u) << "the start's component reached leaves of its own";
        for (unsigned int i = 0; i < data.numVertices(); ++i)
        {
            std::vector<unsigned int> out;
            data.getEdges(i, out);
            for (unsigned int j : out)
            {
                const auto *e = transitionEdge(data, i, j);
                ASSERT_NE(e, nullptr);
                EXPECT_NE(e->transition, r.crossed) << "a crossed-foliation edge with no leaf to cross";
            }
        }
    }
    {
        // The other component has reached x = 0.5 only: every crossed-foliation edge goes along its
        // leaf y = y(start of the edge) to x = 0.5, never to one of the start component's own x.
        seed(52);
        CrossingRule r(true);
        Planning pl(r.graph, r.start, r.goal, nullptr, true, exactSolver());
        pl.planner->setTransitionWeights("along x to a reached x=2");
        EXPECT_EQ(pl.solve(0.3), ob::PlannerStatus::TIMEOUT);  // nothing leads into the goal's state
        const auto &st = pl.planner->transitionStatistics()[static_cast<std::size_t>(r.crossed)];
        EXPECT_GT(st.successes, 0u);
        ob::PlannerData data(pl.si);
        pl.planner->getPlannerData(data);
        std::size_t crossedEdges = 0;
        std::set<long> ownLeaves;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
        {
            const Vec qi = pl.space->configuration(data.getVertex(i).getState());
            if (data.getVertex(i).getTag() == r.plane)
                ownLeaves.insert(std::lround(qi[0] * 1e4));
            std::vector<unsigned int> out;
            data.getEdges(i, out);
            for (unsigned int j : out)
            {
                const auto *e = transitionEdge(data, i, j);
                ASSERT_NE(e, nullptr);
                if (e->transition != r.crossed)
                    continue;
                ++crossedEdges;
                EXPECT_EQ(e->name, "along x to a reached x");
                const Vec qj = pl.space->configuration(data.getVertex(j).getState());
                EXPECT_NEAR(qj[0], 0.5, 1e-4) << "a crossed-foliation edge ends on x = " << qj[0];
                EXPECT_NEAR(qj[1], qi[1], 1e-4) << "it left its leaf of 'along x'";
                EXPECT_NEAR(qj[2], 0.0, 1e-4);
            }
        }
        EXPECT_GT(crossedEdges, 0u);
        EXPECT_GT(ownLeaves.size(), 3u) << "the start's component reached leaves of its own";
    }
}

TEST_F(GraphPlanning, MrrtWaypointChainMakesOneNodePerIntermediateState)
{
    seed(61);
    WaypointLines w;
    Planning pl(w.graph, v2(-0.5, 0.0), v2(0.5, 0.7));
    constraints::FunctionWorkspace ws;
    ASSERT_EQ(w.graph->stateOf(pl.start, ws), w.s0);
    ASSERT_EQ(w.graph->stateOf(pl.goal, ws), w.s1);
    ASSERT_EQ(pl.solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
    checkSolution(pl);

    // Planner data: nodes in W1 exist, each is (0.5, 0), reached by "S0 to W1" from a node of S0 and
    // left by "W1 to S1" toward a node of S1.
    ob::PlannerData data(pl.si);
    pl.planner->getPlannerData(data);
    std::size_t inW1 = 0;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
    {
        const int tag = data.getVertex(i).getTag();
        ASSERT_GE(tag, 0);
        ASSERT_LT(tag, static_cast<int>(w.graph->stateCount()));
        const Vec qi = pl.space->configuration(data.getVertex(i).getState());
        EXPECT_TRUE(w.graph->contains(tag, qi, ws)) << "vertex " << i << " not in its tag's state";
        std::vector<unsigned int> out;
        data.getEdges(i, out);
        for (unsigned int j : out)
        {
            const auto *e = transitionEdge(data, i, j);
            ASSERT_NE(e, nullptr);
            EXPECT_NE(e->transition, w.chain) << "edges are labelled with the chain's parts";
            const int tj = data.getVertex(j).getTag();
            if (e->transition == w.toW1)
            {
                EXPECT_EQ(tag, w.s0);
                EXPECT_EQ(tj, w.w1);
            }
            if (e->transition == w.toS1)
            {
                EXPECT_EQ(tag, w.w1);
                EXPECT_EQ(tj, w.s1);
            }
        }
        if (tag != w.w1)
            continue;
        ++inW1;
        EXPECT_LT((qi - v2(0.5, 0.0)).norm(), 1e-4);
    }
    EXPECT_GT(inW1, 0u) << "no node in the way-point state";

    // The solution goes S0 -> W1 -> S1 with the chain's transitions, in that order.
    const auto &segments = pl.planner->manipulationPath()->segments();
    std::vector<int> transitions;
    for (const auto &s : segments)
        transitions.push_back(s.transition);
    const auto first = std::find(transitions.begin(), transitions.end(), w.toW1);
    ASSERT_NE(first, transitions.end()) << "the chain is not in the solution";
    ASSERT_NE(first + 1, transitions.end());
    EXPECT_EQ(*(first + 1), w.toS1);
    EXPECT_EQ(std::count(transitions.begin(), transitions.end(), w.toW1), 1);
    EXPECT_EQ(std::count(transitions.begin(), transitions.end(), w.toS1), 1);
    const std::size_t k = static_cast<std::size_t>(first - transitions.begin());
    EXPECT_FALSE(segments[k].reversed);
    EXPECT_FALSE(segments[k + 1].reversed);
    EXPECT_TRUE(w.graph->contains(w.w1, segments[k].last(), ws));
    for (std::size_t i = 0; i < k; ++i)
        EXPECT_EQ(segments[i].transition, w.loop0);
    for (std::size_t i = k + 2; i < segments.size(); ++i)
        EXPECT_EQ(segments[i].transition, w.loop1);
    const auto &stats = pl.planner->transitionStatistics();
    EXPECT_GT(stats[static_cast<std::size_t>(w.chain)].attempts, 0u);
    EXPECT_EQ(stats[static_cast<std::size_t>(w.toW1)].attempts, 0u) << "parts of the chain are not chosen alone";
}

TEST_F(GraphPlanning, MrrtSolvesAroundAWallWithAdmissibleSegments)
{
    // A wall |x| ≤ 0.15, y ≤ 0 between start and goal: the path must pass above it.
    seed(71);
    CrossedPlane p;
    auto wall = [](const Vec &q) { return !(std::abs(q[0]) <= 0.15 && q[1] <= 0.0); };
    Planning pl(p.graph, v2(-0.6, -0.4), v2(0.6, -0.4), wall);
    ASSERT_EQ(pl.solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
    checkSolution(pl, 0.01);
    bool above = false;
    for (const auto &c : pl.planner->manipulationPath()->densify(0.01))
        above = above || (std::abs(c.q[0]) <= 0.15 && c.q[1] > 0.0);
    EXPECT_TRUE(above) << "the path went through the wall";
}

TEST_F(GraphPlanning, MrrtTimesOutOnAnUnreachableLeaf)
{
    // Only moves along x: y never changes, and the goal is on another horizontal line.
    seed(81);
    auto cs = box(2);
    auto g = std::make_shared<graph::ConstraintGraph>(cs);
    const int free = g->addState("free");
    g->addTransition("along x", free, free, free, setOf({coordinate("y", 2, 1)}));
    Planning pl(g, v2(-0.5, -0.5), v2(0.5, 0.5));
    EXPECT_EQ(pl.solve(0.3), ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(pl.pdef->hasSolution());
    EXPECT_FALSE(pl.planner->manipulationPath());
    EXPECT_GT(pl.planner->nodeCount(), 2u);
    // Every node is on the start's or the goal's line.
    ob::PlannerData data(pl.si);
    pl.planner->getPlannerData(data);
    for (unsigned int i = 0; i < data.numVertices(); ++i)
    {
        const double y = pl.space->configuration(data.getVertex(i).getState())[1];
        EXPECT_TRUE(std::abs(y + 0.5) < 1e-4 || std::abs(y - 0.5) < 1e-4) << "vertex " << i << " at y = " << y;
    }
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
}

TEST_F(GraphPlanning, MrrtReportsInvalidStartsAndGoals)
{
    auto cs = box(2);
    auto line = std::make_shared<graph::ConstraintGraph>(cs);
    const int onLine = line->addState("y = 0", setOf({coordinate("y = 0", 2, 1)}));
    line->addTransition("slide", onLine, onLine, onLine);
    {
        // The start satisfies no state.
        seed(91);
        Planning pl(line, v2(0.2, 0.3), v2(0.5, 0.0));
        EXPECT_EQ(pl.solve(0.3), ob::PlannerStatus::INVALID_START);
        EXPECT_FALSE(pl.pdef->hasSolution());
    }
    {
        // The start is in collision.
        seed(92);
        auto reject = [](const Vec &q) { return q[0] > -0.3; };
        Planning pl(line, v2(-0.5, 0.0), v2(0.5, 0.0), reject);
        EXPECT_EQ(pl.solve(0.3), ob::PlannerStatus::INVALID_START);
        EXPECT_FALSE(pl.pdef->hasSolution());
    }
    {
        // The goal satisfies no state.
        seed(93);
        Planning pl(line, v2(-0.5, 0.0), v2(0.5, 0.4));
        EXPECT_EQ(pl.solve(0.3), ob::PlannerStatus::INVALID_GOAL);
        EXPECT_FALSE(pl.pdef->hasSolution());
    }
    {
        // Control: the same line with valid ends is solved in one connection.
        seed(94);
        Planning pl(line, v2(-0.5, 0.0), v2(0.5, 0.0));
        ASSERT_EQ(pl.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
        checkSolution(pl);
    }
}

TEST_F(GraphPlanning, MrrtStartOnTheGoal)
{
    seed(95);
    CrossedPlane p;
    Planning pl(p.graph, v2(0.2, -0.3), v2(0.2, -0.3));
    ASSERT_EQ(pl.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    checkSolution(pl);
}

// ====================================================================== ManipulationPath

TEST(ManipulationPath, DensifiesReversedSegmentsBackward)
{
    CrossedPlane p;
    auto space = std::make_shared<graph::GraphStateSpace>(p.graph);
    space->setup();
    constraints::FunctionWorkspace ws;
    planners::ManipulationPath path(space);
    EXPECT_TRUE(path.empty());
    // Down x = 0.2 from y = 0.5 to y = -0.5, as the reverse of a motion generated upward; then along
    // the diagonal x + y = -0.3 to (0.5, -0.8).
    planners::ManipulationSegment up;
    up.transition = p.alongY;
    up.name = p.graph->transition(p.alongY).name;
    up.points = {v2(0.2, -0.5), v2(0.2, 0.5)};
    up.leaf = p.graph->leafOf(p.alongY, up.points.front(), ws);
    up.reversed = true;
    EXPECT_LT((up.first() - v2(0.2, 0.5)).norm(), 1e-15);
    EXPECT_LT((up.last() - v2(0.2, -0.5)).norm(), 1e-15);
    planners::ManipulationSegment diagonal;
    diagonal.transition = p.diagonal;
    diagonal.name = p.graph->transition(p.diagonal).name;
    diagonal.points = {v2(0.2, -0.5), v2(0.5, -0.8)};
    diagonal.leaf = p.graph->leafOf(p.diagonal, diagonal.points.front(), ws);
    path.append(up);
    path.append(diagonal);
    EXPECT_NEAR(path.length(), 1.0 + 0.3 * std::sqrt(2.0), 1e-12);

    const auto dense = path.densify(0.1);
    // 10 steps down x = 0.2, then ceil(0.4243 / 0.1) = 5 along the diagonal (the joint once).
    ASSERT_EQ(dense.size(), 16u);
    for (std::size_t i = 0; i <= 10; ++i)
    {
        EXPECT_EQ(dense[i].segment, 0);
        EXPECT_EQ(dense[i].transition, p.alongY);
        EXPECT_LT((dense[i].q - v2(0.2, 0.5 - 0.1 * static_cast<double>(i))).norm(), 1e-6) << i;
    }
    for (std::size_t i = 11; i < 16; ++i)
    {
        EXPECT_EQ(dense[i].segment, 1);
        EXPECT_EQ(dense[i].transition, p.diagonal);
        const double t = static_cast<double>(i - 10) / 5.0;
        EXPECT_LT((dense[i].q - v2(0.2 + 0.3 * t, -0.5 - 0.3 * t)).norm(), 1e-6) << i;
    }
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    const auto geometric = path.toPathGeometric(si, 0.1);
    ASSERT_EQ(geometric.getStateCount(), dense.size());
    for (std::size_t i = 0; i < dense.size(); ++i)
        EXPECT_LT((Vec(space->configuration(geometric.getState(i))) - dense[i].q).norm(), 1e-12);
    std::ostringstream csv;
    path.writeCsv(csv, 0.1);
    std::size_t lines = 0;
    for (char c : csv.str())
        lines += c == '\n' ? 1 : 0;
    EXPECT_EQ(lines, dense.size() + 1);
    EXPECT_EQ(csv.str().rfind("segment,transition,q0,q1\n", 0), 0u);
}

TEST_F(GraphPlanning, MrrtParametersAndClear)
{
    seed(96);
    CrossedPlane p;
    Planning pl(p.graph, v2(-0.6, -0.4), v2(0.5, 0.7), p.frame, true, exactSolver());
    auto &params = pl.planner->params();
    for (const char *name : {"range", "crossed_foliation", "connection_attempts", "projector", "transition_weights"})
        EXPECT_TRUE(params.hasParam(name)) << name;
    EXPECT_TRUE(params.setParam("range", "0.5"));
    EXPECT_DOUBLE_EQ(pl.planner->getRange(), 0.5);
    EXPECT_TRUE(params.setParam("connection_attempts", "3"));
    EXPECT_EQ(pl.planner->getConnectionAttempts(), 3u);
    EXPECT_TRUE(params.setParam("projector", "global"));
    EXPECT_EQ(pl.planner->getProjector(), "global");
    // Transition weights name transitions of the graph and are finite and >= 0.
    try
    {
        pl.planner->setTransitionWeights("along y=1;no such move=2");
        ADD_FAILURE() << "an unknown transition was accepted";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("'no such move'"));
    }
    try
    {
        pl.planner->setTransitionWeights("along y=-1");
        ADD_FAILURE() << "a negative weight was accepted";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("'along y'"));
        EXPECT_THAT(e.what(), HasSubstr("-1"));
    }
    pl.planner->setTransitionWeights("");
    pl.planner->setup();

    ob::PlannerData before(pl.si);
    pl.planner->getPlannerData(before);  // nothing planned yet: no crash, no vertex
    EXPECT_EQ(before.numVertices(), 0u);

    ASSERT_EQ(pl.solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
    checkSolution(pl);
    EXPECT_GT(pl.planner->nodeCount(), 2u);

    // clear() forgets the roadmap and the solution; the same problem is solved again.
    pl.planner->clear();
    pl.pdef->clearSolutionPaths();
    EXPECT_EQ(pl.planner->nodeCount(), 0u);
    EXPECT_FALSE(pl.planner->manipulationPath());
    for (const auto &s : pl.planner->transitionStatistics())
        EXPECT_EQ(s.attempts, 0u);
    ASSERT_EQ(pl.solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
    checkSolution(pl);
}
