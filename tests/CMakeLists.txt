# GoogleTest suites of ompl_manip, run by CTest.
#
# To add a suite, append one line at the end of this file:
#
#     ompl_manip_add_test(test_my_layer test_my_layer.cpp [more sources...])
#
# The executable links ompl_manip, GTest::gtest_main (so do not write a main())
# and GTest::gmock (matchers such as testing::HasSubstr), sees the compile
# definition OMPL_MANIP_SOURCE_DIR (the source tree, to find demos/models/...)
# and each TEST is registered with CTest on its own by gtest_discover_tests.
# Tests that need randomness use a fixed-seed ompl::RNG instance
# (ompl::RNG rng(seed)) so that every run is reproducible.

include(GoogleTest)
find_package(GTest REQUIRED)

# ompl_manip_add_test(NAME [NO_SANITIZER] [TIMEOUT SECONDS] [LABELS L...] SOURCES...): LABELS adds CTest
# labels ("slow": plans of minutes, which ./run test runs only in part, see run). NO_SANITIZER labels the
# suite "no_sanitizer"; ./run test skips such suites in its ASan+UBSan pass. Use it for suites whose
# states are allocated inside Debian's prebuilt libompl (ompl::base::ConstrainedStateSpace):
# under ASan our build and libompl disagree on Eigen's aligned allocation, and ASan reports a
# bad free inside libompl that is not ours to fix. TIMEOUT sets CTest's TIMEOUT of every test of
# the suite (a test still running then fails): for suites that check that calls return.
function(ompl_manip_add_test NAME)
  cmake_parse_arguments(ARG "NO_SANITIZER" "TIMEOUT" "LABELS" ${ARGN})
  if(NOT ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "ompl_manip_add_test(${NAME} ...): no source files given")
  endif()
  set(labels ${ARG_LABELS})
  if(ARG_NO_SANITIZER)
    list(APPEND labels "no_sanitizer")
  endif()
  add_executable(${NAME} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${NAME} PRIVATE ompl_manip GTest::gtest_main GTest::gmock)
  target_include_directories(${NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)  # PollBudget.h
  # ompl_manip already exports this definition publicly; repeating the identical value
  # keeps the suites usable if that ever changes (CMake drops the duplicate).
  target_compile_definitions(${NAME} PRIVATE OMPL_MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(properties LABELS "${labels}")
  if(ARG_TIMEOUT)
    list(APPEND properties TIMEOUT ${ARG_TIMEOUT})
  endif()
  gtest_discover_tests(${NAME}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES ${properties})
endfunction()

# model layer
ompl_manip_add_test(test_lie_group test_lie_group.cpp)
ompl_manip_add_test(test_configuration_space test_configuration_space.cpp)
ompl_manip_add_test(test_device test_device.cpp)
ompl_manip_add_test(test_collision test_collision.cpp)
ompl_manip_add_test(test_dual_arm_model test_dual_arm_model.cpp)
ompl_manip_add_test(test_state_space test_state_space.cpp)
target_link_libraries(test_state_space PRIVATE ompl_manip_demo_scenes)

# constraints layer
ompl_manip_add_test(test_functions test_functions.cpp)
target_link_libraries(test_functions PRIVATE ompl_manip_demo_scenes)
ompl_manip_add_test(test_segment_lipschitz test_segment_lipschitz.cpp)
target_link_libraries(test_segment_lipschitz PRIVATE ompl_manip_demo_scenes)
ompl_manip_add_test(test_solver test_solver.cpp)
target_link_libraries(test_solver PRIVATE ompl_manip_demo_scenes)
ompl_manip_add_test(test_ompl_constraint test_ompl_constraint.cpp)
ompl_manip_add_test(test_foliated_space test_foliated_space.cpp)
target_link_libraries(test_foliated_space PRIVATE ompl_manip_demo_scenes)

# spaces layer: the drop-in for ompl::base::ProjectedStateSpace
ompl_manip_add_test(test_continuous_projected_space NO_SANITIZER test_continuous_projected_space.cpp)

# projection layer
ompl_manip_add_test(test_projectors test_projectors.cpp)

# calls that must return whatever their input (projectors, ContinuousProjectedStateSpace,
# RRTConnect on the planar chains of benchmarks/problems/ChainMazeProblems.h); each test fails if
# it runs longer than 120 s (its own watchdog gives up on a call after 20 s)
ompl_manip_add_test(test_hang_regressions NO_SANITIZER TIMEOUT 120 test_hang_regressions.cpp
  ${PROJECT_SOURCE_DIR}/benchmarks/problems/ChainMazeProblems.cpp
  ${PROJECT_SOURCE_DIR}/benchmarks/problems/ConstrainedProblems.cpp)
target_include_directories(test_hang_regressions PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/problems)
target_link_libraries(test_hang_regressions PRIVATE ompl_manip_demo_scenes)  # for ConstrainedProblems.cpp

# graph layer: Graph of Constraint, GraphStateSpace, Manipulation-RRT
ompl_manip_add_test(test_constraint_graph test_constraint_graph.cpp)
# the hand-built manipulation problems (a) planar disc, (b) UR5 bottle, (c) trivial graph
ompl_manip_add_test(test_manipulation_problems test_manipulation_problems.cpp)
target_link_libraries(test_manipulation_problems PRIVATE ompl_manip_demo_scenes)
# MRRT's results through OMPL's interfaces only: Benchmark columns and progress (run through
# ompl_benchmark_statistics when installed), ManipulationPathGeometric, setNearestNeighbors
ompl_manip_add_test(test_mrrt_ompl_results test_mrrt_ompl_results.cpp)
target_link_libraries(test_mrrt_ompl_results PRIVATE ompl_manip_demo_scenes)
ompl_manip_add_test(test_documentation test_documentation.cpp)
# bad input: what is read from URDF and documentation files (model/UrdfLoader.h, Documentation.h)
ompl_manip_add_test(test_urdf_validation test_urdf_validation.cpp)
# it silences urdfdom's console_bridge itself (urdfdom is a private dependency of the library)
target_include_directories(test_urdf_validation PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(test_urdf_validation PRIVATE ${urdfdom_LIBRARIES})
ompl_manip_add_test(test_documentation_validation test_documentation_validation.cpp)
ompl_manip_add_test(test_affordance_constraints test_affordance_constraints.cpp)
ompl_manip_add_test(test_graph_factory test_graph_factory.cpp)
target_link_libraries(test_graph_factory PRIVATE ompl_manip_demo_scenes)
# demos/models handle_box, cabinet, placard and their documentation (issue 14)
ompl_manip_add_test(test_object_models test_object_models.cpp)
ompl_manip_add_test(test_models_humanoid test_models_humanoid.cpp)
# demos/models/tools/check_models.py over every demo URDF (structure, inertia, meshes, self-clearance)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME ModelChecks.AllDemoUrdfs
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/demos/models/tools/check_models.py)
endif()
ompl_manip_add_test(test_scenario test_scenario.cpp)
ompl_manip_add_test(test_scenario_validation test_scenario_validation.cpp)
ompl_manip_add_test(test_cli test_cli.cpp)
# test_cli runs the built ompl-manip program on tests/data/tiny_ball.yaml.
add_dependencies(test_cli ompl-manip)
target_compile_definitions(test_cli PRIVATE OMPL_MANIP_CLI="$<TARGET_FILE:ompl-manip>"
                           TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins")
# test_ompl_interfaces: MRRT solutions through getSolutionPath, interpolate, check, PathSimplifier;
# its determinism test runs ompl-manip twice.
ompl_manip_add_test(test_ompl_interfaces test_ompl_interfaces.cpp)
add_dependencies(test_ompl_interfaces ompl-manip)
target_compile_definitions(test_ompl_interfaces PRIVATE OMPL_MANIP_CLI="$<TARGET_FILE:ompl-manip>")
ompl_manip_add_test(test_path_walker test_path_walker.cpp)
# The programs' process and script helpers (src/cli/ExternalTools.h, not part of the library).
ompl_manip_add_test(test_external_tools test_external_tools.cpp)
target_link_libraries(test_external_tools PRIVATE ompl_manip_cli)

# The independent path checker (tests/support/PathChecker.h): its own FK, FCL objects and
# constraint residuals from the scenario, URDF and documentation files. It must never link
# ompl_manip; test suites link it next to the library to check what the planner returns.
add_library(ompl_manip_path_checker STATIC support/PathChecker.cpp)
target_include_directories(ompl_manip_path_checker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support
  PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ompl_manip_path_checker PUBLIC Eigen3::Eigen
  PRIVATE fcl ${urdfdom_LIBRARIES} assimp::assimp tinyxml2::tinyxml2 yaml-cpp)
# Test support: plan a scenario file with MRRT (tests/support/ScenarioPlanning.h) for the checker.
add_library(ompl_manip_test_planning STATIC support/ScenarioPlanning.cpp)
target_include_directories(ompl_manip_test_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(ompl_manip_test_planning PRIVATE OMPL_MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ompl_manip_test_planning PUBLIC ompl_manip ompl_manip_path_checker GTest::gtest)
# Plans the scenario files with MRRT on every guidance and checks the paths with the checker.
ompl_manip_add_test(test_path_checker test_path_checker.cpp)
target_link_libraries(test_path_checker PRIVATE ompl_manip_test_planning)
# The stability layer: NNLS, the criteria, and the humanoid's stances (with the path checker).
ompl_manip_add_test(test_stability_nnls test_stability_nnls.cpp)
ompl_manip_add_test(test_stability_criteria test_stability_criteria.cpp)
ompl_manip_add_test(test_humanoid_stability test_humanoid_stability.cpp)
target_link_libraries(test_humanoid_stability PRIVATE ompl_manip_demo_scenes ompl_manip_path_checker)
# Goals given by object poses (graph/GoalRegion.h): sampling, validation, plans through OMPL.
ompl_manip_add_test(test_goal_region test_goal_region.cpp)
target_link_libraries(test_goal_region PRIVATE ompl_manip_test_planning)
# A standing robot's goal region reached within its feet's leaf (MRRT::setGoalInLeaf).
ompl_manip_add_test(test_humanoid_planning test_humanoid_planning.cpp)
target_link_libraries(test_humanoid_planning PRIVATE ompl_manip_test_planning)
# The thesis's experiments as scenario files: the files and graphs, and (slow) one plan of each.
ompl_manip_add_test(test_thesis_scenarios test_thesis_scenarios.cpp)
target_link_libraries(test_thesis_scenarios PRIVATE ompl_manip_test_planning)
ompl_manip_add_test(test_thesis_scenario_plans LABELS slow TIMEOUT 1200 test_thesis_scenarios.cpp)
target_compile_definitions(test_thesis_scenario_plans PRIVATE OMPL_MANIP_THESIS_PLANS)
target_link_libraries(test_thesis_scenario_plans PRIVATE ompl_manip_test_planning)
# Manipulation path optimization and time parameterization, checked with the path checker.
ompl_manip_add_test(test_path_optimization TIMEOUT 900 test_path_optimization.cpp)
target_include_directories(test_path_optimization PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(test_path_optimization PRIVATE ompl_manip_test_planning ${urdfdom_LIBRARIES})
# The web viewer in headless Chromium (tools/Viewer.h).
if(OMPL_MANIP_BUILD_VIEWER)
  ompl_manip_add_test(test_viewer test_viewer.cpp)
  target_link_libraries(test_viewer PRIVATE ompl_manip_test_planning)
  add_dependencies(test_viewer ompl_manip_viewer_vendor)
endif()
# util::InterruptScope, the projectors and spaces under it, planners::Interruptible
ompl_manip_add_test(test_interrupt test_interrupt.cpp)
# collision layer, bad input: malformed meshes, scales, primitive sizes, COLLADA node graphs
ompl_manip_add_test(test_mesh_validation test_mesh_validation.cpp)

# The bad-input corpus (issue 12; tests/fuzz/mutations.py): several hundred mutated scenario,
# URDF, documentation and mesh files, generated in the build tree, each through
# `ompl-manip graph`: a named error (file, element, value) or a documented acceptance, never a
# crash, a hang or a sanitizer report. Under the sanitizers, every third case (the same code
# paths, a third of the time).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
if(OMPL_MANIP_SANITIZE)
  set(corpus_stride 3)
else()
  set(corpus_stride 1)
endif()
add_test(NAME BadInputCorpus.EveryMutationIsANamedErrorOrADocumentedAcceptance
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/mutations.py check ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:ompl-manip> ${CMAKE_CURRENT_BINARY_DIR}/bad_input_corpus
                 --stride ${corpus_stride} --jobs 2)
set_tests_properties(BadInputCorpus.EveryMutationIsANamedErrorOrADocumentedAcceptance PROPERTIES
                     TIMEOUT 1500 RUN_SERIAL TRUE)

# The planner registry and its plugins (tools/PlannerRegistry.h, tools/Plugin.h). The test plugins
# are built for the tests only, each into its own directory under plugins/ of this build directory
# (good/: the one OMPL_MANIP_PLUGIN_PATH names; same_name/: two that register one name).
set(test_plugins ${CMAKE_CURRENT_BINARY_DIR}/plugins)
ompl_manip_add_plugin(test_plugin_good ompl_manip DIRECTORY ${test_plugins}/good
                      OUTPUT_NAME ompl_manip_test_planner plugins/test_planner_plugin.cpp)
ompl_manip_add_plugin(test_plugin_same_name_a ompl_manip DIRECTORY ${test_plugins}/same_name
                      OUTPUT_NAME same_name_a plugins/registering_plugin.cpp)
target_compile_definitions(test_plugin_same_name_a PRIVATE TEST_PLUGIN_FIRST_NAME="FirstOfA" TEST_PLUGIN_PLANNER_NAME="SameName")
ompl_manip_add_plugin(test_plugin_same_name_b ompl_manip DIRECTORY ${test_plugins}/same_name
                      OUTPUT_NAME same_name_b plugins/registering_plugin.cpp)
target_compile_definitions(test_plugin_same_name_b PRIVATE TEST_PLUGIN_FIRST_NAME="FirstOfB" TEST_PLUGIN_PLANNER_NAME="SameName")
ompl_manip_add_plugin(test_plugin_rrtconnect ompl_manip DIRECTORY ${test_plugins}/bad
                      OUTPUT_NAME rrtconnect plugins/registering_plugin.cpp)
target_compile_definitions(test_plugin_rrtconnect PRIVATE TEST_PLUGIN_FIRST_NAME="FirstOfRRTConnectPlugin" TEST_PLUGIN_PLANNER_NAME="RRTConnect")
ompl_manip_add_plugin(test_plugin_throwing ompl_manip DIRECTORY ${test_plugins}/bad
                      OUTPUT_NAME throwing plugins/throwing_plugin.cpp)
ompl_manip_add_plugin(test_plugin_no_entry ompl_manip DIRECTORY ${test_plugins}/bad
                      OUTPUT_NAME no_entry plugins/no_entry_plugin.cpp)
foreach(kind abi version library)
  ompl_manip_add_plugin(test_plugin_wrong_${kind} ompl_manip DIRECTORY ${test_plugins}/bad
                        OUTPUT_NAME wrong_${kind} plugins/mismatch_plugin.cpp)
endforeach()
target_compile_definitions(test_plugin_wrong_abi PRIVATE TEST_ABI=999 TEST_VERSION="${PROJECT_VERSION}" TEST_LIBRARY="ompl_manip")
target_compile_definitions(test_plugin_wrong_version PRIVATE TEST_ABI=OMPL_MANIP_PLUGIN_ABI_VERSION TEST_VERSION="0.0.0-test" TEST_LIBRARY="ompl_manip")
target_compile_definitions(test_plugin_wrong_library PRIVATE TEST_ABI=OMPL_MANIP_PLUGIN_ABI_VERSION TEST_VERSION="${PROJECT_VERSION}" TEST_LIBRARY="ompl_manip_other")
ompl_manip_add_test(test_planner_registry test_planner_registry.cpp)
target_link_libraries(test_planner_registry PRIVATE ompl_manip_demo_scenes)  # the UR5 trivial problem
set(test_plugin_targets test_plugin_good test_plugin_same_name_a test_plugin_same_name_b test_plugin_rrtconnect
    test_plugin_throwing test_plugin_no_entry test_plugin_wrong_abi test_plugin_wrong_version test_plugin_wrong_library)
add_dependencies(test_planner_registry ompl_manip_planners ${test_plugin_targets})
add_dependencies(test_cli test_plugin_good test_plugin_same_name_a test_plugin_same_name_b)  # ompl-manip planners --plugin-path
target_compile_definitions(test_planner_registry PRIVATE
  TEST_PLUGIN_DIR="${test_plugins}"
  TEST_PLUGIN_GOOD="$<TARGET_FILE:test_plugin_good>"
  TEST_PLUGIN_RRTCONNECT="$<TARGET_FILE:test_plugin_rrtconnect>"
  TEST_PLUGIN_THROWING="$<TARGET_FILE:test_plugin_throwing>"
  TEST_PLUGIN_NO_ENTRY="$<TARGET_FILE:test_plugin_no_entry>"
  TEST_PLUGIN_WRONG_ABI="$<TARGET_FILE:test_plugin_wrong_abi>"
  TEST_PLUGIN_WRONG_VERSION="$<TARGET_FILE:test_plugin_wrong_version>"
  TEST_PLUGIN_WRONG_LIBRARY="$<TARGET_FILE:test_plugin_wrong_library>"
  OMPL_MANIP_DEFAULT_PLUGIN="$<TARGET_FILE:ompl_manip_planners>")
# The plugin built against the library copy without assertions (when that is a second library):
# this suite, linked against ompl_manip, must refuse it without loading it.
if(TARGET ompl_manip_planners_ndebug)
  add_dependencies(test_planner_registry ompl_manip_planners_ndebug)
  target_compile_definitions(test_planner_registry PRIVATE OMPL_MANIP_NDEBUG_PLUGIN="$<TARGET_FILE:ompl_manip_planners_ndebug>")
endif()

# util::InstallLayout in the build tree (the installed case: the Downstream test below)
ompl_manip_add_test(test_install_layout test_install_layout.cpp)
target_compile_definitions(test_install_layout PRIVATE
  OMPL_MANIP_TEST_LIBRARY_DIR="$<TARGET_FILE_DIR:ompl_manip>"
  OMPL_MANIP_TEST_DATA_DIR="${PROJECT_BINARY_DIR}/${OMPL_MANIP_INSTALL_DATADIR}")

# The installed package (top-level CMakeLists.txt, install()): tests/downstream/run_downstream_test.sh
# installs this build into a fresh temporary prefix, builds demos/downstream (a separate project,
# copied out of the source tree) against it alone and runs it: its torus path and its benchmark of
# MRRT and RRT-Connect; no installed file may hold the source or build directory's path. Not under
# the sanitizers (the downstream project is built without them, and its torus states are allocated
# inside libompl, see NO_SANITIZER above).
if(NOT OMPL_MANIP_SANITIZE)
  add_test(NAME Downstream.BuildsAndRunsAgainstInstalledPackage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_downstream_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(Downstream.BuildsAndRunsAgainstInstalledPackage PROPERTIES
                       LABELS no_sanitizer TIMEOUT 600 PROCESSORS 2)
endif()
