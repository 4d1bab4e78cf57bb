#include "ompl_manip/tools/PlannerRegistry.h"

#include "ompl_manip/util/InstallLayout.h"

#include "ompl_manip/planners/Interruptible.h"
#include "ompl_manip/tools/Plugin.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <boost/dll/shared_library.hpp>
#include <elf.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <system_error>

#if !defined(OMPL_MANIP_VERSION) || !defined(OMPL_MANIP_LIBRARY_NAME)
#error "OMPL_MANIP_VERSION and OMPL_MANIP_LIBRARY_NAME are compile definitions of the library target"
#endif

namespace fs = std::filesystem;

namespace ompl_manip
{
    namespace tools
    {
        namespace
        {
            template <typename P>
            PlannerType omplPlanner(const char *name, const char *description)
            {
                return PlannerType{name, description, "OMPL", [](const ompl::base::SpaceInformationPtr &si) {
                                       return ompl::base::PlannerPtr(std::make_shared<planners::Interruptible<P>>(si));
                                   }};
            }

            std::string join(const std::vector<std::string> &items)
            {
                std::string out;
                for (const auto &item : items)
                    out += (out.empty() ? "" : ", ") + item;
                return out;
            }

            std::string inQuotes(const std::string &s)
            {
                return "\"" + s + "\"";
            }

            /** Plugin libraries stay loaded until the process ends (planners, their allocators and the
                control blocks of their shared pointers are plugin code): kept in a list that is never
                destroyed, shared by every registry. */
            boost::dll::shared_library &keepLoaded(boost::dll::shared_library library)
            {
                static std::mutex mutex;
                static auto *const kept = new std::deque<boost::dll::shared_library>();  // never destroyed
                std::lock_guard<std::mutex> lock(mutex);
                kept->push_back(std::move(library));
                return kept->back();
            }

            bool endsWith(const std::string &s, const std::string &suffix)
            {
                return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
            }

            std::string describeDirectory(const PluginSearchDirectory &d)
            {
                return d.path + " (" + d.source + (d.found ? "" : "; absent") + ")";
            }

            /** The DT_NEEDED entries of a 64-bit ELF shared library of this machine's byte order, read
                from its section headers; empty if the file is not one (loading it then says why) or has
                no section headers. Read before the file is loaded: nothing of it runs. */
            std::vector<std::string> neededLibraries(const std::string &file)
            {
                std::error_code ec;
                const std::uint64_t size = fs::file_size(file, ec);
                if (ec)
                    return {};
                // Every part read lies inside the file: a malformed one yields nothing, never more.
                auto inside = [size](std::uint64_t offset, std::uint64_t length) {
                    return offset <= size && length <= size - offset;
                };
                std::ifstream in(file, std::ios::binary);
                Elf64_Ehdr eh{};
                if (!in.read(reinterpret_cast<char *>(&eh), sizeof eh) || std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0 ||
                    eh.e_ident[EI_CLASS] != ELFCLASS64 || eh.e_shoff == 0 || eh.e_shnum == 0 ||
                    eh.e_shentsize != sizeof(Elf64_Shdr) || !inside(eh.e_shoff, std::uint64_t(eh.e_shnum) * sizeof(Elf64_Shdr)))
                    return {};
                const unsigned one = 1;
                const bool little = *reinterpret_cast<const unsigned char *>(&one) == 1;
                if (eh.e_ident[EI_DATA] != (little ? ELFDATA2LSB : ELFDATA2MSB))
                    return {};
                std::vector<Elf64_Shdr> sections(eh.e_shnum);
                in.seekg(static_cast<std::streamoff>(eh.e_shoff));
                if (!in.read(reinterpret_cast<char *>(sections.data()),
                             static_cast<std::streamsize>(sections.size() * sizeof(Elf64_Shdr))))
                    return {};
                std::vector<std::string> needed;
                for (const auto &dynamic : sections)
                {
                    if (dynamic.sh_type != SHT_DYNAMIC || dynamic.sh_link >= sections.size())
                        continue;
                    const auto &strtab = sections[dynamic.sh_link];
                    if (!inside(dynamic.sh_offset, dynamic.sh_size) || !inside(strtab.sh_offset, strtab.sh_size) ||
                        dynamic.sh_size < sizeof(Elf64_Dyn) || strtab.sh_size == 0)
                        return {};
                    std::vector<Elf64_Dyn> entries(dynamic.sh_size / sizeof(Elf64_Dyn));
                    std::string strings(strtab.sh_size, '\0');
                    in.seekg(static_cast<std::streamoff>(dynamic.sh_offset));
                    if (!in.read(reinterpret_cast<char *>(entries.data()),
                                 static_cast<std::streamsize>(entries.size() * sizeof(Elf64_Dyn))))
                        return {};
                    in.seekg(static_cast<std::streamoff>(strtab.sh_offset));
                    if (!in.read(&strings[0], static_cast<std::streamsize>(strings.size())))
                        return {};
                    for (const auto &e : entries)
                    {
                        if (e.d_tag == DT_NULL)
                            break;
                        if (e.d_tag == DT_NEEDED && e.d_un.d_val < strings.size())
                            needed.emplace_back(strings.c_str() + e.d_un.d_val);
                    }
                }
                return needed;
            }

            /** "libompl_manip_ndebug.so.0" → "ompl_manip_ndebug"; "" if not of the form lib<stem>.so[...]. */
            std::string libraryStem(const std::string &fileName)
            {
                const auto so = fileName.find(".so");
                if (fileName.compare(0, 3, "lib") != 0 || so == std::string::npos || so < 3)
                    return "";
                return fileName.substr(3, so - 3);
            }

            /** The copies of the library the project builds (CMakeLists.txt: ompl_manip_add_library). */
            const std::set<std::string> &libraryCopies()
            {
                static const std::set<std::string> copies{"ompl_manip", "ompl_manip_ndebug"};
                return copies;
            }
        }  // namespace

        PlannerRegistry::PlannerRegistry(bool withOmplPlanners)
        {
            if (!withOmplPlanners)
                return;
            using namespace ompl::geometric;
            // The seven of the first scenario files, then those of OMPL's other geometric planners
            // that solve the UR5 problem of test_planner_registry.cpp (OmplTypesRunOnTheGraphSpaces)
            // with valid paths. PDST returns invalid paths there; RRTstar, TRRT, LBTRRT, SST,
            // LazyRRT, BKPIECE1, LBKPIECE1 and SBL found no exact solution in 5 s where
            // RRTConnect needs milliseconds.
            for (auto &t : std::vector<PlannerType>{
                     omplPlanner<RRTConnect>("RRTConnect", "bidirectional RRT (Kuffner & LaValle 2000)"),
                     omplPlanner<RRT>("RRT", "rapidly-exploring random tree (LaValle 1998)"),
                     omplPlanner<BiTRRT>("BiTRRT", "bidirectional transition-based RRT (Devaurs et al. 2013)"),
                     omplPlanner<KPIECE1>("KPIECE1", "kinodynamic planning by interior-exterior cell exploration (Sucan & Kavraki 2009)"),
                     omplPlanner<PRM>("PRM", "probabilistic roadmap (Kavraki et al. 1996)"),
                     omplPlanner<LazyPRM>("LazyPRM", "lazy probabilistic roadmap (Bohlin & Kavraki 2000)"),
                     omplPlanner<EST>("EST", "expansive space trees (Hsu et al. 1997)"),
                     omplPlanner<BiEST>("BiEST", "bidirectional EST"),
                     omplPlanner<ProjEST>("ProjEST", "EST on a projection"),
                     omplPlanner<PRMstar>("PRMstar", "asymptotically optimal PRM (Karaman & Frazzoli 2011)"),
                     omplPlanner<LazyPRMstar>("LazyPRMstar", "asymptotically optimal lazy PRM"),
                     omplPlanner<STRIDE>("STRIDE", "search tree with resolution independent density estimation (Gipson et al. 2013)"),
                 })
                addLocked(std::move(t));
        }

        PlannerRegistry &PlannerRegistry::instance()
        {
            static PlannerRegistry *registry = [] {
                auto r = std::make_unique<PlannerRegistry>(true);
                r->loadSearchPath(defaultSearchPath());
                return r.release();  // never destroyed: plugin planners may outlive static destruction
            }();
            return *registry;
        }

        void PlannerRegistry::add(PlannerType type)
        {
            std::lock_guard<std::mutex> lock(mutex_);
            addLocked(std::move(type));
        }

        void PlannerRegistry::addLocked(PlannerType type)
        {
            const std::string from = type.origin.empty() ? std::string("(no origin)") : type.origin;
            if (type.name.empty())
                throw PlannerRegistryError("planner registry: a planner type from " + from + " has an empty name");
            if (!type.allocate)
                throw PlannerRegistryError("planner registry: planner type " + inQuotes(type.name) + " from " + from +
                                           " has no allocator");
            auto it = byName_.find(type.name);
            if (it != byName_.end())
                throw PlannerRegistryError("planner registry: planner type " + inQuotes(type.name) + " from " + from +
                                           " is already registered by " + types_[it->second].origin);
            byName_.emplace(type.name, types_.size());
            types_.push_back(std::move(type));
        }

        const PlannerType *PlannerRegistry::find(const std::string &name) const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            auto it = byName_.find(name);
            return it == byName_.end() ? nullptr : &types_[it->second];
        }

        std::string PlannerRegistry::unknownNameMessage(const std::string &name) const
        {
            std::vector<std::string> known;
            for (const auto &t : types_)
                known.push_back(t.name);
            std::vector<std::string> dirs;
            for (const auto &d : searched_)
                dirs.push_back(describeDirectory(d));
            return "unknown planner type " + inQuotes(name) + "; known types: " +
                   (known.empty() ? std::string("none") : join(known)) + "; plugin directories searched: " +
                   (dirs.empty() ? std::string("none") : join(dirs));
        }

        ompl::base::PlannerPtr PlannerRegistry::create(const std::string &name,
                                                       const ompl::base::SpaceInformationPtr &si) const
        {
            PlannerAllocator allocate;
            std::string origin;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                auto it = byName_.find(name);
                if (it == byName_.end())
                    throw PlannerRegistryError(unknownNameMessage(name));
                allocate = types_[it->second].allocate;
                origin = types_[it->second].origin;
            }
            auto planner = allocate(si);  // outside the lock: a planner's constructor may take time
            if (!planner)
                throw PlannerRegistryError("planner type " + inQuotes(name) + " from " + origin +
                                           ": its allocator returned no planner");
            return planner;
        }

        std::vector<std::string> PlannerRegistry::names() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            std::vector<std::string> out;
            for (const auto &t : types_)
                out.push_back(t.name);
            return out;
        }

        std::vector<PlannerType> PlannerRegistry::types() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return {types_.begin(), types_.end()};
        }

        bool PlannerRegistry::loadPlugin(const std::string &file)
        {
            std::error_code ec;
            const fs::path canonicalPath = fs::canonical(file, ec);
            if (ec)
                throw PlannerRegistryError("plugin file " + file + ": " + ec.message());
            if (fs::is_directory(canonicalPath))
                throw PlannerRegistryError("plugin file " + file + " is a directory");
            const std::string path = canonicalPath.string();
            const std::string what = "plugin " + path + (path == file ? "" : " (" + file + ")");

            std::lock_guard<std::mutex> lock(mutex_);
            if (loadedFiles_.count(path) != 0)
                return false;

            // A plugin linked against another copy of the library would load that copy too: refused
            // before it is loaded (nothing of it runs). Its PluginInfo is checked again after loading.
            for (const auto &needed : neededLibraries(path))
            {
                const std::string stem = libraryStem(needed);
                if (libraryCopies().count(stem) != 0 && stem != OMPL_MANIP_LIBRARY_NAME)
                    throw PlannerRegistryError(what + " is linked against " + needed + ", this process runs lib" +
                                               OMPL_MANIP_LIBRARY_NAME + ".so (a process must not load two copies of "
                                               "the library; the plugins of each copy are in its own directory, "
                                               "<library directory>/<copy>/plugins): not loaded");
            }

            // Boost.DLL, RTLD_LOCAL: a plugin's symbols do not serve other plugins. Kept loaded for the
            // life of the process (keepLoaded, see the header), also if it turns out not to be a plugin.
            boost::dll::shared_library *plugin = nullptr;
            try
            {
                plugin = &keepLoaded(boost::dll::shared_library(
                    boost::dll::fs::path(path), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local));
            }
            catch (const std::exception &e)
            {
                throw PlannerRegistryError(what + " cannot be loaded: " + e.what());
            }
            for (const char *symbol : {kPluginInfoSymbol, kPluginRegisterSymbol})
                if (!plugin->has(symbol))
                    throw PlannerRegistryError(what + " has no entry point " + symbol +
                                               " (define the entry points with OMPL_MANIP_PLUGIN, ompl_manip/tools/Plugin.h)");
            auto &pluginInfo = plugin->get<const PluginInfo *()>(kPluginInfoSymbol);
            auto &pluginRegister = plugin->get<void(PluginRegistrar &)>(kPluginRegisterSymbol);

            const PluginInfo *info = pluginInfo();
            if (info == nullptr)
                throw PlannerRegistryError(what + ": " + kPluginInfoSymbol + " returned no information");
            if (info->abiVersion != OMPL_MANIP_PLUGIN_ABI_VERSION)
                throw PlannerRegistryError(what + " was built for plugin interface version " +
                                           std::to_string(info->abiVersion) + ", this library has version " +
                                           std::to_string(OMPL_MANIP_PLUGIN_ABI_VERSION) + " (rebuild the plugin)");
            const std::string version = info->version != nullptr ? info->version : "(none)";
            const std::string library = info->library != nullptr ? info->library : "(none)";
            if (version != OMPL_MANIP_VERSION)
                throw PlannerRegistryError(what + " was built against ompl_manip " + version + ", this is ompl_manip " +
                                           OMPL_MANIP_VERSION + " (rebuild the plugin)");
            if (library != OMPL_MANIP_LIBRARY_NAME)
                throw PlannerRegistryError(what + " was built against the library lib" + library +
                                           ".so, this process runs lib" + OMPL_MANIP_LIBRARY_NAME +
                                           ".so (a process must not load two copies of the library; the plugins of "
                                           "each copy are in its own directory, <library directory>/" +
                                           OMPL_MANIP_LIBRARY_NAME + "/plugins)");

            PluginRegistrar registrar(path);
            try
            {
                pluginRegister(registrar);
            }
            catch (const std::exception &e)
            {
                throw PlannerRegistryError(what + ": its registration (" + kPluginRegisterSymbol + ") threw: " + e.what());
            }
            catch (...)
            {
                throw PlannerRegistryError(what + ": its registration (" + kPluginRegisterSymbol +
                                           ") threw an exception that is not a std::exception");
            }

            // All or nothing: every type is checked before the first is added.
            std::set<std::string> own;
            LoadedPlugin loaded{path, version, {}};
            for (auto &t : registrar.plannerTypes())
            {
                t.origin = path;
                if (t.name.empty())
                    throw PlannerRegistryError(what + " registers a planner type with an empty name");
                if (!t.allocate)
                    throw PlannerRegistryError(what + " registers planner type " + inQuotes(t.name) + " without an allocator");
                if (!own.insert(t.name).second)
                    throw PlannerRegistryError(what + " registers planner type " + inQuotes(t.name) + " twice");
                auto it = byName_.find(t.name);
                if (it != byName_.end())
                    throw PlannerRegistryError(what + " registers planner type " + inQuotes(t.name) +
                                               ", already registered by " + types_[it->second].origin);
                loaded.plannerTypes.push_back(t.name);
            }
            for (auto &t : registrar.plannerTypes())
                addLocked(std::move(t));
            loadedFiles_.insert(path);
            plugins_.push_back(std::move(loaded));
            return true;
        }

        std::vector<std::string> PlannerRegistry::loadPlugins(const std::string &directory, bool required,
                                                              const std::string &source)
        {
            PluginSearchDirectory searched{directory, source, required, false};
            std::error_code ec;
            const bool isDirectory = fs::is_directory(directory, ec);
            if (!isDirectory)
            {
                if (required)
                {
                    const bool exists = fs::exists(directory, ec);
                    throw PlannerRegistryError("plugin directory " + directory + " (" + source + ") " +
                                               (exists ? "is not a directory" : "does not exist"));
                }
                std::lock_guard<std::mutex> lock(mutex_);
                searched_.push_back(searched);
                return {};
            }
            searched.found = true;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                searched_.push_back(searched);
            }

            std::vector<fs::path> files;
            fs::directory_iterator it(directory, ec), end;
            if (ec)
                throw PlannerRegistryError("plugin directory " + directory + " (" + source + ") cannot be read: " +
                                           ec.message());
            for (; it != end; it.increment(ec))
            {
                if (ec)
                    throw PlannerRegistryError("plugin directory " + directory + " (" + source +
                                               ") cannot be read: " + ec.message());
                const auto name = it->path().filename().string();
                std::error_code dirEc;
                if (endsWith(name, ".so") && !fs::is_directory(it->path(), dirEc))
                    files.push_back(it->path());
            }
            std::sort(files.begin(), files.end(),
                      [](const fs::path &a, const fs::path &b) { return a.filename().string() < b.filename().string(); });

            std::vector<std::string> loaded;
            for (const auto &f : files)
                if (loadPlugin(f.string()))
                    loaded.push_back(fs::canonical(f).string());
            return loaded;
        }

        void PlannerRegistry::loadSearchPath(const std::vector<PluginSearchDirectory> &path)
        {
            for (const auto &d : path)
                loadPlugins(d.path, d.required, d.source);
        }

        std::vector<LoadedPlugin> PlannerRegistry::loadedPlugins() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return plugins_;
        }

        std::vector<PluginSearchDirectory> PlannerRegistry::searchedDirectories() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return searched_;
        }

        std::vector<PlannerDescription> PlannerRegistry::describe() const
        {
            auto space = std::make_shared<ompl::base::RealVectorStateSpace>(1);
            space->setBounds(0.0, 1.0);
            auto si = std::make_shared<ompl::base::SpaceInformation>(space);
            std::vector<PlannerDescription> out;
            for (const auto &t : types())
            {
                PlannerDescription d{t.name, t.description, t.origin, {}, ""};
                try
                {
                    auto planner = t.allocate(si);
                    if (!planner)
                        d.error = "its allocator returned no planner";
                    else
                        for (const auto &p : planner->params().getParams())
                            d.parameters.push_back({p.first, p.second->getValue(), p.second->getRangeSuggestion()});
                }
                catch (const std::exception &e)
                {
                    d.error = std::string("no planner on a 1-D real vector space: ") + e.what();
                }
                out.push_back(std::move(d));
            }
            return out;
        }

        std::vector<PluginSearchDirectory> PlannerRegistry::defaultSearchPath()
        {
            std::vector<PluginSearchDirectory> path;
            if (const char *env = std::getenv("OMPL_MANIP_PLUGIN_PATH"))
            {
                std::istringstream in(env);
                std::string dir;
                while (std::getline(in, dir, ':'))
                    if (!dir.empty())
                        path.push_back({dir, "OMPL_MANIP_PLUGIN_PATH", true, false});
            }
            path.push_back({defaultPluginDirectory(), "default", false, false});
            return path;
        }

        std::string PlannerRegistry::libraryFile()
        {
            try
            {
                return util::libraryFile().string();
            }
            catch (const std::exception &e)
            {
                throw PlannerRegistryError(std::string("planner registry: ") + e.what());
            }
        }

        std::string PlannerRegistry::defaultPluginDirectory()
        {
            try
            {
                return util::pluginDirectory().string();
            }
            catch (const std::exception &e)
            {
                throw PlannerRegistryError(std::string("planner registry: ") + e.what());
            }
        }

        std::string PlannerRegistry::libraryName()
        {
            return OMPL_MANIP_LIBRARY_NAME;
        }

        std::string PlannerRegistry::libraryVersion()
        {
            return OMPL_MANIP_VERSION;
        }

        void printPlannerDescriptions(std::ostream &out, const std::vector<PlannerDescription> &descriptions)
        {
            std::size_t nameWidth = 0, valueWidth = 0;
            for (const auto &d : descriptions)
            {
                nameWidth = std::max(nameWidth, d.name.size());
                for (const auto &p : d.parameters)
                {
                    nameWidth = std::max(nameWidth, p.name.size() + 2);
                    valueWidth = std::max(valueWidth, p.defaultValue.size());
                }
            }
            for (const auto &d : descriptions)
            {
                out << std::left << std::setw(static_cast<int>(nameWidth)) << d.name << "  " << d.origin;
                if (!d.description.empty())
                    out << "  " << d.description;
                out << '\n';
                if (!d.error.empty())
                    out << "  (" << d.error << ")\n";
                for (const auto &p : d.parameters)
                {
                    std::ostringstream line;
                    line << "  " << std::left << std::setw(static_cast<int>(nameWidth - 2)) << p.name << "  "
                         << std::setw(static_cast<int>(valueWidth)) << p.defaultValue << "  " << p.rangeSuggestion;
                    std::string text = line.str();
                    text.erase(text.find_last_not_of(' ') + 1);  // no padding at the end of the line
                    out << text << '\n';
                }
            }
            out << std::right;
        }

        std::vector<std::string> registeredPlannerTypes()
        {
            return PlannerRegistry::instance().names();
        }

        ompl::base::PlannerPtr createRegisteredPlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
        {
            return PlannerRegistry::instance().create(name, si);
        }
    }  // namespace tools
}  // namespace ompl_manip
