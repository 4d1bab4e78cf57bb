/* ompl_manip — the planner registry: planner types by name, OMPL's built in, more from plugins.
 *
 * A planner type is a name, a one-line description, an origin and an allocator that builds a
 * planner of that type on a SpaceInformation. Scenario files and the ompl-manip program name
 * planner types; they create them through a registry:
 *
 *     auto planner = ompl_manip::tools::PlannerRegistry::instance().create("MRRT", si);
 *
 * Built-in types (origin "OMPL"): OMPL's geometric planners that work on ompl_manip's spaces, each
 * wrapped in planners::Interruptible<> so that its calls into ompl_manip's projections and motion
 * walks stop when its termination condition holds (planners/Interruptible.h): RRTConnect, RRT,
 * BiTRRT, KPIECE1, PRM, LazyPRM, EST, then BiEST, ProjEST, PRMstar, LazyPRMstar and STRIDE
 * (OMPL's other geometric planners found no exact or no valid solution on a simple graph space:
 * see PlannerRegistry.cpp). ompl_manip's own planners, MRRT and ContinuousRRT, come from the
 * plugin plugins/ompl_manip_planners.cpp.
 *
 * Plugins (tools/Plugin.h says how to write one) are shared libraries, loaded with Boost.DLL
 * (boost::dll::shared_library), that register more types.
 *
 *  - Plugin files: in a search directory, every entry whose name ends in ".so" and that is not a
 *    directory (symbolic links are followed), in the order of their file names; the directories
 *    are meant to hold plugins only. Subdirectories are not searched.
 *  - The search path (defaultSearchPath()): first the directories of the environment variable
 *    OMPL_MANIP_PLUGIN_PATH (colon-separated, in order; empty entries ignored), each of which
 *    must exist (an error otherwise: the user asked for it); then the default directory of the
 *    running library copy, skipped if it does not exist (recorded as searched and absent, and
 *    said so in the unknown-name error): util::pluginDirectory() (util/InstallLayout.h), found
 *    from the loaded library file at run time: <prefix>/lib/libompl_manip.so →
 *    <prefix>/lib/ompl_manip/plugins; <build>/lib/libompl_manip_ndebug.so →
 *    <build>/lib/ompl_manip_ndebug/plugins. The build tree and the install
 *    have the same layout, so no source or build path is compiled in.
 *  - One library copy per process: the project builds two copies of the library (ompl_manip and,
 *    for the benchmarks, ompl_manip_ndebug, see CMakeLists.txt), each with its own default
 *    plugin directory and plugins built against it. A plugin file linked against another copy
 *    than the process's (a DT_NEEDED entry lib<other copy>.so, read from the file before it is
 *    opened) is refused without being loaded; a plugin also reports the copy it was compiled
 *    against (Plugin.h), and one compiled against another copy is refused before its
 *    registration runs. Both errors name the file and both copies.
 *  - The same file reached twice (same canonical path, e.g. through a symbolic link or two
 *    search directories) is loaded once per registry; the second time is a no-op.
 *  - Loaded plugin files are never unloaded (planners, allocators and the control blocks of the
 *    planners' shared pointers are plugin code): a plugin stays mapped until the process ends,
 *    also one whose loading failed after the file was opened.
 *  - A plugin is all or nothing: its registration runs into a collector first; if it throws, or
 *    one of its names is empty, without an allocator, registered twice by it, or already known
 *    to the registry, no type of it is added and the error names the file (and, for a duplicate,
 *    the name and both origins). Loading a directory or the search path stops at the first
 *    failing plugin (those before it stay loaded).
 *
 * Errors are PlannerRegistryError, each naming the file and the name or symbol concerned:
 * unknown planner name (listing the known names and the plugin directories searched); a plugin
 * file that does not exist or fails to load (not a shared library, a missing dependency or
 * symbol: the loader's text included); a plugin without an entry point (naming the missing symbol);
 * a plugin built for another plugin interface, another ompl_manip version or another library
 * copy; a plugin whose registration throws (its message included); a name registered twice; a
 * plugin directory asked for explicitly (loadPlugins, OMPL_MANIP_PLUGIN_PATH) that does not
 * exist or is not a directory.
 *
 * Order (names(), describe(), loadedPlugins()): registration order — the built-ins in the order
 * above, then the plugins in load order (search directories in order, files by name), each
 * plugin's types in the order it registered them.
 *
 * Threads: instance() is initialised once, thread-safely (a function-local static; if its
 * initialisation throws, the next call tries again). Every method locks the registry; pointers
 * returned by find() stay valid for the registry's life (types are never removed). Plugins must
 * register through their entry point only, never from static initialisers that call instance().
 */
#ifndef OMPL_MANIP_TOOLS_PLANNER_REGISTRY_
#define OMPL_MANIP_TOOLS_PLANNER_REGISTRY_

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include <deque>
#include <functional>
#include <iosfwd>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace tools
    {
        /** \brief Any error of the registry or of a plugin, naming the file and the name concerned. */
        class PlannerRegistryError : public std::runtime_error
        {
        public:
            using std::runtime_error::runtime_error;
        };

        /** \brief Builds a planner on a SpaceInformation (never returns nullptr: create() refuses that). */
        using PlannerAllocator = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)>;

        /** \brief A planner type: what a scenario's `type:` names. */
        struct PlannerType
        {
            std::string name;         ///< unique in a registry (scenarios and the program use it)
            std::string description;  ///< one line
            /** "OMPL" for the built-ins, the plugin file's canonical path for plugins' types (set by
                the registry when it loads the plugin), whatever the caller says for add(). */
            std::string origin;
            PlannerAllocator allocate;
        };

        /** \brief One parameter of a planner type, as a planner built on the stand-in space has it. */
        struct PlannerParameterDescription
        {
            std::string name;             ///< the ParamSet name (e.g. "range")
            std::string defaultValue;     ///< GenericParam::getValue() right after construction
            std::string rangeSuggestion;  ///< GenericParam::getRangeSuggestion() ("" if none)
        };

        /** \brief A planner type and its parameters (describe()). */
        struct PlannerDescription
        {
            std::string name;
            std::string description;
            std::string origin;
            /** By name (ParamSet's order). Defaults are those of a planner built, not set up, on a
                1-D RealVectorStateSpace on [0, 1]: values that setup() computes from the space
                (e.g. a range of 0, "chosen from the space's extent") show as constructed. */
            std::vector<PlannerParameterDescription> parameters;
            std::string error;  ///< why no planner could be built on the stand-in space ("" if one was)
        };

        /** \brief A plugin file the registry has loaded. */
        struct LoadedPlugin
        {
            std::string file;                       ///< canonical path
            std::string version;                    ///< the ompl_manip version it was built against
            std::vector<std::string> plannerTypes;  ///< the names it registered, in its order
        };

        /** \brief A directory of a plugin search path. */
        struct PluginSearchDirectory
        {
            std::string path;
            std::string source;     ///< "OMPL_MANIP_PLUGIN_PATH", "default", "loadPlugins", ...
            bool required{true};    ///< an error if it does not exist; skipped (and recorded) if not required
            bool found{false};      ///< set in searchedDirectories(): it existed when searched
        };

        /** \brief Planner types by name; see the top of this file. */
        class PlannerRegistry
        {
        public:
            /** \brief A registry with OMPL's built-in types (withOmplPlanners) or none; no plugins
                loaded. Separate registries are independent (tests use their own). */
            explicit PlannerRegistry(bool withOmplPlanners = true);
            PlannerRegistry(const PlannerRegistry &) = delete;
            PlannerRegistry &operator=(const PlannerRegistry &) = delete;

            /** \brief The process-wide registry: OMPL's built-ins, then the plugins of
                defaultSearchPath() (OMPL_MANIP_PLUGIN_PATH as it is at the first call). Throws
                PlannerRegistryError if a plugin of the search path fails (the next call tries again). */
            static PlannerRegistry &instance();

            /** \brief Adds a type; throws if its name is empty, it has no allocator, or the name is
                taken (the message names the name and both origins). */
            void add(PlannerType type);
            /** \brief The type of that name, or nullptr. */
            const PlannerType *find(const std::string &name) const;
            /** \brief A planner of that type on `si`; throws PlannerRegistryError on an unknown name
                (listing the known names and the plugin directories searched) or if the allocator
                returns nullptr; whatever the allocator throws passes through. */
            ompl::base::PlannerPtr create(const std::string &name, const ompl::base::SpaceInformationPtr &si) const;
            /** \brief The names, in registration order (see the top of this file). */
            std::vector<std::string> names() const;
            /** \brief Copies of the types, in registration order. */
            std::vector<PlannerType> types() const;

            /** \brief Loads one plugin file and adds its types (origin: the file's canonical path).
                Returns false if that file was already loaded into this registry (nothing done).
                Throws PlannerRegistryError on every failure listed at the top of this file. */
            bool loadPlugin(const std::string &file);
            /** \brief Loads the plugin files of a directory (files by name); returns the canonical
                paths newly loaded. A directory that does not exist or is not one is an error if
                `required`, else recorded as searched and absent. */
            std::vector<std::string> loadPlugins(const std::string &directory, bool required = true,
                                                 const std::string &source = "loadPlugins");
            /** \brief loadPlugins on each directory of `path`, in order. */
            void loadSearchPath(const std::vector<PluginSearchDirectory> &path);
            /** \brief The plugins loaded, in load order. */
            std::vector<LoadedPlugin> loadedPlugins() const;
            /** \brief The directories searched for plugins so far, in order, with `found` set. */
            std::vector<PluginSearchDirectory> searchedDirectories() const;

            /** \brief Each type (registration order) with the parameters of one planner of it built on
                a stand-in 1-D RealVectorStateSpace. Building a planner draws seeds from ompl::RNG's
                seed generator (its RNG members): call this after ompl::RNG::setSeed() if the
                process's random sequence matters. A type whose planner cannot be built there gets
                its `error` set instead of parameters. */
            std::vector<PlannerDescription> describe() const;

            /** \brief OMPL_MANIP_PLUGIN_PATH's directories (required) then defaultPluginDirectory()
                (not required). */
            static std::vector<PluginSearchDirectory> defaultSearchPath();
            /** \brief util::pluginDirectory(): the running library copy's plugin directory (see the top). */
            static std::string defaultPluginDirectory();
            /** \brief The running library file (canonical path), found with dladdr. */
            static std::string libraryFile();
            /** \brief The library copy this code was compiled as ("ompl_manip", "ompl_manip_ndebug"). */
            static std::string libraryName();
            /** \brief The ompl_manip version this code was compiled as (CMake's PROJECT_VERSION). */
            static std::string libraryVersion();

        private:
            void addLocked(PlannerType type);
            std::string unknownNameMessage(const std::string &name) const;

            mutable std::mutex mutex_;
            std::deque<PlannerType> types_;                 // deque: find()'s pointers stay valid
            std::map<std::string, std::size_t> byName_;
            std::vector<LoadedPlugin> plugins_;
            std::set<std::string> loadedFiles_;             // canonical paths
            std::vector<PluginSearchDirectory> searched_;
        };

        /** \brief Prints descriptions as a table: per type a line "name  origin  description", then one
            line per parameter "  parameter  default  range" (or the error). */
        void printPlannerDescriptions(std::ostream &out, const std::vector<PlannerDescription> &descriptions);

        /** \brief PlannerRegistry::instance().names(). */
        std::vector<std::string> registeredPlannerTypes();
        /** \brief PlannerRegistry::instance().create(name, si). */
        ompl::base::PlannerPtr createRegisteredPlanner(const std::string &name,
                                                       const ompl::base::SpaceInformationPtr &si);
    }  // namespace tools
}  // namespace ompl_manip

#endif
