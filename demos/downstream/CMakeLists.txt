# A project of its own that uses an installed ompl_manip (`cmake --install build --prefix P`):
#
#   cmake -S demos/downstream -B build-downstream -DCMAKE_PREFIX_PATH=P
#   cmake --build build-downstream && build-downstream/ompl_manip_downstream --runs 2 --time 2
#
# It is not part of ompl_manip's own build (tests/downstream/run_downstream_test.sh builds it).
cmake_minimum_required(VERSION 3.16)
project(ompl_manip_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ompl REQUIRED)
find_package(ompl_manip REQUIRED)

add_executable(ompl_manip_downstream ompl_manip_downstream.cpp)
target_link_libraries(ompl_manip_downstream PRIVATE ompl_manip::ompl_manip)
# The installed scenario the benchmark part plans by default.
target_compile_definitions(ompl_manip_downstream PRIVATE
  DEFAULT_SCENARIO="${ompl_manip_DATA_DIR}/benchmarks/scenarios/ur5_ball_in_box.yaml")
