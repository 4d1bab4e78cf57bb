# Scenes shared by the demos, the benchmarks and the tests.
# (downstream/ is a project of its own, built against an installed ompl_manip by the test
# Downstream.BuildsAndRunsAgainstInstalledPackage; this build does not add it.)
add_library(ompl_manip_demo_scenes STATIC scenes/DemoScenes.cpp scenes/ManipulationProblems.cpp scenes/HumanoidScenes.cpp)
target_include_directories(ompl_manip_demo_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
target_link_libraries(ompl_manip_demo_scenes PUBLIC ompl_manip)
# Where the demo models are (demos, benchmarks and tests find demos/models through it).
target_compile_definitions(ompl_manip_demo_scenes PUBLIC OMPL_MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The same scenes on the library without assertions, for the benchmarks (top-level CMakeLists.txt).
if(OMPL_MANIP_BUILD_BENCHMARKS)
  add_library(ompl_manip_demo_scenes_ndebug STATIC scenes/DemoScenes.cpp scenes/ManipulationProblems.cpp scenes/HumanoidScenes.cpp)
  target_include_directories(ompl_manip_demo_scenes_ndebug PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
  target_link_libraries(ompl_manip_demo_scenes_ndebug PUBLIC ompl_manip_ndebug)
  target_compile_definitions(ompl_manip_demo_scenes_ndebug PUBLIC OMPL_MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NDEBUG)
endif()

add_executable(demo_ur5_rrtconnect demo_ur5_rrtconnect.cpp)
target_link_libraries(demo_ur5_rrtconnect ompl_manip_demo_scenes)

add_executable(demo_mrrt demo_mrrt.cpp)
target_link_libraries(demo_mrrt ompl_manip_demo_scenes)
