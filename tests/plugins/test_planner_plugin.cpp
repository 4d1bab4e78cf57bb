/* Test plugin (tests/test_planner_registry.cpp): registers "TestPlanner", an RRT named TestPlanner
 * whose range the plugin sets to 0.25 (the test checks both: they are not OMPL's defaults). */
#include <ompl_manip/tools/Plugin.h>

#include <ompl/geometric/planners/rrt/RRT.h>

OMPL_MANIP_PLUGIN(registrar)
{
    registrar.addPlanner("TestPlanner", "an RRT of range 0.25 (test plugin)", [](const ompl::base::SpaceInformationPtr &si) {
        auto planner = std::make_shared<ompl::geometric::RRT>(si);
        planner->setName("TestPlanner");
        planner->setRange(0.25);
        return planner;
    });
}
