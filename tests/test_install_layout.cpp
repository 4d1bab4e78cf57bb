/* Tests of util/InstallLayout.h in the build tree: the library finds itself, and the data and
 * plugin directories of the layout the top-level CMakeLists.txt builds (its mirror of the install
 * layout). The installed case is tested by Downstream.BuildsAndRunsAgainstInstalledPackage. */
#include "ompl_manip/util/InstallLayout.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;

// CMake's own account of the build: the library file's directory and the data directory.
#if !defined(OMPL_MANIP_TEST_LIBRARY_DIR) || !defined(OMPL_MANIP_TEST_DATA_DIR)
#error "OMPL_MANIP_TEST_LIBRARY_DIR and OMPL_MANIP_TEST_DATA_DIR are not defined (tests/CMakeLists.txt)"
#endif

TEST(InstallLayout, TheLibraryFindsItsOwnDirectory)
{
    EXPECT_EQ(ompl_manip::util::libraryDirectory(), fs::weakly_canonical(OMPL_MANIP_TEST_LIBRARY_DIR));
}

TEST(InstallLayout, TheDataDirectoryIsTheBuildTreesMirrorOfTheInstalledOne)
{
    const fs::path data = ompl_manip::util::dataDirectory();
    EXPECT_EQ(fs::weakly_canonical(data), fs::weakly_canonical(OMPL_MANIP_TEST_DATA_DIR));
    EXPECT_TRUE(fs::is_regular_file(data / "scripts" / "plot_benchmark.py")) << data;
    EXPECT_TRUE(fs::is_regular_file(data / "benchmarks" / "scenarios" / "ur5_ball_in_box.yaml")) << data;
    EXPECT_TRUE(fs::is_regular_file(data / "demos" / "models" / "ur5.urdf")) << data;
}

TEST(InstallLayout, ThePluginDirectoryIsUnderTheLibraryDirectory)
{
    EXPECT_EQ(ompl_manip::util::pluginDirectory(),
              fs::weakly_canonical(OMPL_MANIP_TEST_LIBRARY_DIR) / "ompl_manip" / "plugins");
}
