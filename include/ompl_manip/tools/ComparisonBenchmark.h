/* ompl_manip — one OMPL log for planners benchmarked on several setups. */
#ifndef OMPL_MANIP_TOOLS_COMPARISON_BENCHMARK_
#define OMPL_MANIP_TOOLS_COMPARISON_BENCHMARK_

#include <ompl/tools/benchmark/Benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace tools
    {
        /** \brief A Benchmark that can take over the planners of another one on the same problem (run on
            another state space or setup), so that one log written by OMPL holds the planners of both
            setups and ompl_benchmark_statistics sees them as one experiment. OMPL binds a Benchmark to
            one SimpleSetup; benchmark each setup with its own Benchmark, then append the others' planner
            data to this one and save this one. */
        class ComparisonBenchmark : public ompl::tools::Benchmark
        {
        public:
            using ompl::tools::Benchmark::Benchmark;

            /** \brief Append the recorded planners of `other` (after its benchmark() ran). */
            void appendPlannersOf(const ompl::tools::Benchmark &other)
            {
                const CompleteExperiment &o = other.getRecordedExperimentData();
                exp_.planners.insert(exp_.planners.end(), o.planners.begin(), o.planners.end());
                exp_.totalDuration += o.totalDuration;
            }

            /** \brief Reorder the recorded planners: those named in `names` (log names, with OMPL's
                "geometric_" prefix) first, in that order, then the others as they were. */
            void orderPlanners(const std::vector<std::string> &names)
            {
                auto rank = [&names](const PlannerExperiment &p) {
                    return static_cast<std::size_t>(std::find(names.begin(), names.end(), p.name) - names.begin());
                };
                std::stable_sort(exp_.planners.begin(), exp_.planners.end(),
                                 [&rank](const PlannerExperiment &a, const PlannerExperiment &b) { return rank(a) < rank(b); });
            }
        };
    }  // namespace tools
}  // namespace ompl_manip

#endif
