#include "ompl_manip/util/InstallLayout.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

// Relative paths of the install layout, from the library's directory (top-level CMakeLists.txt).
#if !defined(OMPL_MANIP_LIBRARY_TO_DATA_DIR) || !defined(OMPL_MANIP_LIBRARY_TO_PLUGIN_DIR)
#error "OMPL_MANIP_LIBRARY_TO_DATA_DIR and OMPL_MANIP_LIBRARY_TO_PLUGIN_DIR (install layout) are not defined"
#endif

namespace ompl_manip
{
    namespace util
    {
        namespace
        {
            // An object of this library: dladdr names the file that holds it.
            const char anchor = 0;
        }

        std::filesystem::path libraryFile()
        {
            Dl_info info{};
            if (dladdr(&anchor, &info) == 0 || info.dli_fname == nullptr || info.dli_fname[0] == '\0')
                throw std::runtime_error("ompl_manip: the dynamic loader cannot tell which file the library was "
                                         "loaded from (dladdr failed)");
            std::error_code error;
            const std::filesystem::path file = std::filesystem::canonical(info.dli_fname, error);
            if (error)
                throw std::runtime_error("ompl_manip: cannot resolve the library's path '" +
                                         std::string(info.dli_fname) + "': " + error.message());
            return file;
        }

        std::filesystem::path libraryDirectory()
        {
            return libraryFile().parent_path();
        }

        std::filesystem::path dataDirectory()
        {
            return (libraryDirectory() / OMPL_MANIP_LIBRARY_TO_DATA_DIR).lexically_normal();
        }

        std::filesystem::path pluginDirectory()
        {
            // The installed copy's directory is the install layout's plugin directory; a second copy
            // built next to it (ompl_manip_ndebug) has its own, named after it.
            const std::string copy = OMPL_MANIP_LIBRARY_NAME;
            if (copy == "ompl_manip")
                return (libraryDirectory() / OMPL_MANIP_LIBRARY_TO_PLUGIN_DIR).lexically_normal();
            return libraryDirectory() / copy / "plugins";
        }
    }  // namespace util
}  // namespace ompl_manip
