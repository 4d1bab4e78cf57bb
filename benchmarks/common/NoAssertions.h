/* ompl_manip benchmarks — included first in every benchmark source (benchmarks/CMakeLists.txt):
 * a benchmark measures the code without assert() and Eigen's checks (docs/ARCHITECTURE.md). */
#ifndef OMPL_MANIP_BENCHMARKS_NO_ASSERTIONS_
#define OMPL_MANIP_BENCHMARKS_NO_ASSERTIONS_

#ifndef NDEBUG
#error "benchmarks are compiled with NDEBUG (benchmarks/CMakeLists.txt links ompl_manip_ndebug)"
#endif

#endif
