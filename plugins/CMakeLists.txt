# Plugins of the planner registry (tools/PlannerRegistry.h, tools/Plugin.h), one per library copy:
# ompl_manip_planners registers MRRT and ContinuousRRT (the classes are in the library).
ompl_manip_add_plugin(ompl_manip_planners ompl_manip ompl_manip_planners.cpp)
install(TARGETS ompl_manip_planners LIBRARY DESTINATION ${OMPL_MANIP_INSTALL_PLUGINDIR})

# ompl_manip_ndebug is either an alias of ompl_manip (then the plugin above serves it) or a second
# copy of the library: then the same plugin, built against that copy, in that copy's directory.
if(TARGET ompl_manip_ndebug)
  get_target_property(aliased ompl_manip_ndebug ALIASED_TARGET)
  if(NOT aliased)
    ompl_manip_add_plugin(ompl_manip_planners_ndebug ompl_manip_ndebug OUTPUT_NAME ompl_manip_planners
                          ompl_manip_planners.cpp)
  endif()
endif()
