/* ompl_manip — the Graph of Constraint (thesis chapter 3, Def. 3.1–3.3, Sec. 3.2.3, 3.4.2).
 *
 * States are subsets of the configuration space defined by a validation
 * ConstraintSet (right-hand sides = their defaults); the order in which they
 * are added is their priority (the first added wins when a configuration
 * satisfies several, Sec. 3.1.1). A transition has an origin, a destination,
 * the state its motions lie in, and a parametrization ConstraintSet whose
 * right-hand sides, taken at the configuration a motion starts from, are the
 * leaf the motion stays on (Def. 3.3). Two special kinds:
 *
 *  - a crossed-foliation transition (Sec. 3.2.3) is a copy of a base
 *    transition that knows a crossing transition: when it is used, the
 *    planner draws a leaf of the crossing transition already reached by
 *    another connected component of its roadmap, and adds that leaf to the
 *    target projection;
 *  - a way-point transition (Sec. 3.4.2) is a chain of sub-transitions
 *    through intermediate way-point states, executed in one extension.
 *    Sub-transitions and way-point states are internal: planners do not
 *    choose them on their own, and stateOf() ignores internal states.
 *
 * The graph is a description, read-only once validated: evaluating it takes
 * a FunctionWorkspace from the caller, and TransitionProjector (one per
 * thread and transition) holds the solvers that planners run.
 */
#ifndef OMPL_MANIP_GRAPH_CONSTRAINT_GRAPH_
#define OMPL_MANIP_GRAPH_CONSTRAINT_GRAPH_

#include "ompl_manip/projection/PathProjector.h"

#include <Eigen/SVD>

#include <ompl/util/ClassForward.h>

#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace graph
    {
        OMPL_CLASS_FORWARD(ConstraintGraph);
        using ConfigurationSpaceConstPtr = std::shared_ptr<const model::ConfigurationSpace>;
        using ConstraintGraphConstPtr = std::shared_ptr<const ConstraintGraph>;

        /** \brief A vertex of the graph (Def. 3.1). */
        struct GraphState
        {
            std::string name;
            constraints::ConstraintSet constraints;  ///< validation constraints
            bool waypoint{false};  ///< internal to way-point transitions (ignored by stateOf)
            std::vector<int> outgoing;  ///< transitions whose origin is this state (filled by the graph)
        };

        /** \brief An edge of the graph (Def. 3.2). */
        struct GraphTransition
        {
            std::string name;
            int origin{-1};
            int destination{-1};
            int state{-1};  ///< the state admissible motions lie in
            constraints::ConstraintSet parametrization;  ///< its leaf = right-hand sides at the motion's start
            double weight{1.0};  ///< relative probability of being chosen among the origin's transitions
            int crossing{-1};  ///< crossed-foliation: the transition whose reached leaves it targets
            std::vector<int> chain;  ///< way-point: the sub-transitions, in order
            bool internal{false};  ///< a sub-transition of a way-point transition (or a foliation)
            /** A foliation only (addFoliation): the leaves of `parametrization` over `state`, which
                crossed-foliation transitions target; it admits no motion and is in no state's
                `outgoing`. */
            bool foliation{false};

            bool isCrossedFoliation() const
            {
                return crossing >= 0;
            }
            bool isWaypoint() const
            {
                return !chain.empty();
            }
        };

        class ConstraintGraph
        {
        public:
            explicit ConstraintGraph(ConfigurationSpaceConstPtr space);

            const ConfigurationSpaceConstPtr &space() const
            {
                return space_;
            }

            /** \brief Add a state; its priority is below every state added before. */
            int addState(const std::string &name, constraints::ConstraintSet constraints = {}, bool waypoint = false);
            /** \brief Add a transition (states by index). */
            int addTransition(const std::string &name, int origin, int destination, int state,
                              constraints::ConstraintSet parametrization = {}, double weight = 1.0);
            /** \brief Same, states by name. */
            int addTransition(const std::string &name, const std::string &origin, const std::string &destination,
                              const std::string &state, constraints::ConstraintSet parametrization = {},
                              double weight = 1.0);
            /** \brief A crossed-foliation copy of `base` that also targets leaves of `crossing` reached by
                other connected components (Sec. 3.2.3). */
            int addCrossedFoliationTransition(const std::string &name, int base, int crossing, double weight = 1.0);
            /** \brief A foliation of a state that is not the foliation of any of its motions: the leaves
                of `parametrization` (a part of a loop's, say one object's placement among several)
                over `state`. A crossed-foliation transition may cross it (its target then fixes only
                that part to a leaf reached by another component). It admits no motion: it is internal
                and is not among the state's outgoing transitions. */
            int addFoliation(const std::string &name, int state, constraints::ConstraintSet parametrization);
            /** \brief A way-point transition: the chain's transitions (consecutive: each destination is the
                next origin) become internal; their intermediate states should be way-point states. */
            int addWaypointTransition(const std::string &name, const std::vector<int> &chain, double weight = 1.0);

            std::size_t stateCount() const
            {
                return states_.size();
            }
            std::size_t transitionCount() const
            {
                return transitions_.size();
            }
            const GraphState &state(int i) const
            {
                return states_.at(static_cast<std::size_t>(i));
            }
            const GraphTransition &transition(int i) const
            {
                return transitions_.at(static_cast<std::size_t>(i));
            }
            /** \brief Index by name, -1 if none. */
            int findState(const std::string &name) const;
            int findTransition(const std::string &name) const;

            /** \brief Check the graph; throws std::invalid_argument naming the faulty state, transition
                and value (dangling index, state without outgoing transition, constraint of the wrong
                input size, right-hand side of the wrong size, broken way-point chain, …). */
            void validate() const;

            /** \brief Whether q satisfies the validation constraints of a state (tolerance of the solver). */
            bool contains(int state, const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws,
                          double tolerance = 1e-4) const;
            /** \brief The state of q: the first (highest-priority) non-internal state containing q, -1 if none. */
            int stateOf(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws,
                        double tolerance = 1e-4) const;

            /** \brief The leaf of a transition's foliation through q: T.f(q), right-hand sides concatenated. */
            Eigen::VectorXd leafOf(int transition, const Eigen::Ref<const Eigen::VectorXd> &q,
                                   constraints::FunctionWorkspace &ws) const;
            /** \brief The leaf pieces of T.f at q (ConstraintSet::leafPieces): with leafOf, the leaf through
                q (a placement parametrization's value does not tell the support surface). */
            std::vector<int> leafPiecesOf(int transition, const Eigen::Ref<const Eigen::VectorXd> &q,
                                          constraints::FunctionWorkspace &ws) const;
            /** \brief Whether q lies on the leaf (given by leafOf) of a transition: T.f(q) = leaf. */
            bool onLeaf(int transition, const Eigen::Ref<const Eigen::VectorXd> &leaf,
                        const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws,
                        double tolerance = 1e-4) const;
            /** \brief T.f(q1) = T.f(q2) on the same leaf pieces. */
            bool sameLeaf(int transition, const Eigen::Ref<const Eigen::VectorXd> &q1,
                          const Eigen::Ref<const Eigen::VectorXd> &q2, constraints::FunctionWorkspace &ws,
                          double tolerance = 1e-4) const;
            /** \brief Def. 3.3 at the sampled points of a path (the caller densifies): p(0) in the origin,
                every point in T.state, T.f constant. */
            bool admits(int transition, const std::vector<Eigen::VectorXd> &path, constraints::FunctionWorkspace &ws,
                        double tolerance = 1e-4) const;

            /** \brief The constraints of the reachability set R(q, T) of Eq. 3.1: T.state's validation
                constraints and T.f (entries listed in parametrizationEntries, right-hand sides to set). */
            constraints::ConstraintSet reachabilitySet(int transition, std::vector<std::size_t> *parametrizationEntries) const;
            /** \brief The target constraints of Alg. 3.2: T.destination ∩ T.state ∩ leaf of T.f, and for a
                crossed-foliation transition the crossing transition's T.f (entries in crossingEntries). */
            constraints::ConstraintSet targetSet(int transition, std::vector<std::size_t> *parametrizationEntries,
                                                 std::vector<std::size_t> *crossingEntries) const;

            /** \brief Graphviz DOT: states as nodes (way-point states dashed), transitions as labelled
                edges (crossed-foliation doubled, way-point chains dashed). */
            void writeDot(std::ostream &out) const;
            std::string dot() const;

        private:
            void checkState(int i, const std::string &what) const;
            void checkSet(const constraints::ConstraintSet &set, const std::string &owner) const;

            ConfigurationSpaceConstPtr space_;
            std::vector<GraphState> states_;
            std::vector<GraphTransition> transitions_;
        };

        /** \brief The solvers of one transition, for one thread: the target projection of Alg. 3.2 and the
            path projector onto the reachability set, with the leaf taken from a configuration. */
        class TransitionProjector
        {
        public:
            /** \brief `extraTarget`: constraints (with their right-hand sides) the target projection must
                also satisfy, at level 0 (a goal region's locks, say: the region's configuration on the
                motion's leaf); the path projection does not see them. Its input size must be the graph's
                space's (std::invalid_argument otherwise). */
            TransitionProjector(const ConstraintGraph &graph, int transition,
                                projection::ProjectorType type = projection::ProjectorType::Progressive,
                                projection::ProjectorSettings projectorSettings = projection::ProjectorSettings(),
                                constraints::SolverSettings solverSettings = constraints::SolverSettings(),
                                const constraints::ConstraintSet &extraTarget = constraints::ConstraintSet());

            int transition() const
            {
                return transition_;
            }
            /** \brief Set the leaf to T.f(q) (the motion's start). */
            void setLeafFrom(const Eigen::Ref<const Eigen::VectorXd> &q);
            /** \brief Crossed-foliation: set the crossing leaf to T_cross.f(q) (after setLeafFrom, which
                forgets it). */
            void setCrossingLeafFrom(const Eigen::Ref<const Eigen::VectorXd> &q);
            /** \brief Copy from `from` into `to` the coordinates of every configuration-space component that
                cannot move on the leaf through `from`: those the null space of the reachability set's
                Jacobian at `from` does not reach (an object held still by its placement and its
                parametrization, say). The target of a motion from `from` must have the same values, so
                starting its projection there keeps Newton-Raphson on the right side of a
                parametrization that is ambiguous far away (a placement complement chooses the closest
                pair of polygons, Sec. 4.1.2). Call after setLeafFrom(from). */
            void holdLockedComponents(const Eigen::Ref<const Eigen::VectorXd> &from, Eigen::Ref<Eigen::VectorXd> to);
            /** \brief Project q onto the target (destination ∩ state ∩ leaf [∩ crossing leaf]). A result whose
                leaf pieces (ConstraintGraph::leafPiecesOf) are not those of the configurations the leaves
                were set from is on another leaf of the same value (the foot on the floor where the
                leaf's foot stands on a step): SolverStatus::OtherLeaf. */
            constraints::SolverStatus projectTarget(Eigen::Ref<Eigen::VectorXd> q);
            /** \brief Continuous projection of the straight path q0 → q1 onto state ∩ leaf. */
            bool projectPath(const Eigen::Ref<const Eigen::VectorXd> &q0, const Eigen::Ref<const Eigen::VectorXd> &q1,
                             projection::PathProjection &result);
            projection::PathProjector &pathProjector()
            {
                return *path_;
            }
            /** \brief Polled by the path projector (PathProjector::setInterrupt). */
            void setInterrupt(std::function<bool()> interrupt)
            {
                path_->setInterrupt(std::move(interrupt));
            }
            constraints::NewtonRaphsonSolver &targetSolver()
            {
                return target_;
            }

        private:
            /** \brief The target solver restricted to the current leaf pieces (made on first use), nullptr
                if no parametrization function can be restricted. */
            constraints::NewtonRaphsonSolver *pinnedSolver();

            const ConstraintGraph *graph_;
            int transition_;
            std::vector<std::size_t> targetParam_, targetCrossing_, pathParam_;
            std::vector<int> leafPieces_, crossingPieces_;  // at the configurations the leaves were set from
            bool crossingSet_{false};
            /** Target solvers whose piecewise parametrization functions (the leaf's, the crossing leaf's) are
                restricted to the leaf pieces the leaves were set on (DifferentiableFunction::
                restrictedToLeafPiece), by pieces (leaf's, then -1 and the crossing's); null: none restricts. */
            std::map<std::vector<int>, std::unique_ptr<constraints::NewtonRaphsonSolver>> pinned_;
            constraints::NewtonRaphsonSolver target_;
            projection::PathProjectorPtr path_;
            constraints::FunctionWorkspace ws_;
            Eigen::VectorXd rhs_, error_;
            Eigen::MatrixXd jacobian_;
            /** holdLockedComponents: the null space of the reachability set's Jacobian. The preconditioner
                of NewtonRaphsonSolver: the default JacobiSVD<MatrixXd> is also instantiated inside libompl,
                and two builds of one template in one process must not differ (Eigen asserts). */
            Eigen::JacobiSVD<Eigen::MatrixXd, Eigen::HouseholderQRPreconditioner> svd_;
        };
    }  // namespace graph
}  // namespace ompl_manip

#endif
