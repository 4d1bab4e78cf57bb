/* ompl_manip — where the library finds its own files at run time, in the build tree and in an
 * installed prefix alike.
 *
 * An installation is relocatable (cmake --install build --prefix P, for any P, then moved if need
 * be): nothing of the build machine's paths is compiled in. The library locates itself (the file
 * the dynamic loader loaded it from) and goes from its directory to the others by the relative
 * paths of the install layout (GNUInstallDirs, top-level CMakeLists.txt):
 *
 *     <prefix>/<libdir>/libompl_manip.so        libraryDirectory() = <prefix>/<libdir>
 *     <prefix>/<datadir>/ompl_manip/            dataDirectory(): scripts/plot_benchmark.py,
 *                                               demos/models/, benchmarks/scenarios/
 *     <prefix>/<libdir>/ompl_manip/plugins/     pluginDirectory()
 *
 * The build tree mirrors it: the library is built into <build>/<libdir>, and
 * <build>/<datadir>/ompl_manip holds links to the source tree's benchmarks/scripts, demos/models
 * and benchmarks/scenarios.
 */
#ifndef OMPL_MANIP_UTIL_INSTALL_LAYOUT_
#define OMPL_MANIP_UTIL_INSTALL_LAYOUT_

#include <filesystem>

namespace ompl_manip
{
    namespace util
    {
        /** \brief The loaded ompl_manip library file (canonical: symbolic links resolved); throws
            std::runtime_error if the dynamic loader cannot tell. */
        std::filesystem::path libraryFile();

        /** \brief The directory of libraryFile(). */
        std::filesystem::path libraryDirectory();

        /** \brief The data directory: <prefix>/<datadir>/ompl_manip for an installed library (CMake's
            ompl_manip_DATA_DIR), <build>/<datadir>/ompl_manip in the build tree. */
        std::filesystem::path dataDirectory();

        /** \brief The default plugin directory of this library copy (tools/PlannerRegistry.h): for the
            installed copy <prefix>/<libdir>/ompl_manip/plugins (CMake's ompl_manip_PLUGIN_DIR), for
            the build's second copy ompl_manip_ndebug <build>/<libdir>/ompl_manip_ndebug/plugins (its
            plugins are built against it). It need not exist. */
        std::filesystem::path pluginDirectory();
    }  // namespace util
}  // namespace ompl_manip

#endif
