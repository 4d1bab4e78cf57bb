/* ompl_manip — Manipulation-RRT (thesis Alg. 3.1–3.3, Sec. 3.2.3, 3.4.2) as an OMPL planner.
 *
 * The state space is a graph::GraphStateSpace (the Graph of Constraint comes
 * from it). The roadmap is rooted at the start and at every goal
 * configuration. Each iteration draws one random configuration and, in every
 * connected component, extends the nearest node along a transition of its
 * graph state chosen by weight (Alg. 3.2): the random configuration is
 * projected onto destination ∩ transition state ∩ leaf (for a
 * crossed-foliation transition, also onto a leaf of the crossing foliation
 * already reached by another component, Def. 3.7), the straight path to it is
 * projected continuously onto the transition's state ∩ leaf, checked for
 * collisions, and its longest valid prefix becomes an edge (admissible by
 * Def. 3.4). A way-point transition runs its chain of sub-transitions in one
 * extension, adding one node per intermediate state. The new nodes are then
 * connected pairwise and to the nearest nodes of the other components
 * (Alg. 3.3). The planner succeeds when the start and a goal share a
 * component (with a goal region, sampled lazily — graph::GraphGoalRegion —, also when a node of
 * the start's component lies in the region itself); the solution is a ManipulationPath (segments labelled by
 * transition), added to the problem definition as a ManipulationPathGeometric:
 * the PathGeometric of its interpolation points, which carries the segments
 * (dynamic_pointer_cast the solution path to reach them).
 *
 * Results through OMPL's own interfaces (so that a plain ompl::tools::Benchmark
 * records them):
 *  - getPlannerData() fills PlannerData::properties, which Benchmark copies into
 *    every run's properties (columns of the `runs` table after
 *    ompl_benchmark_statistics), from the counters since the last clear()
 *    (Benchmark clears the planner before every run):
 *      mrrt_nodes, mrrt_components, mrrt_iterations, and the totals over all
 *      transitions mrrt_attempts, mrrt_projection_failures,
 *      mrrt_path_projection_failures, mrrt_collisions, mrrt_extension_successes,
 *      mrrt_connections, mrrt_goal_leaf_attempts, mrrt_goal_leaf_successes (setGoalInLeaf),
 *      mrrt_bridge_attempts (setCrossedBridges: transitions tried from both ends of a crossing),
 *      mrrt_cross_attempts (crossed-foliation extensions towards the nearest leaf),
 *      mrrt_leaf_growth_steps (setLeafGrowth)
 *      (all INTEGER); and, for every transition t of the graph,
 *      mrrt_<counter>_<stem(t)> INTEGER for counter in attempts, successes,
 *      projection_failures, path_projection_failures, collisions, connections
 *      (the TransitionStatistics fields) and mrrt_extension_time_<stem(t)> REAL
 *      (seconds). stem(t) is transitionPropertyStems(graph)[t]: the transition's
 *      name with every character other than an ASCII letter, digit or '_'
 *      replaced by '_' ("approach (cf)" -> "approach__cf_"), "transition" if that
 *      leaves it empty, and, while it equals (ignoring case, as SQLite column
 *      names do) the stem of an earlier transition, followed by "_<index of t>".
 *      Stems are thus unique and depend only on the graph; no "mrrt_<counter>_" is
 *      a prefix of another, so no two columns coincide (nor with the totals or
 *      OMPL's own columns, none of which is "mrrt_<counter>_..."). 7 columns per transition;
 *      foliations (ConstraintGraph::addFoliation) have none. A graph with more than
 *      maxTransitionColumns (40) other transitions has instead the sums over four kinds of
 *      transitions, with the stems kind_loop (origin = destination), kind_change (to another
 *      state), kind_crossed (crossed-foliation) and kind_step (sub-transitions of way-point
 *      chains): the `runs` table of one database holds every planner's columns, and SQLite's
 *      default limit is 2000 (the largest rearrangement graph has 265 transitions: 1855 columns
 *      for that one planner); printTransitionStatistics still lists every transition.
 *  - progress properties (getPlannerProgressProperties(), sampled by Benchmark
 *    from another thread every Request::timeBetweenUpdates): "iterations INTEGER",
 *    "nodes INTEGER", "components INTEGER", "extension attempts INTEGER",
 *    "connections INTEGER". They read atomic counters solve() updates, never the
 *    roadmap.
 */
#ifndef OMPL_MANIP_PLANNERS_MRRT_
#define OMPL_MANIP_PLANNERS_MRRT_

#include "ompl_manip/planners/ManipulationPath.h"
#include "ompl_manip/planners/ManipulationPathGeometric.h"

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Console.h>

#include <atomic>
#include <functional>
#include <map>

namespace ompl_manip
{
    namespace planners
    {
        OMPL_CLASS_FORWARD(MRRT);

        /** \brief Counters of one transition over a solve() (Alg. 3.2 outcomes). */
        struct TransitionStatistics
        {
            std::size_t attempts{0};                ///< extensions along it
            std::size_t projectionFailures{0};      ///< the target projection failed (or no crossing leaf)
            std::size_t pathProjectionFailures{0};  ///< the path projection stopped before the target
            std::size_t collisions{0};              ///< a sample of the projected path was in collision (prefix kept)
            std::size_t successes{0};               ///< reached the target collision-free
            std::size_t connections{0};             ///< successful connections (Alg. 3.3) along it
            double extensionTime{0.0};              ///< seconds spent extending along it
        };

        /** \brief An edge of the roadmap as PlannerData sees it: the transition that admits it. */
        class TransitionEdge : public ompl::base::PlannerDataEdge
        {
        public:
            TransitionEdge() = default;
            TransitionEdge(int transition, std::string name) : transition(transition), name(std::move(name))
            {
            }
            ompl::base::PlannerDataEdge *clone() const override
            {
                return new TransitionEdge(*this);
            }
            int transition{-1};
            std::string name;
        };

        class MRRT : public ompl::base::Planner
        {
        public:
            explicit MRRT(const ompl::base::SpaceInformationPtr &si);
            ~MRRT() override;

            using ompl::base::Planner::solve;  // solve(double seconds) too
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            void clear() override;
            void setup() override;
            /** \brief Vertices tagged with their graph state, edges are TransitionEdge; properties: the
                counters of the last solve() (names in the file comment). */
            void getPlannerData(ompl::base::PlannerData &data) const override;

            /** \brief The column-safe stem of every transition's property names (indexed like the graph's
                transitions; the rule is in the file comment): empty for a foliation (it admits no motion);
                with more than maxTransitionColumns other transitions, the stem of the transition's kind. */
            static std::vector<std::string> transitionPropertyStems(const graph::ConstraintGraph &graph);
            /** \brief Transitions (foliations not counted) up to which each has columns of its own: 40 × 7 =
                280 columns, so that seven MRRT planners of one benchmark stay within SQLite's default limit
                of 2000 columns per table (ompl_benchmark_statistics puts every planner's run properties in
                one `runs` table) next to OMPL's own columns. */
            static constexpr std::size_t maxTransitionColumns = 40;

            /** \brief The nearest-neighbour structure of every component (one per connected component,
                created as components are), e.g. setNearestNeighbors<ompl::NearestNeighborsLinear>();
                default: ompl::tools::SelfConfig::getDefaultNearestNeighbors. As OMPL's planners do, it
                clears the roadmap (with a warning if there was one). */
            template <template <typename T> class NN>
            void setNearestNeighbors()
            {
                if (!nodes_.empty())
                    OMPL_WARN("%s: calling setNearestNeighbors will clear all states.", getName().c_str());
                clear();
                nnFactory_ = []() -> std::shared_ptr<ompl::NearestNeighbors<Node *>> {
                    return std::make_shared<NN<Node *>>();
                };
            }

            /** \brief Longest extension along a loop transition (one that stays in its state), as a
                configuration-space distance; 0 (default): 5 % of the space's maximum extent. A transition
                to another state (or a way-point chain) always aims at its destination, as in the thesis;
                a very large range gives the thesis's unlimited extension everywhere. Measured: on the
                bottle problem the median solve time falls from 1.6-2.1 s (unlimited) to 0.8-0.9 s. */
            void setRange(double range)
            {
                range_ = range;
            }
            double getRange() const
            {
                return range_;
            }
            /** \brief Local targets: a transition to another state (or the first step of a way-point
                chain) projects, instead of the random configuration itself, the configuration `range`
                from the near node towards it (the thesis projects the random configuration, Alg. 3.2).
                The target then lies on the near node's side of the constraint manifold (its inverse-
                kinematics branch, say), so its path is short and more often collision-free; the
                random direction keeps the exploration. Off by default (measured per problem). */
            void setLocalTargets(bool on)
            {
                localTargets_ = on;
            }
            bool getLocalTargets() const
            {
                return localTargets_;
            }
            /** \brief Use crossed-foliation transitions (when off, they are never chosen). */
            void setCrossedFoliation(bool on)
            {
                crossedFoliation_ = on;
            }
            bool getCrossedFoliation() const
            {
                return crossedFoliation_;
            }
            /** \brief Leaf connections (on by default): a new node also tries to connect, in each other
                component, to the node nearest to it among those in its graph state and on its leaf (the
                leaf of the state's loop transition: where the feet stand, where the objects lie). A
                crossed-foliation transition brings a component onto a leaf another one has reached, but
                the nodes the other component has there are seldom the nearest ones overall, which is all
                connection_attempts tries. Linear in the other components' nodes of that state (leaf
                values compared; a match is verified as any connection is). */
            void setLeafConnections(bool on)
            {
                leafConnections_ = on;
            }
            bool getLeafConnections() const
            {
                return leafConnections_;
            }
            /** \brief Crossed connections (on by default; needs setCrossedFoliation): each new node is also
                extended along every crossed-foliation transition out of its state (weight > 0) onto the
                leaf of the nearest node (configuration-space distance) of another component that has
                reached one: RRT-Connect's connection step for crossed foliations. The random
                crossed-foliation extension of Sec. 3.2.3 picks a leaf at random among all those other
                components reached, most of which are out of reach of the node (a step two stairs up). */
            void setCrossedConnections(bool on)
            {
                crossedConnections_ = on;
            }
            bool getCrossedConnections() const
            {
                return crossedConnections_;
            }
            /** \brief Leaf growth (default 8 steps; 0: off): when a leaf connection (setLeafConnections) fails
                on a leaf the two components had not shared before, the two nodes are grown towards each
                other on it, RRT-Connect style: one step (the range) of one along its state's loop
                transition towards the other, then the other towards the new node, until they connect, a
                step is blocked, or this many steps were made. The leaf is remembered (the latest 8 such
                leaves), and one of them, in turn, is explored at every later iteration by both
                components: on each side, the node of that leaf nearest to the iteration's random
                configuration is extended towards it along the loop. Two components reach a common leaf
                rarely (a crossed foliation: a foot where the other component's stands), and a direct
                connection there fails when the swing foot must go around an obstacle; random
                extensions seldom pick the few nodes on that leaf. */
            void setLeafGrowth(unsigned int steps)
            {
                leafGrowth_ = steps;
            }
            unsigned int getLeafGrowth() const
            {
                return leafGrowth_;
            }
            /** \brief Crossed-foliation bridges (on by default): when a crossed-foliation extension from
                component A reaches node n on the leaf of node m of component B (n and m in one state, on
                one leaf of the crossing foliation: the landed foot where m's stands), n and m are each
                extended once along every transition out of that state (not loops, not crossed ones,
                weight > 0), each towards the other's configuration. A transition whose destination's leaf
                is fixed by the crossing foliation alone (lifting the other foot: the single support on
                the shared foot) puts both components on one leaf of the destination, where leaf
                connections join them; in the original algorithm that needs two random extensions of
                the right kind from exactly n and m. */
            void setCrossedBridges(bool on)
            {
                crossedBridges_ = on;
            }
            bool getCrossedBridges() const
            {
                return crossedBridges_;
            }
            /** \brief Nearest nodes of each other component a new node tries to connect to (Alg. 3.3 tries
                the new nodes pairwise; this adds RRT-Connect's connection to the roadmap). */
            void setConnectionAttempts(unsigned int n)
            {
                connectionAttempts_ = n;
            }
            unsigned int getConnectionAttempts() const
            {
                return connectionAttempts_;
            }
            /** \brief With a goal sampled lazily (ompl::base::GoalLazySamples, e.g. graph::GraphGoalRegion):
                the first sample is a root at once; each further sample becomes a root once the
                iterations since the last one reach this interval times 2^(goal roots - 1) (every
                component is extended at every iteration, so each root costs). 0: every sample at once.
                Default 200 (measured on a pick and place whose goal gives the ball's pose only: all
                eight samples at once made the median solve time ~8x that of the same problem with one
                goal configuration). */
            void setGoalRootInterval(unsigned int iterations)
            {
                goalRootInterval_ = iterations;
            }
            unsigned int getGoalRootInterval() const
            {
                return goalRootInterval_;
            }
            /** \brief Goal regions reached within a leaf (on by default). A goal region (graph::GraphGoalRegion)
                fixes some coordinates and leaves the others free, and the free ones may include leaf
                parameters: where a standing robot's feet are, when the goal names only the placard in its
                hand. Its samples then lie on leaves no other component reaches (a measure-zero event), so
                that rooting them is not enough. With this on, every new node in a region's state, in a
                component that has no goal yet, is projected onto the region within its own leaf (its
                state's loop transition: the node's leaf, the region's locks; the locked coordinates copied
                from the region's reference first) and, if that configuration is valid, the certified
                motion to it on the leaf (checked like a connection, all or nothing) makes it a goal node
                of the component. One projection per such node, and a path when it succeeds. Also, when
                solve() starts, each start is projected the same way onto each region within the leaf of
                the region's state through the start (that state's parametrization at the start: the
                start's feet), and a valid result roots a goal component there: a goal tree on a leaf the
                start's component can reach, where leaf connections join them. */
            void setGoalInLeaf(bool on)
            {
                goalInLeaf_ = on;
            }
            bool getGoalInLeaf() const
            {
                return goalInLeaf_;
            }
            /** \brief Probability that an iteration extends, in each component, the node nearest to the
                random configuration among the nodes of one graph state drawn uniformly from the states
                the component has reached, instead of the nearest node of the whole component (the
                thesis, Alg. 3.1: state_bias 0). With the nearest node of the whole component, a state
                is extended in proportion to the volume of its nodes' Voronoi cells: a state entered
                through a narrow passage (a drawer's handle grasped, a second object picked up) keeps a
                handful of nodes and is almost never extended; drawing the state first gives every
                reached state its share (as HPP's manipulation planner does by extending the nearest
                node of every state). Default 1. Measured (way-point graph, 60 s, 10 runs each, the
                same machine and run): two-arm swap 9 of 10 solved (median 45 s) against 0 of 10, the
                drawer 7 of 8 in 30 s against 0 of 8, the placard median 0.73 s against 2.0 s, the
                main job equal; one-arm shift 9 of 10 both, median 9.2 s against 4.0 s (its scenario
                sets 0). */
            void setStateBias(double p)
            {
                if (!(p >= 0.0 && p <= 1.0))
                    throw ompl::Exception(getName() + ": state_bias must lie in [0, 1], got " + std::to_string(p));
                stateBias_ = p;
            }
            double getStateBias() const
            {
                return stateBias_;
            }
            /** \brief The path projector: "progressive", "global", "hermite", "pointwise". */
            void setProjector(const std::string &name);
            std::string getProjector() const;
            /** \brief Override transition weights: "name=w;name=w" (names as in the graph). */
            void setTransitionWeights(const std::string &spec);
            /** \brief The parser of setTransitionWeights (used by setup(), and by the scenario loader to
                check a spec before planning): (transition name, weight) pairs in order; throws
                ompl::Exception (prefixed by `who`) on an item that is not name=weight or a weight that
                is not a finite number >= 0, and, if `graph` is given, on a name it has no transition of. */
            static std::vector<std::pair<std::string, double>> parseTransitionWeights(const std::string &spec,
                                                                                     const std::string &who,
                                                                                     const graph::ConstraintGraph *graph);
            std::string getTransitionWeights() const
            {
                return weightSpec_;
            }

            /** \brief Seed the planner's own generator. Every random choice of MRRT (samples, transitions,
                crossing leaves) comes from it, so two planners given the same seed solve the same
                problem identically, also when they run in two threads at once (OMPL's global seed only
                orders the seeds of generators as they are created, which threads make
                nondeterministic). Without it, the seed comes from OMPL's global sequence. */
            void setLocalSeed(std::uint_fast32_t seed)
            {
                rng_.setLocalSeed(seed);
            }

            /** \brief Per-transition counters of the last solve() (indexed like the graph's transitions). */
            const std::vector<TransitionStatistics> &transitionStatistics() const
            {
                return statistics_;
            }
            void printTransitionStatistics(std::ostream &out) const;
            /** \brief The manipulation path of the last solution (null if none). */
            const ManipulationPathPtr &manipulationPath() const
            {
                return solution_;
            }
            /** \brief Roadmap size and components. */
            std::size_t nodeCount() const
            {
                return nodes_.size();
            }
            std::size_t componentCount() const;

        private:
            struct Component;
            struct Edge;
            struct Node
            {
                ompl::base::State *state{nullptr};
                int graphState{-1};
                Component *component{nullptr};
                bool hidden{false};  // in a way-point state: not extended
                bool start{false}, goal{false};
                std::vector<Edge *> edges;
                bool leafKnown{false};  // leaf: the leaf of its state's loop transition (setLeafConnections)
                Eigen::VectorXd leaf;
            };
            struct Edge
            {
                Node *from{nullptr}, *to{nullptr};
                int transition{-1};
                std::vector<Eigen::VectorXd> points;
            };
            struct Leaf
            {
                Eigen::VectorXd value;
                std::vector<int> pieces;  // ConstraintGraph::leafPiecesOf: which surface, where values alias
                Node *node;
            };
            struct Component
            {
                std::vector<Node *> nodes;
                std::shared_ptr<ompl::NearestNeighbors<Node *>> nn;
                std::map<int, std::shared_ptr<ompl::NearestNeighbors<Node *>>> byState;  // the nodes of nn by graph state
                std::map<int, std::vector<Leaf>> leaves;  // crossing transition -> reached leaves (Def. 3.7)
                std::map<int, std::vector<Node *>> inState;  // the nodes of nn by graph state (setLeafConnections)
                bool hasStart{false}, hasGoal{false};
            };

            Node *addNode(const Eigen::Ref<const Eigen::VectorXd> &q, int graphState, Component *component, bool hidden);
            Component *newComponent();
            std::shared_ptr<ompl::NearestNeighbors<Node *>> newNearestNeighbors();
            /** \brief Make a visible node extensible: add it to its component's nn and byState. */
            void index(Component *c, Node *n);
            /** \brief The node of c to extend towards the query (its nearest, or with probability
                stateBias_ the nearest of one reached state drawn uniformly). */
            Node *selectNear(Component *c, Node *query);
            void registerLeaves(Component *c, Node *n);
            void addEdge(Node *from, Node *to, int transition, std::vector<Eigen::VectorXd> points);
            void merge(Component *a, Component *b);
            int chooseTransition(int graphState);
            /** \brief Alg. 3.2 (and way-point chains); appends the new nodes. */
            void extend(Node *near, int transition, const Eigen::VectorXd &qrand, std::vector<Node *> &added,
                        const ompl::base::PlannerTerminationCondition &ptc, Node *crossingPartner = nullptr);
            /** \brief setLeafGrowth: n and m (other components, one state, one leaf) grown towards each other
                on their leaf; true if they were joined. */
            bool growOnLeaf(Node *n, Node *m, std::vector<Node *> &added, const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief setLeafGrowth: remember a leaf n and m share (the latest few); false if it was known. */
            bool shareLeaf(Node *n, Node *m);
            /** \brief setLeafGrowth: on one shared leaf (in turn), each side's node nearest to qrand extended
                towards it along the loop (random exploration of that leaf by both components). */
            void exploreSharedLeaves(const Eigen::VectorXd &qrand, std::vector<Node *> &added,
                                     const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief A crossed-foliation transition, or a way-point chain that starts with one. */
            bool crossesFoliation(const graph::GraphTransition &T) const;
            /** \brief setCrossedConnections: n extended along each crossed-foliation transition out of its
                state onto the leaf of the nearest node of another component that has one. */
            void crossTowardsNearest(Node *n, std::vector<Node *> &added, const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief Alg. 3.3 between two nodes of different components; merges them on success. */
            bool connect(Node *a, Node *b);
            bool connectDirected(Node *a, Node *b);
            /** \brief Truncate path (of transition projector tp) to its collision-free prefix. Returns true
                when the whole path is valid. */
            bool validPrefix(graph::TransitionProjector &tp, projection::PathProjection &path, bool *collided = nullptr);
            /** \brief The walker's settings: the validity-checking resolution as configuration-space step. */
            model::WalkSettings walkSettings() const;
            /** \brief setCrossedBridges: n (a crossed-foliation extension's end) and m (the node whose leaf
                it reached) extended along each transition out of their state, each towards the other. */
            void bridge(Node *n, Node *m, std::vector<Node *> &added, const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief The planner's walker (scratch reused from walk to walk). */
            model::PathWalker &pathWalker();
            /** \brief Whether the whole path is collision-free (connections: all or nothing). */
            bool pathValid(graph::TransitionProjector &tp, const projection::PathProjection &path);
            bool isValid(const Eigen::Ref<const Eigen::VectorXd> &q);
            graph::TransitionProjector &projector(int transition);
            struct GoalLeaf
            {
                int state;  // the region's graph state
                int loop;   // its loop transition: the leaf, the motion
                Eigen::VectorXd reference;
                std::vector<int> fixed;
                std::unique_ptr<graph::TransitionProjector> projector;  // target: the loop's and the region's locks
            };
            /** \brief setGoalInLeaf: q (in: the configuration `from`, on its leaf) projected onto the region
                within the leaf of `from`, the region's locked coordinates first; true if the result is
                within bounds, valid and in the region. */
            bool projectOntoGoalLeaf(GoalLeaf &gl, const Eigen::VectorXd &from, Eigen::VectorXd &q);
            /** \brief setGoalInLeaf: the goal regions' projectors for this solve() (none if the goal is not a
                graph::GraphGoalRegion or the option is off). */
            void prepareGoalLeaves(const ompl::base::Goal *goal);
            /** \brief setGoalInLeaf: project n onto each goal region of its state within its leaf; true if a
                goal node was added (to n's component, after n, and to `added`). */
            bool reachGoalInLeaf(Node *n, std::vector<Node *> &added);
            /** \brief setGoalInLeaf: goal roots on the starts' leaves (see there); returns how many. */
            std::size_t rootGoalsOnStartLeaves();
            bool solutionFound();
            void buildSolution();
            void freeMemory();

            const graph::GraphStateSpace *space_{nullptr};
            graph::GraphStateSpacePtr spacePtr_;
            double range_{0.0};
            bool localTargets_{false};
            bool crossedFoliation_{true};
            bool leafConnections_{true};
            bool crossedBridges_{true};
            bool crossedConnections_{true};
            std::vector<int> loopOf_;  // graph state -> its loop transition (-1: none)
            unsigned int connectionAttempts_{1};
            unsigned int goalRootInterval_{200};
            bool goalInLeaf_{true};
            std::vector<GoalLeaf> goalLeaves_;
            std::uint64_t goalLeafAttempts_{0}, goalLeafSuccesses_{0};
            std::uint64_t bridgeAttempts_{0}, crossAttempts_{0}, leafGrowthSteps_{0}, sharedLeafExtensions_{0};
            std::vector<std::pair<Node *, Node *>> sharedLeaves_;  // setLeafGrowth: leaves two components share
            unsigned int leafGrowth_{8};
            double stateBias_{1.0};
            projection::ProjectorType projector_{projection::ProjectorType::Progressive};
            std::string weightSpec_;
            std::vector<double> weights_;
            std::vector<int> tracked_;  // crossing transitions whose leaves are recorded

            std::vector<std::unique_ptr<graph::TransitionProjector>> projectors_;
            std::unique_ptr<model::PathWalker> walker_;
            const ompl::base::PlannerTerminationCondition *ptc_{nullptr};  // during solve()
            const ompl::base::Goal *regionGoal_{nullptr};  // during solve(), a lazily sampled goal: nodes are tested against it
            constraints::FunctionWorkspace functions_;
            std::shared_ptr<spaces::ConfigurationStateSampler> sampler_;
            ompl::base::State *scratch_{nullptr};
            std::vector<Node *> nodes_;
            std::vector<Edge *> edges_;
            std::vector<std::unique_ptr<Component>> components_;
            std::vector<TransitionStatistics> statistics_;
            std::vector<std::pair<Node *, Node *>> crossings_;  // new node, node of the targeted crossing leaf
            std::vector<std::pair<Node *, Node *>> bridges_;    // setCrossedBridges: chain end, partner
            ManipulationPathPtr solution_;
            ompl::RNG rng_;
            std::function<std::shared_ptr<ompl::NearestNeighbors<Node *>>()> nnFactory_;  // null: OMPL's default
            // The progress properties' counters (read from Benchmark's collector thread while solve()
            // runs): written by solve() and clear() as the roadmap changes; the roadmap's own containers
            // are never read from another thread. Iterations: sampling iterations since clear().
            std::atomic<std::uint64_t> progressIterations_{0}, progressNodes_{0}, progressComponents_{0},
                progressAttempts_{0}, progressConnections_{0};
        };
    }  // namespace planners
}  // namespace ompl_manip

#endif
