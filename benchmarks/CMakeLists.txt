# Benchmark programs: optimized and without assertions (NDEBUG), on the library's NDEBUG copy
# (top-level CMakeLists.txt, ompl_manip_ndebug); common/NoAssertions.h stops the build of a
# benchmark compiled with assertions.
function(ompl_manip_add_benchmark NAME)
  add_executable(${NAME} ${ARGN})
  target_link_libraries(${NAME} ompl_manip_demo_scenes_ndebug ompl_manip_cli)
  target_compile_definitions(${NAME} PRIVATE NDEBUG)
  target_compile_options(${NAME} PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/common/NoAssertions.h)
endfunction()

ompl_manip_add_benchmark(bench_kinematics bench_kinematics.cpp)
ompl_manip_add_benchmark(bench_projection bench_projection.cpp)
ompl_manip_add_benchmark(bench_constrained_planning bench_constrained_planning.cpp problems/ConstrainedProblems.cpp
  problems/ChainMazeProblems.cpp)
ompl_manip_add_benchmark(bench_path_projection bench_path_projection.cpp)
ompl_manip_add_benchmark(bench_mrrt bench_mrrt.cpp)
ompl_manip_add_benchmark(bench_stability bench_stability.cpp)
# Path optimization and time parameterization; every optimized path also goes through the tests'
# independent path checker (tests/support/PathChecker.cpp: its own URDF, FK, residuals and FCL).
ompl_manip_add_benchmark(bench_path_optimization bench_path_optimization.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/PathChecker.cpp)
target_include_directories(bench_path_optimization PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${urdfdom_INCLUDE_DIRS})
target_link_libraries(bench_path_optimization ${urdfdom_LIBRARIES} assimp::assimp tinyxml2::tinyxml2 yaml-cpp fcl)
