/* ompl_manip benchmarks — small helpers shared by the benchmark programs. */
#ifndef OMPL_MANIP_BENCHMARKS_BENCHMARK_TOOLS_
#define OMPL_MANIP_BENCHMARKS_BENCHMARK_TOOLS_

#include <ompl_manip/tools/BenchmarkRunner.h>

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
        // The statistics helpers live in the library's tools layer (ompl_manip/tools/BenchmarkRunner.h).
        using tools::median;
        using tools::percentile;
        using tools::runProperty;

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
