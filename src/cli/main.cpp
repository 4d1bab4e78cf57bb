/* ompl-manip — the command-line program of ompl_manip: plan, benchmark and draw the constraint
 * graphs of a scenario file (tools/Scenario.h).
 *
 *   ompl-manip plan SCENARIO [--planner NAME] [--time T] [--optimize T] [--path-step S] [--seed S] [--output DIR]
 *   ompl-manip benchmark SCENARIO [--runs N] [--time T] [--optimize T] [--seed S] [--output DIR] [--no-plots]
 *   ompl-manip graph SCENARIO [--guidance none|states|waypoint|all] [--output DIR]
 *   ompl-manip --help | help [VERB] | VERB --help
 *
 * Exit status: 0 success (plan: solved), 1 plan: no exact solution, 2 bad input or error (one
 * line "ompl-manip: <message>" on stderr).
 */
#include "ExternalTools.h"

#include <ompl_manip/affordance/Documentation.h>
#include <ompl_manip/affordance/GraphFactory.h>
#include <ompl_manip/graph/ConstraintGraph.h>
#include <ompl_manip/graph/GraphStateSpace.h>
#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/planners/ManipulationPathOptimizer.h>
#include <ompl_manip/planners/TimeParameterization.h>
#include <ompl_manip/tools/BenchmarkRunner.h>
#include <ompl_manip/tools/PlannerRegistry.h>
#include <ompl_manip/tools/ScenarioPlanners.h>
#include <ompl_manip/tools/ScenarioWorld.h>
#include <ompl_manip/tools/Viewer.h>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/program_options.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace ompl_manip;
namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace
{
    const char *const program = "ompl-manip";

    /** Bad command line: reported with a hint to --help, exit 2. */
    class UsageError : public std::runtime_error
    {
    public:
        UsageError(const std::string &message, std::string verb)
          : std::runtime_error(message), verb(std::move(verb))
        {
        }
        std::string verb;  // empty: the program
    };

    struct OptionHelp
    {
        const char *name;
        const char *argument;  // empty: a flag
        const char *help;
    };

    struct VerbHelp
    {
        const char *name;
        const char *synopsis;
        const char *summary;
        std::vector<OptionHelp> options;
        const char *details;
        bool takesScenario{true};
    };

    const OptionHelp verboseOption{"--verbose", "", "show OMPL's informational messages"};
    const OptionHelp helpOption{"--help", "", "this help (also -h)"};
    const OptionHelp optimizeOption{"--optimize", "T",
                                    "seconds of manipulation path optimization after a solved run, 0: none\n"
                                    "                       (default: the scenario's optimize, else 1)"};
    const OptionHelp pluginOption{"--plugin-path", "DIR",
                                  "also load the planner plugins of DIR (repeatable; searched after\n"
                                  "                       $OMPL_MANIP_PLUGIN_PATH and the default directory)"};

    const std::vector<VerbHelp> &verbs()
    {
        static const std::vector<VerbHelp> v{
            {"plan", "plan SCENARIO [--planner NAME] [--time T] [--optimize T] [--path-step S] [--seed S] [--output DIR]",
             "one run of one planner of the scenario",
             {{"--planner", "NAME", "the scenario planner to run (default: the first one listed)"},
              {"--time", "T", "time limit in seconds (default: the scenario's time_limit)"},
              optimizeOption,
              {"--path-step", "S", "configuration distance between the states of the path file (default\n"
                                   "                       0.005: a few millimetres of motion per state)"},
              {"--seed", "S", "ompl::RNG seed, 1 to 4294967295 in decimal digits (default: the scenario's seed)"},
              {"--output", "DIR", "output directory, created if missing (default: the scenario's output)"},
              pluginOption,
              verboseOption,
              helpOption},
             "Prints the planner status and the solve time; for MRRT also the manipulation path, one\n"
             "segment per line (transition, interpolation points, length), then the optimized path\n"
             "(ManipulationPathOptimizer, --optimize seconds) and its time parameterization (URDF\n"
             "velocity limits, the scenario's timing). Writes DIR/<name>_path.json: for MRRT\n"
             "ManipulationPath::writeJson of the optimized path (segments and the densified states\n"
             "with their transitions) with the planner's own path under \"raw\" and the optimization's\n"
             "figures under \"optimization\"; DIR/<name>_trajectory.json and .csv (time, segment,\n"
             "transition, configuration, velocity, sampled every timing.period s and at every stop);\n"
             "for other planners the configurations of the geometric path with their graph states.\n"
             "Exit status 0 if an exact solution was found, 1 if not."},
            {"benchmark", "benchmark SCENARIO [--runs N] [--time T] [--optimize T] [--seed S] [--output DIR] [--no-plots]",
             "every planner of the scenario, repeatedly, with ompl::tools::Benchmark",
             {{"--runs", "N", "runs per planner (default: the scenario's runs)"},
              {"--time", "T", "time limit of one run in seconds (default: the scenario's time_limit)"},
              optimizeOption,
              {"--seed", "S", "ompl::RNG seed, 1 to 4294967295 in decimal digits (default: the scenario's seed)"},
              {"--output", "DIR", "output directory, created if missing (default: the scenario's output)"},
              {"--no-plots", "", "do not draw DIR/<name>.png"},
              pluginOption,
              verboseOption,
              helpOption},
             "Planners are grouped by graph guidance (one SimpleSetup and Benchmark each) and merged\n"
             "into one experiment named after the scenario. Writes DIR/<name>.log (OMPL's benchmark\n"
             "log), DIR/<name>.db (ompl_benchmark_statistics, Planner Arena's database; skipped if\n"
             "the tool is missing), DIR/<name>.png (solve time, success rate and node counts per\n"
             "planner; needs python3 with matplotlib) and DIR/<name>.json. One progress line per run\n"
             "on stderr. stdout: a table (success = fraction of runs with an exact solution; median\n"
             "and mean over all runs, an unsolved run counting with the time it was given; nodes =\n"
             "mean graph_states) and, as its last line, one JSON object:\n"
             "  {\"scenario\": NAME, \"results\": [{\"planner\": P, \"success\": 0..1, \"median_s\": S,\n"
             "   \"mean_nodes\": N, \"median_length\": L, \"median_optimized_length\": L,\n"
             "   \"median_optimize_s\": S, ...}, ...], ...}\n"
             "After each solved run the path is optimized (--optimize seconds: MRRT's manipulation\n"
             "paths by ManipulationPathOptimizer, other paths by OMPL's PathSimplifier) and the run\n"
             "gets OMPL's simplified-solution columns (simplified_solution_length, simplification_time,\n"
             "simplified_correct_solution, ...)."},
            {"view", "view SCENARIO [PATH.json] [--output DIR] [--snapshot N]",
             "write a web page that shows the scenario and a path",
             {{"--output", "DIR", "output directory, created if missing (default: <the scenario's output>/view)"},
              {"--snapshot", "N", "also render N frames of the path to DIR/frame_<k>.png and side by side to\n"
                                  "                       DIR/strip.png, with headless Chromium (Debian package chromium)"},
              pluginOption,
              verboseOption,
              helpOption},
             "Writes DIR/index.html with viewer.js, three.min.js and scene.js (tools/Viewer.h): the\n"
             "world from its URDF geometry and the path of PATH.json (a path file of `plan`; without\n"
             "one, the start and the goal in turn), played on load, looping, with play/pause, a time\n"
             "slider, speed, the current transition and graph state, gripper/handle frames and contact\n"
             "polygons to toggle, and a camera to orbit (drag) and zoom (wheel). Open it from disk in\n"
             "a browser: no server, no network."},
            {"graph", "graph SCENARIO [--guidance none|states|waypoint|all] [--output DIR]",
             "write the constraint graphs of the scenario as Graphviz files",
             {{"--guidance", "G", "none, states, waypoint or all (default: the guidances of the scenario's planners)"},
              {"--output", "DIR", "output directory, created if missing (default: the scenario's output)"},
              pluginOption,
              verboseOption,
              helpOption},
             "Writes DIR/<name>_<guidance>.dot (ConstraintGraph::writeDot: states as nodes, way-point\n"
             "states dashed; transitions as edges) and DIR/<name>_<guidance>.png through Graphviz\n"
             "'dot -Tpng' (skipped, with a message, if dot is missing); prints the state and\n"
             "transition counts of each graph."},
            {"planners", "planners [--plugin-path DIR]",
             "list the planner types a scenario may name, with their parameters",
             {pluginOption, verboseOption, helpOption},
             "OMPL's geometric planners (registered by the library) and the planners of the plugins\n"
             "found on the plugin search path (the default directory next to the library, then\n"
             "$OMPL_MANIP_PLUGIN_PATH, then --plugin-path), each with where it comes from and its\n"
             "parameters: name, default value and suggested range. A scenario's planners[i].type\n"
             "is one of these names; planners[i].parameters sets the parameters by name.",
             false},
        };
        return v;
    }

    std::string verbList()
    {
        std::string out;
        for (const VerbHelp &v : verbs())
            out += (out.empty() ? "" : ", ") + std::string(v.name);
        return out;
    }

    const VerbHelp *findVerb(const std::string &name)
    {
        for (const VerbHelp &v : verbs())
            if (name == v.name)
                return &v;
        return nullptr;
    }

    void printOptions(std::ostream &out, const std::vector<OptionHelp> &options)
    {
        for (const OptionHelp &o : options)
        {
            std::string left = std::string(o.name) + (*o.argument ? std::string(" ") + o.argument : std::string());
            out << "    " << std::left << std::setw(18) << left << " " << o.help << "\n";
        }
    }

    const char *const scenarioFormat =
        "Scenario file (YAML; full reference in include/ompl_manip/tools/Scenario.h and README.md):\n"
        "  name: ur5_ball                         # experiment name (letters, digits, _ -)\n"
        "  models:                                # paths relative to the scenario file\n"
        "    - {name: ur5, urdf: ../models/ur5.urdf, documentation: ../models/ur5.srdf,\n"
        "       root_joint: fixed, pose: {xyz: [-0.25, 0, 0.75], rpy: [0, 0, 3.14159]}}\n"
        "    - {name: ball, urdf: ..., documentation: ..., root_joint: floating,\n"
        "       bounds: {lower: [...], upper: [...]}}\n"
        "  rules: [{gripper: \"ur5/.*\", handle: \"ball/.*\", allow: true}]   # optional\n"
        "  start: {joints: {ur5/elbow_joint: 1.7, ...}, objects: {ball: {xyz: [...], rpy: [...]}}}\n"
        "  goal:  {joints: {...}, objects: {ball: {xyz: [...]}}}   # or a list; or {grasp: \"g > h\"}\n"
        "  planners:\n"
        "    - {name: MRRT_waypoint, type: MRRT, graph: waypoint, parameters: {range: 0}}\n"
        "    - {name: RRTConnect_none, type: RRTConnect, graph: none}\n"
        "  time_limit: 10                         # seconds per run\n"
        "  runs: 20\n"
        "  seed: 1\n"
        "  output: results/ur5_ball               # relative to the current directory\n";

    void printProgramHelp(std::ostream &out)
    {
        out << "usage: " << program << " VERB SCENARIO [OPTIONS]\n"
            << "       " << program << " --help | help [VERB] | VERB --help\n\n"
            << "Plans and benchmarks manipulation problems described by a scenario file (ompl_manip,\n"
            << "an OMPL extension). Verbs:\n\n";
        for (const VerbHelp &v : verbs())
        {
            out << "  " << program << " " << v.synopsis << "\n      " << v.summary << "\n";
            printOptions(out, v.options);
            out << "\n";
        }
        out << "Output files (DIR = --output, else the scenario's `output`, relative to the current\n"
               "directory, or the current directory if it is empty; <name> = the scenario's name):\n"
               "  plan       DIR/<name>_path.json\n"
               "  benchmark  DIR/<name>.log, DIR/<name>.db, DIR/<name>.png, DIR/<name>.json\n"
               "  graph      DIR/<name>_<guidance>.dot, DIR/<name>_<guidance>.png\n\n"
            << scenarioFormat
            << "\nGraph guidance (Table 3.1 of the thesis): none = bare grasp/release transitions;\n"
               "states = way-point states (pregrasp, intersec, preplace) as plain states; waypoint =\n"
               "way-point transitions that run the whole chain in one extension.\n\n"
               "Exit status: 0 success (plan: solved), 1 plan found no exact solution, 2 bad input or\n"
               "error (\"" << program << ": <message>\" on stderr). `" << program
            << " VERB --help` describes one verb.\n";
    }

    void printVerbHelp(std::ostream &out, const VerbHelp &v)
    {
        out << "usage: " << program << " " << v.synopsis << "\n\n" << v.summary << ".\n\nOptions:\n";
        printOptions(out, v.options);
        out << "\n" << v.details << "\n\n" << scenarioFormat;
    }

    // ------------------------------------------------------------------ command line

    struct Arguments
    {
        std::string verb;
        std::string scenario;
        std::optional<std::string> planner;
        std::optional<double> time;
        std::optional<double> optimize;
        std::optional<double> pathStep;        // plan --path-step
        std::optional<unsigned int> seed;
        std::optional<std::string> output;
        std::optional<unsigned int> runs;
        std::optional<std::string> guidance;
        std::optional<std::string> pathFile;   // view: the path file after SCENARIO
        std::optional<unsigned int> snapshot;  // view --snapshot N
        std::vector<std::string> pluginPath;
        bool plots{true};
        bool verbose{false};
        bool help{false};
    };

    std::string number(double v, int precision = 10);

    double parsePositiveDouble(const std::string &option, const std::string &text, const std::string &verb)
    {
        errno = 0;
        char *end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v) || !(v > 0.0) ||
            v > tools::ScenarioLimits::maxTimeLimit)
            throw UsageError(option + " expects a positive number of seconds (at most " +
                                 number(tools::ScenarioLimits::maxTimeLimit) + "), not '" + text + "'",
                             verb);
        return v;
    }

    unsigned long parsePositiveInteger(const std::string &option, const std::string &text, const std::string &verb,
                                       unsigned long max)
    {
        errno = 0;
        char *end = nullptr;
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        const unsigned long v = digits ? std::strtoul(text.c_str(), &end, 10) : 0;
        if (!digits || errno != 0 || v == 0 || v > max)
            throw UsageError(option + " expects a positive integer (at most " + std::to_string(max) + "), not '" +
                                 text + "'",
                             verb);
        return v;
    }

    /** The verb's options as Boost.Program_options reads them (from the help table, so that the
        help and the parser list the same options): every option long-only, taking a string value
        (checked below with the project's own rules and messages) or none; `--plugin-path` may
        repeat; positional words are SCENARIO. No abbreviations (`--plan` is not `--planner`). */
    po::options_description optionsOf(const VerbHelp &verb)
    {
        po::options_description desc;
        for (const OptionHelp &o : verb.options)
        {
            const std::string name = std::string(o.name).substr(2);
            if (name == "help")
                desc.add_options()("help,h", o.help);
            else if (name == "plugin-path")
                desc.add_options()(name.c_str(), po::value<std::vector<std::string>>()->composing(), o.help);
            else if (*o.argument)
                desc.add_options()(name.c_str(), po::value<std::string>(), o.help);
            else
                desc.add_options()(name.c_str(), o.help);
        }
        desc.add_options()("scenario", po::value<std::vector<std::string>>());
        return desc;
    }

    Arguments parseArguments(int argc, char **argv)
    {
        Arguments a;
        if (argc < 2)
            throw UsageError("no verb given", "");
        const std::string first = argv[1];
        if (first == "--help" || first == "-h" || first == "help")
        {
            a.help = true;
            if (first == "help" && argc > 2)
            {
                a.verb = argv[2];
                if (!findVerb(a.verb))
                    throw UsageError("unknown verb '" + a.verb + "' (verbs: " + verbList() + ")", "");
            }
            return a;
        }
        if (!first.empty() && first[0] == '-')
            throw UsageError("unknown option '" + first + "' (a verb comes first: " + verbList() + ")", "");
        a.verb = first;
        const VerbHelp *verb = findVerb(a.verb);
        if (!verb)
            throw UsageError("unknown verb '" + a.verb + "' (verbs: " + verbList() + ")", "");

        const std::vector<std::string> words(argv + 2, argv + argc);
        po::positional_options_description positional;
        positional.add("scenario", -1);
        po::variables_map vm;
        try
        {
            namespace style = po::command_line_style;
            po::store(po::command_line_parser(words)
                          .options(optionsOf(*verb))
                          .positional(positional)
                          .style(style::allow_long | style::long_allow_adjacent | style::long_allow_next |
                                 style::allow_short | style::allow_dash_for_short | style::short_allow_next)
                          .run(),
                      vm);
        }
        catch (const po::error &e)
        {
            throw UsageError(std::string(e.what()) + " (for '" + a.verb + "')", a.verb);
        }
        if (vm.count("help"))
        {
            a.help = true;
            return a;
        }
        auto text = [&vm](const char *name) -> std::optional<std::string> {
            if (!vm.count(name))
                return std::nullopt;
            return vm[name].as<std::string>();
        };
        a.planner = text("planner");
        if (auto v = text("time"))
            a.time = parsePositiveDouble("--time", *v, a.verb);
        if (auto v = text("optimize"))
        {
            errno = 0;
            char *end = nullptr;
            const double t = std::strtod(v->c_str(), &end);
            if (v->empty() || *end != '\0' || errno != 0 || !std::isfinite(t) || t < 0.0 ||
                t > tools::ScenarioLimits::maxTimeLimit)
                throw UsageError("--optimize expects a number of seconds from 0 to " +
                                     number(tools::ScenarioLimits::maxTimeLimit) + ", not '" + *v + "'",
                                 a.verb);
            a.optimize = t;
        }
        if (auto v = text("path-step"))
        {
            errno = 0;
            char *end = nullptr;
            const double step = std::strtod(v->c_str(), &end);
            if (v->empty() || *end != '\0' || errno != 0 || !std::isfinite(step) || !(step > 0.0) || step > 10.0)
                throw UsageError("--path-step expects a configuration distance above 0 and at most 10, not '" + *v + "'",
                                 a.verb);
            a.pathStep = step;
        }
        if (auto v = text("seed"))
        {
            const std::optional<unsigned int> seed = tools::parseSeed(*v);
            if (!seed)
                throw UsageError("--seed expects an integer between 1 and " +
                                     std::to_string(tools::ScenarioLimits::maxSeed) +
                                     " (decimal digits, no sign, no leading zero), not '" + *v + "'",
                                 a.verb);
            a.seed = *seed;
        }
        if (auto v = text("output"))
        {
            if (v->empty())
                throw UsageError("option '--output' expects a directory", a.verb);
            a.output = *v;
        }
        if (auto v = text("runs"))
            a.runs = static_cast<unsigned int>(parsePositiveInteger("--runs", *v, a.verb, tools::ScenarioLimits::maxRuns));
        a.guidance = text("guidance");
        if (auto v = text("snapshot"))
            a.snapshot = static_cast<unsigned int>(parsePositiveInteger("--snapshot", *v, a.verb, 1000));
        a.plots = !vm.count("no-plots");
        a.verbose = vm.count("verbose") > 0;
        if (vm.count("plugin-path"))
            for (const std::string &dir : vm["plugin-path"].as<std::vector<std::string>>())
            {
                if (dir.empty())
                    throw UsageError("option '--plugin-path' expects a directory", a.verb);
                a.pluginPath.push_back(dir);
            }

        const std::vector<std::string> scenarios =
            vm.count("scenario") ? vm["scenario"].as<std::vector<std::string>>() : std::vector<std::string>();
        if (!verb->takesScenario)
        {
            if (!scenarios.empty())
                throw UsageError("'" + a.verb + "' takes no SCENARIO file, got '" + scenarios.front() + "'", a.verb);
            return a;
        }
        if (scenarios.empty())
            throw UsageError("'" + a.verb + "' needs a SCENARIO file", a.verb);
        if (a.verb == "view" && scenarios.size() == 2)
        {
            a.scenario = scenarios[0];
            a.pathFile = scenarios[1];
            return a;
        }
        if (scenarios.size() > 1)
            throw UsageError("'" + a.verb + "' takes one SCENARIO file, got '" + scenarios[0] + "' and '" +
                                 scenarios[1] + "'",
                             a.verb);
        a.scenario = scenarios[0];
        return a;
    }

    // ------------------------------------------------------------------ verbs

    std::string outputDirectory(const Arguments &a, const tools::Scenario &scenario)
    {
        std::string dir = a.output ? *a.output : scenario.output;
        if (dir.empty())
            dir = ".";
        fs::create_directories(dir);
        return dir;
    }

    std::string joinPath(const std::string &dir, const std::string &file)
    {
        return (fs::path(dir) / file).string();
    }

    std::string number(double v, int precision)
    {
        if (!std::isfinite(v))
            return "null";
        std::ostringstream out;
        out << std::setprecision(precision) << v;
        return out.str();
    }

    /** Configurations of a geometric path on a GraphStateSpace (or any ConfigurationStateSpace). */
    void writeGeometricPathJson(std::ostream &out, const ompl::geometric::PathGeometric &path,
                                const tools::PlannerSpec &spec, bool exact)
    {
        const auto *cs = dynamic_cast<const spaces::ConfigurationStateSpace *>(
            path.getSpaceInformation()->getStateSpace().get());
        const auto *gs = dynamic_cast<const graph::GraphStateSpace *>(cs);
        if (!cs)
            throw std::runtime_error("the solution path of '" + spec.name + "' is not on a configuration space");
        out << "{\"planner\": " << tools::jsonString(spec.name) << ", \"type\": " << tools::jsonString(spec.type)
            << ", \"exact\": " << (exact ? "true" : "false") << ", \"states\": [";
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const ompl::base::State *s = path.getState(i);
            const auto q = cs->configuration(s);
            out << (i ? ",\n  " : "\n  ") << "{\"q\": [";
            for (Eigen::Index k = 0; k < q.size(); ++k)
                out << (k ? ", " : "") << number(q[k], 15);
            out << "]";
            if (gs)
            {
                const int g = gs->graphStateOf(s);
                out << ", \"graph_state\": " << (g >= 0 ? tools::jsonString(gs->graph().state(g).name) : "null");
            }
            out << "}";
        }
        out << "\n]}\n";
    }

    /** plan's default --path-step: about 4 mm of gripper motion on the UR5-like arm, 4 mm of a foot of
        the humanoid (the path checker of the tests allows 1 cm between consecutive states). */
    constexpr double defaultPathStep = 0.005;

    int runPlan(const Arguments &a, tools::ScenarioWorld &world)
    {
        const tools::Scenario &scenario = world.scenario();
        if (scenario.planners.empty())
            throw tools::ScenarioError(scenario.file + ": the scenario has no planner");
        const tools::PlannerSpec *spec = &scenario.planners.front();
        if (a.planner)
        {
            spec = nullptr;
            std::string names;
            for (const tools::PlannerSpec &p : scenario.planners)
            {
                names += (names.empty() ? "" : ", ") + p.name;
                if (p.name == *a.planner)
                    spec = &p;
            }
            if (!spec)
                throw UsageError("--planner '" + *a.planner + "': " + scenario.file + " has no such planner (it has " +
                                     names + ")",
                                 a.verb);
        }
        const double timeLimit = a.time.value_or(scenario.timeLimit);
        const std::string dir = outputDirectory(a, scenario);

        const tools::ManipulationProblem problem = world.problem(spec->graph);
        ompl::geometric::SimpleSetupPtr ss = tools::makeGraphSetup(problem);
        ompl::base::PlannerPtr planner = tools::makePlanner(*spec, ss->getSpaceInformation(), scenario.file);
        ss->setPlanner(planner);
        ss->setup();

        std::cout << "scenario " << scenario.name << ": planner " << spec->name << " (" << spec->type << ", graph "
                  << affordance::guidanceName(spec->graph) << "), time limit " << timeLimit << " s, seed "
                  << ompl::RNG::getSeed() << std::endl;
        const ompl::base::PlannerStatus status = ss->solve(timeLimit);
        const bool exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION && ss->haveExactSolutionPath();
        std::cout << "status: " << status.asString() << "\ntime: " << std::fixed << std::setprecision(3)
                  << ss->getLastPlanComputationTime() << " s" << std::defaultfloat << std::endl;

        const std::string file = joinPath(dir, scenario.name + "_path.json");
        auto mrrt = std::dynamic_pointer_cast<planners::MRRT>(planner);
        if (mrrt)
        {
            std::cout << "roadmap: " << mrrt->nodeCount() << " nodes in " << mrrt->componentCount()
                      << " connected component(s)\n";
            mrrt->printTransitionStatistics(std::cout);
        }
        if (mrrt && mrrt->manipulationPath() && exact)
        {
            const planners::ManipulationPath &raw = *mrrt->manipulationPath();
            std::cout << "manipulation path: " << raw.segments().size() << " segment(s), length " << raw.length()
                      << "\n";
            raw.printSummary(std::cout);
            const double optimizeTime = a.optimize.value_or(scenario.optimizeTime);
            planners::PathOptimizationStatistics stats;
            planners::ManipulationPath path = raw;
            if (optimizeTime > 0.0)
            {
                planners::ManipulationPathOptimizer optimizer(ss->getSpaceInformation());
                path = optimizer.optimize(raw, optimizeTime, &stats);
                std::cout << "optimized path: " << path.segments().size() << " segment(s), length " << path.length()
                          << " (raw " << raw.length() << ", ratio " << std::setprecision(3)
                          << (path.length() > 0.0 ? raw.length() / path.length() : 1.0) << std::defaultfloat
                          << std::setprecision(6) << "), " << stats.shortcuts << " shortcut(s), " << stats.partialShortcuts
                          << " partial, " << stats.merges << " merge(s) in " << stats.attempts << " attempt(s), "
                          << std::fixed << std::setprecision(3) << stats.seconds << " s" << std::defaultfloat
                          << std::setprecision(6) << "\n";
                path.printSummary(std::cout);
            }
            const auto ips = path.interpolationPoints();
            const double straight =
                ips.empty() ? 0.0 : path.space()->configurationSpace().distance(ips.front().q, ips.back().q);
            std::cout << "straight configuration distance from start to goal: " << straight << "\n";
            // The file: the optimized path as ManipulationPath::writeJson writes it, with the raw path and
            // the optimization's figures as two more members.
            std::ostringstream optimizedJson, rawJson;
            const double pathStep = a.pathStep.value_or(defaultPathStep);
            path.writeJson(optimizedJson, pathStep);
            raw.writeJson(rawJson, pathStep);
            std::string text = optimizedJson.str();
            const std::size_t close = text.rfind('}');
            std::ostringstream extra;
            // (No time in the file: a seed reproduces the file, see `plan` in README.)
            extra << std::setprecision(10) << ",\n  \"optimization\": {\"budget_s\": " << optimizeTime
                  << ", \"interrupted\": " << (stats.interrupted ? "true" : "false") << ", \"raw_length\": " << raw.length()
                  << ", \"length\": " << path.length() << ", \"straight_distance\": " << straight
                  << ", \"shortcuts\": " << stats.shortcuts << ", \"partial_shortcuts\": " << stats.partialShortcuts
                  << ", \"merges\": " << stats.merges << ", \"attempts\": " << stats.attempts << "},\n  \"raw\": ";
            std::string rawText = rawJson.str();
            while (!rawText.empty() && rawText.back() == '\n')
                rawText.pop_back();
            // text up to its closing brace ends with the "states" list; the two members follow it.
            text.erase(close);
            while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
                text.pop_back();
            text += extra.str() + rawText + "\n}\n";
            std::ofstream out(file);
            out << text;
            if (!out)
                throw std::runtime_error("cannot write '" + file + "'");
            std::cout << "path written to " << file << " (densified every " << pathStep << ")"
                      << std::endl;
            std::cout << "view: ompl-manip view " << scenario.file << " " << fs::absolute(file).string() << std::endl;

            // The trajectory: URDF velocity limits, the scenario's acceleration limit.
            const planners::TimingLimits limits = planners::TimingLimits::fromDevice(
                *problem.device, scenario.timing.acceleration, scenario.timing.velocity);
            const planners::Trajectory trajectory = planners::timeParameterize(path, limits, problem.collisionStep);
            double peakV = 0.0, peakA = 0.0;
            trajectory.peakRatios(peakV, peakA);
            const std::string trajectoryBase = joinPath(dir, scenario.name + "_trajectory");
            std::ofstream tj(trajectoryBase + ".json"), tc(trajectoryBase + ".csv");
            trajectory.writeJson(tj, scenario.timing.period, path.space()->graph());
            trajectory.writeCsv(tc, scenario.timing.period, path.space()->graph());
            if (!tj || !tc)
                throw std::runtime_error("cannot write '" + trajectoryBase + ".json' or '.csv'");
            std::cout << "trajectory: " << std::fixed << std::setprecision(3) << trajectory.duration() << " s, "
                      << trajectory.stops().size() << " stops, peak velocity " << std::setprecision(3) << peakV
                      << " and acceleration " << peakA << " of their limits" << std::defaultfloat << std::setprecision(6)
                      << ", written to " << trajectoryBase << ".json and .csv (every " << scenario.timing.period
                      << " s)" << std::endl;
        }
        else if (exact)
        {
            // Other planners: OMPL's simplifier under the same budget, as `benchmark` does.
            const double optimizeTime = a.optimize.value_or(scenario.optimizeTime);
            if (optimizeTime > 0.0)
            {
                const double before = ss->getSolutionPath().length();
                ompl::geometric::PathSimplifier simplifier(ss->getSpaceInformation(), ss->getGoal());
                simplifier.simplify(ss->getSolutionPath(), ompl::base::timedPlannerTerminationCondition(optimizeTime), false);
                std::cout << "simplified path (PathSimplifier, " << optimizeTime << " s): length " << before << " -> "
                          << ss->getSolutionPath().length() << "\n";
            }
            const ompl::geometric::PathGeometric &path = ss->getSolutionPath();
            std::cout << "path: " << path.getStateCount() << " states, length " << path.length() << "\n";
            std::ofstream out(file);
            writeGeometricPathJson(out, path, *spec, exact);
            if (!out)
                throw std::runtime_error("cannot write '" + file + "'");
            std::cout << "path written to " << file << std::endl;
        }
        else
            std::cout << "no exact solution: no path written" << std::endl;
        return exact ? 0 : 1;
    }

    int runBenchmark(const Arguments &a, tools::ScenarioWorld &world)
    {
        tools::BenchmarkOptions options;
        options.runs = a.runs;
        options.timeLimit = a.time;
        options.optimizeTime = a.optimize;
        options.outputDirectory = outputDirectory(a, world.scenario());
        options.progress = &std::cerr;
        tools::BenchmarkRunner runner(world, options);
        const tools::BenchmarkResult result = runner.run();

        // The database and the plot, from the log (the library starts no process).
        const std::string base = (fs::path(options.outputDirectory) / world.scenario().name).string();
        std::string database, plot;
        if (cli::writeStatisticsDatabase({result.log}, base + ".db", std::cerr))
        {
            database = base + ".db";
            if (a.plots && cli::runPlotScript(database, {"--nodes", "--output", base + ".png"}, {base + ".png"}, std::cerr))
                plot = base + ".png";
        }

        std::size_t width = 8;
        for (const auto &p : result.planners)
            width = std::max(width, p.planner.size() + 2);
        std::cout << std::left << std::setw(int(width)) << "planner" << std::right << std::setw(6) << "runs"
                  << std::setw(9) << "success" << std::setw(11) << "median s" << std::setw(11) << "mean s"
                  << std::setw(12) << "mean nodes" << std::setw(10) << "length" << std::setw(10) << "optim."
                  << std::setw(10) << "optim. s" << "\n";
        for (const auto &p : result.planners)
            std::cout << std::left << std::setw(int(width)) << p.planner << std::right << std::setw(6) << p.runs
                      << std::fixed << std::setprecision(2) << std::setw(9) << p.success << std::setprecision(4)
                      << std::setw(11) << p.medianTime << std::setw(11) << p.meanTime << std::setprecision(1)
                      << std::setw(12) << p.meanNodes << std::setprecision(2) << std::setw(10) << p.medianLength
                      << std::setw(10) << p.medianOptimizedLength << std::setprecision(3) << std::setw(10)
                      << p.medianOptimizeTime << std::defaultfloat << "\n";
        std::cout << "(" << result.runs << " runs of at most " << result.timeLimit << " s per planner, seed "
                  << result.seed << ". success: fraction of runs with an exact solution; median s, mean s:\n"
                     " solve time over all runs, an unsolved run counting with the time it was given; mean nodes:\n"
                     " graph_states, the vertices of the planner's getPlannerData; length, optim., optim. s: medians over\n"
                     " the solved runs of the solution length, the optimized (simplified) length and the optimization\n"
                     " time, --optimize " << result.optimizeTime << " s)\n";
        std::cout << "log: " << result.log << "\n";
        std::cout << "database: " << (database.empty() ? std::string("(not written)") : database) << "\n";
        std::cout << "plot: " << (plot.empty() ? std::string("(not written)") : plot) << "\n";
        std::cout << "json: " << result.jsonFile << "\n";
        std::cout << result.json() << std::endl;
        return 0;
    }

    int runView(const Arguments &a, tools::ScenarioWorld &world)
    {
        const std::string dir = a.output ? *a.output : joinPath(outputDirectory(a, world.scenario()), "view");
        std::vector<tools::ViewerState> states;
        if (a.pathFile)
            states = tools::readPathStates(*a.pathFile, world.device()->configurationSpace().nq());
        tools::ViewerOptions options;
        options.outputDirectory = dir;
        const std::string page = tools::writeViewer(world, states, options);
        std::cout << "view: " << fs::absolute(page).string() << " ("
                  << (a.pathFile ? std::to_string(states.size()) + " states of " + *a.pathFile : std::string("start and goal"))
                  << ")" << std::endl;
        if (a.snapshot)
        {
            const unsigned int n = *a.snapshot;
            const std::size_t frames = std::max<std::size_t>(1, std::min<std::size_t>(states.empty() ? 2 : states.size(), 2000));
            for (unsigned int k = 0; k < n; ++k)
            {
                const std::size_t frame = n == 1 ? 0 : k * (frames - 1) / (n - 1);
                const std::string png = joinPath(dir, "frame_" + std::to_string(k) + ".png");
                if (!cli::renderPage(fs::absolute(page).string() + "?frame=" + std::to_string(frame), png, std::cerr))
                    return 1;
                std::cout << "snapshot: " << png << " (frame " << frame << ")" << std::endl;
            }
            // The same frames side by side in one picture.
            const std::string strip = joinPath(dir, "strip.png");
            if (!cli::renderPage(fs::absolute(page).string() + "?strip=" + std::to_string(n), strip, std::cerr,
                                 static_cast<int>(std::min(2400u, 320 * n)), 320))
                return 1;
            std::cout << "strip: " << strip << " (" << n << " frames)" << std::endl;
        }
        return 0;
    }

    int runGraph(const Arguments &a, tools::ScenarioWorld &world)
    {
        const tools::Scenario &scenario = world.scenario();
        std::vector<affordance::Guidance> guidances;
        if (a.guidance)
        {
            if (*a.guidance == "all")
                guidances = {affordance::Guidance::None, affordance::Guidance::States, affordance::Guidance::Waypoints};
            else
            {
                try
                {
                    guidances.push_back(affordance::guidanceFromName(*a.guidance));
                }
                catch (const std::invalid_argument &)
                {
                    throw UsageError("--guidance expects none, states, waypoint or all, not '" + *a.guidance + "'",
                                     a.verb);
                }
            }
        }
        else
        {
            for (const tools::PlannerSpec &p : scenario.planners)
                if (std::find(guidances.begin(), guidances.end(), p.graph) == guidances.end())
                    guidances.push_back(p.graph);
            if (guidances.empty())
                guidances.push_back(affordance::Guidance::Waypoints);
        }
        const std::string dir = outputDirectory(a, scenario);
        const std::optional<std::string> dot = cli::findProgram("dot");
        for (affordance::Guidance g : guidances)
        {
            const tools::ManipulationProblem problem = world.problem(g);
            const graph::ConstraintGraph &cg = *problem.graph;
            const std::string stem = joinPath(dir, scenario.name + "_" + affordance::guidanceName(g));
            const std::string dotFile = stem + ".dot", pngFile = stem + ".png";
            {
                std::ofstream out(dotFile);
                cg.writeDot(out);
                if (!out)
                    throw std::runtime_error("cannot write '" + dotFile + "'");
            }
            std::size_t waypointStates = 0, internal = 0, crossed = 0, waypoint = 0;
            for (std::size_t i = 0; i < cg.stateCount(); ++i)
                waypointStates += cg.state(static_cast<int>(i)).waypoint;
            for (std::size_t i = 0; i < cg.transitionCount(); ++i)
            {
                const graph::GraphTransition &t = cg.transition(static_cast<int>(i));
                internal += t.internal;
                crossed += t.isCrossedFoliation();
                waypoint += t.isWaypoint();
            }
            std::cout << "graph " << affordance::guidanceName(g) << ": " << cg.stateCount() << " states, "
                      << cg.transitionCount() << " transitions (" << waypointStates << " way-point states; "
                      << waypoint << " way-point, " << internal << " internal, " << crossed
                      << " crossed-foliation transitions)\n";
            std::cout << "  " << dotFile << "\n";
            if (!dot)
                std::cout << "  (Graphviz 'dot' not found: no PNG drawn)\n";
            else
            {
                fs::remove(pngFile);
                std::string error;
                if (cli::runProgram({*dot, "-Tpng", dotFile, "-o", pngFile}, &error) != 0 || !fs::exists(pngFile))
                    std::cout << "  (dot -Tpng failed: no PNG drawn)\n";
                else
                    std::cout << "  " << pngFile << "\n";
            }
            std::cout << std::flush;
        }
        return 0;
    }

    /** While it is installed, OMPL's warnings and errors are kept (and printed as usual): while a
        scenario is loaded, any of them is an error of the program (a seed OMPL could not apply, a
        parameter it refused), never a line on stderr followed by exit status 0. */
    class OmplLogCapture : public ompl::msg::OutputHandler
    {
    public:
        OmplLogCapture() : previous_(ompl::msg::getOutputHandler())
        {
            ompl::msg::useOutputHandler(this);
        }
        ~OmplLogCapture() override
        {
            release();
        }
        OmplLogCapture(const OmplLogCapture &) = delete;
        OmplLogCapture &operator=(const OmplLogCapture &) = delete;

        void log(const std::string &text, ompl::msg::LogLevel level, const char *filename, int line) override
        {
            if (level >= ompl::msg::LOG_WARN && level != ompl::msg::LOG_NONE && messages_.empty())
                messages_.push_back(text);
            if (previous_)
                previous_->log(text, level, filename, line);
        }
        /** Restore the handler that was in place. */
        void release()
        {
            if (installed_)
                ompl::msg::useOutputHandler(previous_);
            installed_ = false;
        }
        const std::vector<std::string> &messages() const
        {
            return messages_;
        }

    private:
        ompl::msg::OutputHandler *previous_;
        bool installed_{true};
        std::vector<std::string> messages_;
    };

    /** The plugins of --plugin-path, after those of the default search path (which the registry
        loads when it is first used). */
    void loadPluginPath(const Arguments &a)
    {
        tools::PlannerRegistry &registry = tools::PlannerRegistry::instance();
        for (const std::string &dir : a.pluginPath)
            registry.loadPlugins(dir, true, "--plugin-path");
    }

    int runPlanners(const Arguments &a)
    {
        loadPluginPath(a);
        const tools::PlannerRegistry &registry = tools::PlannerRegistry::instance();
        tools::printPlannerDescriptions(std::cout, registry.describe());
        std::cout << "\nplugin directories searched:\n";
        for (const tools::PluginSearchDirectory &d : registry.searchedDirectories())
            std::cout << "  " << d.path << " (" << d.source << (d.found ? "" : ", absent") << ")\n";
        std::cout << "plugins loaded:\n";
        for (const tools::LoadedPlugin &p : registry.loadedPlugins())
        {
            std::cout << "  " << p.file << " (ompl_manip " << p.version << "):";
            for (const std::string &type : p.plannerTypes)
                std::cout << " " << type;
            std::cout << "\n";
        }
        return 0;
    }

    int run(const Arguments &a)
    {
        ompl::msg::setLogLevel(a.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
        if (a.verb == "planners")
            return runPlanners(a);
        std::error_code ec;
        if (!fs::is_regular_file(a.scenario, ec))
            throw tools::ScenarioError("scenario file '" + a.scenario + "' not found");
        OmplLogCapture capture;
        // The file is read once (loadScenario builds nothing random), then ompl::RNG is seeded before
        // anything random exists: each OMPL planner or sampler draws its own seed from ompl::RNG when
        // it is made, and ompl::RNG::setSeed only takes effect before the first one.
        loadPluginPath(a);
        tools::Scenario scenario = tools::loadScenario(a.scenario);
        const std::string file = scenario.file;
        const unsigned int seed = a.seed ? *a.seed : scenario.seed;
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
        if (ompl::RNG::getSeed() != seed)
            throw tools::ScenarioError((a.seed ? std::string("--seed") : file + ": seed") + ": the seed \"" +
                                       std::to_string(seed) +
                                       "\" could not be applied: OMPL's random number generation had already started (its seed is " +
                                       std::to_string(ompl::RNG::getSeed()) + ")");
        tools::ScenarioWorld world(std::move(scenario));
        capture.release();
        if (!capture.messages().empty())
            throw tools::ScenarioError(file + ": OMPL reported, while the scenario was loaded: " +
                                       capture.messages().front());
        if (a.verb == "plan")
            return runPlan(a, world);
        if (a.verb == "benchmark")
            return runBenchmark(a, world);
        if (a.verb == "view")
            return runView(a, world);
        return runGraph(a, world);
    }

    /** An error message on one line (line breaks of nested messages become "; "). */
    std::string oneLine(std::string message)
    {
        while (!message.empty() && (message.back() == '\n' || message.back() == '\r'))
            message.pop_back();
        std::string out;
        for (char c : message)
            if (c == '\n')
                out += "; ";
            else if (c != '\r')
                out += c;
        return out;
    }
}  // namespace

int main(int argc, char **argv)
{
    Arguments arguments;
    try
    {
        arguments = parseArguments(argc, argv);
        if (arguments.help)
        {
            if (const VerbHelp *v = findVerb(arguments.verb))
                printVerbHelp(std::cout, *v);
            else
                printProgramHelp(std::cout);
            return 0;
        }
        return run(arguments);
    }
    catch (const UsageError &e)
    {
        std::cerr << program << ": " << oneLine(e.what()) << " (see '" << program << (e.verb.empty() ? "" : " " + e.verb)
                  << " --help')" << std::endl;
    }
    catch (const tools::ScenarioError &e)
    {
        std::cerr << program << ": " << oneLine(e.what()) << std::endl;
    }
    catch (const affordance::DocumentationError &e)
    {
        std::cerr << program << ": " << oneLine(e.what()) << std::endl;
    }
    catch (const std::exception &e)
    {
        std::cerr << program << ": " << oneLine(e.what()) << std::endl;
    }
    return 2;
}
