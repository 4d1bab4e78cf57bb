#include "ompl_manip/graph/ConstraintGraph.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ompl_manip
{
    namespace graph
    {
        namespace
        {
            /** Append the constraints of `from` to `to` at their levels in `from` (a state's stability
                criterion stays below its contacts, Sec. 2.3.2; parametrizations are at level 0), skipping
                those already in `to` (the same Constraint object); returns the entries added (indices
                in `to`). */
            std::vector<std::size_t> merge(constraints::ConstraintSet &to, const constraints::ConstraintSet &from,
                                           bool keepRightHandSides)
            {
                std::vector<std::size_t> added;
                for (std::size_t i = 0; i < from.size(); ++i)
                {
                    bool present = false;
                    for (std::size_t j = 0; j < to.size() && !present; ++j)
                        present = to.constraint(j) == from.constraint(i) &&
                                  to.rightHandSide(j).isApprox(from.rightHandSide(i));
                    if (present && keepRightHandSides)
                        continue;
                    const std::size_t k = to.add(from.constraint(i), from.level(i));
                    if (keepRightHandSides)
                        to.setRightHandSide(k, from.rightHandSide(i));
                    added.push_back(k);
                }
                return added;
            }

            /** A DOT string literal of the given lines (escaped, joined by DOT's line break). */
            std::string quoted(const std::vector<std::string> &lines)
            {
                std::string out = "\"";
                for (std::size_t i = 0; i < lines.size(); ++i)
                {
                    if (i > 0)
                        out += "\\n";
                    for (char c : lines[i])
                    {
                        if (c == '"' || c == '\\')
                            out += '\\';
                        out += c;
                    }
                }
                return out + "\"";
            }
        }  // namespace

        ConstraintGraph::ConstraintGraph(ConfigurationSpaceConstPtr space) : space_(std::move(space))
        {
            if (!space_)
                throw std::invalid_argument("ConstraintGraph: null configuration space");
        }

        int ConstraintGraph::addState(const std::string &name, constraints::ConstraintSet constraints, bool waypoint)
        {
            if (name.empty())
                throw std::invalid_argument("ConstraintGraph::addState: empty state name");
            if (findState(name) >= 0)
                throw std::invalid_argument("ConstraintGraph::addState: a state named '" + name + "' already exists");
            checkSet(constraints, "state '" + name + "'");
            GraphState s;
            s.name = name;
            s.constraints = std::move(constraints);
            s.waypoint = waypoint;
            states_.push_back(std::move(s));
            return static_cast<int>(states_.size()) - 1;
        }

        int ConstraintGraph::addTransition(const std::string &name, int origin, int destination, int state,
                                           constraints::ConstraintSet parametrization, double weight)
        {
            if (name.empty())
                throw std::invalid_argument("ConstraintGraph::addTransition: empty transition name");
            if (findTransition(name) >= 0)
                throw std::invalid_argument("ConstraintGraph::addTransition: a transition named '" + name +
                                            "' already exists");
            const std::string what = "transition '" + name + "'";
            checkState(origin, what + " origin");
            checkState(destination, what + " destination");
            checkState(state, what + " state");
            if (!(weight >= 0.0) || !std::isfinite(weight))
                throw std::invalid_argument("ConstraintGraph: " + what + " has weight " + std::to_string(weight) +
                                            " (expected a finite value >= 0)");
            checkSet(parametrization, what);
            GraphTransition t;
            t.name = name;
            t.origin = origin;
            t.destination = destination;
            t.state = state;
            t.parametrization = std::move(parametrization);
            t.weight = weight;
            transitions_.push_back(std::move(t));
            const int index = static_cast<int>(transitions_.size()) - 1;
            states_[static_cast<std::size_t>(origin)].outgoing.push_back(index);
            return index;
        }

        int ConstraintGraph::addTransition(const std::string &name, const std::string &origin,
                                           const std::string &destination, const std::string &state,
                                           constraints::ConstraintSet parametrization, double weight)
        {
            auto find = [&](const std::string &s, const char *role) {
                const int i = findState(s);
                if (i < 0)
                    throw std::invalid_argument("ConstraintGraph: transition '" + name + "' " + role +
                                                " is an unknown state '" + s + "'");
                return i;
            };
            return addTransition(name, find(origin, "origin"), find(destination, "destination"), find(state, "state"),
                                 std::move(parametrization), weight);
        }

        int ConstraintGraph::addFoliation(const std::string &name, int state, constraints::ConstraintSet parametrization)
        {
            if (parametrization.empty())
                throw std::invalid_argument("ConstraintGraph: foliation '" + name + "' has no parametrization");
            const int index = addTransition(name, state, state, state, std::move(parametrization), 0.0);
            auto &t = transitions_[static_cast<std::size_t>(index)];
            t.foliation = true;
            t.internal = true;
            auto &outgoing = states_[static_cast<std::size_t>(state)].outgoing;
            outgoing.erase(std::remove(outgoing.begin(), outgoing.end(), index), outgoing.end());
            return index;
        }

        int ConstraintGraph::addCrossedFoliationTransition(const std::string &name, int base, int crossing, double weight)
        {
            if (base < 0 || base >= static_cast<int>(transitions_.size()) || crossing < 0 ||
                crossing >= static_cast<int>(transitions_.size()))
                throw std::invalid_argument("ConstraintGraph: crossed-foliation transition '" + name +
                                            "' refers to transition " + std::to_string(base) + " / " +
                                            std::to_string(crossing) + " of " + std::to_string(transitions_.size()));
            if (transitions_[static_cast<std::size_t>(crossing)].parametrization.empty())
                throw std::invalid_argument("ConstraintGraph: crossed-foliation transition '" + name +
                                            "': crossing transition '" + transitions_[static_cast<std::size_t>(crossing)].name +
                                            "' induces no foliation (no parametrization)");
            if (transitions_[static_cast<std::size_t>(base)].foliation)
                throw std::invalid_argument("ConstraintGraph: crossed-foliation transition '" + name + "': base '" +
                                            transitions_[static_cast<std::size_t>(base)].name +
                                            "' is a foliation, not a transition");
            const GraphTransition b = transitions_[static_cast<std::size_t>(base)];
            const int index = addTransition(name, b.origin, b.destination, b.state, b.parametrization, weight);
            transitions_[static_cast<std::size_t>(index)].crossing = crossing;
            transitions_[static_cast<std::size_t>(index)].internal = b.internal;
            if (b.internal)  // a sub-transition variant: only reachable through a chain
                transitions_[static_cast<std::size_t>(index)].internal = true;
            return index;
        }

        int ConstraintGraph::addWaypointTransition(const std::string &name, const std::vector<int> &chain, double weight)
        {
            if (chain.size() < 2)
                throw std::invalid_argument("ConstraintGraph: way-point transition '" + name + "' has a chain of " +
                                            std::to_string(chain.size()) + " transition(s), expected at least 2");
            for (std::size_t i = 0; i < chain.size(); ++i)
            {
                if (chain[i] < 0 || chain[i] >= static_cast<int>(transitions_.size()))
                    throw std::invalid_argument("ConstraintGraph: way-point transition '" + name + "' element " +
                                                std::to_string(i) + " is transition " + std::to_string(chain[i]) +
                                                " of " + std::to_string(transitions_.size()));
                const auto &t = transitions_[static_cast<std::size_t>(chain[i])];
                if (t.isWaypoint())
                    throw std::invalid_argument("ConstraintGraph: way-point transition '" + name + "' element '" +
                                                t.name + "' is itself a way-point transition");
                if (i > 0 && transitions_[static_cast<std::size_t>(chain[i - 1])].destination != t.origin)
                    throw std::invalid_argument(
                        "ConstraintGraph: way-point transition '" + name + "': '" +
                        transitions_[static_cast<std::size_t>(chain[i - 1])].name + "' ends in '" +
                        states_[static_cast<std::size_t>(transitions_[static_cast<std::size_t>(chain[i - 1])].destination)].name +
                        "' but '" + t.name + "' starts in '" + states_[static_cast<std::size_t>(t.origin)].name + "'");
            }
            const auto &first = transitions_[static_cast<std::size_t>(chain.front())];
            const auto &last = transitions_[static_cast<std::size_t>(chain.back())];
            const int index = addTransition(name, first.origin, last.destination, first.state, {}, weight);
            transitions_[static_cast<std::size_t>(index)].chain = chain;
            for (int c : chain)
                transitions_[static_cast<std::size_t>(c)].internal = true;
            return index;
        }

        int ConstraintGraph::findState(const std::string &name) const
        {
            for (std::size_t i = 0; i < states_.size(); ++i)
                if (states_[i].name == name)
                    return static_cast<int>(i);
            return -1;
        }

        int ConstraintGraph::findTransition(const std::string &name) const
        {
            for (std::size_t i = 0; i < transitions_.size(); ++i)
                if (transitions_[i].name == name)
                    return static_cast<int>(i);
            return -1;
        }

        void ConstraintGraph::checkState(int i, const std::string &what) const
        {
            if (i < 0 || i >= static_cast<int>(states_.size()))
                throw std::invalid_argument("ConstraintGraph: " + what + " is state " + std::to_string(i) +
                                            ", the graph has " + std::to_string(states_.size()) + " states");
        }

        void ConstraintGraph::checkSet(const constraints::ConstraintSet &set, const std::string &owner) const
        {
            if (set.empty())
                return;
            if (set.nq() != space_->nq() || set.nv() != space_->nv())
                throw std::invalid_argument("ConstraintGraph: the constraints of " + owner + " ('" + set.describe() +
                                            "') take configurations of size " + std::to_string(set.nq()) + "/" +
                                            std::to_string(set.nv()) + ", the configuration space has " +
                                            std::to_string(space_->nq()) + "/" + std::to_string(space_->nv()));
            for (std::size_t i = 0; i < set.size(); ++i)
                if (set.rightHandSide(i).size() != set.constraint(i)->function()->outputSize())
                    throw std::invalid_argument("ConstraintGraph: " + owner + ", constraint '" + set.constraint(i)->name() +
                                                "' has a right-hand side of size " +
                                                std::to_string(set.rightHandSide(i).size()) + ", expected " +
                                                std::to_string(set.constraint(i)->function()->outputSize()));
        }

        void ConstraintGraph::validate() const
        {
            if (states_.empty())
                throw std::invalid_argument("ConstraintGraph: the graph has no state");
            for (const auto &s : states_)
                checkSet(s.constraints, "state '" + s.name + "'");
            for (std::size_t i = 0; i < transitions_.size(); ++i)
            {
                const auto &t = transitions_[i];
                const std::string what = "transition '" + t.name + "'";
                checkState(t.origin, what + " origin");
                checkState(t.destination, what + " destination");
                checkState(t.state, what + " state");
                checkSet(t.parametrization, what);
                if (t.crossing >= static_cast<int>(transitions_.size()))
                    throw std::invalid_argument("ConstraintGraph: " + what + " crosses transition " +
                                                std::to_string(t.crossing) + " of " + std::to_string(transitions_.size()));
                for (std::size_t k = 0; k < t.chain.size(); ++k)
                {
                    if (t.chain[k] < 0 || t.chain[k] >= static_cast<int>(transitions_.size()))
                        throw std::invalid_argument("ConstraintGraph: " + what + " chain element " + std::to_string(k) +
                                                    " is a dangling transition " + std::to_string(t.chain[k]));
                    if (k > 0 && transitions_[static_cast<std::size_t>(t.chain[k - 1])].destination !=
                                     transitions_[static_cast<std::size_t>(t.chain[k])].origin)
                        throw std::invalid_argument("ConstraintGraph: " + what + " chain is broken at element " +
                                                    std::to_string(k));
                }
            }
            for (std::size_t i = 0; i < states_.size(); ++i)
            {
                const auto &s = states_[i];
                bool hasChoice = false;
                for (int t : s.outgoing)
                    hasChoice = hasChoice || (s.waypoint ? true : !transitions_[static_cast<std::size_t>(t)].internal);
                if (!hasChoice)
                    throw std::invalid_argument("ConstraintGraph: state '" + s.name + "' has no outgoing transition" +
                                                (s.outgoing.empty() ? "" : " a planner can choose (all are internal)"));
            }
        }

        bool ConstraintGraph::contains(int state, const Eigen::Ref<const Eigen::VectorXd> &q,
                                       constraints::FunctionWorkspace &ws, double tolerance) const
        {
            const auto &set = states_.at(static_cast<std::size_t>(state)).constraints;
            return set.empty() || set.isSatisfied(q, ws, tolerance);
        }

        int ConstraintGraph::stateOf(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws,
                                     double tolerance) const
        {
            for (std::size_t i = 0; i < states_.size(); ++i)
                if (!states_[i].waypoint && contains(static_cast<int>(i), q, ws, tolerance))
                    return static_cast<int>(i);
            return -1;
        }

        Eigen::VectorXd ConstraintGraph::leafOf(int transition, const Eigen::Ref<const Eigen::VectorXd> &q,
                                                constraints::FunctionWorkspace &ws) const
        {
            constraints::ConstraintSet p = transitions_.at(static_cast<std::size_t>(transition)).parametrization;
            p.rightHandSideFromConfiguration(q, ws);
            return p.leaf();
        }

        std::vector<int> ConstraintGraph::leafPiecesOf(int transition, const Eigen::Ref<const Eigen::VectorXd> &q,
                                                       constraints::FunctionWorkspace &ws) const
        {
            return transitions_.at(static_cast<std::size_t>(transition)).parametrization.leafPieces(q, ws);
        }

        bool ConstraintGraph::onLeaf(int transition, const Eigen::Ref<const Eigen::VectorXd> &leaf,
                                     const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws,
                                     double tolerance) const
        {
            const auto &param = transitions_.at(static_cast<std::size_t>(transition)).parametrization;
            if (param.empty())
                return true;
            constraints::ConstraintSet p = param;
            p.setLeaf(leaf);
            return p.isSatisfied(q, ws, tolerance);
        }

        bool ConstraintGraph::sameLeaf(int transition, const Eigen::Ref<const Eigen::VectorXd> &q1,
                                       const Eigen::Ref<const Eigen::VectorXd> &q2, constraints::FunctionWorkspace &ws,
                                       double tolerance) const
        {
            if (transitions_.at(static_cast<std::size_t>(transition)).parametrization.empty())
                return true;
            if (leafPiecesOf(transition, q1, ws) != leafPiecesOf(transition, q2, ws))
                return false;
            const Eigen::VectorXd leaf = leafOf(transition, q1, ws);
            return onLeaf(transition, leaf, q2, ws, tolerance);
        }

        bool ConstraintGraph::admits(int transition, const std::vector<Eigen::VectorXd> &path,
                                     constraints::FunctionWorkspace &ws, double tolerance) const
        {
            const auto &t = transitions_.at(static_cast<std::size_t>(transition));
            if (path.empty() || !contains(t.origin, path.front(), ws, tolerance))
                return false;
            const Eigen::VectorXd leaf = leafOf(transition, path.front(), ws);
            const std::vector<int> pieces = leafPiecesOf(transition, path.front(), ws);
            for (const auto &q : path)
                if (!contains(t.state, q, ws, tolerance) || !onLeaf(transition, leaf, q, ws, tolerance) ||
                    leafPiecesOf(transition, q, ws) != pieces)
                    return false;
            return true;
        }

        constraints::ConstraintSet ConstraintGraph::reachabilitySet(int transition,
                                                                    std::vector<std::size_t> *parametrizationEntries) const
        {
            const auto &t = transitions_.at(static_cast<std::size_t>(transition));
            constraints::ConstraintSet set;
            merge(set, states_[static_cast<std::size_t>(t.state)].constraints, true);
            auto p = merge(set, t.parametrization, false);
            if (parametrizationEntries)
                *parametrizationEntries = p;
            return set;
        }

        constraints::ConstraintSet ConstraintGraph::targetSet(int transition, std::vector<std::size_t> *parametrizationEntries,
                                                              std::vector<std::size_t> *crossingEntries) const
        {
            const auto &t = transitions_.at(static_cast<std::size_t>(transition));
            constraints::ConstraintSet set;
            merge(set, states_[static_cast<std::size_t>(t.destination)].constraints, true);
            merge(set, states_[static_cast<std::size_t>(t.state)].constraints, true);
            auto p = merge(set, t.parametrization, false);
            if (parametrizationEntries)
                *parametrizationEntries = p;
            std::vector<std::size_t> c;
            if (t.crossing >= 0)
                c = merge(set, transitions_[static_cast<std::size_t>(t.crossing)].parametrization, false);
            if (crossingEntries)
                *crossingEntries = c;
            return set;
        }

        void ConstraintGraph::writeDot(std::ostream &out) const
        {
            out << "digraph ConstraintGraph {\n  rankdir=LR;\n  node [shape=ellipse, fontname=\"Helvetica\"];\n"
                << "  edge [fontname=\"Helvetica\", fontsize=10];\n";
            for (std::size_t i = 0; i < states_.size(); ++i)
            {
                const auto &s = states_[i];
                out << "  s" << i << " [label="
                    << quoted({s.name, s.constraints.empty() ? std::string("(free)") : s.constraints.describe()})
                    << (s.waypoint ? ", style=dashed" : "") << "];\n";
            }
            for (std::size_t i = 0; i < transitions_.size(); ++i)
            {
                const auto &t = transitions_[i];
                std::vector<std::string> label{t.name};
                if (t.state != t.origin)
                    label.push_back("in " + states_[static_cast<std::size_t>(t.state)].name);
                if (t.isCrossedFoliation())
                    label.push_back("crossing " + transitions_[static_cast<std::size_t>(t.crossing)].name);
                std::string style;
                if (t.foliation)
                    style = ", style=dotted, color=gray60";
                else if (t.isWaypoint())
                    style = ", style=dashed, penwidth=2";
                else if (t.isCrossedFoliation())
                    style = ", color=\"black:invis:black\"";
                else if (t.internal)
                    style = ", color=gray40";
                out << "  s" << t.origin << " -> s" << t.destination << " [label=" << quoted(label) << style << "];\n";
            }
            out << "}\n";
        }

        std::string ConstraintGraph::dot() const
        {
            std::ostringstream s;
            writeDot(s);
            return s.str();
        }

        // ------------------------------------------------------------------ TransitionProjector
        namespace
        {
            constraints::ConstraintSet withExtraConstraints(const ConstraintGraph &graph, int transition,
                                                            const constraints::ConstraintSet &extra,
                                                            std::vector<std::size_t> *param, std::vector<std::size_t> *crossing)
            {
                constraints::ConstraintSet set = graph.targetSet(transition, param, crossing);
                if (extra.empty())
                    return set;
                if (extra.nq() != graph.space()->nq())
                    throw std::invalid_argument("TransitionProjector: transition '" + graph.transition(transition).name +
                                                "': extra target constraints of input size " + std::to_string(extra.nq()) +
                                                " on a configuration space of size " + std::to_string(graph.space()->nq()));
                for (std::size_t i = 0; i < extra.size(); ++i)
                {
                    const std::size_t k = set.add(extra.constraint(i), 0);
                    set.setRightHandSide(k, extra.rightHandSide(i));
                }
                return set;
            }
        }  // namespace

        TransitionProjector::TransitionProjector(const ConstraintGraph &graph, int transition, projection::ProjectorType type,
                                                 projection::ProjectorSettings projectorSettings,
                                                 constraints::SolverSettings solverSettings,
                                                 const constraints::ConstraintSet &extraTarget)
          : graph_(&graph)
          , transition_(transition)
          , target_(graph.space(), withExtraConstraints(graph, transition, extraTarget, &targetParam_, &targetCrossing_),
                    solverSettings)
        {
            // Region constraints (static stability) are checked along the path, not projected onto
            // (DifferentiableFunction::isRegion); the parametrization entries are renumbered.
            std::vector<std::size_t> fullParam;
            const constraints::ConstraintSet full = graph.reachabilitySet(transition, &fullParam);
            constraints::ConstraintSet manifold, regions;
            std::vector<std::size_t> index(full.size(), 0);
            for (std::size_t i = 0; i < full.size(); ++i)
            {
                const bool region = full.constraint(i)->function()->isRegion();
                constraints::ConstraintSet &to = region ? regions : manifold;
                index[i] = to.add(full.constraint(i), region ? 0 : full.level(i));
                to.setRightHandSide(index[i], full.rightHandSide(i));
                if (region)
                    for (std::size_t p : fullParam)
                        if (p == i)
                            throw std::logic_error("TransitionProjector: transition '" + graph.transition(transition).name +
                                                   "' has a region constraint in its parametrization");
            }
            for (std::size_t p : fullParam)
                pathParam_.push_back(index[p]);
            path_ = projection::makeProjector(type, graph.space(), std::move(manifold), projectorSettings, solverSettings);
            path_->setRegions(std::move(regions));
        }

        void TransitionProjector::setLeafFrom(const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            const auto &param = graph_->transition(transition_).parametrization;
            leafPieces_ = param.leafPieces(q, ws_);
            crossingSet_ = false;
            for (std::size_t i = 0; i < param.size(); ++i)
            {
                const auto &f = *param.constraint(i)->function();
                rhs_.resize(f.outputSize());
                f.compute(q, ws_, rhs_, nullptr);
                target_.constraints().setRightHandSide(targetParam_[i], rhs_);
                path_->constraints().setRightHandSide(pathParam_[i], rhs_);
            }
        }

        void TransitionProjector::setCrossingLeafFrom(const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            const int crossing = graph_->transition(transition_).crossing;
            if (crossing < 0)
                return;
            const auto &param = graph_->transition(crossing).parametrization;
            crossingPieces_ = param.leafPieces(q, ws_);
            crossingSet_ = true;
            for (std::size_t i = 0; i < param.size(); ++i)
            {
                const auto &f = *param.constraint(i)->function();
                rhs_.resize(f.outputSize());
                f.compute(q, ws_, rhs_, nullptr);
                target_.constraints().setRightHandSide(targetCrossing_[i], rhs_);
            }
        }

        constraints::NewtonRaphsonSolver *TransitionProjector::pinnedSolver()
        {
            std::vector<int> key = leafPieces_;
            if (crossingSet_)
            {
                key.push_back(-1);
                key.insert(key.end(), crossingPieces_.begin(), crossingPieces_.end());
            }
            auto found = pinned_.find(key);
            if (found != pinned_.end())
                return found->second.get();
            // The target set with each piecewise parametrization function (the leaf's; the crossing
            // leaf's) replaced by its restriction to the piece its leaf was set on.
            const constraints::ConstraintSet &set = target_.constraints();
            std::map<std::size_t, constraints::ConstraintConstPtr> replaced;  // target entry -> restricted
            std::vector<std::pair<const constraints::DifferentiableFunction *, int>> pinnedPieces;
            auto restrict = [&](const constraints::ConstraintSet &param, const std::vector<std::size_t> &entries,
                                const std::vector<int> &pieces) {
                std::size_t k = 0;  // into pieces: the piecewise functions of `param`, in its order
                for (std::size_t i = 0; i < param.size() && i < entries.size() && k < pieces.size(); ++i)
                {
                    const constraints::ConstraintConstPtr &c = set.constraint(entries[i]);
                    if (!c->function()->isPiecewise())
                        continue;
                    if (auto f = c->function()->restrictedToLeafPiece(pieces[k]))
                    {
                        replaced[entries[i]] = std::make_shared<constraints::Constraint>(f, c->mask(), c->comparisons());
                        pinnedPieces.emplace_back(c->function().get(), pieces[k]);
                    }
                    ++k;
                }
            };
            const auto &T = graph_->transition(transition_);
            restrict(T.parametrization, targetParam_, leafPieces_);
            if (crossingSet_ && T.crossing >= 0)
                restrict(graph_->transition(T.crossing).parametrization, targetCrossing_, crossingPieces_);
            // The same object's placement (and pre-placement) in the target set, on the same pair: otherwise
            // it pulls the object onto the support nearest to where Newton-Raphson starts.
            for (std::size_t i = 0; i < set.size(); ++i)
            {
                if (replaced.count(i))
                    continue;
                const constraints::ConstraintConstPtr &c = set.constraint(i);
                for (const auto &pp : pinnedPieces)
                    if (c->function()->isPiecewise() && c->function()->sharesLeafPiecesWith(*pp.first))
                        if (auto f = c->function()->restrictedToLeafPiece(pp.second))
                        {
                            replaced[i] = std::make_shared<constraints::Constraint>(f, c->mask(), c->comparisons());
                            break;
                        }
            }
            std::unique_ptr<constraints::NewtonRaphsonSolver> solver;
            if (!replaced.empty())
            {
                constraints::ConstraintSet pinned;
                for (std::size_t i = 0; i < set.size(); ++i)
                {
                    const auto it = replaced.find(i);
                    const std::size_t k = pinned.add(it != replaced.end() ? it->second : set.constraint(i), set.level(i));
                    pinned.setRightHandSide(k, set.rightHandSide(i));
                }
                solver = std::make_unique<constraints::NewtonRaphsonSolver>(graph_->space(), std::move(pinned), target_.settings());
            }
            return (pinned_[key] = std::move(solver)).get();
        }

        void TransitionProjector::holdLockedComponents(const Eigen::Ref<const Eigen::VectorXd> &from,
                                                       Eigen::Ref<Eigen::VectorXd> to)
        {
            const constraints::ConstraintSet &set = path_->constraints();
            const int rows = set.rows(), nv = set.nv();
            if (rows == 0 || nv == 0)
                return;
            error_.resize(rows);
            jacobian_.resize(rows, nv);
            Eigen::Ref<Eigen::MatrixXd> J(jacobian_);
            set.error(from, ws_, error_, &J);
            svd_.compute(jacobian_, Eigen::ComputeFullV);  // sized once: no allocation after the first call
            const Eigen::VectorXd &sigma = svd_.singularValues();
            const double threshold = 1e-8 * std::max(1.0, sigma.size() ? sigma(0) : 0.0);
            int rank = 0;
            while (rank < sigma.size() && sigma(rank) > threshold)
                ++rank;
            if (rank == 0)
                return;
            const auto nullSpace = svd_.matrixV().rightCols(nv - rank);
            for (const auto &c : graph_->space()->components())
                if (nullSpace.middleRows(c.iv, c.nv).norm() < 1e-6)
                    to.segment(c.iq, c.nq) = from.segment(c.iq, c.nq);
        }

        constraints::SolverStatus TransitionProjector::projectTarget(Eigen::Ref<Eigen::VectorXd> q)
        {
            constraints::NewtonRaphsonSolver *pinned = pinnedSolver();
            constraints::NewtonRaphsonSolver &solver = pinned ? *pinned : target_;
            if (pinned)
            {
                pinned->settings() = target_.settings();
                for (std::size_t i = 0; i < target_.constraints().size(); ++i)
                    pinned->constraints().setRightHandSide(i, target_.constraints().rightHandSide(i));
            }
            const constraints::SolverStatus status = solver.solve(q);
            if (status != constraints::SolverStatus::Success)
                return status;
            const auto &T = graph_->transition(transition_);
            // leafPieces_ is empty only if the leaf was never set (the default right-hand sides) or no
            // function of the leaf is piecewise: nothing to compare then.
            if (!leafPieces_.empty() && T.parametrization.leafPieces(q, ws_) != leafPieces_)
                return constraints::SolverStatus::OtherLeaf;
            if (crossingSet_ && T.crossing >= 0 &&
                graph_->transition(T.crossing).parametrization.leafPieces(q, ws_) != crossingPieces_)
                return constraints::SolverStatus::OtherLeaf;
            return status;
        }

        bool TransitionProjector::projectPath(const Eigen::Ref<const Eigen::VectorXd> &q0,
                                              const Eigen::Ref<const Eigen::VectorXd> &q1, projection::PathProjection &result)
        {
            return path_->project(q0, q1, result);
        }
    }  // namespace graph
}  // namespace ompl_manip
