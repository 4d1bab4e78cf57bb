cmake_minimum_required(VERSION 3.16)
project(ompl_manip VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(OMPL_MANIP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OMPL_MANIP_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(OMPL_MANIP_BUILD_DEMOS "Build the demo programs" ON)
option(OMPL_MANIP_KEEP_ASSERTS "Keep assert() active in Release builds (the library, tests, demos, ompl-manip; never the benchmarks)" ON)
option(OMPL_MANIP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMPL_MANIP_BUILD_VIEWER "Fetch the web viewer's three.js with npm (ompl-manip view, test_viewer)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(OMPL_MANIP_KEEP_ASSERTS)
  # Release optimisation, but assertions stay on (the project's test builds
  # check invariants with assert()).
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(OMPL_MANIP_SANITIZE)
  # float-cast-overflow: GCC's -fsanitize=undefined leaves it out (a double out of an integer's
  # range converted to it, e.g. a step count, is undefined behaviour we want reported).
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

find_package(ompl REQUIRED)
include(cmake/ompl_manipOmplTarget.cmake)  # ompl::ompl (Debian's OMPL 1.5 defines no target)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)

# The install layout (GNUInstallDirs, relative to the install prefix): headers in
# ${CMAKE_INSTALL_INCLUDEDIR}/ompl_manip, libompl_manip.so in ${CMAKE_INSTALL_LIBDIR}, ompl-manip in
# ${CMAKE_INSTALL_BINDIR}, and
#   OMPL_MANIP_INSTALL_CMAKEDIR   the CMake package (ompl_manipConfig.cmake, ompl_manipTargets.cmake)
#   OMPL_MANIP_INSTALL_DATADIR    scripts/plot_benchmark.py, demos/models/, benchmarks/scenarios/
#                                 (the scenarios' model paths ../../demos/models/... resolve there)
#   OMPL_MANIP_INSTALL_PLUGINDIR  plugin libraries (install(TARGETS <plugin> LIBRARY DESTINATION
#                                 ${OMPL_MANIP_INSTALL_PLUGINDIR})); util::pluginDirectory() at run time,
#                                 <build>/${OMPL_MANIP_INSTALL_PLUGINDIR} in the build tree (a plugin's
#                                 LIBRARY_OUTPUT_DIRECTORY there keeps the build tree a mirror)
# The library finds the data and plugin directories from its own location by these relative
# paths (util/InstallLayout.h), so that an installation is relocatable and holds no path of the
# build machine. The build tree mirrors the layout: the library is built into
# <build>/${CMAKE_INSTALL_LIBDIR}, <build>/${OMPL_MANIP_INSTALL_DATADIR} links to the source's data.
include(GNUInstallDirs)
foreach(dir CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_DATADIR CMAKE_INSTALL_BINDIR CMAKE_INSTALL_INCLUDEDIR)
  if(IS_ABSOLUTE "${${dir}}")
    message(FATAL_ERROR "${dir} is '${${dir}}': ompl_manip installs relocatably, its install "
                        "directories must be relative to the prefix")
  endif()
endforeach()
set(OMPL_MANIP_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/ompl_manip")
set(OMPL_MANIP_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/ompl_manip")
set(OMPL_MANIP_INSTALL_PLUGINDIR "${CMAKE_INSTALL_LIBDIR}/ompl_manip/plugins")
file(RELATIVE_PATH OMPL_MANIP_LIBRARY_TO_DATA_DIR "/prefix/${CMAKE_INSTALL_LIBDIR}" "/prefix/${OMPL_MANIP_INSTALL_DATADIR}")
file(RELATIVE_PATH OMPL_MANIP_LIBRARY_TO_PLUGIN_DIR "/prefix/${CMAKE_INSTALL_LIBDIR}" "/prefix/${OMPL_MANIP_INSTALL_PLUGINDIR}")
file(RELATIVE_PATH OMPL_MANIP_BIN_TO_LIBRARY_DIR "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
foreach(data benchmarks/scripts:scripts demos/models:demos/models benchmarks/scenarios:benchmarks/scenarios
        viewer/web:viewer)
  string(REPLACE ":" ";" data "${data}")
  list(GET data 0 from)
  list(GET data 1 to)
  get_filename_component(parent "${PROJECT_BINARY_DIR}/${OMPL_MANIP_INSTALL_DATADIR}/${to}" DIRECTORY)
  file(MAKE_DIRECTORY "${parent}")
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${from}" "${PROJECT_BINARY_DIR}/${OMPL_MANIP_INSTALL_DATADIR}/${to}"
       SYMBOLIC COPY_ON_ERROR)
endforeach()

set(OMPL_MANIP_SOURCES
  src/util/Interrupt.cpp
  src/util/InstallLayout.cpp
  src/util/Text.cpp
  src/model/LieGroup.cpp
  src/model/ConfigurationSpace.cpp
  src/model/Device.cpp
  src/model/UrdfLoader.cpp
  src/model/PathWalker.cpp
  src/collision/MeshLoader.cpp
  src/collision/CollisionScene.cpp
  src/collision/CollisionChecker.cpp
  src/constraints/DifferentiableFunction.cpp
  src/constraints/Functions.cpp
  src/constraints/Constraint.cpp
  src/constraints/NewtonRaphsonSolver.cpp
  src/constraints/OmplConstraint.cpp
  src/projection/PathProjector.cpp
  src/spaces/ConfigurationStateSpace.cpp
  src/spaces/FoliatedStateSpace.cpp
  src/spaces/CollisionValidityChecker.cpp
  src/planners/ContinuousRRT.cpp
  src/planners/ManipulationPath.cpp
  src/planners/ManipulationPathGeometric.cpp
  src/planners/ManipulationPathOptimizer.cpp
  src/planners/TimeParameterization.cpp
  src/planners/MRRT.cpp
  src/graph/ConstraintGraph.cpp
  src/graph/GraphStateSpace.cpp
  src/graph/GoalRegion.cpp
  src/stability/NonNegativeLeastSquares.cpp
  src/stability/StabilityFunctions.cpp
  src/spaces/ContinuousProjectedStateSpace.cpp
  src/affordance/Documentation.cpp
  src/affordance/DocumentationFrames.cpp
  src/affordance/GraspConstraints.cpp
  src/affordance/PlacementFunction.cpp
  src/affordance/GraphFactory.cpp
  src/tools/Viewer.cpp
  src/tools/ManipulationProblem.cpp
  src/tools/ScenarioReader.cpp
  src/tools/ScenarioPlanners.cpp
  src/tools/ScenarioWorld.cpp
  src/tools/BenchmarkRunner.cpp
  src/tools/PlannerRegistry.cpp
)
# Compiled-in file names (__FILE__ of assert(), debug information) relative to the source and build
# trees, so that no installed file holds a path of this machine.
set(OMPL_MANIP_PREFIX_MAPS "-ffile-prefix-map=${PROJECT_BINARY_DIR}/=" "-ffile-prefix-map=${PROJECT_SOURCE_DIR}/=")
# PUBLIC dependencies are those the installed headers include (OMPL, Eigen, FCL in collision/);
# ompl_manipConfig.cmake finds them again. The others stay PRIVATE (a shared library's private
# dependencies are not part of its exported interface).
function(ompl_manip_add_library NAME)
  add_library(${NAME} SHARED ${OMPL_MANIP_SOURCES})
  target_include_directories(${NAME} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(${NAME} PUBLIC
    ompl::ompl Eigen3::Eigen fcl
    PRIVATE ${urdfdom_LIBRARIES} assimp::assimp tinyxml2::tinyxml2 yaml-cpp Boost::filesystem ${CMAKE_DL_LIBS})
  target_compile_options(${NAME} PRIVATE ${OMPL_MANIP_PREFIX_MAPS})
  set_target_properties(${NAME} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
  # What a plugin was compiled against (tools/Plugin.h): the version and the library copy. PUBLIC,
  # so plugins (and everything else) linking this copy see its own name.
  target_compile_definitions(${NAME} PUBLIC OMPL_MANIP_VERSION="${PROJECT_VERSION}" OMPL_MANIP_LIBRARY_NAME="${NAME}")
endfunction()

# ompl_manip_add_plugin(TARGET LIBRARY OUTPUT_NAME NAME DIRECTORY DIR SOURCES...): a plugin
# (tools/Plugin.h) as a MODULE library linking the library copy LIBRARY (ompl_manip or
# ompl_manip_ndebug), written to DIR as lib<NAME>.so. Default directory of a copy:
# $<TARGET_FILE_DIR:LIBRARY>/LIBRARY/plugins, where PlannerRegistry looks (the installed layout:
# <prefix>/lib/libompl_manip.so, <prefix>/lib/ompl_manip/plugins/).
function(ompl_manip_add_plugin TARGET LIBRARY)
  cmake_parse_arguments(ARG "" "OUTPUT_NAME;DIRECTORY" "" ${ARGN})
  if(NOT ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "ompl_manip_add_plugin(${TARGET} ...): no source files given")
  endif()
  if(NOT ARG_OUTPUT_NAME)
    set(ARG_OUTPUT_NAME ${TARGET})
  endif()
  if(NOT ARG_DIRECTORY)
    set(ARG_DIRECTORY $<TARGET_FILE_DIR:${LIBRARY}>/${LIBRARY}/plugins)
  endif()
  add_library(${TARGET} MODULE ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${TARGET} PRIVATE ${LIBRARY})
  # Installed next to <prefix>/lib/libompl_manip.so, two levels up.
  set_target_properties(${TARGET} PROPERTIES OUTPUT_NAME ${ARG_OUTPUT_NAME}
                        LIBRARY_OUTPUT_DIRECTORY ${ARG_DIRECTORY} INSTALL_RPATH "$ORIGIN/../..")
endfunction()
ompl_manip_add_library(ompl_manip)
add_library(ompl_manip::ompl_manip ALIAS ompl_manip)
# 0.x: minor versions may break the ABI, so the soname carries major.minor (libompl_manip.so.0.1).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(OMPL_MANIP_SOVERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
  set(OMPL_MANIP_COMPATIBILITY SameMinorVersion)
else()
  set(OMPL_MANIP_SOVERSION "${PROJECT_VERSION_MAJOR}")
  set(OMPL_MANIP_COMPATIBILITY SameMajorVersion)
endif()
set_target_properties(ompl_manip PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${OMPL_MANIP_SOVERSION})
set_property(SOURCE src/util/InstallLayout.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  OMPL_MANIP_LIBRARY_TO_DATA_DIR="${OMPL_MANIP_LIBRARY_TO_DATA_DIR}"
  OMPL_MANIP_LIBRARY_TO_PLUGIN_DIR="${OMPL_MANIP_LIBRARY_TO_PLUGIN_DIR}")

# Benchmarks measure the code without assert() and without Eigen's own checks (eigen_assert, on
# unless NDEBUG): docs/ARCHITECTURE.md, "Benchmarks are built optimized without assertions (NDEBUG); tests keep
# them". OMPL_MANIP_KEEP_ASSERTS (on by default) takes -DNDEBUG out of the Release flags for
# everything above, so the benchmarks get their own copy of the library, compiled and consumed
# with NDEBUG (ompl_manip_ndebug: a PUBLIC definition, so every benchmark source sees it too).
# Without kept assertions an optimized build already has NDEBUG and the copy is the library itself.
if(NOT OMPL_MANIP_KEEP_ASSERTS AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
  add_library(ompl_manip_ndebug ALIAS ompl_manip)
elseif(OMPL_MANIP_BUILD_BENCHMARKS)
  ompl_manip_add_library(ompl_manip_ndebug)
  target_compile_definitions(ompl_manip_ndebug PUBLIC NDEBUG)
endif()

# ompl_manip's own planners (MRRT, ContinuousRRT) come to the planner registry from a plugin,
# built for each library copy into the copy's plugin directory.
# The web viewer's JavaScript (tools/Viewer.h): three.js at the version pinned in
# viewer/package-lock.json, fetched by npm when the project is built, into
# <build>/<datadir>/ompl_manip/viewer-vendor (installed next to the viewer's own files).
if(OMPL_MANIP_BUILD_VIEWER)
  find_program(OMPL_MANIP_NPM npm REQUIRED)
  set(viewer_npm "${PROJECT_BINARY_DIR}/viewer-npm")
  set(viewer_vendor "${PROJECT_BINARY_DIR}/${OMPL_MANIP_INSTALL_DATADIR}/viewer-vendor")
  file(MAKE_DIRECTORY "${viewer_npm}" "${viewer_vendor}")
  add_custom_command(
    OUTPUT "${viewer_vendor}/three.min.js"
    COMMAND ${CMAKE_COMMAND} -E copy "${PROJECT_SOURCE_DIR}/viewer/package.json"
            "${PROJECT_SOURCE_DIR}/viewer/package-lock.json" "${viewer_npm}"
    COMMAND ${OMPL_MANIP_NPM} ci --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E copy "${viewer_npm}/node_modules/three/build/three.min.js" "${viewer_vendor}/three.min.js"
    COMMAND ${CMAKE_COMMAND} -E copy "${viewer_npm}/node_modules/three/LICENSE" "${viewer_vendor}/three.LICENSE"
    WORKING_DIRECTORY "${viewer_npm}"
    DEPENDS "${PROJECT_SOURCE_DIR}/viewer/package.json" "${PROJECT_SOURCE_DIR}/viewer/package-lock.json"
    COMMENT "npm ci: three.js for the web viewer")
  add_custom_target(ompl_manip_viewer_vendor ALL DEPENDS "${viewer_vendor}/three.min.js")
  install(FILES "${viewer_vendor}/three.min.js" "${viewer_vendor}/three.LICENSE"
          DESTINATION ${OMPL_MANIP_INSTALL_DATADIR}/viewer-vendor)
endif()

add_subdirectory(plugins)

# What the programs share and the library must not do (start processes: ompl_benchmark_statistics,
# the plot script, Graphviz): src/cli/ExternalTools.h. It finds the scripts in the library's data
# directory (util/InstallLayout.h) and so links no library copy itself: each program brings its own.
find_package(Boost REQUIRED COMPONENTS program_options)
add_library(ompl_manip_cli STATIC src/cli/ExternalTools.cpp)
target_include_directories(ompl_manip_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/cli
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The command-line program: plan, benchmark, draw the graphs of a scenario file, list the planners.
add_executable(ompl-manip src/cli/main.cpp)
target_link_libraries(ompl-manip PRIVATE ompl_manip ompl_manip_cli Boost::program_options)
add_dependencies(ompl-manip ompl_manip_planners)
target_compile_options(ompl-manip PRIVATE ${OMPL_MANIP_PREFIX_MAPS})
# Installed, it finds libompl_manip.so from its own directory, whatever the prefix.
set_target_properties(ompl-manip PROPERTIES INSTALL_RPATH "$ORIGIN/${OMPL_MANIP_BIN_TO_LIBRARY_DIR}")
# The same program without assertions, for `ompl-manip benchmark` runs (./run bench): a benchmark.
if(OMPL_MANIP_BUILD_BENCHMARKS)
  add_executable(ompl-manip-ndebug src/cli/main.cpp)
  target_link_libraries(ompl-manip-ndebug PRIVATE ompl_manip_ndebug ompl_manip_cli Boost::program_options)
  if(TARGET ompl_manip_planners_ndebug)  # the plugin of the library copy it links (plugins/)
    add_dependencies(ompl-manip-ndebug ompl_manip_planners_ndebug)
  else()
    add_dependencies(ompl-manip-ndebug ompl_manip_planners)
  endif()
endif()

# The demo scenes library is needed by benchmarks and tests too.
if(TRUE)
  add_subdirectory(demos)
endif()
if(OMPL_MANIP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(OMPL_MANIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation (`cmake --install build --prefix P`): the layout above and the CMake package, for
# `find_package(ompl_manip)` and `target_link_libraries(... ompl_manip::ompl_manip)` downstream
# (demos/downstream/). ompl_manip_ndebug and the demo scenes are not installed.
install(TARGETS ompl_manip EXPORT ompl_manipTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ompl-manip RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ompl_manip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(PROGRAMS benchmarks/scripts/plot_benchmark.py DESTINATION ${OMPL_MANIP_INSTALL_DATADIR}/scripts)
install(DIRECTORY demos/models/ DESTINATION ${OMPL_MANIP_INSTALL_DATADIR}/demos/models)
install(DIRECTORY viewer/web/ DESTINATION ${OMPL_MANIP_INSTALL_DATADIR}/viewer)
install(DIRECTORY benchmarks/scenarios/ DESTINATION ${OMPL_MANIP_INSTALL_DATADIR}/benchmarks/scenarios
        FILES_MATCHING PATTERN "*.yaml" PATTERN "_*" EXCLUDE)

include(CMakePackageConfigHelpers)
install(EXPORT ompl_manipTargets NAMESPACE ompl_manip:: DESTINATION ${OMPL_MANIP_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/ompl_manipConfig.cmake.in
  "${PROJECT_BINARY_DIR}/ompl_manipConfig.cmake"
  INSTALL_DESTINATION ${OMPL_MANIP_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR OMPL_MANIP_INSTALL_DATADIR OMPL_MANIP_INSTALL_PLUGINDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/ompl_manipConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY ${OMPL_MANIP_COMPATIBILITY})
install(FILES "${PROJECT_BINARY_DIR}/ompl_manipConfig.cmake" "${PROJECT_BINARY_DIR}/ompl_manipConfigVersion.cmake"
              cmake/ompl_manipOmplTarget.cmake
        DESTINATION ${OMPL_MANIP_INSTALL_CMAKEDIR})
