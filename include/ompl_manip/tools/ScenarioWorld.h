/* ompl_manip — a scenario's world (the third step of reading a scenario, tools/Scenario.h): the
 * models of a checked Scenario loaded and checked against their documentation, with the collision
 * scene, the graph factory, the start and goal configurations and the graphs of its guidances.
 */
#ifndef OMPL_MANIP_TOOLS_SCENARIO_WORLD_
#define OMPL_MANIP_TOOLS_SCENARIO_WORLD_

#include "ompl_manip/affordance/GraphFactory.h"
#include "ompl_manip/tools/ManipulationProblem.h"
#include "ompl_manip/tools/Scenario.h"

#include <map>
#include <memory>
#include <vector>

namespace ompl_manip
{
    namespace tools
    {
        /** \brief A scenario's world, loaded and checked: one device and collision scene shared by the
            problems of every guidance. */
        class ScenarioWorld
        {
        public:
            /** \brief Checks the planners' parameters (checkScenarioPlanners: it builds planners, so
                seed ompl::RNG before), loads URDFs and documentation, builds the collision scene (with the scenario's and
                the documentation's disabled pairs), the factory, the start and goal configurations, and
                the graph of the first planner's guidance; throws ScenarioError (naming the file, key and
                value) on any inconsistency, including a start or goal that satisfies no state of that
                graph (with the objects off every contact surface) or is in collision (with the pair). */
            explicit ScenarioWorld(Scenario scenario);

            const Scenario &scenario() const
            {
                return scenario_;
            }
            const model::DeviceConstPtr &device() const
            {
                return device_;
            }
            const collision::CollisionScenePtr &collision() const
            {
                return collision_;
            }
            const affordance::GraphFactory &factory() const
            {
                return *factory_;
            }
            const Eigen::VectorXd &start() const
            {
                return start_;
            }
            /** \brief The goals that fix every joint (configurations). */
            const std::vector<Eigen::VectorXd> &goals() const
            {
                return goals_;
            }
            /** \brief The goals that leave some joint free (regions: tools/Scenario.h, graph/GoalRegion.h). */
            const std::vector<graph::GoalRegionDefinition> &goalRegions() const
            {
                return goalRegions_;
            }
            /** \brief The graph of one guidance, built on first use and cached; throws ScenarioError if the
                factory rejects the world. */
            const graph::ConstraintGraphPtr &graph(affordance::Guidance guidance);
            /** \brief The problem with the graph of one guidance (graphs are built once per guidance). */
            ManipulationProblem problem(affordance::Guidance guidance);

        private:
            /** \brief The spec's configuration: its joints and object poses over `base` (neutral if null). */
            Eigen::VectorXd configurationOf(const ConfigurationSpec &spec, const Eigen::VectorXd *base = nullptr) const;
            void setRootPose(Eigen::VectorXd &q, const ModelSpec &model, const model::Transform &pose,
                             const std::string &key) const;
            void checkConfiguration(const Eigen::VectorXd &q, const ConfigurationSpec &spec, bool isGoal);
            /** \brief Whether the spec leaves a joint free (not listed, and not the root of a listed object). */
            bool leavesJointsFree(const ConfigurationSpec &spec) const;
            graph::GoalRegionDefinition regionOf(const ConfigurationSpec &spec) const;
            void checkRegion(const graph::GoalRegionDefinition &region, const ConfigurationSpec &spec);

            Scenario scenario_;
            model::DeviceConstPtr device_;
            collision::CollisionScenePtr collision_;
            std::shared_ptr<affordance::GraphFactory> factory_;
            Eigen::VectorXd start_;
            std::vector<Eigen::VectorXd> goals_;
            std::vector<graph::GoalRegionDefinition> goalRegions_;
            std::map<affordance::Guidance, graph::ConstraintGraphPtr> graphs_;
        };

    }  // namespace tools
}  // namespace ompl_manip

#endif
