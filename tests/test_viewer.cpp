/* The web viewer (tools/Viewer.h, `ompl-manip view`), in a real browser: headless Chromium (Debian
 * package chromium, WebGL by SwiftShader) loads the page of the main scenario's planned path from
 * disk and runs the page's own test hook (?test=1), whose JSON it prints in the DOM:
 *  - no script error (the page's own error handler, and no console error or uncaught exception on
 *    Chromium's log);
 *  - it draws: the first and the last frame each cover pixels other than the background, and they
 *    differ;
 *  - the held object moves with the gripper: over a run of frames in a grasp state, the handle's
 *    frame (a child of the ball's link in the scene graph) stays on the gripper's frame (a child of
 *    the arm's last link) while the gripper moves;
 *  - the table's top, an STL mesh, is drawn (pixels of its own with everything else hidden).
 * And the files: a path file that is not one is an error naming the file and the state.
 */
#include "ScenarioPlanning.h"

#include <ompl_manip/tools/Scenario.h>
#include <ompl_manip/tools/ScenarioWorld.h>
#include <ompl_manip/tools/Viewer.h>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace ompl_manip;
namespace fs = std::filesystem;

namespace
{
    std::string chromium()
    {
        for (const char *name : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"})
            if (fs::exists(name))
                return name;
        return "";
    }

    /** stdout of a shell command (its stderr to `errFile`). */
    std::string capture(const std::string &command)
    {
        std::string out;
        FILE *pipe = popen(command.c_str(), "r");
        if (!pipe)
            return out;
        std::array<char, 4096> buffer{};
        std::size_t n;
        while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
            out.append(buffer.data(), n);
        pclose(pipe);
        return out;
    }

    std::string unescapeHtml(std::string s)
    {
        for (const auto &[from, to] : std::vector<std::pair<std::string, std::string>>{
                 {"&gt;", ">"}, {"&lt;", "<"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}})
            for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
                s.replace(at, from.size(), to);
        return s;
    }

    std::string readAll(const fs::path &file)
    {
        std::ifstream in(file);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }
}  // namespace

TEST(Viewer, TheMainScenarioPlaysInHeadlessChromium)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string browser = chromium();
    ASSERT_FALSE(browser.empty()) << "headless Chromium is needed (Debian package chromium; ./run installs it)";
    const std::string scenario = ompl_manip_tests::scenarioFile("ur5_ball_in_box.yaml");
    const auto planned = ompl_manip_tests::plan(scenario, affordance::Guidance::Waypoints, 1);
    ASSERT_TRUE(planned.solved);
    const fs::path dir = fs::temp_directory_path() / ("ompl_manip_test_viewer_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path pathFile = dir / "path.json";
    std::ofstream(pathFile) << planned.json;

    ompl::RNG::setSeed(1);
    tools::ScenarioWorld world(tools::loadScenario(scenario));
    const auto states = tools::readPathStates(pathFile.string(), world.device()->configurationSpace().nq());
    ASSERT_GT(states.size(), 10u);
    tools::ViewerOptions options;
    options.outputDirectory = (dir / "view").string();
    const std::string page = tools::writeViewer(world, states, options);
    for (const char *file : {"index.html", "viewer.js", "three.min.js", "scene.js"})
        EXPECT_TRUE(fs::exists(dir / "view" / file)) << file;

    const fs::path log = dir / "chromium.log";
    const std::string dom = capture(browser + " --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader "
                                              "--use-angle=swiftshader --window-size=800,600 --virtual-time-budget=5000 "
                                              "--enable-logging=stderr --v=0 --dump-dom 'file://" + page +
                                    "?test=1' 2> '" + log.string() + "'");
    const std::string marker = "<pre id=\"test-result\">";
    const auto at = dom.find(marker);
    ASSERT_NE(at, std::string::npos) << dom.substr(0, 2000);
    const auto end = dom.find("</pre>", at);
    const std::string text = unescapeHtml(dom.substr(at + marker.size(), end - at - marker.size()));
    ASSERT_FALSE(text.empty()) << "the test hook did not run: " << readAll(log).substr(0, 3000);
    boost::property_tree::ptree result;
    std::istringstream in(text);
    ASSERT_NO_THROW(boost::property_tree::read_json(in, result)) << text;

    EXPECT_TRUE(result.get_child("errors").empty()) << text;
    const std::string console = readAll(log);
    EXPECT_THAT(console, testing::Not(testing::HasSubstr("Uncaught")));
    EXPECT_THAT(console, testing::Not(testing::HasSubstr(":ERROR:CONSOLE")));
    EXPECT_EQ(result.get<std::size_t>("frames"), states.size());
    EXPECT_GT(result.get<int>("firstNonBackground"), 1000) << text;
    EXPECT_GT(result.get<int>("lastNonBackground"), 1000) << text;
    EXPECT_GT(result.get<int>("differingPixels"), 100) << "the first and last frames look alike: " << text;
    EXPECT_GE(result.get<int>("meshes"), 1);
    EXPECT_GT(result.get<int>("meshPixels"), 1000) << "the table top's mesh is not drawn: " << text;
    ASSERT_TRUE(result.get_child_optional("grasp")) << "no grasp segment found: " << text;
    const double gripper = result.get<double>("grasp.gripperMoved");
    EXPECT_GT(gripper, 0.05) << text;
    EXPECT_NEAR(result.get<double>("grasp.handleMoved"), gripper, 0.005) << text;
    EXPECT_LT(result.get<double>("grasp.handleToGripperFirst"), 0.005) << text;
    EXPECT_LT(result.get<double>("grasp.handleToGripperLast"), 0.005) << text;
    fs::remove_all(dir);
}

TEST(Viewer, BadPathFilesNameTheFileAndTheState)
{
    const fs::path dir = fs::temp_directory_path() / ("ompl_manip_test_viewer_bad_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "path.json";
    auto errorOf = [&](const std::string &text, int nq) -> std::string {
        std::ofstream(file) << text;
        try
        {
            tools::readPathStates(file.string(), nq);
        }
        catch (const std::runtime_error &e)
        {
            return e.what();
        }
        return "no error";
    };
    EXPECT_THAT(errorOf("{\"segments\": []}", 2), testing::AllOf(testing::HasSubstr(file.string()), testing::HasSubstr("states")));
    EXPECT_THAT(errorOf("{\"states\": [{\"q\": [0, 1]}, {\"q\": [0]}]}", 2),
                testing::AllOf(testing::HasSubstr("states[1].q"), testing::HasSubstr("expected 2")));
    EXPECT_THAT(errorOf("{\"states\": [{\"q\": [0, \"x\"]}]}", 2), testing::HasSubstr("states[0].q[1]"));
    EXPECT_THAT(errorOf("{\"states\": [{\"q\": [0, .nan]}]}", 2), testing::HasSubstr("states[0].q[1]"));
    EXPECT_THAT(errorOf("{\"states\": [", 2), testing::HasSubstr(file.string()));
    EXPECT_EQ(errorOf("{\"states\": [{\"q\": [0, 1], \"transition\": \"t\", \"state\": \"s\", \"segment\": 3}]}", 2), "no error");
    fs::remove_all(dir);
}

TEST(Viewer, WithoutAPathTheStartAndTheGoalsAreTheFrames)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    tools::ScenarioWorld world(tools::loadScenario(ompl_manip_tests::scenarioFile("ur5_ball_pick_and_place.yaml")));
    const fs::path dir = fs::temp_directory_path() / ("ompl_manip_test_viewer_start_" + std::to_string(::getpid()));
    tools::ViewerOptions options;
    options.outputDirectory = dir.string();
    tools::writeViewer(world, {}, options);
    const std::string scene = readAll(dir / "scene.js");
    EXPECT_EQ(scene.rfind("window.OMPL_MANIP_VIEW = {", 0), 0u);
    auto count = [&](const std::string &what) {
        std::size_t n = 0;
        for (std::size_t at = scene.find(what); at != std::string::npos; at = scene.find(what, at + 1))
            ++n;
        return n;
    };
    EXPECT_EQ(count("\"state\": \"start\""), 1u);
    EXPECT_EQ(count("\"state\": \"goal\""), world.goals().size());
    EXPECT_GE(world.goals().size(), 1u);
    // One pose per link in every frame; the documentation's gripper, handle and contacts as markers.
    EXPECT_EQ(count("\"poses\": ["), 1u + world.goals().size());
    EXPECT_GE(count("\"kind\": \"gripper\""), 1u);
    EXPECT_GE(count("\"kind\": \"handle\""), 1u);
    EXPECT_GE(count("\"kind\": \"contact\""), 2u);
    EXPECT_GE(count("\"type\": \"mesh\""), 1u);
    fs::remove_all(dir);
}
