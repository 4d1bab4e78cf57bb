/* The programs' external tools (src/cli/ExternalTools.h): processes started without a shell, the
 * scripts found next to the program, statistics and plots that are written whole or not at all. */
#include "ExternalTools.h"

#include <ompl_manip/util/InstallLayout.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace ompl_manip;
namespace fs = std::filesystem;

namespace
{
    fs::path scratch(const std::string &name)
    {
        const fs::path dir = fs::temp_directory_path() / ("ompl_manip_tools_" + std::to_string(::getpid()) + "_" + name);
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }
}  // namespace

TEST(ExternalTools, ArgumentsReachTheProgramVerbatimWithoutAShell)
{
    // A file name with a space, a quote and a shell metacharacter: a shell command line would split
    // or interpret it; posix_spawn passes it as one argument.
    const fs::path dir = scratch("verbatim");
    const std::string odd = (dir / "a b'c;$(x)").string();
    EXPECT_EQ(cli::runProgram({"sh", "-c", "printf %s \"$1\" > \"$2\"", "sh", "a b'c;$(x)", odd}), 0);
    std::ifstream in(odd);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), "a b'c;$(x)");
    fs::remove_all(dir);
}

TEST(ExternalTools, ExitStatusAndFailuresAreReported)
{
    std::string error;
    EXPECT_EQ(cli::runProgram({"sh", "-c", "exit 3"}, &error), 3);
    EXPECT_NE(error.find("status 3"), std::string::npos) << error;
    error.clear();
    EXPECT_EQ(cli::runProgram({"ompl_manip_no_such_program_xyz"}, &error), -1);
    EXPECT_NE(error.find("ompl_manip_no_such_program_xyz"), std::string::npos) << error;
    EXPECT_EQ(cli::runProgram({}, &error), -1);
    EXPECT_EQ(cli::runProgram({"sh", "-c", "kill -9 $$"}, &error), -1);
    EXPECT_NE(error.find("signal 9"), std::string::npos) << error;
}

TEST(ExternalTools, ProgramsAreFoundOnThePath)
{
    const auto sh = cli::findProgram("sh");
    ASSERT_TRUE(sh.has_value());
    EXPECT_TRUE(fs::path(*sh).is_absolute());
    EXPECT_FALSE(cli::findProgram("ompl_manip_no_such_program_xyz").has_value());
    EXPECT_FALSE(cli::findProgram("").has_value());
}

TEST(ExternalTools, ScriptsAreFoundThroughTheEnvironmentFirst)
{
    const fs::path dir = scratch("scripts");
    std::ofstream(dir / "plot_benchmark.py") << "# stand-in\n";
    ::setenv("OMPL_MANIP_SCRIPTS_DIR", dir.c_str(), 1);
    std::vector<std::string> searched;
    EXPECT_EQ(cli::findScript("plot_benchmark.py", &searched), (dir / "plot_benchmark.py").string());
    ASSERT_FALSE(searched.empty());
    EXPECT_EQ(searched.front(), dir.string());
    searched.clear();
    EXPECT_EQ(cli::findScript("no_such_script.py", &searched), "");
    // The environment, then the library's data directory.
    ASSERT_EQ(searched.size(), 2u);
    EXPECT_EQ(searched[1], (ompl_manip::util::dataDirectory() / "scripts").string());
    ::unsetenv("OMPL_MANIP_SCRIPTS_DIR");
    searched.clear();
    EXPECT_EQ(cli::findScript("plot_benchmark.py", &searched), (ompl_manip::util::dataDirectory() / "scripts" / "plot_benchmark.py").string());
    EXPECT_EQ(searched.size(), 1u);
    ::unsetenv("OMPL_MANIP_SCRIPTS_DIR");
    fs::remove_all(dir);
}

TEST(ExternalTools, AFailedStatisticsRunLeavesNoDatabase)
{
    if (!cli::findProgram("ompl_benchmark_statistics"))
        GTEST_SKIP() << "ompl_benchmark_statistics (Debian package ompl-demos) not installed";
    const fs::path dir = scratch("statistics");
    const fs::path db = dir / "x.db";
    std::ofstream(db) << "stale";
    std::ostringstream messages;
    EXPECT_FALSE(cli::writeStatisticsDatabase({(dir / "missing.log").string()}, db.string(), messages));
    EXPECT_FALSE(fs::exists(db));
    EXPECT_NE(messages.str().find("missing.log"), std::string::npos) << messages.str();
    fs::remove_all(dir);
}
