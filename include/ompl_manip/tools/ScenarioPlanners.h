/* ompl_manip — the planners of a scenario (planners[i] of tools/Scenario.h): a type by name,
 * its parameters checked and set, with errors that name the file, the key, the value and the line.
 *
 * Parameter values are strings as in the YAML file. Each is checked against the parameter's type
 * first (numbers must parse whole and be finite; booleans are true/false/yes/no/on/off/1/0), then
 * against its range suggestion where that is a hard bound (a suggestion "0:…" refuses a negative
 * value; "0:…:1" a value above 1), then by the planner's own setParam. MRRT's
 * transition_weights ("name=w;name=w", w >= 0) is read by MRRT::parseTransitionWeights; its names
 * are checked against the graph by ScenarioWorld.
 */
#ifndef OMPL_MANIP_TOOLS_SCENARIO_PLANNERS_
#define OMPL_MANIP_TOOLS_SCENARIO_PLANNERS_

#include "ompl_manip/tools/Scenario.h"

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace ompl_manip
{
    namespace tools
    {
        /** \brief Planner types a scenario may name: those of PlannerRegistry::instance()
            (tools/PlannerRegistry.h: OMPL's geometric planners, MRRT and ContinuousRRT from the
            plugin of plugins/, and the types of any plugin on the search path), in its order. */
        std::vector<std::string> plannerTypes();
        /** \brief A planner of a type on `si`, its name and parameters set; throws ScenarioError on an
            unknown type or parameter, or a value the parameter rejects (naming the file, the planner,
            the parameter and the value). Values are checked against the parameter's type first
            (numbers must parse whole; booleans are true/false/yes/no/on/off/1/0). */
        ompl::base::PlannerPtr makePlanner(const PlannerSpec &spec, const ompl::base::SpaceInformationPtr &si,
                                           const std::string &scenarioFile = "");
        /** \brief Try each planner's parameters on a planner of its type built on a stand-in space;
            throws ScenarioError as makePlanner does, with the parameter's YAML line. Building a
            planner draws a seed from ompl::RNG's seed generator: call this after seeding (so that the
            seed applies), as ScenarioWorld does first thing. */
        void checkScenarioPlanners(const Scenario &scenario);
    }  // namespace tools
}  // namespace ompl_manip

#endif
