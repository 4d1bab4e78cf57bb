/* Tests of the planner registry and its plugins (tools/PlannerRegistry.h, tools/Plugin.h).
 *
 * The process-wide registry is checked as a program sees it: OMPL_MANIP_PLUGIN_PATH names the
 * directory of the test plugin "TestPlanner" (set below, before main, so that instance() sees it
 * whichever test runs first), the default directory holds ompl_manip_planners (MRRT,
 * ContinuousRRT). The error tests use registries of their own, so that they do not disturb each
 * other. The test plugins (tests/plugins/) are built into plugins/ of the build directory:
 * good/ (TestPlanner), same_name/ (two plugins registering "SameName"), bad/ (one plugin per
 * error). Paths come from CMake (compile definitions), never from the registry under test.
 */
#include <ManipulationProblems.h>
#include <ompl_manip/graph/GraphStateSpace.h>
#include <ompl_manip/planners/ContinuousRRT.h>
#include <ompl_manip/planners/Interruptible.h>
#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/tools/ManipulationProblem.h>
#include <ompl_manip/tools/Plugin.h>
#include <ompl_manip/tools/PlannerRegistry.h>
#include <ompl_manip/tools/ScenarioWorld.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace ompl_manip;
using testing::AllOf;
using testing::HasSubstr;
using testing::Not;

namespace fs = std::filesystem;

namespace
{
    const std::string goodDir = TEST_PLUGIN_DIR "/good";
    const std::string sameNameDir = TEST_PLUGIN_DIR "/same_name";

    // Before main: instance() reads the variable at its first call, whichever test makes it.
    const bool pluginPathSet = [] {
        setenv("OMPL_MANIP_PLUGIN_PATH", (goodDir + ":").c_str(), 1);  // an empty entry is ignored
        return true;
    }();

    std::string canonical(const std::string &file)
    {
        return fs::canonical(file).string();
    }

    ompl::base::SpaceInformationPtr standInSpace()
    {
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(1);
        space->setBounds(0.0, 1.0);
        return std::make_shared<ompl::base::SpaceInformation>(space);
    }

    /** The message of the PlannerRegistryError that `f` throws ("" and a failure if none). */
    template <typename F>
    std::string errorOf(F f)
    {
        try
        {
            f();
        }
        catch (const tools::PlannerRegistryError &e)
        {
            return e.what();
        }
        ADD_FAILURE() << "no PlannerRegistryError thrown";
        return "";
    }

    /** A fresh directory under the temporary directory, removed at the end of the test. */
    class TemporaryDirectory
    {
    public:
        TemporaryDirectory()
        {
            std::string pattern = (fs::temp_directory_path() / "ompl_manip_registry_XXXXXX").string();
            if (mkdtemp(&pattern[0]) == nullptr)
                throw std::runtime_error("mkdtemp failed");
            path_ = pattern;
        }
        ~TemporaryDirectory()
        {
            std::error_code ec;
            fs::remove_all(path_, ec);
        }
        std::string file(const std::string &name) const
        {
            return (path_ / name).string();
        }
        std::string path() const
        {
            return path_.string();
        }

    private:
        fs::path path_;
    };
}  // namespace

TEST(PlannerRegistry, InstanceHasOmplsPlannersThenThePluginsOfTheSearchPathInOrder)
{
    ASSERT_TRUE(pluginPathSet);
    const auto names = tools::PlannerRegistry::instance().names();
    const std::vector<std::string> firstSeven{"RRTConnect", "RRT", "BiTRRT", "KPIECE1", "PRM", "LazyPRM", "EST"};
    ASSERT_GE(names.size(), firstSeven.size() + 3);
    EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 7), firstSeven);
    // Then the other built-ins, then OMPL_MANIP_PLUGIN_PATH's plugin, then the default directory's.
    const std::vector<std::string> last{names.end() - 3, names.end()};
    EXPECT_EQ(last, (std::vector<std::string>{"TestPlanner", "MRRT", "ContinuousRRT"}));
    EXPECT_EQ(tools::registeredPlannerTypes(), names);
    for (const auto &t : tools::PlannerRegistry::instance().types())
    {
        if (t.name != "TestPlanner" && t.name != "MRRT" && t.name != "ContinuousRRT")
        {
            EXPECT_EQ(t.origin, "OMPL") << t.name;
        }
    }

    const auto plugins = tools::PlannerRegistry::instance().loadedPlugins();
    ASSERT_EQ(plugins.size(), 2u);
    EXPECT_EQ(plugins[0].file, canonical(TEST_PLUGIN_GOOD));
    EXPECT_EQ(plugins[0].plannerTypes, std::vector<std::string>{"TestPlanner"});
    EXPECT_EQ(plugins[1].file, canonical(OMPL_MANIP_DEFAULT_PLUGIN));
    EXPECT_EQ(plugins[1].plannerTypes, (std::vector<std::string>{"MRRT", "ContinuousRRT"}));
    EXPECT_EQ(plugins[1].version, tools::PlannerRegistry::libraryVersion());

    const auto searched = tools::PlannerRegistry::instance().searchedDirectories();
    ASSERT_EQ(searched.size(), 2u);
    EXPECT_EQ(searched[0].path, goodDir);
    EXPECT_EQ(searched[0].source, "OMPL_MANIP_PLUGIN_PATH");
    EXPECT_TRUE(searched[0].found);
    EXPECT_EQ(searched[1].source, "default");
    EXPECT_TRUE(searched[1].found);
}

TEST(PlannerRegistry, DefaultDirectoryIsNextToTheRunningLibrary)
{
    // CMake wrote the plugin to $<TARGET_FILE_DIR:ompl_manip>/ompl_manip/plugins.
    EXPECT_EQ(tools::PlannerRegistry::defaultPluginDirectory(),
              fs::path(canonical(OMPL_MANIP_DEFAULT_PLUGIN)).parent_path().string());
    const fs::path library = tools::PlannerRegistry::libraryFile();
    // libompl_manip.so.<version> (the versioned file the soname links resolve to).
    EXPECT_EQ(library.filename().string().rfind("libompl_manip.so", 0), 0u) << library;
    EXPECT_EQ(tools::PlannerRegistry::defaultPluginDirectory(), (library.parent_path() / "ompl_manip" / "plugins").string());
    EXPECT_EQ(tools::PlannerRegistry::libraryName(), "ompl_manip");
}

TEST(PlannerRegistry, CreatesPlannersByNameWithTheirTypes)
{
    auto si = standInSpace();
    auto &registry = tools::PlannerRegistry::instance();

    auto mrrt = registry.create("MRRT", si);
    EXPECT_NE(dynamic_cast<planners::MRRT *>(mrrt.get()), nullptr);
    auto crrt = tools::createRegisteredPlanner("ContinuousRRT", si);
    EXPECT_NE(dynamic_cast<planners::ContinuousRRT *>(crrt.get()), nullptr);
    EXPECT_EQ(registry.find("MRRT")->origin, canonical(OMPL_MANIP_DEFAULT_PLUGIN));

    auto rrtc = registry.create("RRTConnect", si);
    EXPECT_NE(dynamic_cast<planners::Interruptible<ompl::geometric::RRTConnect> *>(rrtc.get()), nullptr);
    EXPECT_EQ(rrtc->getSpaceInformation(), si);

    auto test = registry.create("TestPlanner", si);
    auto *rrt = dynamic_cast<ompl::geometric::RRT *>(test.get());
    ASSERT_NE(rrt, nullptr);
    EXPECT_EQ(rrt->getName(), "TestPlanner");
    EXPECT_EQ(rrt->getRange(), 0.25);  // set by the plugin; OMPL's default is 0
    EXPECT_EQ(registry.find("TestPlanner")->origin, canonical(TEST_PLUGIN_GOOD));
    EXPECT_EQ(registry.find("NoSuchPlanner"), nullptr);
}

TEST(PlannerRegistry, ListingHasEachPlannerWithItsParameters)
{
    const auto &registry = tools::PlannerRegistry::instance();
    const auto descriptions = registry.describe();
    std::vector<std::string> listed;
    for (const auto &d : descriptions)
        listed.push_back(d.name);
    EXPECT_EQ(listed, registry.names());

    auto find = [&](const std::string &name) {
        return *std::find_if(descriptions.begin(), descriptions.end(),
                             [&](const tools::PlannerDescription &d) { return d.name == name; });
    };
    auto parameter = [](const tools::PlannerDescription &d, const std::string &name) {
        auto it = std::find_if(d.parameters.begin(), d.parameters.end(),
                               [&](const tools::PlannerParameterDescription &p) { return p.name == name; });
        return it == d.parameters.end() ? nullptr : &*it;
    };
    for (const auto &d : descriptions)
    {
        EXPECT_EQ(d.error, "") << d.name;
        if (d.name != "PRMstar" && d.name != "LazyPRMstar")  // OMPL's ...star PRMs remove PRM's only one
        {
            EXPECT_FALSE(d.parameters.empty()) << d.name;
        }
        EXPECT_FALSE(d.description.empty()) << d.name;
    }

    // RRTConnect: the parameters of an RRTConnect built here, by name, values and suggestions.
    const auto rrtc = find("RRTConnect");
    ompl::geometric::RRTConnect reference(standInSpace());
    const auto &params = reference.params().getParams();
    ASSERT_EQ(rrtc.parameters.size(), params.size());
    auto expected = params.begin();
    for (const auto &p : rrtc.parameters)
    {
        EXPECT_EQ(p.name, expected->first);
        EXPECT_EQ(p.defaultValue, expected->second->getValue());
        EXPECT_EQ(p.rangeSuggestion, expected->second->getRangeSuggestion());
        ++expected;
    }
    ASSERT_NE(parameter(rrtc, "range"), nullptr);
    EXPECT_EQ(rrtc.origin, "OMPL");

    const auto mrrt = find("MRRT");
    EXPECT_NE(parameter(mrrt, "range"), nullptr);
    EXPECT_NE(parameter(mrrt, "transition_weights"), nullptr);
    EXPECT_EQ(mrrt.origin, canonical(OMPL_MANIP_DEFAULT_PLUGIN));
    const auto test = find("TestPlanner");
    ASSERT_NE(parameter(test, "range"), nullptr);
    EXPECT_EQ(std::stod(parameter(test, "range")->defaultValue), 0.25);

    std::ostringstream table;
    tools::printPlannerDescriptions(table, descriptions);
    const std::string text = table.str();
    EXPECT_THAT(text, HasSubstr("RRTConnect"));
    EXPECT_THAT(text, HasSubstr("transition_weights"));
    EXPECT_THAT(text, Not(HasSubstr(" \n")));  // no trailing blanks
    // One line per type and per parameter.
    std::size_t lines = std::count(text.begin(), text.end(), '\n');
    std::size_t expectedLines = 0;
    for (const auto &d : descriptions)
        expectedLines += 1 + d.parameters.size();
    EXPECT_EQ(lines, expectedLines);
}

TEST(PlannerRegistry, UnknownNameIsNamedWithTheKnownNamesAndTheDirectoriesSearched)
{
    tools::PlannerRegistry registry;
    registry.loadPlugins(goodDir);
    registry.loadPlugins(TEST_PLUGIN_DIR "/absent", false, "test");
    const std::string message = errorOf([&] { registry.create("NoSuchPlanner", standInSpace()); });
    EXPECT_THAT(message, AllOf(HasSubstr("\"NoSuchPlanner\""), HasSubstr("RRTConnect"), HasSubstr("LazyPRM"),
                               HasSubstr("TestPlanner"), HasSubstr(goodDir + " (loadPlugins)"),
                               HasSubstr(TEST_PLUGIN_DIR "/absent (test; absent)")));
    EXPECT_THAT(message, Not(HasSubstr("MRRT")));  // not loaded into this registry

    tools::PlannerRegistry empty(false);
    EXPECT_TRUE(empty.names().empty());
    EXPECT_THAT(errorOf([&] { empty.create("RRT", standInSpace()); }),
                AllOf(HasSubstr("\"RRT\""), HasSubstr("known types: none"), HasSubstr("directories searched: none")));
}

TEST(PlannerRegistry, BrokenFileIsNamedWithTheLoadersReason)
{
    TemporaryDirectory dir;
    const std::string file = dir.file("libompl_manip_broken.so");
    std::ofstream(file) << "not a shared library\n";
    tools::PlannerRegistry registry;
    const auto before = registry.names();
    std::string message = errorOf([&] { registry.loadPlugin(file); });
    EXPECT_THAT(message, AllOf(HasSubstr(canonical(file)), HasSubstr("cannot be loaded")));
    // dlerror's own text follows: the loader names the file too and says what is wrong with it.
    EXPECT_THAT(message.substr(message.find("cannot be loaded")), HasSubstr("libompl_manip_broken.so"));
    // The same through the directory.
    message = errorOf([&] { registry.loadPlugins(dir.path()); });
    EXPECT_THAT(message, HasSubstr(canonical(file)));
    EXPECT_EQ(registry.names(), before);
    EXPECT_TRUE(registry.loadedPlugins().empty());

    EXPECT_THAT(errorOf([&] { registry.loadPlugin(dir.file("libmissing.so")); }),
                HasSubstr(dir.file("libmissing.so")));
    EXPECT_THAT(errorOf([&] { registry.loadPlugin(dir.path()); }), HasSubstr("is a directory"));
}

TEST(PlannerRegistry, PluginWithoutEntryPointIsNamedWithTheEntryPoint)
{
    tools::PlannerRegistry registry;
    const std::string message = errorOf([&] { registry.loadPlugin(TEST_PLUGIN_NO_ENTRY); });
    EXPECT_THAT(message, AllOf(HasSubstr(canonical(TEST_PLUGIN_NO_ENTRY)), HasSubstr("no entry point"),
                               HasSubstr(tools::kPluginInfoSymbol)));
}

TEST(PlannerRegistry, PluginWhoseRegistrationThrowsAddsNothing)
{
    tools::PlannerRegistry registry;
    const auto before = registry.names();
    const std::string message = errorOf([&] { registry.loadPlugin(TEST_PLUGIN_THROWING); });
    EXPECT_THAT(message, AllOf(HasSubstr(canonical(TEST_PLUGIN_THROWING)), HasSubstr(tools::kPluginRegisterSymbol),
                               HasSubstr("the throwing test plugin refuses to register")));
    EXPECT_EQ(registry.names(), before);  // its first type is not added either
    EXPECT_EQ(registry.find("ThrowingPluginPlanner"), nullptr);
    EXPECT_TRUE(registry.loadedPlugins().empty());
}

TEST(PlannerRegistry, NameRegisteredTwiceNamesTheNameAndBothOrigins)
{
    // Two plugins: same_name_a.so loads (files by name), same_name_b.so is refused as a whole.
    {
        tools::PlannerRegistry registry(false);
        const std::string a = canonical(sameNameDir + "/libsame_name_a.so");
        const std::string b = canonical(sameNameDir + "/libsame_name_b.so");
        const std::string message = errorOf([&] { registry.loadPlugins(sameNameDir); });
        EXPECT_THAT(message, AllOf(HasSubstr("\"SameName\""), HasSubstr("plugin " + b), HasSubstr("registered by " + a)));
        EXPECT_EQ(registry.names(), (std::vector<std::string>{"FirstOfA", "SameName"}));
        EXPECT_EQ(registry.find("SameName")->origin, a);
        ASSERT_EQ(registry.loadedPlugins().size(), 1u);
        EXPECT_EQ(registry.loadedPlugins()[0].file, a);
    }
    // A plugin and a built-in.
    {
        tools::PlannerRegistry registry;
        const auto before = registry.names();
        const std::string message = errorOf([&] { registry.loadPlugin(TEST_PLUGIN_RRTCONNECT); });
        EXPECT_THAT(message, AllOf(HasSubstr("\"RRTConnect\""), HasSubstr(canonical(TEST_PLUGIN_RRTCONNECT)),
                                   HasSubstr("already registered by OMPL")));
        EXPECT_EQ(registry.names(), before);  // FirstOfRRTConnectPlugin not added
        auto rrtc = registry.create("RRTConnect", standInSpace());
        EXPECT_NE(dynamic_cast<planners::Interruptible<ompl::geometric::RRTConnect> *>(rrtc.get()), nullptr);
    }
    // add() itself.
    {
        tools::PlannerRegistry registry;
        auto allocate = [](const ompl::base::SpaceInformationPtr &si) {
            return std::make_shared<ompl::geometric::RRT>(si);
        };
        EXPECT_THAT(errorOf([&] { registry.add({"RRT", "", "my program", allocate}); }),
                    AllOf(HasSubstr("\"RRT\""), HasSubstr("my program"), HasSubstr("already registered by OMPL")));
        EXPECT_THAT(errorOf([&] { registry.add({"", "", "my program", allocate}); }),
                    AllOf(HasSubstr("my program"), HasSubstr("empty name")));
        EXPECT_THAT(errorOf([&] { registry.add({"Mine", "", "my program", nullptr}); }),
                    AllOf(HasSubstr("\"Mine\""), HasSubstr("no allocator")));
        registry.add({"Mine", "mine", "my program", allocate});
        EXPECT_EQ(registry.names().back(), "Mine");
        EXPECT_NE(dynamic_cast<ompl::geometric::RRT *>(registry.create("Mine", standInSpace()).get()), nullptr);
        registry.add({"Null", "", "my program", [](const ompl::base::SpaceInformationPtr &) { return nullptr; }});
        EXPECT_THAT(errorOf([&] { registry.create("Null", standInSpace()); }),
                    AllOf(HasSubstr("\"Null\""), HasSubstr("my program"), HasSubstr("no planner")));
    }
}

TEST(PlannerRegistry, VersionMismatchIsNamed)
{
    tools::PlannerRegistry registry;
    const auto before = registry.names();
    EXPECT_THAT(errorOf([&] { registry.loadPlugin(TEST_PLUGIN_WRONG_VERSION); }),
                AllOf(HasSubstr(canonical(TEST_PLUGIN_WRONG_VERSION)), HasSubstr("ompl_manip 0.0.0-test"),
                      HasSubstr("this is ompl_manip " + tools::PlannerRegistry::libraryVersion())));
    EXPECT_THAT(errorOf([&] { registry.loadPlugin(TEST_PLUGIN_WRONG_ABI); }),
                AllOf(HasSubstr(canonical(TEST_PLUGIN_WRONG_ABI)), HasSubstr("interface version 999"),
                      HasSubstr("version " + std::to_string(OMPL_MANIP_PLUGIN_ABI_VERSION))));
    EXPECT_THAT(errorOf([&] { registry.loadPlugin(TEST_PLUGIN_WRONG_LIBRARY); }),
                AllOf(HasSubstr(canonical(TEST_PLUGIN_WRONG_LIBRARY)), HasSubstr("libompl_manip_other.so"),
                      HasSubstr("libompl_manip.so")));
    EXPECT_EQ(registry.names(), before);
    EXPECT_EQ(registry.find("MismatchPlanner"), nullptr);
}

#ifdef OMPL_MANIP_NDEBUG_PLUGIN
TEST(PlannerRegistry, PluginOfTheOtherLibraryCopyIsRefusedWithoutLoadingIt)
{
    tools::PlannerRegistry registry;
    const std::string file = canonical(OMPL_MANIP_NDEBUG_PLUGIN);
    EXPECT_THAT(errorOf([&] { registry.loadPlugin(file); }),
                AllOf(HasSubstr(file), HasSubstr("linked against libompl_manip_ndebug.so"),
                      HasSubstr("this process runs libompl_manip.so"), HasSubstr("not loaded")));
    // Neither the plugin nor the other copy of the library is in the process.
    EXPECT_EQ(dlopen(file.c_str(), RTLD_NOW | RTLD_NOLOAD), nullptr);
    EXPECT_EQ(dlopen("libompl_manip_ndebug.so", RTLD_NOW | RTLD_NOLOAD), nullptr);
    EXPECT_EQ(registry.find("MRRT"), nullptr);
}
#endif

TEST(PlannerRegistry, SameFileReachedTwiceLoadsOnce)
{
    TemporaryDirectory dir;
    fs::create_symlink(canonical(TEST_PLUGIN_GOOD), dir.file("liblink.so"));
    tools::PlannerRegistry registry;
    EXPECT_TRUE(registry.loadPlugin(TEST_PLUGIN_GOOD));
    EXPECT_FALSE(registry.loadPlugin(dir.file("liblink.so")));
    EXPECT_TRUE(registry.loadPlugins(goodDir).empty());
    EXPECT_TRUE(registry.loadPlugins(dir.path()).empty());
    ASSERT_EQ(registry.loadedPlugins().size(), 1u);
    EXPECT_EQ(registry.loadedPlugins()[0].file, canonical(TEST_PLUGIN_GOOD));
    const auto names = registry.names();
    EXPECT_EQ(std::count(names.begin(), names.end(), "TestPlanner"), 1);

    // A second registry loads it again for itself (the library stays mapped once).
    tools::PlannerRegistry other(false);
    EXPECT_EQ(other.loadPlugins(dir.path()), std::vector<std::string>{canonical(TEST_PLUGIN_GOOD)});
    EXPECT_EQ(other.names(), std::vector<std::string>{"TestPlanner"});
}

TEST(PlannerRegistry, MissingDirectoryIsAnErrorWhenAskedForAndRecordedOtherwise)
{
    tools::PlannerRegistry registry;
    const std::string missing = TEST_PLUGIN_DIR "/no_such_directory";
    EXPECT_THAT(errorOf([&] { registry.loadPlugins(missing); }),
                AllOf(HasSubstr(missing), HasSubstr("does not exist"), HasSubstr("loadPlugins")));
    EXPECT_THAT(errorOf([&] { registry.loadPlugins(TEST_PLUGIN_GOOD); }), HasSubstr("is not a directory"));
    EXPECT_TRUE(registry.loadPlugins(missing, false, "default").empty());
    const auto searched = registry.searchedDirectories();
    ASSERT_EQ(searched.size(), 1u);
    EXPECT_EQ(searched[0].path, missing);
    EXPECT_FALSE(searched[0].found);

    // OMPL_MANIP_PLUGIN_PATH: its directories are required, in order, then the default one.
    const std::string saved = std::getenv("OMPL_MANIP_PLUGIN_PATH");
    setenv("OMPL_MANIP_PLUGIN_PATH", (goodDir + "::" + missing).c_str(), 1);
    const auto path = tools::PlannerRegistry::defaultSearchPath();
    setenv("OMPL_MANIP_PLUGIN_PATH", saved.c_str(), 1);
    ASSERT_EQ(path.size(), 3u);
    EXPECT_EQ(path[0].path, goodDir);
    EXPECT_TRUE(path[0].required);
    EXPECT_EQ(path[1].path, missing);
    EXPECT_TRUE(path[1].required);
    EXPECT_EQ(path[2].path, tools::PlannerRegistry::defaultPluginDirectory());
    EXPECT_FALSE(path[2].required);
    tools::PlannerRegistry fromPath;
    EXPECT_THAT(errorOf([&] { fromPath.loadSearchPath(path); }),
                AllOf(HasSubstr(missing), HasSubstr("OMPL_MANIP_PLUGIN_PATH"), HasSubstr("does not exist")));
    EXPECT_TRUE(fromPath.find("TestPlanner") != nullptr);  // the directory before it was loaded
}

/* Every built-in OMPL type plans on ompl_manip's spaces: those of a scenario
   (tests/data/tiny_ball.yaml, graphs "none" and "waypoint", 0.2 s each) and the UR5 alone around
   the pillar (demos: a graph of one state and one loop transition without constraint, 0.5 s).
   solve() returns a regular status (no exception, no crash, no INVALID_*, CRASH or ABORT), and a
   solution is a valid path. Whether it solves within the time is not checked: that depends on the
   planner and on the machine (with 5 s each, every registered type but RRT and BiTRRT solved the
   UR5 problem; PlannerRegistry.cpp says which of OMPL's planners were left out and why).
   TEST_PLANNER_REGISTRY_VERBOSE=1 prints each status. */
TEST(PlannerRegistry, OmplTypesRunOnTheGraphSpaces)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    tools::ScenarioWorld world(tools::loadScenario(OMPL_MANIP_SOURCE_DIR "/tests/data/tiny_ball.yaml"));
    const tools::PlannerRegistry registry;  // OMPL's types only
    struct Case
    {
        std::string name;
        tools::ManipulationProblem problem;
        double time;
    };
    const std::vector<Case> cases{{"tiny_ball none", world.problem(affordance::Guidance::None), 0.2},
                                  {"tiny_ball waypoint", world.problem(affordance::Guidance::Waypoints), 0.2},
                                  {"ur5 trivial", demos::makeUr5TrivialProblem(), 0.5}};
    for (const auto &c : cases)
    {
        auto ss = tools::makeGraphSetup(c.problem);
        for (const auto &name : registry.names())
        {
            SCOPED_TRACE(name + " on " + c.name);
            ss->clear();
            ss->setPlanner(registry.create(name, ss->getSpaceInformation()));
            const auto status = ss->solve(c.time);
            if (std::getenv("TEST_PLANNER_REGISTRY_VERBOSE"))
                std::cout << name << " on " << c.name << ": " << status.asString() << std::endl;
            EXPECT_TRUE(status == ompl::base::PlannerStatus::TIMEOUT ||
                        status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION ||
                        status == ompl::base::PlannerStatus::EXACT_SOLUTION)
                << status.asString();
            if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
            {
                EXPECT_TRUE(ss->getSolutionPath().check());
            }
        }
    }
}
