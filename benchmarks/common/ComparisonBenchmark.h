/* ompl_manip benchmarks — ComparisonBenchmark now lives in the library (tools layer). */
#ifndef OMPL_MANIP_BENCHMARKS_COMPARISON_BENCHMARK_
#define OMPL_MANIP_BENCHMARKS_COMPARISON_BENCHMARK_

#include <ompl_manip/tools/ComparisonBenchmark.h>

namespace ompl_manip
{
    namespace benchmarks
    {
        using tools::ComparisonBenchmark;
    }  // namespace benchmarks
}  // namespace ompl_manip

#endif
