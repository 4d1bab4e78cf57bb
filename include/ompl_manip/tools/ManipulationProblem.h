/* ompl_manip — a manipulation problem ready to plan: the world (device, collision scene),
 * its Graph of Constraint, start and goal configurations, and the numerical settings of the
 * motions. Hand-built problems (demos/scenes/ManipulationProblems.h) and scenario files
 * (tools/Scenario.h) both produce one; makeGraphSetup turns it into an OMPL SimpleSetup.
 */
#ifndef OMPL_MANIP_TOOLS_MANIPULATION_PROBLEM_
#define OMPL_MANIP_TOOLS_MANIPULATION_PROBLEM_

#include "ompl_manip/collision/CollisionScene.h"
#include "ompl_manip/graph/GoalRegion.h"
#include "ompl_manip/graph/GraphStateSpace.h"
#include "ompl_manip/model/Device.h"

#include <ompl/geometric/SimpleSetup.h>

#include <string>
#include <vector>

namespace ompl_manip
{
    namespace tools
    {
        struct ManipulationProblem
        {
            std::string name;
            model::DeviceConstPtr device;
            collision::CollisionScenePtr collision;
            graph::ConstraintGraphPtr graph;
            Eigen::VectorXd start;
            std::vector<Eigen::VectorXd> goals;
            /** \brief Goal regions (graph/GoalRegion.h): goals given by object poses (and some joints), the
                robot's other joints free. With any, the goal is a GraphGoalRegion holding them and `goals`. */
            std::vector<graph::GoalRegionDefinition> goalRegions;
            graph::GoalRegionOptions goalRegionOptions;
            /** \brief Configuration-space distance between two collision checks along a motion (OMPL's
                resolution is this over the space's maximum extent: validityResolution()). 0.02 moves
                the UR5-like arm's gripper by at most about 1.6 cm. */
            double collisionStep{0.02};
            /** \brief Path-projection parameters for this problem (N_max, …). */
            projection::ProjectorSettings projectorSettings;
        };

        /** \brief The problem's collision step as OMPL's validity-checking resolution for `space`. */
        double validityResolution(const ManipulationProblem &problem, const ompl::base::StateSpace &space);

        /** \brief A SimpleSetup on a GraphStateSpace over the problem's graph: collision validity
            checker, the problem's resolution, GraphMotionValidator, the start state and the goal: GoalStates
            of `goals`, or a GraphGoalRegion if the problem has goal regions (its sampling thread seeded from
            OMPL's global sequence; GraphGoalRegion::restart reseeds it). */
        ompl::geometric::SimpleSetupPtr makeGraphSetup(const ManipulationProblem &problem,
                                                       projection::ProjectorType projector = projection::ProjectorType::Progressive);
    }  // namespace tools
}  // namespace ompl_manip

#endif
