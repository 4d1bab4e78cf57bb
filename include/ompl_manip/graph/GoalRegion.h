/* ompl_manip — goals given by what must hold at the end, not by one configuration.
 *
 * A user states a manipulation goal as "these objects there" (and perhaps some joints of the
 * robot); the robot's other joints are free. Such a goal is a region of the configuration
 * space: the configurations of one graph state (the grasps the goal names; "free" for none)
 * whose locked joints (the objects' roots at their poses, the joints the goal gives) have the
 * goal's values. GoalRegionDefinition describes one region, GoalRegionSampler draws
 * configurations in it (one per thread), and GraphGoalRegion makes the region an OMPL goal
 * (ompl::base::GoalLazySamples): a thread samples configurations lazily — a uniform random
 * configuration with the locked coordinates set, projected by Newton-Raphson onto the state's
 * validation constraints and the locks, kept if the graph puts it in that state (priorities
 * included), within bounds and collision-free — so that stock planners (RRTConnect, …) get goal
 * states through PlannerInputStates as usual, and MRRT roots a component at each sample it draws.
 * A region is satisfied (isSatisfied) by every configuration of its state whose locks hold,
 * whether sampled or not.
 */
#ifndef OMPL_MANIP_GRAPH_GOAL_REGION_
#define OMPL_MANIP_GRAPH_GOAL_REGION_

#include "ompl_manip/graph/ConstraintGraph.h"
#include "ompl_manip/util/WorkspacePool.h"

#include <ompl/base/goals/GoalLazySamples.h>
#include <ompl/util/RandomNumbers.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace graph
    {
        /** \brief One goal region: the configurations of a graph state whose locked joints have given values. */
        struct GoalRegionDefinition
        {
            std::string name;   ///< for messages ("goal", "goal[1]")
            std::string state;  ///< the graph state's name (the same in the graph of every guidance)
            /** \brief Locked joints: constraints whose right-hand sides are the goal's values (LockedJoint
                functions, say), all at one priority level. */
            constraints::ConstraintSet locks;
            /** \brief A configuration holding the locked values; its coordinates listed in `fixed` are
                copied into every random configuration before projection (the others are drawn). The
                first attempt of a sampler projects the reference itself (a scenario's reference keeps the
                start's values of the free joints: the region's configuration nearest the start, often). */
            Eigen::VectorXd reference;
            std::vector<int> fixed;
        };

        struct GoalRegionOptions
        {
            /** \brief Samples kept (each a root of MRRT's roadmap, a goal state of RRTConnect): the sampling
                thread stops when it has that many. */
            unsigned int maxSamples{8};
            /** \brief Projection attempts of the sampling thread over its life (a bounded thread). */
            unsigned int maxAttempts{100000};
            /** \brief Samples closer than this (configuration-space distance) to a kept one are dropped. */
            double minDistance{1e-3};
        };

        /** \brief Draws configurations of one region (not thread safe: one per thread). */
        class GoalRegionSampler
        {
        public:
            /** \brief Throws std::invalid_argument naming the region and the value if the graph has no state
                of that name, the locks' input size is not the configuration space's, the reference has the
                wrong size or a fixed coordinate is out of range. */
            GoalRegionSampler(ConstraintGraphConstPtr graph, GoalRegionDefinition definition,
                              constraints::SolverSettings settings = constraints::SolverSettings());

            const GoalRegionDefinition &definition() const
            {
                return definition_;
            }
            int state() const
            {
                return state_;
            }
            /** \brief One attempt (bounded work: one uniform sample — the reference at the first attempt —, one projection): q receives the
                projected configuration; true if it lies in the region (contains()) and within the bounds.
                Collisions are the caller's (the validity checker's) to judge. */
            bool attempt(ompl::RNG &rng, Eigen::Ref<Eigen::VectorXd> q);
            /** \brief The next attempt is a first one again (it projects the reference). */
            void rewind()
            {
                first_ = true;
            }
            /** \brief Whether q is in the region: the graph's state of q (by priority) is the region's state
                and every lock holds (solver tolerance). */
            bool contains(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws) const;
            /** \brief The norm of the error of the state's validation constraints and the locks at q. */
            double error(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws) const;

        private:
            ConstraintGraphConstPtr graph_;
            GoalRegionDefinition definition_;
            int state_{-1};
            constraints::ConstraintSet constraints_;  // state validation (level 0) and locks (level 0)
            double tolerance_;
            constraints::NewtonRaphsonSolver solver_;
            bool first_{true};
        };

        OMPL_CLASS_FORWARD(GraphGoalRegion);

        /** \brief The union of goal regions (and goal configurations) as an OMPL goal on a GraphStateSpace.
            The sampling thread starts when the goal is made (it waits until the space information is set
            up) and stops after GoalRegionOptions::maxSamples samples, maxAttempts attempts, or when the
            goal is destroyed or restart()ed. It draws from its own generator, seeded by the constructor
            and by restart(): the sequence of samples depends on that seed only. */
        class GraphGoalRegion : public ompl::base::GoalLazySamples
        {
        public:
            /** \brief si's state space must be a GraphStateSpace (std::invalid_argument otherwise, or on a
                region its graph cannot hold, see GoalRegionSampler). `configurations` are goal
                configurations kept as they are (each one sample). */
            GraphGoalRegion(const ompl::base::SpaceInformationPtr &si, std::vector<GoalRegionDefinition> regions,
                            std::vector<Eigen::VectorXd> configurations = {}, GoalRegionOptions options = GoalRegionOptions(),
                            std::uint_fast32_t seed = 0);
            ~GraphGoalRegion() override;

            /** \brief In a region (GoalRegionSampler::contains) or at a goal configuration (within the
                solver's tolerance in configuration-space distance). */
            bool isSatisfied(const ompl::base::State *st) const override;
            using ompl::base::GoalLazySamples::isSatisfied;
            /** \brief 0 in the goal; otherwise the smallest over the regions of their constraint error and
                over the configurations of their distance (a positive number). */
            double distanceGoal(const ompl::base::State *st) const override;

            /** \brief Stop the thread, forget the samples, reseed (0: draw a seed from OMPL's global
                sequence) and start again: every run of a benchmark then begins alike. */
            void restart(std::uint_fast32_t seed);

            const std::vector<GoalRegionDefinition> &regions() const
            {
                return definitions_;
            }
            const GoalRegionOptions &options() const
            {
                return options_;
            }
            /** \brief Attempts of the sampling thread since the last (re)start. */
            unsigned int attempts() const
            {
                return attempts_;
            }

        private:
            bool sampleOne(ompl::base::State *st);
            void addConfigurations();

            std::vector<GoalRegionDefinition> definitions_;
            std::vector<Eigen::VectorXd> configurations_;
            GoalRegionOptions options_;
            std::vector<std::unique_ptr<GoalRegionSampler>> samplers_;  // the sampling thread's
            ompl::RNG rng_;                                              // the sampling thread's
            std::atomic<unsigned int> attempts_{0};
            std::size_t next_{0};  // the region of the thread's next attempt
            mutable util::WorkspacePool<constraints::FunctionWorkspace> workspaces_;
        };
    }  // namespace graph
}  // namespace ompl_manip

#endif
