#include "ompl_manip/graph/GraphStateSpace.h"

#include <ompl/util/Exception.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_manip
{
    namespace graph
    {
        namespace
        {
            ConfigurationSpaceConstPtr spaceOf(const ConstraintGraphConstPtr &graph)
            {
                if (!graph)
                    throw std::invalid_argument("GraphStateSpace: null constraint graph");
                return graph->space();
            }
        }  // namespace

        GraphStateSpace::GraphStateSpace(ConstraintGraphConstPtr graph, projection::ProjectorType projector,
                                         projection::ProjectorSettings projectorSettings,
                                         constraints::SolverSettings solverSettings)
          : spaces::FoliatedStateSpace(spaceOf(graph), constraints::ConstraintSet(), projector,
                                       projectorSettings, solverSettings)
          , graph_(std::move(graph))
        {
            graph_->validate();
            setName("Graph" + getName());
            const std::size_t nt = graph_->transitionCount(), ns = graph_->stateCount();
            pool_ = std::make_shared<WorkspacePool>([nt, ns]() {
                auto ws = std::make_unique<Workspace>();
                ws->transitions.resize(nt);
                ws->states.resize(ns);
                return ws;
            });
        }

        TransitionProjector &GraphStateSpace::transitionProjector(Workspace &ws, int transition) const
        {
            auto &p = ws.transitions.at(static_cast<std::size_t>(transition));
            if (!p)
                p = std::make_unique<TransitionProjector>(*graph_, transition, projectorType(), projectorSettings(),
                                                          solverSettings());
            return *p;
        }

        int GraphStateSpace::graphStateOf(const ompl::base::State *state) const
        {
            const int g = state->as<StateType>()->graphState;
            if (g >= 0)
                return g;
            auto ws = workspace();
            return graph_->stateOf(configuration(state), ws->functions, solverSettings().tolerance);
        }

        int GraphStateSpace::labelState(ompl::base::State *state) const
        {
            auto ws = workspace();
            const int g = graph_->stateOf(configuration(state), ws->functions, solverSettings().tolerance);
            state->as<StateType>()->graphState = g;
            return g;
        }

        int GraphStateSpace::admittingTransition(const ompl::base::State *s1, const ompl::base::State *s2) const
        {
            const int g1 = graphStateOf(s1), g2 = graphStateOf(s2);
            if (g1 < 0 || g2 < 0)
                return -1;
            auto ws = workspace();
            const double tol = solverSettings().tolerance;
            const auto q1 = configuration(s1);
            const auto q2 = configuration(s2);
            int fallback = -1;
            for (int t : graph_->state(g1).outgoing)
            {
                const auto &T = graph_->transition(t);
                if (T.isWaypoint())
                    continue;
                if (fallback >= 0 && T.destination != g2)
                    continue;
                if (!graph_->contains(T.state, q1, ws->functions, tol) || !graph_->contains(T.state, q2, ws->functions, tol) ||
                    !graph_->sameLeaf(t, q1, q2, ws->functions, tol))
                    continue;
                if (T.destination == g2)
                    return t;
                fallback = t;
            }
            return fallback;
        }

        bool GraphStateSpace::projectAlong(int transition, const Eigen::Ref<const Eigen::VectorXd> &from,
                                           const Eigen::Ref<const Eigen::VectorXd> &to,
                                           projection::PathProjection &result) const
        {
            auto ws = workspace();
            auto &tp = transitionProjector(*ws, transition);
            tp.setLeafFrom(from);
            return tp.projectPath(from, to, result);
        }

        bool GraphStateSpace::interpolateAlong(int transition, const Eigen::Ref<const Eigen::VectorXd> &leafFrom,
                                               const Eigen::Ref<const Eigen::VectorXd> &a,
                                               const Eigen::Ref<const Eigen::VectorXd> &b, double t,
                                               Eigen::Ref<Eigen::VectorXd> out) const
        {
            if (t <= 0.0)
            {
                out = a;
                return true;
            }
            if (t >= 1.0)
            {
                out = b;
                return true;
            }
            auto ws = workspace();
            auto &tp = transitionProjector(*ws, transition);
            tp.setLeafFrom(leafFrom);
            return tp.pathProjector().interpolate(a, b, t, out);
        }

        bool GraphStateSpace::projectOntoState(int graphState, Eigen::Ref<Eigen::VectorXd> q) const
        {
            auto ws = workspace();
            auto &solver = ws->states.at(static_cast<std::size_t>(graphState));
            if (!solver)
                solver = std::make_unique<constraints::NewtonRaphsonSolver>(
                    configurationSpacePtr(), graph_->state(graphState).constraints, solverSettings());
            return solver->solve(q) == constraints::SolverStatus::Success;
        }

        void GraphStateSpace::interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                                          ompl::base::State *state) const
        {
            // OMPL's contract: t = 0 gives `from`, t = 1 gives `to` (whether a transition admits the
            // motion is the motion validator's business).
            if (t <= 0.0)
            {
                copyState(state, from);
                return;
            }
            if (t >= 1.0)
            {
                copyState(state, to);
                return;
            }
            // Copies: `state` may be `from` or `to` (OMPL allows overlapping arguments).
            const Eigen::VectorXd qf = configuration(from);
            const Eigen::VectorXd qt = configuration(to);
            const int toGraphState = graphStateOf(to);
            {
                auto guardWs = workspace();
                auto *ws = &*guardWs;
                // OMPL's RRTConnect connects "while advanced" without polling its termination condition;
                // steps along a leaf toward a configuration off it may shrink without end or creep along
                // the leaf (seen on the main job's baseline: one solve never returned). After
                // maxStepsTowardOneTarget consecutive calls toward the same configuration (a reachable one takes
                // distance / range of them), stay put: the motion then goes nowhere, which the motion validator refuses, and the connection stops.
                constexpr unsigned int maxStepsTowardOneTarget = 50;
                if (ws->interpolationTarget.size() == qt.size() && ws->interpolationTarget == qt)
                    ++ws->interpolationSteps;
                else
                {
                    ws->interpolationTarget = qt;
                    ws->interpolationSteps = 1;
                }
                if (ws->interpolationSteps > maxStepsTowardOneTarget)
                {
                    copyState(state, from);
                    return;
                }
            }
            int T = admittingTransition(from, to);
            if (T < 0)
            {
                // No transition admits from → to: move toward `to` on the leaf of the first transition
                // of from's state that `from` lies in (the state's loop, usually).
                const int g = graphStateOf(from);
                auto ws = workspace();

                if (g >= 0)
                    for (int c : graph_->state(g).outgoing)
                        if (!graph_->transition(c).isWaypoint() &&
                            graph_->contains(graph_->transition(c).state, qf, ws->functions, solverSettings().tolerance))
                        {
                            T = c;
                            break;
                        }
            }
            if (T < 0)
            {
                copyState(state, from);
                return;
            }
            // One workspace, the leaf set once, for the path and the point on it.
            auto ws = workspace();
            auto &tp = transitionProjector(*ws, T);
            tp.setLeafFrom(qf);
            projection::PathProjection path;
            tp.projectPath(qf, qt, path);
            const auto &P = path.points;
            if (P.size() < 2 || t <= 0.0)
            {
                copyState(state, from);
                return;
            }
            double total = 0.0;
            for (std::size_t i = 1; i < P.size(); ++i)
                total += configurationSpace().distance(P[i - 1], P[i]);
            const double target = std::min(t, 1.0) * total;
            double acc = 0.0;
            auto out = configuration(state);
            out = P.back();
            for (std::size_t i = 1; i < P.size(); ++i)
            {
                const double d = configurationSpace().distance(P[i - 1], P[i]);
                if (acc + d >= target)
                {
                    const double local = d > 0.0 ? std::min(1.0, (target - acc) / d) : 1.0;
                    if (local >= 1.0)
                        out = P[i];
                    else if (!tp.pathProjector().interpolate(P[i - 1], P[i], local, out))
                        out = P[i - 1];
                    break;
                }
                acc += d;
            }
            auto *s = state->as<StateType>();
            s->leaf = -1;
            if (t >= 1.0 && path.success && configurationSpace().distance(P.back(), qt) < 1e-9)
                s->graphState = toGraphState;
            else
            {
                const int g = labelState(state);
                if (g < 0)
                    s->graphState = graph_->transition(T).state;
            }
        }

        void GraphStateSpace::sanityChecks() const
        {
            const unsigned int flags = ~(ompl::base::StateSpace::STATESPACE_INTERPOLATION |
                                         ompl::base::StateSpace::STATESPACE_TRIANGLE_INEQUALITY);
            ompl::base::StateSpace::sanityChecks(std::numeric_limits<double>::epsilon(),
                                                 std::numeric_limits<float>::epsilon(), flags);
        }

        ompl::base::StateSamplerPtr GraphStateSpace::allocDefaultStateSampler() const
        {
            return std::make_shared<GraphStateSampler>(this);
        }

        void GraphStateSpace::printSettings(std::ostream &out) const
        {
            spaces::FoliatedStateSpace::printSettings(out);
            out << "  constraint graph: " << graph_->stateCount() << " states, " << graph_->transitionCount()
                << " transitions" << std::endl;
        }

        void GraphStateSpace::installMotionValidator(const ompl::base::SpaceInformationPtr &si)
        {
            if (!dynamic_cast<GraphStateSpace *>(si->getStateSpace().get()))
                throw ompl::Exception("GraphStateSpace::installMotionValidator: the space information's state space is "
                                      "not a GraphStateSpace");
            si->setMotionValidator(std::make_shared<GraphMotionValidator>(si));
        }

        // ------------------------------------------------------------------ sampler
        GraphStateSampler::GraphStateSampler(const GraphStateSpace *space)
          : ompl::base::StateSampler(space), graphSpace_(space), ambient_(space)
        {
        }

        void GraphStateSampler::finish(ompl::base::State *state, int graphState)
        {
            auto *s = state->as<GraphStateSpace::StateType>();
            s->leaf = -1;
            if (graphSpace_->graph().state(graphState).waypoint)
                s->graphState = graphState;
            else if (graphSpace_->labelState(state) < 0)
                s->graphState = graphState;
        }

        void GraphStateSampler::sampleUniform(ompl::base::State *state)
        {
            const int n = static_cast<int>(graphSpace_->graph().stateCount());
            const int g = rng_.uniformInt(0, n - 1);
            for (unsigned int i = 0; i < attempts_; ++i)
            {
                ambient_.sampleUniform(state);
                if (graphSpace_->projectOntoState(g, graphSpace_->configuration(state)))
                    break;
            }
            finish(state, g);
        }

        void GraphStateSampler::sampleUniformNear(ompl::base::State *state, const ompl::base::State *near,
                                                  double distance)
        {
            const int g = std::max(0, graphSpace_->graphStateOf(near));
            for (unsigned int i = 0; i < attempts_; ++i)
            {
                ambient_.sampleUniformNear(state, near, distance);
                if (graphSpace_->projectOntoState(g, graphSpace_->configuration(state)))
                    break;
            }
            finish(state, g);
        }

        void GraphStateSampler::sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev)
        {
            const int g = std::max(0, graphSpace_->graphStateOf(mean));
            for (unsigned int i = 0; i < attempts_; ++i)
            {
                ambient_.sampleGaussian(state, mean, stdDev);
                if (graphSpace_->projectOntoState(g, graphSpace_->configuration(state)))
                    break;
            }
            finish(state, g);
        }

        // ------------------------------------------------------------------ motion validator
        GraphMotionValidator::GraphMotionValidator(const ompl::base::SpaceInformationPtr &si)
          : GraphMotionValidator(si.get())
        {
        }

        GraphMotionValidator::GraphMotionValidator(ompl::base::SpaceInformation *si)
          : spaces::FoliatedMotionValidator(si), space_(dynamic_cast<const GraphStateSpace *>(si->getStateSpace().get()))
        {
            if (!space_)
                throw ompl::Exception("GraphMotionValidator: the state space is not a GraphStateSpace");
        }

        bool GraphMotionValidator::walk(const ompl::base::State *s1, const ompl::base::State *s2,
                                        ompl::base::State *lastValid, double *fraction) const
        {
            if (fraction)
                *fraction = 0.0;
            const auto q1 = space_->configuration(s1);
            // A motion that goes nowhere is refused: interpolate() toward a configuration off the
            // leaf stops at the leaf's closest point, and OMPL's RRTConnect, which connects "while
            // advanced" without polling its termination condition, would add that same state
            // forever (seen in the main job's baseline).
            if (space_->configurationSpace().distance(q1, space_->configuration(s2)) < 1e-9)
                return false;
            const int T = space_->admittingTransition(s1, s2);
            if (T < 0)
                return false;
            // One workspace and the leaf set once for the whole walk (not per sample).
            auto ws = space_->workspace();
            auto &tp = space_->transitionProjector(*ws, T);
            tp.setLeafFrom(q1);
            projection::PathProjection path;
            const bool reached = tp.projectPath(q1, space_->configuration(s2), path);
            const auto &P = path.points;
            const auto &cs = space_->configurationSpace();
            const double resolution = si_->getStateValidityCheckingResolution() * space_->getMaximumExtent();
            ompl::base::State *scratch = space_->allocState();
            space_->copyState(scratch, s1);
            auto q = space_->configuration(scratch);
            double total = 0.0;
            for (std::size_t i = 1; i < P.size(); ++i)
                total += cs.distance(P[i - 1], P[i]);
            double acc = 0.0, lastGood = 0.0;
            bool valid = !P.empty();
            for (std::size_t i = 1; valid && i < P.size(); ++i)
            {
                const double d = cs.distance(P[i - 1], P[i]);
                const int steps = std::max(1, static_cast<int>(std::ceil(d / resolution)));
                for (int k = 1; k <= steps; ++k)
                {
                    const double t = static_cast<double>(k) / steps;
                    const bool onPath = k == steps ? (q = P[i], true) : tp.pathProjector().interpolate(P[i - 1], P[i], t, q);
                    if (!onPath || !si_->isValid(scratch))
                    {
                        valid = false;
                        break;
                    }
                    lastGood = acc + t * d;
                    if (lastValid)
                    {
                        space_->copyState(lastValid, scratch);
                        space_->labelState(lastValid);
                    }
                }
                acc += d;
            }
            space_->freeState(scratch);
            const bool ok = valid && reached && cs.distance(P.back(), space_->configuration(s2)) < 1e-6;
            if (fraction)
                *fraction = ok ? 1.0 : (total > 0.0 ? std::min(1.0, lastGood / total) : 0.0);
            return ok;
        }

    }  // namespace graph
}  // namespace ompl_manip
