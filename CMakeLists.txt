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
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)

set(OMPL_MANIP_SOURCES
  src/util/Interrupt.cpp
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
  src/planners/MRRT.cpp
  src/graph/ConstraintGraph.cpp
  src/graph/GraphStateSpace.cpp
  src/spaces/ContinuousProjectedStateSpace.cpp
  src/affordance/Documentation.cpp
  src/affordance/DocumentationFrames.cpp
  src/affordance/GraspConstraints.cpp
  src/affordance/PlacementFunction.cpp
  src/affordance/GraphFactory.cpp
  src/tools/ManipulationProblem.cpp
  src/tools/ScenarioReader.cpp
  src/tools/ScenarioPlanners.cpp
  src/tools/ScenarioWorld.cpp
  src/tools/BenchmarkRunner.cpp
  src/tools/PlannerRegistry.cpp
)
function(ompl_manip_add_library NAME)
  add_library(${NAME} SHARED ${OMPL_MANIP_SOURCES})
  target_include_directories(${NAME} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>
    ${OMPL_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(${NAME} PUBLIC
    ${OMPL_LIBRARIES} Eigen3::Eigen fcl ${urdfdom_LIBRARIES}
    PRIVATE assimp::assimp tinyxml2::tinyxml2 yaml-cpp Boost::filesystem ${CMAKE_DL_LIBS})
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

# Benchmarks measure the code without assert() and without Eigen's own checks (eigen_assert, on
# unless NDEBUG): DESIGN.md, "Benchmarks are built optimized without assertions (NDEBUG); tests keep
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
add_subdirectory(plugins)

# What the programs share and the library must not do (start processes: ompl_benchmark_statistics,
# the plot script, Graphviz): src/cli/ExternalTools.h. The programs find the scripts next to them
# (<exe>/../share/ompl_manip/scripts when installed or under build/benchmarks, <exe>/share/... for
# build/ompl-manip): the build copies them to <build>/share/ompl_manip/scripts.
find_package(Boost REQUIRED COMPONENTS program_options)
add_library(ompl_manip_cli STATIC src/cli/ExternalTools.cpp)
target_include_directories(ompl_manip_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
configure_file(benchmarks/scripts/plot_benchmark.py ${CMAKE_BINARY_DIR}/share/ompl_manip/scripts/plot_benchmark.py COPYONLY)

# The command-line program: plan, benchmark, draw the graphs of a scenario file, list the planners.
add_executable(ompl-manip src/cli/main.cpp)
target_link_libraries(ompl-manip PRIVATE ompl_manip ompl_manip_cli Boost::program_options)
add_dependencies(ompl-manip ompl_manip_planners)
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

install(TARGETS ompl_manip LIBRARY DESTINATION lib)
install(TARGETS ompl-manip RUNTIME DESTINATION bin)
install(DIRECTORY include/ompl_manip DESTINATION include)
