# ompl::ompl: OMPL as an imported target, from the variables of OMPL's CMake config.
#
# Debian's OMPL 1.5 (omplConfig.cmake) sets OMPL_INCLUDE_DIRS and OMPL_LIBRARIES but defines no
# target; OMPL 1.6 and later define ompl::ompl themselves, and then theirs is used. ompl_manip links
# it PUBLIC, so that the exported target ompl_manip::ompl_manip names it instead of this machine's
# library paths: included by the top-level CMakeLists.txt after find_package(ompl), and installed
# next to ompl_manipConfig.cmake, which includes it after find_dependency(ompl).
if(NOT TARGET ompl::ompl)
  if(NOT OMPL_LIBRARIES OR NOT OMPL_INCLUDE_DIRS)
    message(FATAL_ERROR "ompl::ompl: find_package(ompl) set no OMPL_LIBRARIES / OMPL_INCLUDE_DIRS")
  endif()
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
