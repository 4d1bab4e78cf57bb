/* ompl_manip benchmarks — one OMPL log for planners benchmarked on two setups. */
#ifndef OMPL_MANIP_BENCHMARKS_COMPARISON_BENCHMARK_
#define OMPL_MANIP_BENCHMARKS_COMPARISON_BENCHMARK_

#include <ompl/tools/benchmark/Benchmark.h>

namespace ompl_manip
{
    namespace benchmarks
    {
        /** \brief A Benchmark that can take over the planners of another one on the same problem (run on
            another state space), so that one log written by OMPL holds the planners of both setups and
            ompl_benchmark_statistics sees them as one experiment. */
        class ComparisonBenchmark : public ompl::tools::Benchmark
        {
        public:
            using ompl::tools::Benchmark::Benchmark;
            void appendPlannersOf(const ompl::tools::Benchmark &other)
            {
                const CompleteExperiment &o = other.getRecordedExperimentData();
                exp_.planners.insert(exp_.planners.end(), o.planners.begin(), o.planners.end());
                exp_.totalDuration += o.totalDuration;
            }
        };
    }  // namespace benchmarks
}  // namespace ompl_manip

#endif
