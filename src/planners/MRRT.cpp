#include "ompl_manip/planners/MRRT.h"

#include "ompl_manip/graph/GoalRegion.h"

#include <ompl/base/goals/GoalLazySamples.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <deque>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

namespace ompl_manip
{
    namespace planners
    {
        namespace
        {
            /** a += b, counter by counter (totals and per-column sums of getPlannerData). */
            void accumulate(TransitionStatistics &a, const TransitionStatistics &b)
            {
                a.attempts += b.attempts;
                a.projectionFailures += b.projectionFailures;
                a.pathProjectionFailures += b.pathProjectionFailures;
                a.collisions += b.collisions;
                a.successes += b.successes;
                a.connections += b.connections;
                a.extensionTime += b.extensionTime;
            }

            /** Default extension range along loop transitions, as a fraction of the space's extent
                (measured on the planar, bottle and trivial problems, see bench_mrrt). */
            constexpr double defaultRangeFraction = 0.05;
            /** Leaf connections: leaf values this close are candidates (connect() then checks the leaf at the
                solver's tolerance): a leaf reached by crossing is the other's within that tolerance. */
            constexpr double leafMatchTolerance = 1e-3;
            /** Leaf growth: the shared leaves explored in turn, one per iteration (the latest ones). */
            constexpr std::size_t maxSharedLeaves = 8;
        }  // namespace

        MRRT::MRRT(const ompl::base::SpaceInformationPtr &si) : ompl::base::Planner(si, "MRRT")
        {
            specs_.recognizedGoal = ompl::base::GOAL_SAMPLEABLE_REGION;
            specs_.multithreaded = false;
            specs_.directed = false;
            if (const auto *gs = dynamic_cast<const graph::GraphStateSpace *>(si->getStateSpace().get()))
                projector_ = gs->projectorType();
            Planner::declareParam<double>("range", this, &MRRT::setRange, &MRRT::getRange, "0.:0.1:100.");
            Planner::declareParam<bool>("local_targets", this, &MRRT::setLocalTargets, &MRRT::getLocalTargets, "0,1");
            Planner::declareParam<bool>("crossed_foliation", this, &MRRT::setCrossedFoliation,
                                        &MRRT::getCrossedFoliation, "0,1");
            Planner::declareParam<unsigned int>("connection_attempts", this, &MRRT::setConnectionAttempts,
                                                &MRRT::getConnectionAttempts, "0:1:20");
            Planner::declareParam<unsigned int>("goal_root_interval", this, &MRRT::setGoalRootInterval,
                                                &MRRT::getGoalRootInterval, "0:10:100000");
            Planner::declareParam<bool>("leaf_connections", this, &MRRT::setLeafConnections, &MRRT::getLeafConnections,
                                        "0,1");
            Planner::declareParam<bool>("crossed_connections", this, &MRRT::setCrossedConnections,
                                        &MRRT::getCrossedConnections, "0,1");
            Planner::declareParam<bool>("crossed_bridges", this, &MRRT::setCrossedBridges, &MRRT::getCrossedBridges,
                                        "0,1");
            Planner::declareParam<unsigned int>("leaf_growth", this, &MRRT::setLeafGrowth, &MRRT::getLeafGrowth, "0:1:100");
            Planner::declareParam<bool>("goal_in_leaf", this, &MRRT::setGoalInLeaf, &MRRT::getGoalInLeaf, "0,1");
            Planner::declareParam<double>("state_bias", this, &MRRT::setStateBias, &MRRT::getStateBias, "0.:0.1:1.");
            Planner::declareParam<std::string>("projector", this, &MRRT::setProjector, &MRRT::getProjector,
                                               "progressive,global,hermite,pointwise");
            Planner::declareParam<std::string>("transition_weights", this, &MRRT::setTransitionWeights,
                                               &MRRT::getTransitionWeights);
            // Called from Benchmark's collector thread while solve() runs: atomics only.
            const auto counter = [](const std::atomic<std::uint64_t> &c) {
                return [&c]() { return std::to_string(c.load(std::memory_order_relaxed)); };
            };
            addPlannerProgressProperty("iterations INTEGER", counter(progressIterations_));
            addPlannerProgressProperty("nodes INTEGER", counter(progressNodes_));
            addPlannerProgressProperty("components INTEGER", counter(progressComponents_));
            addPlannerProgressProperty("extension attempts INTEGER", counter(progressAttempts_));
            addPlannerProgressProperty("connections INTEGER", counter(progressConnections_));
        }

        MRRT::~MRRT()
        {
            freeMemory();
        }

        void MRRT::setProjector(const std::string &name)
        {
            projector_ = projection::projectorTypeFromName(name);
            projectors_.clear();
        }

        std::string MRRT::getProjector() const
        {
            return projection::projectorTypeName(projector_);
        }

        void MRRT::setTransitionWeights(const std::string &spec)
        {
            weightSpec_ = spec;
            if (setup_)
                setup();
        }

        std::vector<std::pair<std::string, double>> MRRT::parseTransitionWeights(const std::string &spec,
                                                                               const std::string &who,
                                                                               const graph::ConstraintGraph *graph)
        {
            // "name=w;name=w"
            std::vector<std::pair<std::string, double>> out;
            std::stringstream ss(spec);
            std::string item;
            while (std::getline(ss, item, ';'))
            {
                if (item.find_first_not_of(" \t") == std::string::npos)
                    continue;
                const auto eq = item.rfind('=');
                if (eq == std::string::npos)
                    throw ompl::Exception(who + ": transition_weights item '" + item + "' is not name=weight");
                const std::string name = item.substr(0, eq);
                if (graph && graph->findTransition(name) < 0)
                    throw ompl::Exception(who + ": transition_weights names an unknown transition '" + name + "'");
                double w = -1.0;
                const std::string text = item.substr(eq + 1);
                try
                {
                    std::size_t used = 0;
                    w = std::stod(text, &used);
                    if (text.find_first_not_of(" \t", used) != std::string::npos)
                        w = -1.0;  // trailing characters: "1.5x"
                }
                catch (const std::exception &)
                {
                }
                if (!(w >= 0.0) || !std::isfinite(w))
                    throw ompl::Exception(who + ": transition_weights gives '" + name + "' the weight '" + text +
                                          "' (expected a finite number >= 0)");
                out.emplace_back(name, w);
            }
            return out;
        }

        void MRRT::setup()
        {
            Planner::setup();
            space_ = dynamic_cast<const graph::GraphStateSpace *>(si_->getStateSpace().get());
            if (!space_)
                throw ompl::Exception(getName() + ": the state space must be an ompl_manip graph::GraphStateSpace");
            spacePtr_ = std::dynamic_pointer_cast<graph::GraphStateSpace>(si_->getStateSpace());
            walker_.reset();  // made for this space on first use
            const auto &g = space_->graph();
            weights_.assign(g.transitionCount(), 0.0);
            for (std::size_t t = 0; t < g.transitionCount(); ++t)
                weights_[t] = g.transition(static_cast<int>(t)).weight;
            for (const auto &item : parseTransitionWeights(weightSpec_, getName(), &g))
                weights_[static_cast<std::size_t>(g.findTransition(item.first))] = item.second;
            tracked_.clear();
            for (std::size_t t = 0; t < g.transitionCount(); ++t)
            {
                const int c = g.transition(static_cast<int>(t)).crossing;
                if (c >= 0 && std::find(tracked_.begin(), tracked_.end(), c) == tracked_.end())
                    tracked_.push_back(c);
            }
            statistics_.assign(g.transitionCount(), TransitionStatistics());
            // Each state's loop transition (its leaf: leaf connections, goal regions within a leaf).
            loopOf_.assign(g.stateCount(), -1);
            for (std::size_t i = 0; i < g.stateCount(); ++i)
                for (int t : g.state(static_cast<int>(i)).outgoing)
                {
                    const auto &T = g.transition(t);
                    if (T.origin == static_cast<int>(i) && T.destination == T.origin && T.state == T.origin &&
                        !T.isWaypoint() && !T.isCrossedFoliation() && !T.internal)
                    {
                        loopOf_[i] = t;
                        break;
                    }
                }
        }

        void MRRT::freeMemory()
        {
            for (auto *n : nodes_)
            {
                si_->freeState(n->state);
                delete n;
            }
            for (auto *e : edges_)
                delete e;
            nodes_.clear();
            edges_.clear();
            components_.clear();
            crossings_.clear();
            bridges_.clear();
            sharedLeaves_.clear();
            progressNodes_ = 0;
            progressComponents_ = 0;
            if (scratch_)
            {
                si_->freeState(scratch_);
                scratch_ = nullptr;
            }
        }

        void MRRT::clear()
        {
            Planner::clear();
            freeMemory();
            sampler_.reset();
            solution_.reset();
            for (auto &s : statistics_)
                s = TransitionStatistics();
            progressIterations_ = 0;
            goalLeafAttempts_ = 0;
            goalLeafSuccesses_ = 0;
            bridgeAttempts_ = 0;
            crossAttempts_ = 0;
            leafGrowthSteps_ = 0;
            sharedLeafExtensions_ = 0;
            progressAttempts_ = 0;
            progressConnections_ = 0;
        }

        std::size_t MRRT::componentCount() const
        {
            return components_.size();
        }

        MRRT::Component *MRRT::newComponent()
        {
            auto c = std::make_unique<Component>();
            c->nn = newNearestNeighbors();
            components_.push_back(std::move(c));
            progressComponents_ = components_.size();
            return components_.back().get();
        }

        std::shared_ptr<ompl::NearestNeighbors<MRRT::Node *>> MRRT::newNearestNeighbors()
        {
            std::shared_ptr<ompl::NearestNeighbors<Node *>> nn;
            if (nnFactory_)
                nn = nnFactory_();
            else
                nn.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Node *>(this));
            nn->setDistanceFunction([this](const Node *a, const Node *b) { return si_->distance(a->state, b->state); });
            return nn;
        }

        void MRRT::index(Component *c, Node *n)
        {
            c->nn->add(n);
            if (leafConnections_)
            {
                const int loop = n->graphState >= 0 && static_cast<std::size_t>(n->graphState) < loopOf_.size()
                                     ? loopOf_[static_cast<std::size_t>(n->graphState)]
                                     : -1;
                if (loop >= 0)
                {
                    if (!n->leafKnown)
                    {
                        // The value, then the leaf pieces (which surface): equal vectors, equal leaves.
                        const auto q = space_->configuration(n->state);
                        const Eigen::VectorXd value = space_->graph().leafOf(loop, q, functions_);
                        const std::vector<int> pieces = space_->graph().leafPiecesOf(loop, q, functions_);
                        n->leaf.resize(value.size() + static_cast<Eigen::Index>(pieces.size()));
                        n->leaf.head(value.size()) = value;
                        for (std::size_t k = 0; k < pieces.size(); ++k)
                            n->leaf[value.size() + static_cast<Eigen::Index>(k)] = pieces[k];
                        n->leafKnown = true;
                    }
                    c->inState[n->graphState].push_back(n);
                }
            }
            auto &slot = c->byState[n->graphState];
            if (!slot)
                slot = newNearestNeighbors();
            slot->add(n);
        }

        MRRT::Node *MRRT::selectNear(Component *c, Node *query)
        {
            if (stateBias_ > 0.0 && c->byState.size() > 1 && rng_.uniform01() < stateBias_)
            {
                auto it = c->byState.begin();
                std::advance(it, rng_.uniformInt(0, static_cast<int>(c->byState.size()) - 1));
                return it->second->nearest(query);
            }
            return c->nn->nearest(query);
        }

        MRRT::Node *MRRT::addNode(const Eigen::Ref<const Eigen::VectorXd> &q, int graphState, Component *component,
                                  bool hidden)
        {
            auto *n = new Node;
            n->state = si_->allocState();
            space_->configuration(n->state) = q;
            auto *s = n->state->as<graph::GraphStateSpace::StateType>();
            s->graphState = graphState;
            s->leaf = -1;
            n->graphState = graphState;
            n->component = component;
            n->hidden = hidden;
            nodes_.push_back(n);
            progressNodes_ = nodes_.size();
            component->nodes.push_back(n);
            if (!hidden)
                index(component, n);
            registerLeaves(component, n);
            // A goal region (graph::GraphGoalRegion: the robot's joints free, say) holds more than its
            // samples: a node that reaches it is a goal node, whatever component it is in.
            if (!hidden && regionGoal_ && regionGoal_->isSatisfied(n->state))
            {
                n->goal = true;
                component->hasGoal = true;
            }
            return n;
        }

        void MRRT::registerLeaves(Component *c, Node *n)
        {
            const auto &g = space_->graph();
            const double tol = space_->solverSettings().tolerance;
            const auto q = space_->configuration(n->state);
            for (int t : tracked_)
            {
                if (!g.contains(g.transition(t).state, q, functions_, tol))
                    continue;
                Eigen::VectorXd leaf = g.leafOf(t, q, functions_);
                std::vector<int> pieces = g.leafPiecesOf(t, q, functions_);
                auto &list = c->leaves[t];
                bool known = false;
                for (const auto &l : list)
                    if (l.pieces == pieces && (l.value - leaf).norm() < 1e-2 && g.onLeaf(t, l.value, q, functions_, tol))
                    {
                        known = true;
                        break;
                    }
                if (!known)
                    list.push_back(Leaf{std::move(leaf), std::move(pieces), n});
            }
        }

        void MRRT::addEdge(Node *from, Node *to, int transition, std::vector<Eigen::VectorXd> points)
        {
            auto *e = new Edge;
            e->from = from;
            e->to = to;
            e->transition = transition;
            e->points = std::move(points);
            edges_.push_back(e);
            from->edges.push_back(e);
            to->edges.push_back(e);
        }

        void MRRT::merge(Component *a, Component *b)
        {
            if (a == b)
                return;
            if (a->nodes.size() < b->nodes.size())
                std::swap(a, b);
            for (auto *n : b->nodes)
            {
                n->component = a;
                a->nodes.push_back(n);
                if (!n->hidden)
                    index(a, n);
            }
            for (auto &kv : b->leaves)
            {
                auto &list = a->leaves[kv.first];
                list.insert(list.end(), kv.second.begin(), kv.second.end());
            }
            a->hasStart = a->hasStart || b->hasStart;
            a->hasGoal = a->hasGoal || b->hasGoal;
            components_.erase(std::remove_if(components_.begin(), components_.end(),
                                             [b](const std::unique_ptr<Component> &c) { return c.get() == b; }),
                              components_.end());
            progressComponents_ = components_.size();
        }

        int MRRT::chooseTransition(int graphState)
        {
            const auto &g = space_->graph();
            double total = 0.0;
            for (int t : g.state(graphState).outgoing)
            {
                const auto &T = g.transition(t);
                if (T.internal || (T.isCrossedFoliation() && !crossedFoliation_))
                    continue;
                total += weights_[static_cast<std::size_t>(t)];
            }
            if (total <= 0.0)
                return -1;
            double r = rng_.uniform01() * total;
            int last = -1;
            for (int t : g.state(graphState).outgoing)
            {
                const auto &T = g.transition(t);
                if (T.internal || (T.isCrossedFoliation() && !crossedFoliation_))
                    continue;
                const double w = weights_[static_cast<std::size_t>(t)];
                if (w <= 0.0)
                    continue;
                last = t;
                if (r < w)
                    return t;
                r -= w;
            }
            return last;
        }

        graph::TransitionProjector &MRRT::projector(int transition)
        {
            auto &slot = projectors_[static_cast<std::size_t>(transition)];
            if (!slot)
            {
                slot = std::make_unique<graph::TransitionProjector>(space_->graph(), transition, projector_,
                                                                    space_->projectorSettings(), space_->solverSettings());
                slot->setInterrupt([this]() { return ptc_ && (*ptc_)(); });
            }
            return *slot;
        }

        void MRRT::prepareGoalLeaves(const ompl::base::Goal *goal)
        {
            goalLeaves_.clear();
            const auto *region = dynamic_cast<const graph::GraphGoalRegion *>(goal);
            if (!goalInLeaf_ || !region)
                return;
            const auto &g = space_->graph();
            for (const auto &d : region->regions())
            {
                const int s = g.findState(d.state);
                const int loop = s >= 0 && static_cast<std::size_t>(s) < loopOf_.size() ? loopOf_[static_cast<std::size_t>(s)] : -1;
                if (loop < 0)
                    continue;
                GoalLeaf gl;
                gl.state = s;
                gl.loop = loop;
                gl.reference = d.reference;
                gl.fixed = d.fixed;
                gl.projector = std::make_unique<graph::TransitionProjector>(g, loop, projector_, space_->projectorSettings(),
                                                                            space_->solverSettings(), d.locks);
                gl.projector->setInterrupt([this]() { return ptc_ && (*ptc_)(); });
                goalLeaves_.push_back(std::move(gl));
            }
        }

        bool MRRT::projectOntoGoalLeaf(GoalLeaf &gl, const Eigen::VectorXd &from, Eigen::VectorXd &q)
        {
            graph::TransitionProjector &tp = *gl.projector;
            tp.setLeafFrom(from);
            q = from;
            for (int i : gl.fixed)
                q[i] = gl.reference[i];
            if (tp.projectTarget(q) != constraints::SolverStatus::Success ||
                !space_->configurationSpace().satisfiesBounds(q) || !isValid(q))
                return false;
            space_->configuration(scratch_) = q;
            scratch_->as<graph::GraphStateSpace::StateType>()->graphState = gl.state;
            return regionGoal_->isSatisfied(scratch_);  // its state by priority, the locks
        }

        bool MRRT::reachGoalInLeaf(Node *n, std::vector<Node *> &added)
        {
            if (n->hidden || n->goal || n->component->hasGoal || !regionGoal_)
                return false;
            const auto &cs = space_->configurationSpace();
            for (auto &gl : goalLeaves_)
            {
                if (gl.state != n->graphState || (ptc_ && (*ptc_)()))
                    continue;
                ++goalLeafAttempts_;
                const Eigen::VectorXd qn = space_->configuration(n->state);
                Eigen::VectorXd q;
                if (!projectOntoGoalLeaf(gl, qn, q))
                    continue;
                graph::TransitionProjector &tp = *gl.projector;
                projection::PathProjection path;
                if (!tp.projectPath(qn, q, path) || cs.distance(path.points.back(), q) > 1e-6 || !pathValid(tp, path))
                    continue;
                path.points.back() = q;
                Node *goalNode = addNode(q, n->graphState, n->component, false);
                addEdge(n, goalNode, gl.loop, std::move(path.points));
                added.push_back(goalNode);
                if (goalNode->goal)
                {
                    ++goalLeafSuccesses_;
                    return true;
                }
            }
            return false;
        }

        std::size_t MRRT::rootGoalsOnStartLeaves()
        {
            if (goalLeaves_.empty() || !regionGoal_)
                return 0;
            std::vector<Node *> starts;
            for (auto *n : nodes_)
                if (n->start)
                    starts.push_back(n);
            std::size_t rooted = 0;
            for (Node *s : starts)
                for (auto &gl : goalLeaves_)
                {
                    if (ptc_ && (*ptc_)())
                        return rooted;
                    // The leaf of the region's state through the start (its parametrization at the start:
                    // where the feet stand), the region's locks, the locked coordinates first.
                    ++goalLeafAttempts_;
                    Eigen::VectorXd q;
                    if (!projectOntoGoalLeaf(gl, space_->configuration(s->state), q))
                        continue;
                    Component *c = newComponent();
                    c->hasGoal = true;
                    Node *n = addNode(q, gl.state, c, false);
                    n->goal = true;
                    ++rooted;
                    connect(s, n);  // on one leaf, in one state: perhaps directly
                }
            return rooted;
        }

        model::WalkSettings MRRT::walkSettings() const
        {
            model::WalkSettings w;
            w.step = si_->getStateValidityCheckingResolution() * space_->getMaximumExtent();
            return w;
        }

        bool MRRT::pathValid(graph::TransitionProjector &tp, const projection::PathProjection &path)
        {
            // All or nothing, samples checked by bisection (van der Corput order), so that a collision in
            // the middle of a long connection is found early.
            model::PathWalker &walker = pathWalker();
            return walker
                .walk(path.points, tp.pathProjector().validatingCurve(path.points),
                      [this](const Eigen::Ref<const Eigen::VectorXd> &q) { return isValid(q); },
                      model::WalkOrder::Bisection, walkSettings(), [this]() { return ptc_ && (*ptc_)(); })
                .valid();
        }

        model::PathWalker &MRRT::pathWalker()
        {
            // One walker per planner: its sample buffers are reused by every extension and connection.
            if (!walker_)
                walker_ = std::make_unique<model::PathWalker>(space_->configurationSpace());
            return *walker_;
        }

        bool MRRT::isValid(const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            space_->configuration(scratch_) = q;
            return si_->isValid(scratch_);
        }

        bool MRRT::validPrefix(graph::TransitionProjector &tp, projection::PathProjection &path, bool *collided)
        {
            auto &P = path.points;
            model::PathWalker &walker = pathWalker();
            const auto valid = [this](const Eigen::Ref<const Eigen::VectorXd> &q) { return isValid(q); };
            const auto interrupt = [this]() { return ptc_ && (*ptc_)(); };
            const model::WalkResult r =
                walker.walk(P, tp.pathProjector().validatingCurve(P), valid, model::WalkOrder::Prefix, walkSettings(), interrupt);
            if (collided)
                *collided = r.end == model::WalkEnd::Invalid;
            if (r.valid())
                return true;
            // Keep the IPs up to the segment of the last valid sample, then a freshly certified piece up to
            // that sample (it lies on the projected segment, but the segment to it must carry its own
            // certificate), checked all or nothing.
            const std::size_t keep = std::min(P.size(), r.segment + 1);
            std::vector<Eigen::VectorXd> kept(P.begin(), P.begin() + static_cast<std::ptrdiff_t>(keep));
            if (r.t > 0.0 && r.end != model::WalkEnd::Interrupted)
            {
                projection::PathProjection piece;
                if (tp.projectPath(kept.back(), r.lastValid, piece) && piece.points.size() >= 2 &&
                    walker.walk(piece.points, tp.pathProjector().validatingCurve(piece.points), valid, model::WalkOrder::AllOrNothing,
                                walkSettings(), interrupt)
                        .valid())
                    kept.insert(kept.end(), piece.points.begin() + 1, piece.points.end());
            }
            P = std::move(kept);
            path.success = false;
            return false;
        }

        void MRRT::extend(Node *near, int transition, const Eigen::VectorXd &qrand, std::vector<Node *> &added,
                          const ompl::base::PlannerTerminationCondition &ptc, Node *crossingPartner)
        {
            const auto &g = space_->graph();
            const auto &cs = space_->configurationSpace();
            const auto &T = g.transition(transition);
            auto &stats = statistics_[static_cast<std::size_t>(transition)];
            ++stats.attempts;
            ++progressAttempts_;
            const std::vector<int> steps = T.isWaypoint() ? T.chain : std::vector<int>{transition};
            Node *current = near;
            Node *partner = nullptr;  // crossed-foliation: the node whose leaf the extension targets
            Eigen::VectorXd guess = qrand, qt(cs.nq()), goal(cs.nq());
            projection::PathProjection path;
            const double range = range_ > 0.0 ? range_ : defaultRangeFraction * space_->getMaximumExtent();
            if (localTargets_ && (T.destination != T.origin || T.isWaypoint()))
            {
                const auto qn = space_->configuration(near->state);
                const double dr = cs.distance(qn, qrand);
                if (dr > range)
                    cs.interpolate(qn, qrand, range / dr, guess);
            }
            for (std::size_t idx = 0; idx < steps.size(); ++idx)
            {
                const int sub = steps[idx];
                const auto &S = g.transition(sub);
                graph::TransitionProjector &tp = projector(sub);
                const auto qc = space_->configuration(current->state);
                tp.setLeafFrom(qc);
                if (S.isCrossedFoliation() && crossingPartner)
                {
                    tp.setCrossingLeafFrom(space_->configuration(crossingPartner->state));
                    partner = crossingPartner;
                }
                else if (S.isCrossedFoliation())
                {
                    // A leaf of the crossing foliation reached by another component (Sec. 3.2.3).
                    std::vector<const Leaf *> candidates;
                    for (const auto &c : components_)
                    {
                        if (c.get() == current->component)
                            continue;
                        auto it = c->leaves.find(S.crossing);
                        if (it != c->leaves.end())
                            for (const auto &l : it->second)
                                candidates.push_back(&l);
                    }
                    if (candidates.empty())
                    {
                        ++stats.projectionFailures;
                        return;
                    }
                    const Leaf *l = candidates[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(candidates.size()) - 1))];
                    tp.setCrossingLeafFrom(space_->configuration(l->node->state));
                    partner = l->node;
                }
                qt = guess;
                tp.holdLockedComponents(qc, qt);
                bool projected = tp.projectTarget(qt) == constraints::SolverStatus::Success;
                // The previous target may already lie in this one (a pre-placement way-point is in the
                // grasp state): the chain then aims further, at the random configuration, and if that
                // motion goes nowhere the way-point node itself becomes a node of the destination.
                auto reachedHere = [&]() {
                    if (current->hidden && !g.state(S.destination).waypoint)
                    {
                        current->hidden = false;
                        current->graphState = S.destination;
                        current->state->as<graph::GraphStateSpace::StateType>()->graphState = S.destination;
                        index(current->component, current);
                    }
                };
                bool atDestination = false;
                if (projected && idx > 0 && cs.distance(qc, qt) < 1e-9)
                {
                    atDestination = true;
                    qt = qrand;
                    if (localTargets_)
                    {
                        const double dr = cs.distance(qc, qrand);
                        if (dr > range)
                            cs.interpolate(qc, qrand, range / dr, qt);
                    }
                    projected = tp.projectTarget(qt) == constraints::SolverStatus::Success;
                }
                if (!projected)
                {
                    ++stats.projectionFailures;
                    if (atDestination)
                        reachedHere();
                    return;
                }
                const double d = cs.distance(qc, qt);
                if (d < 1e-9)
                {
                    // Already there: the current node is in the destination.
                    reachedHere();
                    guess = qt;
                    continue;
                }
                // The range limits exploration steps on a leaf (loop transitions); a transition to
                // another state aims at its destination, and a chain must reach each way-point.
                const bool loop = S.destination == S.origin && steps.size() == 1;
                const bool truncated = loop && d > range;
                if (truncated)
                    cs.interpolate(qc, qt, range / d, goal);
                else
                    goal = qt;
                const bool projectedPath = tp.projectPath(qc, goal, path);
                if (!projectedPath)
                    ++stats.pathProjectionFailures;
                bool collided = false;
                const bool valid = path.points.size() >= 2 && validPrefix(tp, path, &collided);
                if (collided)
                    ++stats.collisions;
                if (path.points.size() < 2 || cs.distance(path.points.front(), path.points.back()) < 1e-9)
                {
                    if (atDestination)
                        reachedHere();
                    return;
                }
                const Eigen::VectorXd end = path.points.back();
                const bool reached = projectedPath && valid && !truncated;
                int gs;
                if (reached)
                    gs = g.state(S.destination).waypoint ? S.destination : g.stateOf(end, functions_, space_->solverSettings().tolerance);
                else
                    gs = g.state(S.state).waypoint ? S.state : g.stateOf(end, functions_, space_->solverSettings().tolerance);
                if (gs < 0)
                    gs = reached ? S.destination : S.state;
                Node *node = addNode(end, gs, current->component, g.state(gs).waypoint);
                addEdge(current, node, sub, std::move(path.points));
                added.push_back(node);
                if (partner && reached)
                    crossings_.emplace_back(node, partner);
                if (!reached || ptc)
                    return;
                current = node;
                guess = qt;
            }
            ++stats.successes;
            if (partner && crossedBridges_)
                bridges_.emplace_back(current, partner);
        }

        bool MRRT::crossesFoliation(const graph::GraphTransition &T) const
        {
            return T.isCrossedFoliation() || (T.isWaypoint() && space_->graph().transition(T.chain.front()).isCrossedFoliation());
        }

        void MRRT::crossTowardsNearest(Node *n, std::vector<Node *> &added, const ompl::base::PlannerTerminationCondition &ptc)
        {
            if (n->hidden)
                return;
            const auto &g = space_->graph();
            for (int t : g.state(n->graphState).outgoing)
            {
                const auto &T = g.transition(t);
                if (T.internal || !crossesFoliation(T) || !crossedFoliation_ || weights_[static_cast<std::size_t>(t)] <= 0.0 || ptc)
                    continue;
                const int crossing = g.transition(T.isWaypoint() ? T.chain.front() : t).crossing;
                Node *best = nullptr;
                double bestDistance = std::numeric_limits<double>::infinity();
                for (const auto &c : components_)
                {
                    if (c.get() == n->component)
                        continue;
                    auto it = c->leaves.find(crossing);
                    if (it == c->leaves.end())
                        continue;
                    for (const auto &l : it->second)
                    {
                        const double d = si_->distance(n->state, l.node->state);
                        if (d < bestDistance)
                        {
                            bestDistance = d;
                            best = l.node;
                        }
                    }
                }
                if (!best)
                    continue;
                ++crossAttempts_;
                extend(n, t, space_->configuration(best->state), added, ptc, best);
            }
        }

        bool MRRT::growOnLeaf(Node *n, Node *m, std::vector<Node *> &added, const ompl::base::PlannerTerminationCondition &ptc)
        {
            // RRT-Connect on the shared leaf: a step (the range) of a towards b along the state's loop, then
            // the roles swap, until the two meet, a step is blocked, or the budget is spent.
            Node *a = n, *b = m;
            for (unsigned int k = 0; k < leafGrowth_ && !ptc; ++k)
            {
                const int loop = a->graphState >= 0 ? loopOf_[static_cast<std::size_t>(a->graphState)] : -1;
                if (loop < 0 || a->component == b->component)
                    return a->component == b->component;
                const std::size_t before = added.size();
                ++leafGrowthSteps_;
                extend(a, loop, space_->configuration(b->state), added, ptc);
                if (added.size() == before || added.back()->hidden || added.back()->graphState != a->graphState)
                    return false;
                Node *reached = added.back();
                if (connect(reached, b))
                    return true;
                a = b;
                b = reached;
            }
            return false;
        }

        bool MRRT::shareLeaf(Node *n, Node *m)
        {
            for (const auto &s : sharedLeaves_)
                if (s.first->graphState == n->graphState &&
                    ((s.first->component == n->component && s.second->component == m->component) ||
                     (s.first->component == m->component && s.second->component == n->component)) &&
                    (s.first->leaf - n->leaf).norm() <= leafMatchTolerance)
                    return false;
            if (sharedLeaves_.size() >= maxSharedLeaves)
                sharedLeaves_.erase(sharedLeaves_.begin());
            sharedLeaves_.emplace_back(n, m);
            return true;
        }

        void MRRT::exploreSharedLeaves(const Eigen::VectorXd &qrand, std::vector<Node *> &added,
                                       const ompl::base::PlannerTerminationCondition &ptc)
        {
            sharedLeaves_.erase(std::remove_if(sharedLeaves_.begin(), sharedLeaves_.end(),
                                               [](const std::pair<Node *, Node *> &s) {
                                                   return s.first->component == s.second->component;
                                               }),
                                sharedLeaves_.end());
            if (sharedLeaves_.empty())
                return;
            // One shared leaf per iteration, in turn.
            const auto s = sharedLeaves_[static_cast<std::size_t>(progressIterations_.load()) % sharedLeaves_.size()];
            for (Node *side : {s.first, s.second})
            {
                if (ptc || s.first->component == s.second->component)
                    break;
                const int loop = loopOf_[static_cast<std::size_t>(side->graphState)];
                auto it = side->component->inState.find(side->graphState);
                if (loop < 0 || it == side->component->inState.end())
                    continue;
                Node *near = nullptr;
                double best = std::numeric_limits<double>::infinity();
                for (Node *k : it->second)
                {
                    if (k->hidden || k->leaf.size() != side->leaf.size() || (k->leaf - side->leaf).norm() > leafMatchTolerance)
                        continue;
                    const double d = space_->configurationSpace().distance(space_->configuration(k->state), qrand);
                    if (d < best)
                    {
                        best = d;
                        near = k;
                    }
                }
                if (near)
                {
                    ++sharedLeafExtensions_;
                    extend(near, loop, qrand, added, ptc);
                }
            }
        }

        void MRRT::bridge(Node *n, Node *m, std::vector<Node *> &added, const ompl::base::PlannerTerminationCondition &ptc)
        {
            if (n->hidden || m->hidden || n->component == m->component || n->graphState != m->graphState)
                return;
            const auto &g = space_->graph();
            const Eigen::VectorXd qn = space_->configuration(n->state), qm = space_->configuration(m->state);
            for (int t : g.state(n->graphState).outgoing)
            {
                const auto &T = g.transition(t);
                if (T.internal || T.foliation || crossesFoliation(T) || (T.destination == T.origin && !T.isWaypoint()) ||
                    weights_[static_cast<std::size_t>(t)] <= 0.0 || ptc)
                    continue;
                ++bridgeAttempts_;
                extend(n, t, qm, added, ptc);
                if (!ptc)
                    extend(m, t, qn, added, ptc);
            }
        }

        bool MRRT::connectDirected(Node *a, Node *b)
        {
            const auto &g = space_->graph();
            const double tol = space_->solverSettings().tolerance;
            const auto qa = space_->configuration(a->state);
            const auto qb = space_->configuration(b->state);
            for (int t : g.state(a->graphState).outgoing)
            {
                const auto &T = g.transition(t);
                if (T.isWaypoint() || T.isCrossedFoliation() || T.destination != b->graphState)
                    continue;
                if (!g.contains(T.state, qa, functions_, tol) || !g.contains(T.state, qb, functions_, tol) ||
                    !g.sameLeaf(t, qa, qb, functions_, tol))
                    continue;
                graph::TransitionProjector &tp = projector(t);
                tp.setLeafFrom(qa);
                projection::PathProjection path;
                if (!tp.projectPath(qa, qb, path) || space_->configurationSpace().distance(path.points.back(), qb) > 1e-6)
                    continue;
                if (!pathValid(tp, path))
                    continue;
                path.points.back() = qb;
                ++statistics_[static_cast<std::size_t>(t)].connections;
                ++progressConnections_;
                addEdge(a, b, t, std::move(path.points));
                merge(a->component, b->component);
                return true;
            }
            return false;
        }

        bool MRRT::connect(Node *a, Node *b)
        {
            if (a->component == b->component || a->hidden || b->hidden)
                return false;
            return connectDirected(a, b) || connectDirected(b, a);
        }

        bool MRRT::solutionFound()
        {
            for (const auto &c : components_)
                if (c->hasStart && c->hasGoal)
                    return true;
            return false;
        }

        void MRRT::buildSolution()
        {
            // Breadth-first search from the start nodes to a goal node of the same component.
            std::map<const Node *, Edge *> via;
            std::deque<Node *> queue;
            for (auto *n : nodes_)
                if (n->start && n->component->hasGoal)
                {
                    queue.push_back(n);
                    via[n] = nullptr;
                }
            Node *reached = nullptr;
            while (!queue.empty() && !reached)
            {
                Node *n = queue.front();
                queue.pop_front();
                if (n->goal)
                {
                    reached = n;
                    break;
                }
                for (Edge *e : n->edges)
                {
                    Node *m = e->from == n ? e->to : e->from;
                    if (via.count(m))
                        continue;
                    via[m] = e;
                    queue.push_back(m);
                }
            }
            if (!reached)
                return;
            std::vector<std::pair<Edge *, bool>> chain;  // edge, reversed
            for (const Node *n = reached; via[n];)
            {
                Edge *e = via[n];
                const bool reversed = e->from == n;
                chain.emplace_back(e, reversed);
                n = reversed ? e->to : e->from;
            }
            std::reverse(chain.begin(), chain.end());
            solution_ = std::make_shared<ManipulationPath>(spacePtr_);
            const auto &g = space_->graph();
            for (const auto &ce : chain)
            {
                ManipulationSegment s;
                s.transition = ce.first->transition;
                s.name = g.transition(s.transition).name;
                s.points = ce.first->points;
                s.leaf = g.leafOf(s.transition, s.points.front(), functions_);
                s.reversed = ce.second;
                solution_->append(std::move(s));
            }
            if (chain.empty())
            {
                // The start is a goal: a single-point path.
                ManipulationSegment s;
                const auto q = space_->configuration(reached->state);
                s.points = {q, q};
                for (int t : g.state(reached->graphState).outgoing)
                    if (!g.transition(t).isWaypoint())
                    {
                        s.transition = t;
                        break;
                    }
                if (s.transition >= 0)
                {
                    s.name = g.transition(s.transition).name;
                    s.leaf = g.leafOf(s.transition, q, functions_);
                    solution_->append(std::move(s));
                }
            }
        }

        ompl::base::PlannerStatus MRRT::solve(const ompl::base::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            auto *goal = dynamic_cast<ompl::base::GoalSampleableRegion *>(pdef_->getGoal().get());
            if (!goal)
                return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            // Path projections and collision walks poll the termination condition.
            struct Reset
            {
                const ompl::base::PlannerTerminationCondition *&p;
                const ompl::base::Goal *&g;
                ~Reset()
                {
                    p = nullptr;
                    g = nullptr;
                }
            } reset{ptc_, regionGoal_};
            ptc_ = &ptc;
            const auto &g = space_->graph();
            const double tol = space_->solverSettings().tolerance;
            if (!scratch_)
                scratch_ = si_->allocState();
            if (projectors_.size() != g.transitionCount())
                projectors_.resize(g.transitionCount());
            if (statistics_.size() != g.transitionCount())
                statistics_.assign(g.transitionCount(), TransitionStatistics());

            // Roots: the start(s) and every goal configuration (Alg. 3.1, line 2).
            while (const ompl::base::State *st = pis_.nextStart())
            {
                const auto q = space_->configuration(st);
                const int gs = g.stateOf(q, functions_, tol);
                if (gs < 0)
                {
                    OMPL_WARN("%s: a start configuration satisfies no state of the constraint graph", getName().c_str());
                    continue;
                }
                if (!si_->isValid(st))
                {
                    OMPL_WARN("%s: a start configuration is in collision", getName().c_str());
                    continue;
                }
                Component *c = newComponent();
                c->hasStart = true;
                addNode(q, gs, c, false)->start = true;
            }
            bool haveStart = false;
            for (auto *n : nodes_)
                haveStart = haveStart || n->start;
            if (!haveStart)
            {
                OMPL_ERROR("%s: no valid start (in a graph state and collision-free)", getName().c_str());
                return ompl::base::PlannerStatus::INVALID_START;
            }
            if (!goal->couldSample())
                return ompl::base::PlannerStatus::INVALID_GOAL;
            if (!sampler_)
            {
                sampler_ = std::make_shared<spaces::ConfigurationStateSampler>(space_);
                // The sampler's seed comes from the planner's generator: a planner's run depends on its
                // own seed only (setLocalSeed), not on which thread created its sampler first.
                sampler_->setLocalSeed(static_cast<std::uint_fast32_t>(rng_.uniformInt(1, 1 << 30)));
            }

            unsigned int invalidGoals = 0;
            std::size_t goalRoots = 0;  // goal samples rooted by this solve()
            auto pullGoal = [&](const ompl::base::PlannerTerminationCondition &cond) {
                const ompl::base::State *gst = pis_.nextGoal(cond);
                if (!gst)
                    return false;
                const auto q = space_->configuration(gst);
                const int gs = g.stateOf(q, functions_, tol);
                if (gs < 0 || !si_->isValid(gst))
                {
                    ++invalidGoals;
                    OMPL_WARN("%s: a goal configuration %s", getName().c_str(),
                              gs < 0 ? "satisfies no state of the constraint graph" : "is in collision");
                    return true;
                }
                Component *c = newComponent();
                c->hasGoal = true;
                Node *n = addNode(q, gs, c, false);
                n->goal = true;
                ++goalRoots;
                // A goal may be directly reachable from the roots.
                for (auto *m : nodes_)
                    if (m != n && (m->start || m->goal))
                        connect(m, n);
                return true;
            };
            auto goalCount = [&]() {
                std::size_t k = 0;
                for (auto *n : nodes_)
                    k += n->goal ? 1 : 0;
                return k;
            };
            while (goalCount() == 0 && !ptc)
            {
                if (!pullGoal(ptc))
                    break;
                if (goalCount() == 0 && !pis_.haveMoreGoalStates())
                    break;
            }
            if (goalCount() == 0)
            {
                OMPL_ERROR("%s: no valid goal configuration", getName().c_str());
                return invalidGoals > 0 || !ptc ? ompl::base::PlannerStatus::INVALID_GOAL
                                                : ompl::base::PlannerStatus::TIMEOUT;
            }
            // Every goal of a finite set is a root; a lazily sampled region's samples join one by one.
            const bool lazyGoal = dynamic_cast<ompl::base::GoalLazySamples *>(goal) != nullptr;
            regionGoal_ = lazyGoal ? goal : nullptr;
            prepareGoalLeaves(regionGoal_);
            for (auto *n : nodes_)  // the roots added so far
                if (regionGoal_ && !n->goal && regionGoal_->isSatisfied(n->state))
                {
                    n->goal = true;
                    n->component->hasGoal = true;
                }
            goalRoots += rootGoalsOnStartLeaves();
            std::uint64_t sinceGoalRoot = 0;
            while (!lazyGoal && pis_.haveMoreGoalStates() && pis_.getSampledGoalsCount() < goal->maxSampleCount() && !ptc)
                if (!pullGoal(ompl::base::plannerAlwaysTerminatingCondition()))
                    break;

            Node query;
            query.state = si_->allocState();
            Eigen::VectorXd qrand(space_->configurationSpace().nq());
            std::vector<Node *> added;
            std::vector<Component *> snapshot;
            std::vector<Node *> nearest;
            bool solved = solutionFound();
            while (!solved && !ptc)
            {
                ++progressIterations_;
                // A goal region sampled lazily (GoalLazySamples) adds samples while we plan: the next one
                // becomes a root (without waiting for it) once the iterations since the last root reach
                // goalRootInterval_ times 2^(roots - 1), so that the roots' cost (every component is
                // extended at every iteration) stays logarithmic in the iterations.
                if (lazyGoal && pis_.haveMoreGoalStates() && !ptc &&
                    sinceGoalRoot >= static_cast<std::uint64_t>(goalRootInterval_)
                                         << std::min<std::size_t>(goalRoots > 0 ? goalRoots - 1 : 0, 40))
                {
                    sinceGoalRoot = 0;
                    pullGoal(ompl::base::plannerAlwaysTerminatingCondition());
                    solved = solutionFound();
                    if (solved)
                        break;
                }
                ++sinceGoalRoot;
                sampler_->sampleUniform(query.state);
                qrand = space_->configuration(query.state);
                added.clear();
                snapshot.clear();
                for (const auto &c : components_)
                    snapshot.push_back(c.get());
                for (Component *c : snapshot)
                {
                    if (ptc)
                        break;
                    if (c->nn->size() == 0)
                        continue;
                    Node *near = selectNear(c, &query);
                    const int t = chooseTransition(near->graphState);
                    if (t >= 0)
                    {
                        const auto t0 = std::chrono::steady_clock::now();
                        extend(near, t, qrand, added, ptc);
                        statistics_[static_cast<std::size_t>(t)].extensionTime +=
                            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    }
                }
                if (leafGrowth_ > 0 && !sharedLeaves_.empty())
                    exploreSharedLeaves(qrand, added, ptc);
                // Crossed connections: the new nodes onto the nearest leaves other components reached.
                if (crossedConnections_ && crossedFoliation_)
                    for (std::size_t i = 0, count = added.size(); i < count && !ptc; ++i)
                        crossTowardsNearest(added[i], added, ptc);
                // Alg. 3.3: the new nodes pairwise, then each to the nearest nodes of the other components.
                // A node made on a crossing leaf first tries the node that leaf came from (Sec. 3.2.3).
                for (const auto &pair : crossings_)
                    if (!ptc)
                        connect(pair.first, pair.second);
                crossings_.clear();
                // Crossed-foliation bridges: both ends of a crossing, one step out of their state each.
                for (std::size_t b = 0; b < bridges_.size() && !ptc; ++b)
                    bridge(bridges_[b].first, bridges_[b].second, added, ptc);
                bridges_.clear();
                for (std::size_t i = 0; i < added.size() && !ptc; ++i)
                    for (std::size_t j = i + 1; j < added.size() && !ptc; ++j)
                        connect(added[i], added[j]);
                if (connectionAttempts_ > 0)
                    for (std::size_t i = 0; i < added.size() && !ptc; ++i)
                    {
                        Node *n = added[i];
                        if (n->hidden)
                            continue;
                        snapshot.clear();
                        for (const auto &c : components_)
                            if (c.get() != n->component)
                                snapshot.push_back(c.get());
                        for (Component *c : snapshot)
                        {
                            if (ptc || c->nn->size() == 0 || n->component == c)
                                continue;
                            c->nn->nearestK(n, connectionAttempts_, nearest);
                            for (Node *m : nearest)
                            {
                                if (std::find(added.begin(), added.end(), m) != added.end())
                                    continue;  // tried pairwise above
                                if (connect(n, m))
                                    break;
                            }
                        }
                    }
                // Leaf connections: each new node to the nearest node on its leaf in every other component.
                if (leafConnections_)
                    for (std::size_t i = 0; i < added.size() && !ptc; ++i)
                    {
                        Node *n = added[i];
                        if (n->hidden || !n->leafKnown)
                            continue;
                        snapshot.clear();
                        for (const auto &c : components_)
                            if (c.get() != n->component)
                                snapshot.push_back(c.get());
                        for (Component *c : snapshot)
                        {
                            if (ptc || n->component == c)
                                continue;
                            auto it = c->inState.find(n->graphState);
                            if (it == c->inState.end())
                                continue;
                            Node *best = nullptr;
                            double bestDistance = std::numeric_limits<double>::infinity();
                            for (Node *m : it->second)
                            {
                                if (m->leaf.size() != n->leaf.size() || (m->leaf - n->leaf).norm() > leafMatchTolerance)
                                    continue;
                                const double d = si_->distance(n->state, m->state);
                                if (d < bestDistance)
                                {
                                    bestDistance = d;
                                    best = m;
                                }
                            }
                            // A leaf the two components had not shared before: grow them towards each
                            // other there (each shared leaf once; then explored, see below).
                            if (best && !connect(n, best) && leafGrowth_ > 0 && shareLeaf(n, best))
                                growOnLeaf(n, best, added, ptc);
                        }
                    }
                // setGoalInLeaf: the new nodes in a goal region's state, projected onto it on their leaf.
                for (std::size_t i = 0, count = added.size(); i < count && !goalLeaves_.empty() && !ptc; ++i)
                    reachGoalInLeaf(added[i], added);
                solved = solutionFound();
            }
            si_->freeState(query.state);

            OMPL_INFORM("%s: %u nodes in %u components", getName().c_str(), static_cast<unsigned>(nodes_.size()),
                        static_cast<unsigned>(components_.size()));
            if (!solved)
                return ompl::base::PlannerStatus::TIMEOUT;
            buildSolution();
            if (!solution_ || solution_->empty())
                return ompl::base::PlannerStatus::TIMEOUT;
            // The IPs, carrying the segments: PathGeometric::interpolate() (through
            // GraphStateSpace::interpolate) or manipulationPath()->toPathGeometric(si, step) densify it
            // along the certified segments.
            auto path = std::make_shared<ManipulationPathGeometric>(si_, *solution_, 0.0);
            pdef_->addSolutionPath(path, false, 0.0, getName());
            return ompl::base::PlannerStatus::EXACT_SOLUTION;
        }

        void MRRT::getPlannerData(ompl::base::PlannerData &data) const
        {
            Planner::getPlannerData(data);
            if (!space_)
                return;
            for (const auto *n : nodes_)
            {
                ompl::base::PlannerDataVertex v(n->state, n->graphState);
                if (n->start)
                    data.addStartVertex(v);
                else if (n->goal)
                    data.addGoalVertex(v);
                else
                    data.addVertex(v);
            }
            const auto &g = space_->graph();
            for (const auto *e : edges_)
                data.addEdge(ompl::base::PlannerDataVertex(e->from->state, e->from->graphState),
                             ompl::base::PlannerDataVertex(e->to->state, e->to->graphState),
                             TransitionEdge(e->transition, g.transition(e->transition).name));

            // The counters as properties (names in the header's file comment); Benchmark copies them
            // into the run's properties.
            auto &p = data.properties;
            const auto integer = [&p](const std::string &name, std::uint64_t value) {
                p[name + " INTEGER"] = std::to_string(value);
            };
            TransitionStatistics total;
            const std::vector<std::string> stems = transitionPropertyStems(g);
            std::map<std::string, TransitionStatistics> columns;  // by stem: a transition's, or a kind's
            for (std::size_t t = 0; t < statistics_.size() && t < stems.size(); ++t)
            {
                accumulate(total, statistics_[t]);
                if (!stems[t].empty())
                    accumulate(columns[stems[t]], statistics_[t]);
            }
            for (const auto &column : columns)
            {
                const TransitionStatistics &s = column.second;
                const std::string &stem = column.first;
                integer("mrrt_attempts_" + stem, s.attempts);
                integer("mrrt_successes_" + stem, s.successes);
                integer("mrrt_projection_failures_" + stem, s.projectionFailures);
                integer("mrrt_path_projection_failures_" + stem, s.pathProjectionFailures);
                integer("mrrt_collisions_" + stem, s.collisions);
                integer("mrrt_connections_" + stem, s.connections);
                std::ostringstream time;
                time << std::setprecision(9) << s.extensionTime;
                p["mrrt_extension_time_" + stem + " REAL"] = time.str();
            }
            integer("mrrt_nodes", nodes_.size());
            integer("mrrt_goal_leaf_attempts", goalLeafAttempts_);
            integer("mrrt_goal_leaf_successes", goalLeafSuccesses_);
            integer("mrrt_bridge_attempts", bridgeAttempts_);
            integer("mrrt_cross_attempts", crossAttempts_);
            integer("mrrt_leaf_growth_steps", leafGrowthSteps_);
            integer("mrrt_shared_leaf_extensions", sharedLeafExtensions_);
            integer("mrrt_components", components_.size());
            integer("mrrt_iterations", progressIterations_.load());
            integer("mrrt_attempts", total.attempts);
            integer("mrrt_projection_failures", total.projectionFailures);
            integer("mrrt_path_projection_failures", total.pathProjectionFailures);
            integer("mrrt_collisions", total.collisions);
            integer("mrrt_extension_successes", total.successes);
            integer("mrrt_connections", total.connections);
        }

        std::vector<std::string> MRRT::transitionPropertyStems(const graph::ConstraintGraph &graph)
        {
            std::vector<std::string> stems(graph.transitionCount());
            std::size_t reported = 0;
            for (std::size_t t = 0; t < graph.transitionCount(); ++t)
                reported += graph.transition(static_cast<int>(t)).foliation ? 0 : 1;
            if (reported > maxTransitionColumns)
            {
                // By kind (the column stems "kind_loop", "kind_change", "kind_crossed", "kind_step").
                for (std::size_t t = 0; t < graph.transitionCount(); ++t)
                {
                    const auto &T = graph.transition(static_cast<int>(t));
                    stems[t] = T.foliation              ? ""
                               : T.isCrossedFoliation() ? "kind_crossed"
                               : T.internal             ? "kind_step"
                               : T.origin == T.destination ? "kind_loop"
                                                           : "kind_change";
                }
                return stems;
            }
            std::set<std::string> used;  // lower case: SQLite compares column names ignoring case
            const auto lower = [](std::string s) {
                for (char &c : s)
                    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
                return s;
            };
            // "kind_…" stems are the per-kind columns of large graphs: never a transition's.
            used.insert({"kind_loop", "kind_change", "kind_crossed", "kind_step"});
            for (std::size_t t = 0; t < graph.transitionCount(); ++t)
            {
                if (graph.transition(static_cast<int>(t)).foliation)
                    continue;
                std::string stem = graph.transition(static_cast<int>(t)).name;
                for (char &c : stem)
                {
                    const auto u = static_cast<unsigned char>(c);
                    const bool safe = (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9') || u == '_';
                    if (!safe)
                        c = '_';
                }
                if (stem.empty())
                    stem = "transition";
                while (used.count(lower(stem)))
                    stem += "_" + std::to_string(t);
                used.insert(lower(stem));
                stems[t] = std::move(stem);
            }
            return stems;
        }

        void MRRT::printTransitionStatistics(std::ostream &out) const
        {
            if (!space_)
                return;
            const auto &g = space_->graph();
            // The name column as wide as the longest name; every number column one wider than its header.
            std::size_t width = std::string("transition").size();
            for (std::size_t t = 0; t < g.transitionCount(); ++t)
                width = std::max(width, g.transition(static_cast<int>(t)).name.size());
            const int w = 11;
            std::ostringstream table;
            table << std::left << std::setw(static_cast<int>(width)) << "transition" << std::right << std::setw(w)
                  << "attempts" << std::setw(w) << "proj.fail" << std::setw(w) << "path.fail" << std::setw(w) << "collide"
                  << std::setw(w) << "success" << std::setw(w) << "connect" << std::setw(w) << "time (s)" << "\n";
            for (std::size_t t = 0; t < statistics_.size() && t < g.transitionCount(); ++t)
            {
                const auto &s = statistics_[t];
                table << std::left << std::setw(static_cast<int>(width)) << g.transition(static_cast<int>(t)).name
                      << std::right << std::setw(w) << s.attempts << std::setw(w) << s.projectionFailures << std::setw(w)
                      << s.pathProjectionFailures << std::setw(w) << s.collisions << std::setw(w) << s.successes
                      << std::setw(w) << s.connections << std::setw(w) << std::setprecision(3) << s.extensionTime << "\n";
            }
            out << table.str();
        }
    }  // namespace planners
}  // namespace ompl_manip
