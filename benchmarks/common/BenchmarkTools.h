/* ompl_manip benchmarks — small helpers shared by the benchmark programs. */
#ifndef OMPL_MANIP_BENCHMARKS_BENCHMARK_TOOLS_
#define OMPL_MANIP_BENCHMARKS_BENCHMARK_TOOLS_

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace benchmarks
    {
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

        /** \brief `--samples N --seed S` into the given defaults; prints the usage and returns false on
            anything else. */
        inline bool parseSamplesAndSeed(int argc, char **argv, std::size_t &samples, unsigned long &seed)
        {
            for (int i = 1; i < argc; ++i)
            {
                if (!std::strcmp(argv[i], "--samples") && i + 1 < argc)
                    samples = std::strtoul(argv[++i], nullptr, 10);
                else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
                    seed = std::strtoul(argv[++i], nullptr, 10);
                else
                {
                    std::cerr << "usage: " << argv[0] << " [--samples N] [--seed S]\n";
                    return false;
                }
            }
            if (samples == 0)
            {
                std::cerr << argv[0] << ": --samples must be positive\n";
                return false;
            }
            return true;
        }
    }  // namespace benchmarks
}  // namespace ompl_manip

#endif
