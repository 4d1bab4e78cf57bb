#include "ompl_manip/tools/Scenario.h"

#include "ompl_manip/collision/CollisionChecker.h"
#include "ompl_manip/model/UrdfLoader.h"
#include "ompl_manip/planners/ContinuousRRT.h"
#include "ompl_manip/planners/Interruptible.h"
#include "ompl_manip/planners/MRRT.h"

#include <ompl/base/GenericParam.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
// GCC 12's libstdc++ <regex> trips -Wmaybe-uninitialized in its own std::function moves (a known
// false positive under optimization and the sanitizers); silence it for that header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <regex>
#pragma GCC diagnostic pop
#include <set>
#include <sstream>

namespace ompl_manip
{
    namespace tools
    {
        namespace
        {
            namespace fs = std::filesystem;

            /** Tolerance of the checks on the start and goal configurations (the solver's ε). */
            constexpr double configurationTolerance = 1e-4;
            /** How far a pose may leave the plane of a planar root joint (m, and rotation matrix entries). */
            constexpr double planarTolerance = 1e-6;
            /** Longest value quoted in a message. */
            constexpr std::size_t maxQuotedValue = 120;

            std::string join(const std::vector<std::string> &items, const std::string &separator = ", ")
            {
                std::string out;
                for (std::size_t i = 0; i < items.size(); ++i)
                    out += (i ? separator : "") + items[i];
                return out;
            }

            std::string number(double x)
            {
                std::ostringstream out;
                out << std::setprecision(10) << x;
                return out.str();
            }

            std::string vectorText(const Eigen::VectorXd &v)
            {
                std::string out = "[";
                for (int i = 0; i < v.size(); ++i)
                    out += (i ? ", " : "") + number(v[i]);
                return out + "]";
            }

            /** "{xyz: [x, y, z], rpy: [r, p, y]}" (URDF roll-pitch-yaw). */
            std::string poseText(const model::Transform &T)
            {
                const Eigen::Vector3d ypr = T.R.eulerAngles(2, 1, 0);
                Eigen::Vector3d rpy(ypr[2], ypr[1], ypr[0]);
                for (int i = 0; i < 3; ++i)
                    if (std::abs(rpy[i]) < 1e-12)
                        rpy[i] = 0.0;
                return "{xyz: " + vectorText(T.p) + ", rpy: " + vectorText(rpy) + "}";
            }

            /** `<file>: <key>: <what> "<value>": <hint> (line <n>)`; empty parts are left out. */
            std::string formatError(const std::string &file, const std::string &key, const std::string &what,
                                    const std::optional<std::string> &value, const std::string &hint, int line)
            {
                std::string msg;
                if (!file.empty())
                    msg += file + ": ";
                if (!key.empty())
                    msg += key + ": ";
                msg += what;
                if (value)
                {
                    std::string v = *value;
                    if (v.size() > maxQuotedValue)
                        v = v.substr(0, maxQuotedValue - 3) + "...";
                    msg += " \"" + v + "\"";
                }
                if (!hint.empty())
                    msg += ": " + hint;
                if (line > 0)
                    msg += " (line " + std::to_string(line) + ")";
                return msg;
            }

            /** The line of a key path, or of the nearest enclosing key that has one. */
            int lineOf(const std::map<std::string, int> &lines, std::string key)
            {
                while (!key.empty())
                {
                    auto it = lines.find(key);
                    if (it != lines.end())
                        return it->second;
                    const std::size_t cut = key.find_last_of(".[");
                    if (cut == std::string::npos)
                        break;
                    key.resize(cut);
                }
                return -1;
            }

            bool validIdentifier(const std::string &name, bool planner)
            {
                if (name.empty() || name.size() > ScenarioLimits::maxNameLength)
                    return false;
                for (char c : name)
                {
                    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                                    (planner && (c == '.' || c == '+'));
                    if (!ok)
                        return false;
                }
                return true;
            }

            std::string trim(const std::string &s)
            {
                const auto b = s.find_first_not_of(" \t");
                if (b == std::string::npos)
                    return "";
                const auto e = s.find_last_not_of(" \t");
                return s.substr(b, e - b + 1);
            }

            /** "g > h" → (g, h); empty strings if the text is not of that form. */
            std::pair<std::string, std::string> splitGrasp(const std::string &text)
            {
                const auto gt = text.find('>');
                if (gt == std::string::npos || text.find('>', gt + 1) != std::string::npos)
                    return {};
                return {trim(text.substr(0, gt)), trim(text.substr(gt + 1))};
            }

            // ------------------------------------------------------------------------- the planners

            struct PlannerType
            {
                const char *name;
                std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)> create;
            };

            template <typename P>
            ompl::base::PlannerPtr make(const ompl::base::SpaceInformationPtr &si)
            {
                return std::make_shared<P>(si);
            }

            const std::vector<PlannerType> &plannerTable()
            {
                static const std::vector<PlannerType> table = {
                    {"MRRT", make<planners::MRRT>},
                    // Stock planners see ompl_manip's projections and walks stop when their time is up
                    // (planners/Interruptible.h): RRTConnect's connect loop does not poll it itself.
                    {"RRTConnect", make<planners::Interruptible<ompl::geometric::RRTConnect>>},
                    {"RRT", make<planners::Interruptible<ompl::geometric::RRT>>},
                    {"BiTRRT", make<planners::Interruptible<ompl::geometric::BiTRRT>>},
                    {"KPIECE1", make<planners::Interruptible<ompl::geometric::KPIECE1>>},
                    {"PRM", make<planners::Interruptible<ompl::geometric::PRM>>},
                    {"LazyPRM", make<planners::Interruptible<ompl::geometric::LazyPRM>>},
                    {"EST", make<planners::Interruptible<ompl::geometric::EST>>},
                    {"ContinuousRRT", make<planners::ContinuousRRT>},
                };
                return table;
            }

            ompl::base::PlannerPtr createPlanner(const std::string &type, const ompl::base::SpaceInformationPtr &si)
            {
                for (const auto &t : plannerTable())
                    if (type == t.name)
                        return t.create(si);
                return nullptr;
            }

            template <typename T>
            bool isParam(const ompl::base::GenericParamPtr &p)
            {
                return dynamic_cast<const ompl::base::SpecificParam<T> *>(p.get()) != nullptr;
            }

            /** The value in the form OMPL's parameter of that type reads, or an explanation in `why`. */
            std::optional<std::string> normalizeValue(const ompl::base::GenericParamPtr &param, const std::string &value,
                                                      std::string &why)
            {
                const char *begin = value.c_str();
                char *end = nullptr;
                if (isParam<bool>(param))
                {
                    std::string v = value;
                    std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
                    if (v == "true" || v == "yes" || v == "on" || v == "1")
                        return std::string("1");
                    if (v == "false" || v == "no" || v == "off" || v == "0")
                        return std::string("0");
                    why = "expected true or false";
                    return std::nullopt;
                }
                if (isParam<double>(param) || isParam<float>(param) || isParam<long double>(param))
                {
                    errno = 0;
                    const double x = std::strtod(begin, &end);
                    if (value.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(x))
                    {
                        why = "expected a finite number";
                        return std::nullopt;
                    }
                    return value;
                }
                if (isParam<int>(param) || isParam<long>(param) || isParam<long long>(param))
                {
                    errno = 0;
                    const long long x = std::strtoll(begin, &end, 10);
                    if (value.empty() || *end != '\0' || errno == ERANGE ||
                        (isParam<int>(param) && (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())))
                    {
                        why = "expected an integer";
                        return std::nullopt;
                    }
                    return value;
                }
                if (isParam<unsigned int>(param) || isParam<unsigned long>(param) || isParam<unsigned long long>(param))
                {
                    errno = 0;
                    const unsigned long long x = std::strtoull(begin, &end, 10);
                    if (value.empty() || value.find('-') != std::string::npos || *end != '\0' || errno == ERANGE ||
                        (isParam<unsigned int>(param) && x > std::numeric_limits<unsigned int>::max()))
                    {
                        why = "expected a non-negative integer";
                        return std::nullopt;
                    }
                    return value;
                }
                if (isParam<char>(param) && value.size() != 1)
                {
                    why = "expected one character";
                    return std::nullopt;
                }
                return value;
            }

            /** A number against its parameter's range suggestion "lo:step:hi": refused below 0 when lo is
                0 (a distance, count or probability is never negative), above 1 when the range is 0 to 1
                (a fraction). Other suggestions are only suggestions. */
            bool withinSuggestion(const ompl::base::GenericParamPtr &param, const std::string &value, std::string &why)
            {
                const bool numeric = isParam<double>(param) || isParam<float>(param) || isParam<long double>(param) ||
                                     isParam<int>(param) || isParam<long>(param) || isParam<long long>(param);
                if (!numeric)
                    return true;
                const std::string range = param->getRangeSuggestion();
                const auto c1 = range.find(':'), c2 = range.rfind(':');
                if (c1 == std::string::npos || c1 == c2)
                    return true;
                char *end = nullptr;
                const std::string loText = range.substr(0, c1), hiText = range.substr(c2 + 1);
                const double lo = std::strtod(loText.c_str(), &end);
                if (loText.empty() || *end != '\0')
                    return true;
                const double hi = std::strtod(hiText.c_str(), &end);
                const bool hiOk = !hiText.empty() && *end == '\0';
                const double x = std::strtod(value.c_str(), nullptr);
                if (lo == 0.0 && x < 0.0)
                {
                    why = "expected a number >= 0";
                    return false;
                }
                if (lo == 0.0 && hiOk && hi == 1.0 && x > 1.0)
                {
                    why = "expected a fraction between 0 and 1";
                    return false;
                }
                return true;
            }

            std::vector<std::string> parameterNames(const ompl::base::Planner &planner)
            {
                std::vector<std::string> names;
                planner.params().getParamNames(names);
                std::sort(names.begin(), names.end());
                return names;
            }

            /** Set the spec's parameters on a planner; errors name `file`, the parameter's key path and
                line (from `lines`, may be empty). */
            void applyParameters(ompl::base::Planner &planner, const PlannerSpec &spec, const std::string &file,
                                 const std::map<std::string, int> &lines)
            {
                const std::string base = (spec.key.empty() ? "planner '" + spec.name + "'" : spec.key) + ".parameters";
                const std::string who = "planner '" + spec.name + "' (" + spec.type + ")";
                for (const auto &kv : spec.parameters)
                {
                    const std::string key = base + "." + kv.first;
                    if (!planner.params().hasParam(kv.first))
                    {
                        const auto names = parameterNames(planner);
                        throw ScenarioError(formatError(file, key, who + " has no parameter", kv.first,
                                                        names.empty() ? "it has none" : "its parameters are " + join(names),
                                                        lineOf(lines, key)));
                    }
                    const auto param = planner.params().getParams().at(kv.first);
                    std::string why;
                    const auto value = normalizeValue(param, kv.second, why);
                    bool ok = value.has_value() && withinSuggestion(param, *value, why);
                    if (ok)
                    {
                        try
                        {
                            ok = planner.params().setParam(kv.first, *value);
                            if (!ok)
                                why = "the planner refused it";
                        }
                        catch (const std::exception &e)
                        {
                            ok = false;
                            why = e.what();
                        }
                    }
                    if (!ok)
                    {
                        const std::string range = param->getRangeSuggestion();
                        if (!range.empty())
                            why += " (suggested range " + range + ")";
                        throw ScenarioError(formatError(file, key, who + " rejects the value of '" + kv.first + "'",
                                                        kv.second, why, lineOf(lines, key)));
                    }
                }
            }

            /** A planner-free space to try a scenario's planner parameters on at load time. */
            ompl::base::SpaceInformationPtr probeSpaceInformation()
            {
                auto space = std::make_shared<ompl::base::RealVectorStateSpace>(1);
                space->setBounds(0.0, 1.0);
                return std::make_shared<ompl::base::SpaceInformation>(space);
            }

            // ------------------------------------------------------------------------- the reader

            /** A node as it reads in flow style ("[1, 2]", "{a: b}"), "null", or "" if undefined. */
            std::string describeNode(const YAML::Node &node)
            {
                if (!node.IsDefined())
                    return "";
                if (node.IsNull())
                    return "null";
                if (node.IsScalar())
                    return node.Scalar();
                YAML::Node copy = YAML::Clone(node);
                copy.SetStyle(YAML::EmitterStyle::Flow);
                YAML::Emitter out;
                out.SetMapFormat(YAML::Flow);
                out.SetSeqFormat(YAML::Flow);
                out << copy;
                return out.c_str();
            }

            class Reader
            {
            public:
                Reader(std::string source, fs::path directory, Scenario &scenario)
                  : source_(std::move(source)), directory_(std::move(directory)), scenario_(scenario)
                {
                }

                void read(const YAML::Node &root)
                {
                    Scenario &s = scenario_;
                    if (!root.IsDefined() || root.IsNull())
                        fail(root, "", "the scenario is empty", std::nullopt,
                             "expected a map with name, models, start, goal and planners");
                    checkKeys(root, "", {"name", "models", "disable_collisions", "rules", "graph", "start", "goal",
                                         "planners", "time_limit", "runs", "seed", "output"});
                    s.name = string(required(root, "", "name"), "name");
                    if (!validIdentifier(s.name, false))
                        fail(root["name"], "name", "invalid experiment name", s.name,
                             "use 1 to 100 letters, digits, '_' and '-'");

                    const YAML::Node models = required(root, "", "models");
                    checkSequence(models, "models", true);
                    for (std::size_t i = 0; i < models.size(); ++i)
                        s.models.push_back(readModel(models[i], "models[" + std::to_string(i) + "]"));

                    if (const YAML::Node dc = root["disable_collisions"])
                    {
                        checkSequence(dc, "disable_collisions", false);
                        for (std::size_t i = 0; i < dc.size(); ++i)
                        {
                            const std::string key = "disable_collisions[" + std::to_string(i) + "]";
                            const YAML::Node pair = dc[i];
                            record(pair, key);
                            if (!pair.IsSequence() || pair.size() != 2)
                                fail(pair, key, "expected a pair of link names [a, b], got", describe(pair));
                            const std::string a = string(pair[0], key + "[0]"), b = string(pair[1], key + "[1]");
                            if (a == b)
                                fail(pair, key, "a link cannot be disabled against itself", a);
                            s.disabledCollisions.emplace_back(a, b);
                        }
                    }

                    if (const YAML::Node rules = root["rules"])
                    {
                        checkSequence(rules, "rules", false);
                        for (std::size_t i = 0; i < rules.size(); ++i)
                            s.rules.push_back(readRule(rules[i], "rules[" + std::to_string(i) + "]"));
                    }

                    if (const YAML::Node g = root["graph"])
                    {
                        checkKeys(g, "graph", {"crossed_foliation", "placement_margin", "collision_step",
                                               "max_points_per_unit_length", "lipschitz"});
                        if (const YAML::Node n = g["lipschitz"])
                        {
                            // Only the certain constant is left: `estimate` (a sampled K, no proof
                            // inside a step) was removed once the segment bounds became tighter.
                            const std::string k = string(n, "graph.lipschitz");
                            if (k != "bound")
                                fail(n, "graph.lipschitz",
                                     "expected bound (the only value: every constant is a proven segment bound), got", k);
                        }
                        if (const YAML::Node n = g["crossed_foliation"])
                            s.crossedFoliation = boolean(n, "graph.crossed_foliation");
                        if (const YAML::Node n = g["placement_margin"])
                            s.placementMargin = atMost(n, "graph.placement_margin", positive(n, "graph.placement_margin", true),
                                                       ScenarioLimits::maxPlacementMargin, "m");
                        if (const YAML::Node n = g["collision_step"])
                        {
                            // The lower end relative to the space's extent is checked by ScenarioWorld.
                            s.collisionStep = atMost(n, "graph.collision_step", positive(n, "graph.collision_step", false),
                                                     ScenarioLimits::maxCollisionStep,
                                                     "a configuration-space distance between collision checks");
                        }
                        if (const YAML::Node n = g["max_points_per_unit_length"])
                        {
                            const double x = positive(n, "graph.max_points_per_unit_length", false);
                            if (x < ScenarioLimits::minPointsPerUnitLength)
                                fail(n, "graph.max_points_per_unit_length", "must be at least " +
                                                                                number(ScenarioLimits::minPointsPerUnitLength) +
                                                                                ", got",
                                     describe(n));
                            s.maxPointsPerUnitLength = atMost(n, "graph.max_points_per_unit_length", x,
                                                              ScenarioLimits::maxPointsPerUnitLength, "");
                        }
                    }

                    s.start = readConfiguration(required(root, "", "start"), "start");

                    const YAML::Node goal = required(root, "", "goal");
                    if (goal.IsSequence())
                    {
                        if (goal.size() == 0)
                            fail(goal, "goal", "expected at least one configuration, got", describe(goal));
                        for (std::size_t i = 0; i < goal.size(); ++i)
                        {
                            const std::string key = "goal[" + std::to_string(i) + "]";
                            record(goal[i], key);
                            s.goals.push_back(readConfiguration(goal[i], key));
                        }
                    }
                    else
                        s.goals.push_back(readConfiguration(goal, "goal"));

                    const YAML::Node planners = required(root, "", "planners");
                    checkSequence(planners, "planners", true);
                    std::map<std::string, std::string> plannerKeys;
                    for (std::size_t i = 0; i < planners.size(); ++i)
                    {
                        const std::string key = "planners[" + std::to_string(i) + "]";
                        PlannerSpec p = readPlanner(planners[i], key);
                        auto done = plannerKeys.emplace(p.name, key);
                        if (!done.second)
                            fail(planners[i]["name"], key + ".name", "duplicate planner name", p.name,
                                 "already used by " + done.first->second);
                        s.planners.push_back(std::move(p));
                    }

                    if (const YAML::Node n = root["time_limit"])
                        s.timeLimit = atMost(n, "time_limit", positive(n, "time_limit", false), ScenarioLimits::maxTimeLimit,
                                             "seconds");
                    if (const YAML::Node n = root["runs"])
                        s.runs = static_cast<unsigned int>(integer(n, "runs", 1, ScenarioLimits::maxRuns));
                    if (const YAML::Node n = root["seed"])
                        s.seed = seed(n);
                    if (const YAML::Node n = root["output"])
                        s.output = string(n, "output");
                }

            private:
                [[noreturn]] void fail(const YAML::Node &node, const std::string &key, const std::string &what,
                                       const std::optional<std::string> &value, const std::string &hint = "") const
                {
                    int line = -1;
                    if (node.IsDefined() && !node.Mark().is_null())
                        line = node.Mark().line + 1;
                    if (line <= 0)
                        line = lineOf(scenario_.lines, key);
                    throw ScenarioError(formatError(source_, key, what, value, hint, line));
                }

                static std::string child(const std::string &path, const std::string &key)
                {
                    return path.empty() ? key : path + "." + key;
                }

                static std::string describe(const YAML::Node &node)
                {
                    return describeNode(node);
                }

                static std::string typeName(const YAML::Node &node)
                {
                    if (node.IsNull())
                        return "nothing";
                    if (node.IsSequence())
                        return "a list";
                    if (node.IsMap())
                        return "a map";
                    return "a scalar";
                }

                void record(const YAML::Node &node, const std::string &key)
                {
                    if (node.IsDefined() && !node.Mark().is_null())
                        scenario_.lines[key] = node.Mark().line + 1;
                }

                YAML::Node required(const YAML::Node &map, const std::string &path, const char *key) const
                {
                    const YAML::Node n = map[key];
                    if (!n)
                        fail(map, child(path, key), "required key is missing", std::nullopt);
                    return n;
                }

                /** `node` must be a map whose keys are among `allowed`, each once. */
                void checkKeys(const YAML::Node &node, const std::string &path, std::initializer_list<const char *> allowed)
                {
                    const std::string where = path.empty() ? "the scenario" : path;
                    if (!node.IsMap())
                        fail(node, path, "expected a map, got " + typeName(node), describe(node));
                    std::vector<std::string> names(allowed.begin(), allowed.end());
                    std::set<std::string> seen;
                    for (auto it = node.begin(); it != node.end(); ++it)
                    {
                        if (!it->first.IsScalar())
                            fail(it->first, path, "a key must be a name, got", describe(it->first));
                        const std::string key = it->first.Scalar();
                        if (!seen.insert(key).second)
                            fail(it->first, path, "duplicate key", key);
                        if (std::find(names.begin(), names.end(), key) == names.end())
                            fail(it->first, path, "unknown key", key, "expected " + join(names) + " in " + where);
                        record(it->first, child(path, key));
                    }
                }

                /** A map with arbitrary keys (joint, object or parameter names), each once. */
                void checkNameMap(const YAML::Node &node, const std::string &path)
                {
                    if (!node.IsMap())
                        fail(node, path, "expected a map, got " + typeName(node), describe(node));
                    std::set<std::string> seen;
                    for (auto it = node.begin(); it != node.end(); ++it)
                    {
                        if (!it->first.IsScalar() || it->first.Scalar().empty())
                            fail(it->first, path, "a key must be a name, got", describe(it->first));
                        if (!seen.insert(it->first.Scalar()).second)
                            fail(it->first, path, "duplicate key", it->first.Scalar());
                        record(it->first, child(path, it->first.Scalar()));
                    }
                }

                void checkSequence(const YAML::Node &node, const std::string &path, bool nonEmpty)
                {
                    if (!node.IsSequence())
                        fail(node, path, "expected a list, got " + typeName(node), describe(node));
                    if (nonEmpty && node.size() == 0)
                        fail(node, path, "expected at least one entry, got", describe(node));
                }

                std::string string(const YAML::Node &node, const std::string &key) const
                {
                    if (!node.IsScalar())
                        fail(node, key, "expected a string, got " + typeName(node), describe(node));
                    if (node.Scalar().empty())
                        fail(node, key, "expected a non-empty string, got", node.Scalar());
                    return node.Scalar();
                }

                double real(const YAML::Node &node, const std::string &key) const
                {
                    double x = 0.0;
                    if (!node.IsScalar() || !YAML::convert<double>::decode(node, x))
                        fail(node, key, "expected a number, got" + (node.IsScalar() ? std::string("") : " " + typeName(node)),
                             describe(node));
                    if (!std::isfinite(x))
                        fail(node, key, "expected a finite number, got", describe(node));
                    return x;
                }

                double positive(const YAML::Node &node, const std::string &key, bool zeroAllowed) const
                {
                    const double x = real(node, key);
                    if (zeroAllowed ? x < 0.0 : !(x > 0.0))
                        fail(node, key, zeroAllowed ? "must be >= 0, got" : "must be > 0, got", describe(node));
                    return x;
                }

                /** A decimal integer in [lower, upper]: digits only (an optional '-' if lower < 0), no
                    leading zero, no "0x", "+", exponent or fraction (yaml-cpp would read "0x10" as 16). */
                long long integer(const YAML::Node &node, const std::string &key, long long lower,
                                  unsigned long long upper) const
                {
                    if (!node.IsScalar())
                        fail(node, key, "expected an integer, got " + typeName(node), describe(node));
                    const std::string &text = node.Scalar();
                    const bool negative = !text.empty() && text[0] == '-';
                    const std::string digits = negative ? text.substr(1) : text;
                    const bool ok = !digits.empty() && digits.size() <= 20 &&
                                    digits.find_first_not_of("0123456789") == std::string::npos &&
                                    (digits.size() == 1 || digits[0] != '0');
                    if (!ok)
                        fail(node, key, "expected an integer (decimal digits, no sign, no leading zero), got", text);
                    const std::string range = "must be between " + std::to_string(lower) + " and " + std::to_string(upper) + ", got";
                    if (negative)
                    {
                        if (lower >= 0 || digits.size() > 18 || -std::stoll(digits) < lower)
                            fail(node, key, range, text);
                        return -std::stoll(digits);
                    }
                    errno = 0;
                    const unsigned long long x = std::strtoull(digits.c_str(), nullptr, 10);
                    if (errno == ERANGE || x > upper || (lower > 0 && x < static_cast<unsigned long long>(lower)))
                        fail(node, key, range, text);
                    return static_cast<long long>(x);
                }

                /** Same rule and message as loadScenarioSeed(). */
                unsigned int seed(const YAML::Node &node) const
                {
                    const std::optional<unsigned int> x = node.IsScalar() ? parseSeed(node.Scalar()) : std::nullopt;
                    if (!x)
                        fail(node, "seed",
                             "expected an integer between 1 and " + std::to_string(ScenarioLimits::maxSeed) +
                                 " (decimal digits, no sign, no leading zero), got",
                             node.IsScalar() ? node.Scalar() : describe(node));
                    return *x;
                }

                /** x (read from node) if x <= limit; `unit` completes the message. */
                double atMost(const YAML::Node &node, const std::string &key, double x, double limit,
                              const std::string &unit) const
                {
                    if (!(x <= limit))
                        fail(node, key,
                             "must be at most " + number(limit) + (unit.empty() ? std::string() : " (" + unit + ")") + ", got",
                             describe(node));
                    return x;
                }

                /** A finite number with |x| <= limit. */
                double bounded(const YAML::Node &node, const std::string &key, double limit, const std::string &what) const
                {
                    const double x = real(node, key);
                    if (!(std::abs(x) <= limit))
                        fail(node, key, what + " must lie in [-" + number(limit) + ", " + number(limit) + "], got",
                             describe(node));
                    return x;
                }

                bool boolean(const YAML::Node &node, const std::string &key) const
                {
                    bool b = false;
                    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, b))
                        fail(node, key, "expected true or false, got", describe(node));
                    return b;
                }

                Eigen::VectorXd numbers(const YAML::Node &node, const std::string &key, std::size_t count,
                                        double limit, const std::string &what) const
                {
                    if (!node.IsSequence() || node.size() != count)
                        fail(node, key, "expected a list of " + std::to_string(count) + " numbers, got", describe(node));
                    Eigen::VectorXd v(static_cast<int>(node.size()));
                    for (std::size_t i = 0; i < node.size(); ++i)
                        v[static_cast<int>(i)] = bounded(node[i], key + "[" + std::to_string(i) + "]", limit, what);
                    return v;
                }

                model::Transform pose(const YAML::Node &node, const std::string &key)
                {
                    checkKeys(node, key, {"xyz", "rpy"});
                    Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
                    if (const YAML::Node n = node["xyz"])
                        xyz = numbers(n, key + ".xyz", 3, ScenarioLimits::maxLength, "a coordinate (m)");
                    if (const YAML::Node n = node["rpy"])
                        rpy = numbers(n, key + ".rpy", 3, ScenarioLimits::maxAngle, "an angle (rad)");
                    return model::Transform::fromXyzRpy(xyz, rpy);
                }

                /** An existing file, relative to the scenario's directory; returned absolute. */
                std::string file(const YAML::Node &node, const std::string &key) const
                {
                    const std::string written = string(node, key);
                    fs::path p(written);
                    if (p.is_relative())
                        p = directory_ / p;
                    p = p.lexically_normal();
                    std::error_code ec;
                    if (!fs::exists(p, ec))
                        fail(node, key, "no such file", written, "looked for " + p.string());
                    if (!fs::is_regular_file(p, ec))
                        fail(node, key, "not a regular file", written, "looked for " + p.string());
                    return p.string();
                }

                ModelSpec readModel(const YAML::Node &node, const std::string &path)
                {
                    record(node, path);
                    checkKeys(node, path, {"name", "urdf", "documentation", "root_joint", "pose", "bounds"});
                    ModelSpec m;
                    m.name = string(required(node, path, "name"), path + ".name");
                    if (!validIdentifier(m.name, false))
                        fail(node["name"], path + ".name", "invalid model name", m.name,
                             "use 1 to 100 letters, digits, '_' and '-'");
                    for (const auto &other : scenario_.models)
                        if (other.name == m.name)
                            fail(node["name"], path + ".name", "duplicate model name", m.name);
                    m.urdf = file(required(node, path, "urdf"), path + ".urdf");
                    if (const YAML::Node n = node["documentation"])
                        m.documentation = file(n, path + ".documentation");
                    if (const YAML::Node n = node["root_joint"])
                    {
                        const std::string type = string(n, path + ".root_joint");
                        if (type == "fixed")
                            m.rootJoint = model::JointType::Fixed;
                        else if (type == "planar")
                            m.rootJoint = model::JointType::Planar;
                        else if (type == "floating")
                            m.rootJoint = model::JointType::Floating;
                        else
                            fail(n, path + ".root_joint", "unknown root joint", type, "expected fixed, planar or floating");
                    }
                    if (const YAML::Node n = node["pose"])
                        m.pose = pose(n, path + ".pose");
                    if (const YAML::Node b = node["bounds"])
                    {
                        const std::string key = path + ".bounds";
                        if (m.rootJoint == model::JointType::Fixed)
                            fail(b, key, "bounds apply to planar and floating root joints only; the root joint is",
                                 std::string("fixed"));
                        checkKeys(b, key, {"lower", "upper"});
                        const bool planar = m.rootJoint == model::JointType::Planar;
                        const std::size_t count = planar ? 2 : 3;
                        if (const YAML::Node n = b["lower"])
                            m.lower.head(static_cast<int>(count)) =
                                numbers(n, key + ".lower", count, ScenarioLimits::maxLength, "a bound (m)");
                        if (const YAML::Node n = b["upper"])
                            m.upper.head(static_cast<int>(count)) =
                                numbers(n, key + ".upper", count, ScenarioLimits::maxLength, "a bound (m)");
                        if (planar)
                            m.lower.z() = m.upper.z() = 0.0;
                        for (std::size_t i = 0; i < count; ++i)
                            if (!(m.lower[static_cast<int>(i)] < m.upper[static_cast<int>(i)]))
                                fail(b, key, "each lower bound must be below its upper bound, got",
                                     "lower " + vectorText(m.lower.head(static_cast<int>(count))) + ", upper " +
                                         vectorText(m.upper.head(static_cast<int>(count))));
                    }
                    return m;
                }

                /** std::regex compiles (and matches) by recursion: a pattern's length and group nesting
                    are bounded before it is compiled, so that no pattern can overflow the stack. */
                void checkPatternSize(const YAML::Node &node, const std::string &key, const std::string &pattern) const
                {
                    if (pattern.size() > ScenarioLimits::maxPatternLength)
                        fail(node, key,
                             "regular expression of " + std::to_string(pattern.size()) + " characters (at most " +
                                 std::to_string(ScenarioLimits::maxPatternLength) + ")",
                             pattern);
                    int depth = 0, deepest = 0;
                    bool inClass = false;
                    for (std::size_t i = 0; i < pattern.size(); ++i)
                    {
                        const char c = pattern[i];
                        if (c == '\\')
                            ++i;  // an escaped character, whatever it is
                        else if (inClass)
                            inClass = c != ']';
                        else if (c == '[')
                            inClass = true;  // ECMAScript: the class ends at the first unescaped ']' ("[]" is empty)
                        else if (c == '(')
                            deepest = std::max(deepest, ++depth);
                        else if (c == ')' && depth > 0)
                            --depth;
                    }
                    if (deepest > ScenarioLimits::maxPatternNesting)
                        fail(node, key,
                             "regular expression with " + std::to_string(deepest) + " nested groups (at most " +
                                 std::to_string(ScenarioLimits::maxPatternNesting) + ")",
                             pattern);
                }

                affordance::Rule readRule(const YAML::Node &node, const std::string &path)
                {
                    record(node, path);
                    checkKeys(node, path, {"gripper", "handle", "allow"});
                    affordance::Rule r;
                    for (const char *field : {"gripper", "handle"})
                        if (const YAML::Node n = node[field])
                        {
                            const std::string key = path + "." + field;
                            const std::string pattern = string(n, key);
                            checkPatternSize(n, key, pattern);
                            try
                            {
                                std::regex re(pattern, std::regex::ECMAScript);
                            }
                            catch (const std::regex_error &e)
                            {
                                fail(n, key, "invalid regular expression", pattern, e.what());
                            }
                            (std::string(field) == "gripper" ? r.gripper : r.handle) = pattern;
                        }
                    if (const YAML::Node n = node["allow"])
                        r.allow = boolean(n, path + ".allow");
                    return r;
                }

                ConfigurationSpec readConfiguration(const YAML::Node &node, const std::string &path)
                {
                    record(node, path);
                    checkKeys(node, path, {"joints", "objects"});
                    ConfigurationSpec c;
                    c.key = path;
                    if (const YAML::Node joints = node["joints"])
                    {
                        const std::string key = path + ".joints";
                        checkNameMap(joints, key);
                        for (auto it = joints.begin(); it != joints.end(); ++it)
                            c.joints[it->first.Scalar()] = bounded(it->second, key + "." + it->first.Scalar(),
                                                                   ScenarioLimits::maxLength, "a joint value (m or rad)");
                    }
                    if (const YAML::Node objects = node["objects"])
                    {
                        const std::string key = path + ".objects";
                        checkNameMap(objects, key);
                        for (auto it = objects.begin(); it != objects.end(); ++it)
                        {
                            const std::string okey = key + "." + it->first.Scalar();
                            const YAML::Node v = it->second;
                            ObjectPlacement placement;
                            if (v.IsMap() && v["grasp"])
                            {
                                checkKeys(v, okey, {"grasp"});
                                const std::string text = string(v["grasp"], okey + ".grasp");
                                const auto gh = splitGrasp(text);
                                if (gh.first.empty() || gh.second.empty())
                                    fail(v["grasp"], okey + ".grasp", "expected \"gripper > handle\", got", text);
                                placement.grasp = gh.first + " > " + gh.second;
                            }
                            else
                            {
                                if (!v.IsMap())
                                    fail(v, okey, "expected a pose {xyz: [...], rpy: [...]} or {grasp: \"gripper > handle\"}, got",
                                         describe(v));
                                for (auto k = v.begin(); k != v.end(); ++k)
                                    if (k->first.IsScalar() && k->first.Scalar() != "xyz" && k->first.Scalar() != "rpy")
                                        fail(k->first, okey, "unknown key", k->first.Scalar(),
                                             "expected xyz and rpy (a pose) or grasp");
                                placement.pose = pose(v, okey);
                            }
                            c.objects[it->first.Scalar()] = placement;
                        }
                    }
                    return c;
                }

                PlannerSpec readPlanner(const YAML::Node &node, const std::string &path)
                {
                    record(node, path);
                    checkKeys(node, path, {"name", "type", "graph", "parameters"});
                    PlannerSpec p;
                    p.key = path;
                    p.name = string(required(node, path, "name"), path + ".name");
                    if (!validIdentifier(p.name, true))
                        fail(node["name"], path + ".name", "invalid planner name", p.name,
                             "use 1 to 100 letters, digits, '_', '-', '.' and '+'");
                    p.type = string(required(node, path, "type"), path + ".type");
                    if (std::find_if(plannerTable().begin(), plannerTable().end(),
                                     [&](const PlannerType &t) { return p.type == t.name; }) == plannerTable().end())
                        fail(node["type"], path + ".type", "unknown planner type", p.type,
                             "expected one of " + join(plannerTypes()));
                    if (const YAML::Node n = node["graph"])
                    {
                        const std::string g = string(n, path + ".graph");
                        try
                        {
                            p.graph = affordance::guidanceFromName(g);
                        }
                        catch (const std::invalid_argument &)
                        {
                            fail(n, path + ".graph", "unknown graph", g, "expected none, states or waypoint");
                        }
                    }
                    if (const YAML::Node params = node["parameters"])
                    {
                        const std::string key = path + ".parameters";
                        checkNameMap(params, key);
                        for (auto it = params.begin(); it != params.end(); ++it)
                        {
                            const std::string pkey = key + "." + it->first.Scalar();
                            if (!it->second.IsScalar())
                                fail(it->second, pkey, "expected a value, got " + typeName(it->second),
                                     describe(it->second));
                            p.parameters[it->first.Scalar()] = it->second.Scalar();
                        }
                    }
                    // The parameters on a planner of that type (on a stand-in space): names and values.
                    auto probe = createPlanner(p.type, probeSpaceInformation());
                    probe->setName(p.name);
                    applyParameters(*probe, p, source_, scenario_.lines);
                    // MRRT reads transition_weights in setup(): its parser now (the names need the
                    // graph: ScenarioWorld checks them).
                    auto weights = p.parameters.find("transition_weights");
                    if (p.type == "MRRT" && weights != p.parameters.end())
                    {
                        const std::string pkey = path + ".parameters.transition_weights";
                        try
                        {
                            planners::MRRT::parseTransitionWeights(weights->second, "planner '" + p.name + "'", nullptr);
                        }
                        catch (const std::exception &e)
                        {
                            fail(node["parameters"]["transition_weights"], pkey,
                                 "planner '" + p.name + "' (MRRT) rejects the value of 'transition_weights'",
                                 weights->second, e.what());
                        }
                    }
                    return p;
                }

                std::string source_;
                fs::path directory_;
                Scenario &scenario_;
            };

            /** The one YAML document of a scenario file (none: a null node). */
            YAML::Node loadDocument(const std::string &yaml, const std::string &source)
            {
                std::vector<YAML::Node> documents;
                try
                {
                    documents = YAML::LoadAll(yaml);
                }
                catch (const YAML::Exception &e)
                {
                    throw ScenarioError(source + ": malformed YAML: " + e.what());
                }
                if (documents.size() > 1)
                {
                    const YAML::Mark mark = documents[1].Mark();
                    std::string first;
                    if (documents[1].IsScalar())
                        first = documents[1].Scalar();
                    else if (documents[1].IsMap() && documents[1].begin() != documents[1].end() &&
                             documents[1].begin()->first.IsScalar())
                        first = documents[1].begin()->first.Scalar();
                    throw ScenarioError(formatError(source, "", "a second YAML document", first.empty() ? std::nullopt : std::optional<std::string>(first),
                                                    "a scenario file holds one document (remove the '---' line and what follows, or merge it)",
                                                    mark.is_null() ? -1 : mark.line + 1));
                }
                return documents.empty() ? YAML::Node(YAML::NodeType::Null) : documents.front();
            }

            Scenario parse(const std::string &yaml, const std::string &source, const fs::path &directory)
            {
                const YAML::Node root = loadDocument(yaml, source);
                Scenario s;
                s.file = source;
                try
                {
                    Reader(source, directory, s).read(root);
                }
                catch (const ScenarioError &)
                {
                    throw;
                }
                catch (const YAML::Exception &e)
                {
                    throw ScenarioError(source + ": " + e.what());
                }
                return s;
            }
        }  // namespace

        std::optional<unsigned int> parseSeed(const std::string &text)
        {
            if (text.empty() || text.size() > 10 || text.find_first_not_of("0123456789") != std::string::npos ||
                text[0] == '0')
                return std::nullopt;
            const unsigned long long x = std::stoull(text);
            if (x < 1 || x > ScenarioLimits::maxSeed)
                return std::nullopt;
            return static_cast<unsigned int>(x);
        }

        namespace
        {
            /** The normalized absolute path of a scenario file and its text, or ScenarioError. */
            std::pair<fs::path, std::string> readScenarioFile(const std::string &file)
            {
                std::error_code ec;
                fs::path path = fs::absolute(fs::path(file), ec);
                if (ec)
                    path = fs::path(file);
                path = path.lexically_normal();
                std::ifstream in(path);
                if (!in || fs::is_directory(path, ec))
                    throw ScenarioError(path.string() + ": cannot read the scenario file \"" + file + "\"");
                std::ostringstream text;
                text << in.rdbuf();
                return {path, text.str()};
            }
        }  // namespace

        unsigned int loadScenarioSeed(const std::string &file)
        {
            const auto [path, text] = readScenarioFile(file);
            const YAML::Node root = loadDocument(text, path.string());
            if (!root.IsMap() || !root["seed"])
                return Scenario().seed;  // loadScenario() reports what is wrong with the rest
            const YAML::Node n = root["seed"];
            const std::optional<unsigned int> seed = n.IsScalar() ? parseSeed(n.Scalar()) : std::nullopt;
            if (!seed)
                throw ScenarioError(formatError(path.string(), "seed",
                                                "expected an integer between 1 and " + std::to_string(ScenarioLimits::maxSeed) +
                                                    " (decimal digits, no sign, no leading zero), got",
                                                describeNode(n),
                                                "", n.Mark().is_null() ? -1 : n.Mark().line + 1));
            return *seed;
        }

        Scenario loadScenario(const std::string &file)
        {
            const auto [path, text] = readScenarioFile(file);
            return parse(text, path.string(), path.parent_path());
        }

        Scenario loadScenarioString(const std::string &yaml, const std::string &sourceName, const std::string &directory)
        {
            std::error_code ec;
            fs::path dir = fs::absolute(fs::path(directory.empty() ? "." : directory), ec);
            if (ec)
                dir = fs::path(directory);
            return parse(yaml, sourceName, dir.lexically_normal());
        }

        // ----------------------------------------------------------------------------- the world

        namespace
        {
            /** Errors of the world: file, key path, the key's line. */
            struct WorldErrors
            {
                const Scenario &s;

                ScenarioError operator()(const std::string &key, const std::string &what,
                                         const std::optional<std::string> &value = std::nullopt,
                                         const std::string &hint = "", const std::string &lineKey = "") const
                {
                    return ScenarioError(
                        formatError(s.file, key, what, value, hint, lineOf(s.lines, lineKey.empty() ? key : lineKey)));
                }
            };

            const ModelSpec *findModel(const Scenario &s, const std::string &name, std::size_t *index = nullptr)
            {
                for (std::size_t i = 0; i < s.models.size(); ++i)
                    if (s.models[i].name == name)
                    {
                        if (index)
                            *index = i;
                        return &s.models[i];
                    }
                return nullptr;
            }
        }  // namespace

        ScenarioWorld::ScenarioWorld(Scenario scenario) : scenario_(std::move(scenario))
        {
            // Key paths for messages when the scenario was not read from a file.
            if (scenario_.start.key.empty())
                scenario_.start.key = "start";
            for (std::size_t k = 0; k < scenario_.goals.size(); ++k)
                if (scenario_.goals[k].key.empty())
                    scenario_.goals[k].key = scenario_.goals.size() == 1 ? "goal" : "goal[" + std::to_string(k) + "]";
            for (std::size_t i = 0; i < scenario_.planners.size(); ++i)
                if (scenario_.planners[i].key.empty())
                    scenario_.planners[i].key = "planners[" + std::to_string(i) + "]";
            const Scenario &s = scenario_;
            const WorldErrors error{s};
            if (s.models.empty())
                throw error("models", "the scenario has no model");
            if (s.goals.empty())
                throw error("goal", "the scenario has no goal configuration");

            // Models, in order.
            model::DeviceBuilder builder;
            for (std::size_t i = 0; i < s.models.size(); ++i)
            {
                const ModelSpec &m = s.models[i];
                const std::string key = "models[" + std::to_string(i) + "]";
                model::RootJoint root;
                switch (m.rootJoint)
                {
                    case model::JointType::Fixed:
                        root = model::RootJoint::fixed(m.pose);
                        break;
                    case model::JointType::Planar:
                        root = model::RootJoint::planar(m.lower.head<2>(), m.upper.head<2>(), m.pose);
                        break;
                    case model::JointType::Floating:
                        root = model::RootJoint::floating(m.lower, m.upper, m.pose);
                        break;
                    default:
                        throw error(key + ".root_joint", "unsupported root joint", model::jointTypeName(m.rootJoint),
                                    "expected fixed, planar or floating");
                }
                try
                {
                    builder.addUrdfModel(m.name, m.urdf, root);
                }
                catch (const std::exception &e)
                {
                    throw error(key + ".urdf", "cannot load the model", m.urdf, e.what());
                }
            }

            // Documentation: its gripper, handle and contact frames are part of the device.
            std::vector<affordance::Documentation> docs(s.models.size());
            for (std::size_t i = 0; i < s.models.size(); ++i)
            {
                const ModelSpec &m = s.models[i];
                if (m.documentation.empty())
                    continue;
                const std::string key = "models[" + std::to_string(i) + "].documentation";
                const std::string prefix = m.name + "/";
                std::set<std::string> links;
                for (const auto &link : builder.device().links())
                    if (link.model == m.name && link.name.compare(0, prefix.size(), prefix) == 0)
                        links.insert(link.name.substr(prefix.size()));
                try
                {
                    docs[i] = affordance::parseDocumentationFile(m.documentation, links, model::urdfRobotName(m.urdf));
                    affordance::addDocumentationFrames(builder, m.name, docs[i]);
                }
                catch (const std::exception &e)
                {
                    throw error(key, "invalid documentation", m.documentation, e.what());
                }
            }
            device_ = builder.build();

            // The collision step against the space it walks (OMPL: validity checking resolution =
            // step / extent, a fraction in (0, 1); PathWalker: a motion across the space within its
            // sample budget).
            {
                const double extent = device_->configurationSpace().maximumExtent();
                const std::string key = "graph.collision_step";
                const std::string hint = "the configuration space's maximum extent is " + number(extent) +
                                         ": the step must be below it and at least extent / " +
                                         number(ScenarioLimits::maxChecksPerExtent) + " = " +
                                         number(extent / ScenarioLimits::maxChecksPerExtent);
                if (!std::isfinite(extent) || !(extent > 0.0))
                    throw error("models", "the configuration space has no finite, positive extent", number(extent));
                if (!(s.collisionStep < extent))
                    throw error(key, "collision step not below the extent of the configuration space",
                                number(s.collisionStep), hint);
                if (!(s.collisionStep * ScenarioLimits::maxChecksPerExtent >= extent))
                    throw error(key, "collision step too small for the configuration space", number(s.collisionStep),
                                hint);
            }

            // The factory (it only looks the documentation's frames up), rules.
            factory_ = std::make_shared<affordance::GraphFactory>(device_);
            for (std::size_t i = 0; i < s.models.size(); ++i)
            {
                const ModelSpec &m = s.models[i];
                if (m.documentation.empty())
                    continue;
                try
                {
                    factory_->addDocumentation(m.name, docs[i]);
                }
                catch (const std::exception &e)
                {
                    throw error("models[" + std::to_string(i) + "].documentation", "invalid documentation",
                                m.documentation, e.what());
                }
            }
            factory_->setRules(s.rules);

            // Collision scene: the scenario's pairs, then the documentation's.
            try
            {
                collision_ = std::make_shared<collision::CollisionScene>(device_);
            }
            catch (const std::exception &e)
            {
                throw error("models", "cannot build the collision geometry", std::nullopt, e.what());
            }
            for (std::size_t k = 0; k < s.disabledCollisions.size(); ++k)
            {
                const std::string key = "disable_collisions[" + std::to_string(k) + "]";
                for (const std::string &link : {s.disabledCollisions[k].first, s.disabledCollisions[k].second})
                    if (device_->findLink(link) < 0)
                        throw error(key, "unknown link", link, "device links are named \"model/link\"");
                collision_->disableCollision(s.disabledCollisions[k].first, s.disabledCollisions[k].second);
            }
            for (std::size_t i = 0; i < s.models.size(); ++i)
                for (const auto &pair : docs[i].disabledCollisions)
                {
                    const std::string a = s.models[i].name + "/" + pair.first, b = s.models[i].name + "/" + pair.second;
                    if (device_->findLink(a) < 0 || device_->findLink(b) < 0)
                        throw error("models[" + std::to_string(i) + "].documentation",
                                    "disable_collisions names an unknown link", device_->findLink(a) < 0 ? a : b);
                    collision_->disableCollision(a, b);
                }

            // MRRT's transition weights name transitions of its planner's graph.
            for (const PlannerSpec &p : s.planners)
            {
                auto weights = p.parameters.find("transition_weights");
                if (p.type != "MRRT" || weights == p.parameters.end())
                    continue;
                const std::string key = p.key + ".parameters.transition_weights";
                const graph::ConstraintGraphPtr &g = graph(p.graph);
                try
                {
                    planners::MRRT::parseTransitionWeights(weights->second, "planner '" + p.name + "'", g.get());
                }
                catch (const std::exception &e)
                {
                    std::vector<std::string> names;
                    for (std::size_t t = 0; t < g->transitionCount(); ++t)
                        names.push_back(g->transition(static_cast<int>(t)).name);
                    std::string list = join(names);
                    if (list.size() > 400)
                        list = list.substr(0, 397) + "...";
                    throw error(key, "planner '" + p.name + "' (MRRT) rejects the value of 'transition_weights'",
                                weights->second,
                                std::string(e.what()) + " (the transitions of its graph '" +
                                    affordance::guidanceName(p.graph) + "': " + list + ")");
                }
            }

            // Start and goals.
            start_ = configurationOf(s.start);
            for (const auto &goal : s.goals)
                goals_.push_back(configurationOf(goal));

            // Against the graph of the first planner's guidance, and collisions.
            checkConfiguration(start_, s.start, false);
            for (std::size_t k = 0; k < goals_.size(); ++k)
                checkConfiguration(goals_[k], s.goals[k], true);
        }

        Eigen::VectorXd ScenarioWorld::configurationOf(const ConfigurationSpec &spec) const
        {
            const Scenario &s = scenario_;
            const WorldErrors error{s};
            const std::string &key = spec.key;
            const auto &space = device_->configurationSpace();
            for (const auto &kv : spec.joints)
            {
                const int j = device_->findJoint(kv.first);
                if (j < 0)
                    throw error(key + ".joints", "unknown joint", kv.first, "", key + ".joints." + kv.first);
                const model::Joint &joint = device_->joints()[static_cast<std::size_t>(j)];
                const std::string jkey = key + ".joints." + kv.first;
                switch (joint.type)
                {
                    case model::JointType::Revolute:
                    case model::JointType::Prismatic:
                    {
                        const auto &c = space.component(static_cast<std::size_t>(joint.component));
                        if (kv.second < c.lower[0] || kv.second > c.upper[0])
                            throw error(jkey, "value outside the joint's bounds [" + number(c.lower[0]) + ", " +
                                                  number(c.upper[0]) + "]",
                                        number(kv.second));
                        break;
                    }
                    case model::JointType::Continuous:
                        break;
                    default:
                        throw error(jkey, std::string("the joint is ") + model::jointTypeName(joint.type) +
                                              " and takes no single value",
                                    kv.first, "give the object's pose under " + key + ".objects");
                }
            }
            Eigen::VectorXd q = device_->configuration(spec.joints);

            // Objects with a pose first, then grasps (which may depend on them).
            for (int pass = 0; pass < 2; ++pass)
                for (const auto &kv : spec.objects)
                {
                    const std::string okey = key + ".objects." + kv.first;
                    const ModelSpec *m = findModel(s, kv.first);
                    if (!m)
                        throw error(key + ".objects", "unknown object", kv.first, "", okey);
                    if (m->rootJoint == model::JointType::Fixed)
                        throw error(okey, "the model has a fixed root joint: its pose is the model's pose", kv.first,
                                    "give it root_joint: floating or planar");
                    const ObjectPlacement &placement = kv.second;
                    if (pass == 0 && placement.pose)
                        setRootPose(q, *m, *placement.pose, okey);
                    if (pass == 0 || placement.pose)
                        continue;

                    const std::string gkey = okey + ".grasp";
                    const auto gh = splitGrasp(placement.grasp);
                    const auto &grippers = factory_->grippers();
                    const auto &handles = factory_->handles();
                    if (std::find(grippers.begin(), grippers.end(), gh.first) == grippers.end())
                        throw error(gkey, "unknown gripper", gh.first,
                                    grippers.empty() ? "no documentation declares a gripper" : "grippers: " + join(grippers));
                    if (std::find(handles.begin(), handles.end(), gh.second) == handles.end())
                        throw error(gkey, "unknown handle", gh.second,
                                    handles.empty() ? "no documentation declares a handle" : "handles: " + join(handles));
                    const std::string prefix = kv.first + "/";
                    if (gh.second.compare(0, prefix.size(), prefix) != 0)
                        throw error(gkey, "the handle is not one of object '" + kv.first + "'", gh.second);
                    if (gh.first.compare(0, prefix.size(), prefix) == 0)
                        throw error(gkey, "the gripper belongs to the object it would grasp", gh.first);
                    if (!factory_->allowed(gh.first, gh.second))
                        throw error(gkey, "the rules forbid this grasp", placement.grasp);
                    const int gf = device_->findFrame(gh.first), hf = device_->findFrame(gh.second);
                    const int rj = device_->findJoint(kv.first + "/root_joint");
                    if (gf < 0 || hf < 0 || rj < 0)
                        throw error(gkey, "the device has no frame for the grasp", placement.grasp);
                    model::DeviceData data(*device_);
                    device_->forwardKinematics(q, data);
                    const int rootLink = device_->joints()[static_cast<std::size_t>(rj)].childLink;
                    // The handle in the object's root link: exact whatever the object's inner joints
                    // (they do not move when the root does).
                    const model::Transform handleInRoot =
                        data.linkPoses[static_cast<std::size_t>(rootLink)].inverse() * data.framePoses[static_cast<std::size_t>(hf)];
                    const model::Transform root = data.framePoses[static_cast<std::size_t>(gf)] * handleInRoot.inverse();
                    setRootPose(q, *m, root, gkey);
                }
            return q;
        }

        void ScenarioWorld::setRootPose(Eigen::VectorXd &q, const ModelSpec &m, const model::Transform &pose,
                                        const std::string &key) const
        {
            const WorldErrors error{scenario_};
            const int j = device_->findJoint(m.name + "/root_joint");
            if (j < 0)
                throw error(key, "the model has no root joint", m.name);
            const model::Joint &joint = device_->joints()[static_cast<std::size_t>(j)];
            const model::Transform local = joint.origin.inverse() * pose;
            const auto &c = device_->configurationSpace().component(static_cast<std::size_t>(joint.component));
            const int iq = joint.iq;
            if (joint.type == model::JointType::Floating)
            {
                for (int k = 0; k < 3; ++k)
                    if (local.p[k] < c.lower[k] || local.p[k] > c.upper[k])
                        throw error(key, "pose outside the bounds of the root joint of '" + m.name + "' (lower " +
                                             vectorText(c.lower) + ", upper " + vectorText(c.upper) +
                                             " in the joint frame)",
                                    poseText(pose));
                Eigen::Quaterniond quat(local.R);
                quat.normalize();
                if (quat.w() < 0.0)
                    quat.coeffs() = -quat.coeffs();
                q.segment<3>(iq) = local.p;
                q.segment<4>(iq + 3) = quat.coeffs();
            }
            else if (joint.type == model::JointType::Planar)
            {
                if (std::abs(local.p.z()) > planarTolerance || std::abs(local.R(2, 2) - 1.0) > planarTolerance)
                    throw error(key, "pose not reachable by the planar root joint of '" + m.name +
                                         "' (it must lie in the joint frame's z = 0 plane, turned about its z axis)",
                                poseText(pose));
                for (int k = 0; k < 2; ++k)
                    if (local.p[k] < c.lower[k] || local.p[k] > c.upper[k])
                        throw error(key, "pose outside the bounds of the root joint of '" + m.name + "' (lower " +
                                             vectorText(c.lower) + ", upper " + vectorText(c.upper) +
                                             " in the joint frame)",
                                    poseText(pose));
                const double theta = std::atan2(local.R(1, 0), local.R(0, 0));
                q[iq] = local.p.x();
                q[iq + 1] = local.p.y();
                q[iq + 2] = std::cos(theta);
                q[iq + 3] = std::sin(theta);
            }
            else
                throw error(key, "the model has a fixed root joint", m.name);
        }

        void ScenarioWorld::checkConfiguration(const Eigen::VectorXd &q, const ConfigurationSpec &spec, bool isGoal)
        {
            const Scenario &s = scenario_;
            const WorldErrors error{s};
            const std::string &key = spec.key;
            const std::string what = isGoal ? "goal" : "start";
            const affordance::Guidance guidance =
                s.planners.empty() ? affordance::Guidance::Waypoints : s.planners.front().graph;
            const graph::ConstraintGraphPtr g = graph(guidance);

            constraints::FunctionWorkspace ws;
            if (g->stateOf(q, ws, configurationTolerance) < 0)
            {
                // Why: the objects off every contact surface (those not held by a grasp), the grasps not exact.
                // The diagnosis itself must not throw anything but the error it reports.
                auto violation = [&](const constraints::ConstraintPtr &c) -> double {
                    if (!c)
                        return 0.0;
                    try
                    {
                        Eigen::VectorXd e(c->size());
                        c->error(q, c->defaultRightHandSide(), ws, e, nullptr);
                        return e.norm();
                    }
                    catch (const std::exception &)
                    {
                        return 0.0;
                    }
                };
                std::vector<std::string> reasons;
                for (const auto &object : factory_->objects())
                {
                    auto it = spec.objects.find(object);
                    if (it != spec.objects.end() && !it->second.pose)
                    {
                        const auto gh = splitGrasp(it->second.grasp);
                        affordance::GraspConstraints gc;
                        try
                        {
                            gc = factory_->graspConstraints(gh.first, gh.second);
                        }
                        catch (const std::exception &)
                        {
                        }
                        const double e = violation(gc.grasp);
                        if (e > configurationTolerance)
                            reasons.push_back("grasp '" + it->second.grasp + "' is not satisfied (error " + number(e) + ")");
                        continue;
                    }
                    affordance::PlacementConstraints pc;
                    try
                    {
                        if (factory_->placeable(object))
                            pc = factory_->placementConstraints(object, s.placementMargin);
                    }
                    catch (const std::exception &)
                    {
                    }
                    const double e = violation(pc.placement);
                    if (e <= configurationTolerance)
                        continue;
                    const std::string okey = key + ".objects." + object;
                    const bool posed = it != spec.objects.end();
                    if (isGoal && posed)
                        throw error(okey, "pose \"" + poseText(*it->second.pose) +
                                              "\" is off every contact surface (placement error " + number(e) + ")");
                    const int line = lineOf(s.lines, okey);
                    reasons.push_back("object '" + object + "' is off every contact surface (placement error " + number(e) +
                                      (!posed      ? std::string(", its pose is not given")
                                       : line > 0 ? ", " + okey + " at line " + std::to_string(line)
                                                  : ", " + okey) +
                                      ")");
                }
                throw error(key, what + " satisfies no state of the graph", std::nullopt,
                            reasons.empty() ? "every object is placed or held; check the rules" : join(reasons, "; "));
            }

            collision::CollisionChecker checker(collision_);
            collision::CollisionReport report;
            if (!checker.isValid(q, &report))
            {
                if (report.inCollision)
                    throw error(key, what + " is in collision: \"" + report.firstLink + "\" and \"" + report.secondLink +
                                         "\" collide");
                throw error(key, what + " is not valid", std::nullopt, report.message);
            }
        }

        const graph::ConstraintGraphPtr &ScenarioWorld::graph(affordance::Guidance guidance)
        {
            auto it = graphs_.find(guidance);
            if (it != graphs_.end())
                return it->second;
            affordance::GraphFactoryOptions options;
            options.guidance = guidance;
            options.crossedFoliation = scenario_.crossedFoliation;
            options.placementMargin = scenario_.placementMargin;
            graph::ConstraintGraphPtr g;
            try
            {
                g = factory_->build(options);
            }
            catch (const std::exception &e)
            {
                throw WorldErrors{scenario_}("graph", std::string("cannot build the constraint graph"),
                                             std::string(affordance::guidanceName(guidance)), e.what());
            }
            return graphs_.emplace(guidance, std::move(g)).first->second;
        }

        ManipulationProblem ScenarioWorld::problem(affordance::Guidance guidance)
        {
            ManipulationProblem p;
            p.name = scenario_.name;
            p.device = device_;
            p.collision = collision_;
            p.graph = graph(guidance);
            p.start = start_;
            p.goals = goals_;
            p.collisionStep = scenario_.collisionStep;
            p.projectorSettings.maxPointsPerUnitLength = scenario_.maxPointsPerUnitLength;
            return p;
        }

        std::vector<std::string> plannerTypes()
        {
            std::vector<std::string> names;
            for (const auto &t : plannerTable())
                names.emplace_back(t.name);
            return names;
        }

        ompl::base::PlannerPtr makePlanner(const PlannerSpec &spec, const ompl::base::SpaceInformationPtr &si,
                                           const std::string &scenarioFile)
        {
            const std::string key = spec.key.empty() ? "planner '" + spec.name + "'" : spec.key;
            if (!si)
                throw ScenarioError(formatError(scenarioFile, key, "no space information for planner", spec.name, "", -1));
            auto planner = createPlanner(spec.type, si);
            if (!planner)
                throw ScenarioError(formatError(scenarioFile, key + ".type", "unknown planner type", spec.type,
                                                "expected one of " + join(plannerTypes()), -1));
            planner->setName(spec.name);
            applyParameters(*planner, spec, scenarioFile, {});
            return planner;
        }
    }  // namespace tools
}  // namespace ompl_manip
