/* ompl_manip — the benchmark of a scenario on ompl::tools::Benchmark.
 *
 * The scenario's planners are grouped by the guidance of their graph (affordance::Guidance):
 * each group runs on its own SimpleSetup (makeGraphSetup(world.problem(guidance))) through its
 * own ompl::tools::Benchmark, and the groups are merged into one log (ComparisonBenchmark), so
 * that ompl_benchmark_statistics sees one experiment named after the scenario, planners in the
 * scenario's order. Files written under the output directory:
 *
 *   <name>.log   Benchmark::saveResultsToFile (OMPL's log format, accepted unchanged by
 *                ompl_benchmark_statistics and Planner Arena)
 *   <name>.json  the per-planner results (BenchmarkResult::json)
 *
 * The library starts no process: the SQLite database (`ompl_benchmark_statistics <name>.log -d
 * <name>.db`) and the plot (plot_benchmark.py) are made by the program from the log (`ompl-manip
 * benchmark` writes <name>.db and <name>.png next to the log).
 *
 * Every run of an MRRT planner also records MRRT's roadmap size and per-transition counters:
 * MRRT puts them in its PlannerData properties, which ompl::tools::Benchmark copies into the run's
 * properties (columns of the `runs` table; planners/MRRT.h lists them), as any Benchmark of MRRT
 * does, this runner or a user's own.
 */
#ifndef OMPL_MANIP_TOOLS_BENCHMARK_RUNNER_
#define OMPL_MANIP_TOOLS_BENCHMARK_RUNNER_

#include <ompl/base/Planner.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace tools
    {
        class ScenarioWorld;

        /** \brief The p-quantile (0 ≤ p < 1) of a sample, by selection (0 for an empty sample). */
        inline double percentile(std::vector<double> v, double p)
        {
            if (v.empty())
                return 0.0;
            const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()));
            std::nth_element(v.begin(), v.begin() + k, v.end());
            return v[k];
        }

        /** \brief The median: the middle value, or the mean of the two middle values of an even count
            (0 for an empty sample). */
        inline double median(std::vector<double> v)
        {
            if (v.empty())
                return 0.0;
            const std::size_t n = v.size();
            std::nth_element(v.begin(), v.begin() + n / 2, v.end());
            const double upper = v[n / 2];
            if (n % 2)
                return upper;
            return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + n / 2));
        }

        /** \brief A property of an ompl::tools::Benchmark run (a map from "name TYPE" to its text),
            read as T; `fallback` if missing, empty or unreadable. */
        template <typename T, typename Properties>
        T runProperty(const Properties &run, const std::string &key, T fallback)
        {
            auto it = run.find(key);
            if (it == run.end() || it->second.empty())
                return fallback;
            std::istringstream in(it->second);
            T value;
            return (in >> value) ? value : fallback;
        }

        /** \brief Whether a recorded run found an exact solution (OMPL's "solved" also holds for an
            approximate one). */
        bool runSolvedExactly(const ompl::tools::Benchmark::RunProperties &run);

        /** \brief The OMPL log's planner name without its "geometric_" (or "control_") prefix. */
        std::string plannerDisplayName(const std::string &logName);

        struct BenchmarkOptions
        {
            std::optional<unsigned int> runs;  ///< runs per planner (default: the scenario's)
            std::optional<double> timeLimit;   ///< seconds per run (default: the scenario's)
            /** \brief Seconds of path optimization after each solved run (default: the scenario's
                `optimize`); 0: none. */
            std::optional<double> optimizeTime;
            /** \brief If set, ompl::RNG::setSeed(seed) is called before the setups and planners are
                built. Leave it unset when the caller seeded OMPL before building the ScenarioWorld (as
                `ompl-manip` does: that is the only way the world's own random choices are covered). */
            std::optional<unsigned long> seed;
            std::string outputDirectory;  ///< created if missing; default: the scenario's `output`
            std::ostream *progress{&std::cerr};  ///< one line per run; null: silent
        };

        /** \brief What the recorded runs of one planner say. */
        struct PlannerBenchmarkResult
        {
            std::string planner;  ///< the scenario's planner name
            std::string type;     ///< the planner type (MRRT, RRTConnect, …); empty if unknown
            std::string graph;    ///< guidance name of its graph; empty if unknown
            std::size_t runs{0};
            std::size_t solved{0};  ///< runs with an exact solution
            double success{0.0};     ///< solved / runs
            /** \brief Median solve time (s) over all runs. An unsolved run counts with the time OMPL
                recorded for it (about the time limit), so once fewer than half of the runs succeed
                the median is the time limit: an upper bound, not a solve time. */
            double medianTime{0.0};
            double meanTime{0.0};   ///< mean of the same times
            double meanNodes{0.0};  ///< mean of `graph states` (vertices of getPlannerData) over all runs
            /** \brief Medians over the runs with an exact solution of `solution length`, `simplified solution
                length` (the optimized path) and `simplification time` (0 for none). */
            double medianLength{0.0};
            double medianOptimizedLength{0.0};
            double medianOptimizeTime{0.0};
        };

        /** \brief Summary of one planner of an experiment (type and graph left empty). */
        PlannerBenchmarkResult summarizePlannerRuns(const ompl::tools::Benchmark::PlannerExperiment &planner);

        struct BenchmarkResult
        {
            std::string scenario;  ///< the experiment name
            std::vector<PlannerBenchmarkResult> planners;  ///< in the scenario's order
            unsigned int runs{0};
            double timeLimit{0.0};
            double optimizeTime{0.0};
            unsigned long seed{0};  ///< ompl::RNG::getSeed() during the benchmark
            std::string log, jsonFile;  ///< paths written

            /** \brief One line: {"scenario": …, "results": [{"planner", "success", "median_s",
                "mean_nodes", "mean_s", "runs", "solved", "type", "graph", "median_length",
                "median_optimized_length", "median_optimize_s"}, …], "runs", "time_limit_s", "optimize_s",
                "seed"}. */
            std::string json() const;
        };

        /** \brief Runs a scenario's benchmark and writes its log and JSON.

            Request: the time limit, 4096 MB, the run count, progress polled every 0.05 s, OMPL's
            progress bar off (the runner prints its own line per run), console output not saved, and
            OMPL's own simplification off. Instead, after each run with a solution path (exact or
            approximate, as OMPL simplifies), the
            post-run event optimizes it for at most the optimize time: a manipulation path (MRRT's
            ManipulationPathGeometric) with planners::ManipulationPathOptimizer, any other path with
            OMPL's PathSimplifier under the same time budget; the run then gets OMPL's own
            simplified-solution properties (`simplification time`, `simplified solution length`,
            `… smoothness`, `… clearance`, `… segments`, `simplified correct solution` and `… strict`,
            computed as ompl::tools::Benchmark computes them), so that the database and Planner
            Arena show them where they show OMPL's. The recorded `time` stays the planner's. Each
            run prints
            `[run i/N] <planner>  solved|unsolved  <time> s  (elapsed <s> s)` to the progress
            stream, i counting over all runs of all planners (N = runs × planners). */
        class BenchmarkRunner
        {
        public:
            BenchmarkRunner(ScenarioWorld &world, BenchmarkOptions options = BenchmarkOptions());

            /** \brief Run the benchmark. Throws std::runtime_error if the log or the JSON cannot be
                written, and whatever building the problems and planners throws (ScenarioError, …). */
            BenchmarkResult run();

            const BenchmarkOptions &options() const
            {
                return options_;
            }

        private:
            ScenarioWorld &world_;
            BenchmarkOptions options_;
        };

        /** \brief The JSON text of a string (quoted, escaped). */
        std::string jsonString(const std::string &text);
    }  // namespace tools
}  // namespace ompl_manip

#endif
