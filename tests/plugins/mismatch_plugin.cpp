/* Test plugins (tests/test_planner_registry.cpp): the entry points written by hand (as
 * OMPL_MANIP_PLUGIN in tools/Plugin.h defines them), reporting TEST_ABI, TEST_VERSION and
 * TEST_LIBRARY (compile definitions) instead of the values they were compiled against. */
#include <ompl_manip/tools/Plugin.h>

#include <ompl/geometric/planners/rrt/RRT.h>

extern "C" BOOST_SYMBOL_EXPORT const ompl_manip::tools::PluginInfo *ompl_manip_plugin_info()
{
    static const ompl_manip::tools::PluginInfo info{TEST_ABI, TEST_VERSION, TEST_LIBRARY};
    return &info;
}

extern "C" BOOST_SYMBOL_EXPORT void ompl_manip_register_plugin(ompl_manip::tools::PluginRegistrar &registrar)
{
    registrar.addPlanner<ompl::geometric::RRT>("MismatchPlanner", "never added");
}
