/* ompl_manip — the plugin of ompl_manip's own planners: MRRT and ContinuousRRT.
 *
 * The classes are in the library (programs link them directly too); this plugin only names them
 * to the planner registry (tools/PlannerRegistry.h). Neither needs planners::Interruptible<>:
 * both stop their projections and walks on their termination condition themselves.
 */
#include <ompl_manip/planners/ContinuousRRT.h>
#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/tools/Plugin.h>

OMPL_MANIP_PLUGIN(registrar)
{
    registrar.addPlanner<ompl_manip::planners::MRRT>(
        "MRRT", "Manipulation-RRT on a GraphStateSpace (thesis Alg. 3.1-3.3): extends along the graph's transitions");
    registrar.addPlanner<ompl_manip::planners::ContinuousRRT>(
        "ContinuousRRT", "Continuous Constrained RRT (thesis Alg. 2.3): bidirectional RRT on a FoliatedStateSpace, continuous constrained edges");
}
