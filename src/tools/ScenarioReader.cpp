/* ompl_manip — the scenario reader: a YAML file (yaml-cpp) to a checked tools::Scenario.
 *
 * Syntax and values only: no model is loaded and nothing random is built (ScenarioWorld loads the
 * world; checkScenarioPlanners tries the planner parameters), so a program reads its scenario once,
 * seeds ompl::RNG from it and only then builds planners and samplers.
 */
#include "ompl_manip/tools/Scenario.h"

#include "ScenarioMessages.h"

#include "ompl_manip/planners/MRRT.h"
#include "ompl_manip/tools/ScenarioPlanners.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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
            using namespace detail;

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
                                         "planners", "time_limit", "runs", "seed", "output", "optimize", "timing"});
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
                                               "max_points_per_unit_length", "lipschitz", "stability"});
                        if (const YAML::Node n = g["stability"])
                        {
                            const std::string k = string(n, "graph.stability");
                            try
                            {
                                s.stability = affordance::stabilityCriterionFromName(k);
                            }
                            catch (const std::invalid_argument &)
                            {
                                fail(n, "graph.stability", "expected none, com or static_equilibrium, got", k);
                            }
                        }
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
                    if (const YAML::Node n = root["optimize"])
                        s.optimizeTime = atMost(n, "optimize", positive(n, "optimize", true), ScenarioLimits::maxTimeLimit,
                                                "seconds");
                    if (const YAML::Node t = root["timing"])
                    {
                        checkKeys(t, "timing", {"acceleration", "velocity", "period"});
                        if (const YAML::Node n = t["acceleration"])
                            s.timing.acceleration = atMost(n, "timing.acceleration", positive(n, "timing.acceleration", false),
                                                           ScenarioLimits::maxTimingValue, "per second squared");
                        if (const YAML::Node n = t["velocity"])
                            s.timing.velocity = atMost(n, "timing.velocity", positive(n, "timing.velocity", false),
                                                       ScenarioLimits::maxTimingValue, "per second");
                        if (const YAML::Node n = t["period"])
                            s.timing.period = atMost(n, "timing.period", positive(n, "timing.period", false),
                                                     ScenarioLimits::maxTimeLimit, "seconds");
                    }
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

                /** The seed: decimal digits, 1 to ScenarioLimits::maxSeed (parseSeed, the rule of --seed too). */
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
                    checkKeys(node, path, {"name", "urdf", "documentation", "root_joint", "pose", "bounds", "locked_joints"});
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
                    if (const YAML::Node locked = node["locked_joints"])
                    {
                        // Joint names of the URDF (no model prefix); the loader checks them and their limits.
                        const std::string key = path + ".locked_joints";
                        checkNameMap(locked, key);
                        for (auto it = locked.begin(); it != locked.end(); ++it)
                            m.lockedJoints[it->first.Scalar()] = bounded(it->second, key + "." + it->first.Scalar(),
                                                                         ScenarioLimits::maxLength, "a joint value (m or rad)");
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
                    checkKeys(node, path, {"joints", "objects", "stance"});
                    ConfigurationSpec c;
                    c.key = path;
                    if (const YAML::Node stance = node["stance"])
                    {
                        const std::string key = path + ".stance";
                        if (path == "start")
                            fail(stance, key, "the start's stance is the one its configuration stands on, got",
                                 describe(stance), "give the robot's pose and joints; a goal may name a stance");
                        checkSequence(stance, key, false);
                        for (std::size_t i = 0; i < stance.size(); ++i)
                        {
                            const std::string contact = string(stance[i], key + "[" + std::to_string(i) + "]");
                            if (std::find(c.stance.begin(), c.stance.end(), contact) != c.stance.end())
                                fail(stance[i], key + "[" + std::to_string(i) + "]", "contact given twice:", contact);
                            c.stance.push_back(contact);
                        }
                        c.stanceGiven = true;
                    }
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
                            if (v.IsMap() && v["grasp"] && (v["xyz"] || v["rpy"]))
                            {
                                // Held at a pose: a goal region's object (the robot free to hold it there).
                                if (path == "start")
                                    fail(v, okey, "a start object takes a pose or a grasp, not both", describe(v),
                                         "a pose and a grasp together describe a goal: the object held at that pose");
                                checkKeys(v, okey, {"grasp", "xyz", "rpy"});
                                const std::string text = string(v["grasp"], okey + ".grasp");
                                const auto gh = splitGrasp(text);
                                if (gh.first.empty() || gh.second.empty())
                                    fail(v["grasp"], okey + ".grasp", "expected \"gripper > handle\", got", text);
                                placement.grasp = gh.first + " > " + gh.second;
                                YAML::Node at;
                                if (v["xyz"])
                                    at["xyz"] = v["xyz"];
                                if (v["rpy"])
                                    at["rpy"] = v["rpy"];
                                placement.pose = pose(at, okey);
                            }
                            else if (v.IsMap() && v["grasp"])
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
                    const std::vector<std::string> types = plannerTypes();
                    if (std::find(types.begin(), types.end(), p.type) == types.end())
                        fail(node["type"], path + ".type", "unknown planner type", p.type,
                             "expected one of " + join(types));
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

    }  // namespace tools
}  // namespace ompl_manip
