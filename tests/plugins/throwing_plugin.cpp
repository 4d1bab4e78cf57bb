/* Test plugin (tests/test_planner_registry.cpp): registers a type, then its registration throws. */
#include <ompl_manip/tools/Plugin.h>

#include <ompl/geometric/planners/rrt/RRT.h>

#include <stdexcept>

OMPL_MANIP_PLUGIN(registrar)
{
    registrar.addPlanner<ompl::geometric::RRT>("ThrowingPluginPlanner", "never added");
    throw std::runtime_error("the throwing test plugin refuses to register");
}
