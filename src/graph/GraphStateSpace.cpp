#include "ompl_manip/graph/GraphStateSpace.h"

#include <ompl/util/Exception.h>

#include <algorithm>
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

        bool GraphStateSpace::admits(int transition, const Eigen::Ref<const Eigen::VectorXd> &q1,
                                     const Eigen::Ref<const Eigen::VectorXd> &q2, Workspace &ws) const
        {
            if (transition < 0 || transition >= static_cast<int>(graph_->transitionCount()))
                return false;
            const auto &T = graph_->transition(transition);
            const double tol = solverSettings().tolerance;
            return !T.isWaypoint() && graph_->contains(T.state, q1, ws.functions, tol) &&
                   graph_->contains(T.state, q2, ws.functions, tol) && graph_->sameLeaf(transition, q1, q2, ws.functions, tol);
        }

        int GraphStateSpace::motionTransition(const ompl::base::State *s1, const ompl::base::State *s2) const
        {
            // The transition a state was produced along (its label) comes first: interpolation between
            // two states of one segment follows that segment's transition and leaf.
            const auto q1 = configuration(s1);
            const auto q2 = configuration(s2);
            {
                auto ws = workspace();
                for (int label : {s2->as<StateType>()->transition, s1->as<StateType>()->transition})
                    if (admits(label, q1, q2, *ws))
                        return label;
            }
            const int forward = admittingTransition(s1, s2);
            if (forward >= 0)
                return forward;
            // OMPL takes a motion and its reverse for one motion: PathSimplifier::shortcutPath checks
            // s0 → s1 and keeps s1 → s0 when s1 comes first on the path, and check() then walks it that
            // way. A transition admitting s2 → s1 holds both configurations on one of its leaves, and
            // the motion s1 → s2 on that leaf is the reverse of one it admits: it is admitted too.
            return admittingTransition(s2, s1);
        }

        bool GraphStateSpace::motionCurve(int transition, const Eigen::Ref<const Eigen::VectorXd> &q1,
                                          const Eigen::Ref<const Eigen::VectorXd> &q2, Workspace &ws,
                                          projection::PathProjection &path, bool &reversed) const
        {
            // One curve for q1 → q2 and q2 → q1 (OMPL's PathSimplifier checks s0 → s1 and may keep s1 → s0):
            // the projection from the first of the two in lexicographic order, on its leaf, or the reverse
            // of the projection from the other (the certificate is not symmetric: σ differs at the two
            // ends) on that one's leaf.
            auto &tp = transitionProjector(ws, transition);
            const auto &cs = configurationSpace();
            const bool q1First = canonicalOrder(q1, q2);
            const auto &c1 = q1First ? q1 : q2;
            const auto &c2 = q1First ? q2 : q1;
            reversed = !q1First;
            projection::PathProjection fromFirst, fromSecond;
            tp.setLeafFrom(c1);
            if (tp.projectPath(c1, c2, fromFirst) && cs.distance(fromFirst.points.back(), c2) < 1e-6)
            {
                path = std::move(fromFirst);
                return true;
            }
            tp.setLeafFrom(c2);
            if (tp.projectPath(c2, c1, fromSecond) && cs.distance(fromSecond.points.back(), c1) < 1e-6)
            {
                std::reverse(fromSecond.points.begin(), fromSecond.points.end());
                fromSecond.points.front() = c1;
                path = std::move(fromSecond);
                return true;
            }
            // Not joined: the validated prefix from q1, on q1's leaf.
            reversed = false;
            if (q1First)
            {
                tp.setLeafFrom(q1);
                path = std::move(fromFirst);
            }
            else
                path = std::move(fromSecond);
            return false;
        }

        bool GraphStateSpace::motionPath(int transition, const Eigen::Ref<const Eigen::VectorXd> &q1,
                                         const Eigen::Ref<const Eigen::VectorXd> &q2, Workspace &ws,
                                         projection::PathProjection &path) const
        {
            bool reversed = false;
            const bool joined = motionCurve(transition, q1, q2, ws, path, reversed);
            if (reversed)
                std::reverse(path.points.begin(), path.points.end());
            return joined;
        }

        bool GraphStateSpace::pieceCurve(const ompl::base::State *s1, const ompl::base::State *s2, Workspace &ws,
                                         MotionPiece &piece, projection::PathProjection &path) const
        {
            bool reversed = false;
            if (!motionPiece(s1, s2, piece) || !admits(piece.transition, piece.from, piece.to, ws) ||
                !motionCurve(piece.transition, piece.from, piece.to, ws, path, reversed) || reversed)
                return false;
            auto &tp = transitionProjector(ws, piece.transition);
            const auto curve = tp.pathProjector().curve(path.points);
            return onMotionCurve(path.points, curve, piece.begin, configuration(s1)) &&
                   onMotionCurve(path.points, curve, piece.end, configuration(s2));
        }

        bool GraphStateSpace::ordinaryCurve(const ompl::base::State *s1, const ompl::base::State *s2, int transition,
                                            Workspace &ws, MotionPiece &piece, projection::PathProjection &path) const
        {
            const auto q1 = configuration(s1);
            const auto q2 = configuration(s2);
            bool reversed = false;
            const bool joined = motionCurve(transition, q1, q2, ws, path, reversed);
            piece.from = reversed ? q2 : q1;
            piece.to = reversed ? q1 : q2;
            piece.transition = transition;
            piece.begin = reversed ? 1.0 : 0.0;
            piece.end = reversed ? 0.0 : 1.0;
            return joined;
        }

        void GraphStateSpace::interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                                          ompl::base::State *state) const
        {
            // OMPL's contract: t = 0 gives `from`, t = 1 gives `to` (whether a transition admits the
            // motion is the motion validator's business). The result depends on the arguments only.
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
            auto ws = workspace();
            auto *s = state->as<StateType>();
            auto label = [&](int T) {
                s->leaf = -1;
                s->transition = T;
                const int g = graph_->stateOf(configuration(state), ws->functions, solverSettings().tolerance);
                s->graphState = g >= 0 ? g : graph_->transition(T).state;
            };
            // The point at t of a piece of a certified motion, recorded in the state: motions to and from it
            // are pieces of that curve.
            auto onPiece = [&](const MotionPiece &piece, const projection::PathProjection &curvePath) {
                const double u = piece.begin + t * (piece.end - piece.begin);
                Eigen::VectorXd q(configurationSpace().nq());
                auto &tp = transitionProjector(*ws, piece.transition);
                model::PathWalker walker(configurationSpace());
                if (!walker.pointAt(curvePath.points, tp.pathProjector().curve(curvePath.points), u, q))
                    return false;
                configuration(state) = q;
                label(piece.transition);
                recordMotion(state, piece.from, piece.to, piece.transition, u);
                return true;
            };
            projection::PathProjection path;
            MotionPiece piece;
            // A piece of a recorded motion: on that motion's own curve, transition and leaf.
            if (pieceCurve(from, to, *ws, piece, path) && onPiece(piece, path))
                return;
            // Copies: `state` may be `from` or `to` (OMPL allows overlapping arguments).
            const Eigen::VectorXd qf = configuration(from);
            const Eigen::VectorXd qt = configuration(to);
            const int fromGraphState = graphStateOf(from);
            int T = motionTransition(from, to);
            bool reached = false, projected = false;
            if (T >= 0)
            {
                // A motion that a transition admits and whose curve joins its ends: the whole of that
                // curve, traversed from `from`.
                if (ordinaryCurve(from, to, T, *ws, piece, path))
                {
                    if (onPiece(piece, path))
                        return;
                    configuration(state) = qf;  // a point of the curve that cannot be evaluated: no move
                    label(T);
                    clearMotion(state);
                    return;
                }
                projected = true;  // `path`: the validated prefix from `from`
            }
            else if (fromGraphState >= 0)
            {
                // No transition admits from → to: move toward `to` on the leaf of the first transition
                // of from's state that `from` lies in (the state's loop, usually).
                for (int c : graph_->state(fromGraphState).outgoing)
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
            if (!projected)
                reached = motionPath(T, qf, qt, *ws, path);
            // The motion does not join `to` (or no transition admits it): a point of the validated prefix
            // from `from`, or `from` itself.
            auto out = configuration(state);
            if (path.points.empty())
                out = qf;
            else
            {
                auto &tp = transitionProjector(*ws, T);
                pointOnMotion(path.points, tp.pathProjector().curve(path.points), reached, qf, qt, t, out);
            }
            label(T);
            clearMotion(state);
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
            s->transition = -1;
            graphSpace_->clearMotion(state);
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
            const auto q2 = space_->configuration(s2);
            // A motion that goes nowhere is refused (with GraphStateSpace::interpolate's rule for
            // unreachable targets, this ends OMPL's RRTConnect connect loop, which does not poll its
            // termination condition).
            if (space_->configurationSpace().distance(q1, q2) < 1e-9)
                return false;
            // One workspace and the leaf set once for the whole walk (not per sample).
            auto ws = space_->workspace();
            projection::PathProjection path;
            auto labelled = [this](ompl::base::State *st, int T) {
                auto *gs = st->as<GraphStateSpace::StateType>();
                gs->transition = T;
                if (space_->labelState(st) < 0)
                    gs->graphState = space_->graph().transition(T).state;
            };
            {
                // A piece of a recorded motion: that piece of the motion's own curve, walked on the samples
                // of the whole motion's walk.
                GraphStateSpace::MotionPiece piece;
                if (space_->pieceCurve(s1, s2, *ws, piece, path))
                {
                    auto &tp = space_->transitionProjector(*ws, piece.transition);
                    return space_->walkPiece(si_, path.points, tp.pathProjector().validatingCurve(path.points), piece.begin,
                                             piece.end, s1, s2, lastValid, fraction,
                                             [&](ompl::base::State *st, double u) {
                                                 labelled(st, piece.transition);
                                                 space_->recordMotion(st, piece.from, piece.to, piece.transition, u);
                                             });
                }
            }
            const int T = space_->motionTransition(s1, s2);
            if (T < 0)
                return false;
            GraphStateSpace::MotionPiece whole;
            if (space_->ordinaryCurve(s1, s2, T, *ws, whole, path))
            {
                // The curve joins s1 and s2: walked as the whole piece of itself, on the samples of its
                // walk from the first of its two ends in lexicographic order (the same for s2 → s1).
                auto &tp = space_->transitionProjector(*ws, T);
                return space_->walkPiece(si_, path.points, tp.pathProjector().validatingCurve(path.points), whole.begin, whole.end,
                                         s1, s2, lastValid, fraction, [&](ompl::base::State *st, double u) {
                                             labelled(st, T);
                                             space_->recordMotion(st, whole.from, whole.to, T, u);
                                         });
            }
            // Not joined: refused; the last valid state of the validated prefix from s1.
            if (path.points.empty())
                return false;
            auto &tp = space_->transitionProjector(*ws, T);
            return space_->walkMotion(
                si_, path.points, false, s1, lastValid, fraction,
                [&tp](const std::vector<Eigen::VectorXd> &P) { return tp.pathProjector().validatingCurve(P); },
                [&](ompl::base::State *st, double) {
                    labelled(st, T);
                    space_->clearMotion(st);
                });
        }


        GraphSpaceInformation::GraphSpaceInformation(const GraphStateSpacePtr &space)
          : ompl::base::SpaceInformation(space)
        {
        }

        void GraphSpaceInformation::printProperties(std::ostream &out) const
        {
            const auto &space = getStateSpace();
            out << "Properties of the state space '" << space->getName() << "'\n"
                << "  - signature:";
            std::vector<int> signature;
            space->computeSignature(signature);
            for (int x : signature)
                out << " " << x;
            out << "\n  - dimension: " << space->getDimension() << "\n  - extent: " << space->getMaximumExtent() << "\n";
            if (!isSetup())
            {
                out << "Call setup() before to get more information\n";
                return;
            }
            const unsigned int n = propertySamples;
            out << "  - probability of valid states: " << probabilityOfValidState(n) << " (" << n << " samples)\n"
                << "  - average length of a valid motion: " << averageValidMotionLength(n) << " (" << n << " samples)\n";
            double uniform = 0.0, near = 0.0, gaussian = 0.0;
            samplesPerSecond(uniform, near, gaussian, n);
            out << "  - average number of samples drawn per second: sampleUniform()=" << uniform
                << " sampleUniformNear()=" << near << " sampleGaussian()=" << gaussian << " (" << n << " samples)\n";
        }
    }  // namespace graph
}  // namespace ompl_manip
