/* Test plugins (tests/test_planner_registry.cpp) that register one planner type named
 * TEST_PLUGIN_PLANNER_NAME (a compile definition: "SameName" twice, "RRTConnect" once), an RRT,
 * after a first type TEST_PLUGIN_FIRST_NAME: the registry must add neither when the second is a
 * duplicate (a plugin is all or nothing). */
#include <ompl_manip/tools/Plugin.h>

#include <ompl/geometric/planners/rrt/RRT.h>

OMPL_MANIP_PLUGIN(registrar)
{
    registrar.addPlanner<ompl::geometric::RRT>(TEST_PLUGIN_FIRST_NAME, "first type of a test plugin");
    registrar.addPlanner<ompl::geometric::RRT>(TEST_PLUGIN_PLANNER_NAME, "second type of a test plugin");
}
