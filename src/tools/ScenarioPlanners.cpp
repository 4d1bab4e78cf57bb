/* ompl_manip — the planners of a scenario: types by name, their parameters checked and set
 * (tools/ScenarioPlanners.h).
 */
#include "ompl_manip/tools/ScenarioPlanners.h"

#include "ScenarioMessages.h"

#include "ompl_manip/tools/PlannerRegistry.h"


#include <ompl/base/GenericParam.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>

namespace ompl_manip
{
    namespace tools
    {
        using namespace detail;

        namespace
        {
            // ------------------------------------------------------------------------- the planners

            /** A planner of a registered type, or null if the type is unknown. */
            ompl::base::PlannerPtr createPlanner(const std::string &type, const ompl::base::SpaceInformationPtr &si)
            {
                const PlannerRegistry &registry = PlannerRegistry::instance();
                return registry.find(type) ? registry.create(type, si) : nullptr;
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
        }  // namespace

        std::vector<std::string> plannerTypes()
        {
            return PlannerRegistry::instance().names();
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

        void checkScenarioPlanners(const Scenario &scenario)
        {
            for (std::size_t i = 0; i < scenario.planners.size(); ++i)
            {
                PlannerSpec spec = scenario.planners[i];
                if (spec.key.empty())
                    spec.key = "planners[" + std::to_string(i) + "]";
                auto probe = createPlanner(spec.type, probeSpaceInformation());
                if (!probe)
                    throw ScenarioError(formatError(scenario.file, spec.key + ".type", "unknown planner type", spec.type,
                                                    "expected one of " + join(plannerTypes()),
                                                    lineOf(scenario.lines, spec.key + ".type")));
                probe->setName(spec.name);
                applyParameters(*probe, spec, scenario.file, scenario.lines);
            }
        }
    }  // namespace tools
}  // namespace ompl_manip
