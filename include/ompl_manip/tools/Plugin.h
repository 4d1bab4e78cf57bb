/* ompl_manip — the plugin interface: a shared library that registers planner types.
 *
 * A plugin is one source file (or more) built as a shared library (CMake: a MODULE library) that
 * links the ompl_manip library copy of the processes that load it, with one entry point:
 *
 *     #include <ompl_manip/tools/Plugin.h>
 *
 *     OMPL_MANIP_PLUGIN(registrar)
 *     {
 *         registrar.addPlanner<MyPlanner>("MyPlanner", "one line about it");
 *         registrar.addPlanner("MyTunedRRT", "RRT with range 0.1", [](const ompl::base::SpaceInformationPtr &si) {
 *             auto p = std::make_shared<ompl::geometric::RRT>(si);
 *             p->setRange(0.1);
 *             return p;
 *         });
 *     }
 *
 * Put the file in a plugin directory (tools/PlannerRegistry.h: OMPL_MANIP_PLUGIN_PATH, or
 * <prefix>/lib/ompl_manip/plugins next to the installed library), with a name ending in ".so".
 *
 * The macro defines two extern "C" functions with default visibility (BOOST_SYMBOL_EXPORT):
 *
 *   - `const ompl_manip::tools::PluginInfo *ompl_manip_plugin_info()` (kPluginInfoSymbol): what the
 *     plugin was compiled against — the plugin interface version (OMPL_MANIP_PLUGIN_ABI_VERSION),
 *     the ompl_manip version (OMPL_MANIP_VERSION) and the library copy (OMPL_MANIP_LIBRARY_NAME).
 *     The registry reads it before anything else and refuses the plugin (naming the file) unless
 *     all three equal its own: another interface, another version, or another library copy (a
 *     process must never run two copies of the library).
 *   - `void ompl_manip_register_plugin(ompl_manip::tools::PluginRegistrar &)` (kPluginRegisterSymbol):
 *     the body after the macro. It may throw: the registry then adds none of its types and its
 *     error names the file and carries the exception's message.
 *
 * OMPL_MANIP_VERSION and OMPL_MANIP_LIBRARY_NAME are compile definitions of the library's CMake
 * targets (PUBLIC: a target linking ompl_manip or ompl_manip_ndebug sees the right ones); a
 * plugin compiled without them stops at the #error below.
 *
 * Planner classes registered by a plugin should call their termination condition often or be
 * wrapped in planners::Interruptible<> (planners/Interruptible.h) when they run on ompl_manip's
 * spaces, as the built-in OMPL planners are.
 */
#ifndef OMPL_MANIP_TOOLS_PLUGIN_
#define OMPL_MANIP_TOOLS_PLUGIN_

#include "ompl_manip/tools/PlannerRegistry.h"

#include <boost/config.hpp>  // BOOST_SYMBOL_EXPORT

#include <memory>
#include <string>
#include <utility>
#include <vector>

/** The layout of PluginInfo and the signatures of the two entry points; raised when they change. */
#define OMPL_MANIP_PLUGIN_ABI_VERSION 1

#if !defined(OMPL_MANIP_VERSION) || !defined(OMPL_MANIP_LIBRARY_NAME)
#error "ompl_manip plugins are compiled against the CMake target ompl_manip (or ompl_manip_ndebug), which defines OMPL_MANIP_VERSION and OMPL_MANIP_LIBRARY_NAME"
#endif

namespace ompl_manip
{
    namespace tools
    {
        /** \brief What a plugin was compiled against (a C layout: its first member is read first). */
        struct PluginInfo
        {
            int abiVersion;       ///< OMPL_MANIP_PLUGIN_ABI_VERSION
            const char *version;  ///< OMPL_MANIP_VERSION, e.g. "0.1.0"
            const char *library;  ///< OMPL_MANIP_LIBRARY_NAME: "ompl_manip" or "ompl_manip_ndebug"
        };

        constexpr const char *kPluginInfoSymbol = "ompl_manip_plugin_info";
        constexpr const char *kPluginRegisterSymbol = "ompl_manip_register_plugin";

        /** \brief What a plugin's entry point adds to: planner types, collected, then handed to the
            registry (which sets their origin to the plugin file). */
        class PluginRegistrar
        {
        public:
            explicit PluginRegistrar(std::string file = "") : file_(std::move(file))
            {
            }

            /** \brief The plugin file being loaded (canonical path). */
            const std::string &file() const
            {
                return file_;
            }

            /** \brief Adds a planner type built by `allocate`. */
            void addPlanner(std::string name, std::string description, PlannerAllocator allocate)
            {
                types_.push_back(PlannerType{std::move(name), std::move(description), file_, std::move(allocate)});
            }

            /** \brief Adds a planner type of class P, built as std::make_shared<P>(si). */
            template <typename P>
            void addPlanner(std::string name, std::string description)
            {
                addPlanner(std::move(name), std::move(description),
                           [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr {
                               return std::make_shared<P>(si);
                           });
            }

            /** \brief The types added so far, in order. */
            std::vector<PlannerType> &plannerTypes()
            {
                return types_;
            }

        private:
            std::string file_;
            std::vector<PlannerType> types_;
        };
    }  // namespace tools
}  // namespace ompl_manip

/** \brief Defines a plugin's entry points; the block after it is the registration, `registrar` its
    PluginRegistrar & parameter. Use once per plugin. */
#define OMPL_MANIP_PLUGIN(registrar)                                                                              \
    extern "C" BOOST_SYMBOL_EXPORT const ::ompl_manip::tools::PluginInfo *ompl_manip_plugin_info()                \
    {                                                                                                             \
        static const ::ompl_manip::tools::PluginInfo info{OMPL_MANIP_PLUGIN_ABI_VERSION, OMPL_MANIP_VERSION,       \
                                                          OMPL_MANIP_LIBRARY_NAME};                               \
        return &info;                                                                                             \
    }                                                                                                             \
    extern "C" BOOST_SYMBOL_EXPORT void ompl_manip_register_plugin(::ompl_manip::tools::PluginRegistrar &registrar)

#endif
