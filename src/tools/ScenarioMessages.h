/* ompl_manip — what the scenario units (reader, planners, world) share to word their errors:
 * `<file>: <key path>: <what> "<value>": <hint> (line <n>)`. Internal to src/tools.
 */
#ifndef OMPL_MANIP_SRC_TOOLS_SCENARIO_MESSAGES_
#define OMPL_MANIP_SRC_TOOLS_SCENARIO_MESSAGES_

#include "ompl_manip/model/LieGroup.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ompl_manip
{
    namespace tools
    {
        namespace detail
        {
            /** Longest value quoted in a message. */
            constexpr std::size_t maxQuotedValue = 120;

            inline std::string join(const std::vector<std::string> &items, const std::string &separator = ", ")
            {
                std::string out;
                for (std::size_t i = 0; i < items.size(); ++i)
                    out += (i ? separator : "") + items[i];
                return out;
            }

            inline std::string number(double x)
            {
                std::ostringstream out;
                out << std::setprecision(10) << x;
                return out.str();
            }

            inline std::string vectorText(const Eigen::VectorXd &v)
            {
                std::string out = "[";
                for (int i = 0; i < v.size(); ++i)
                    out += (i ? ", " : "") + number(v[i]);
                return out + "]";
            }

            /** "{xyz: [x, y, z], rpy: [r, p, y]}" (URDF roll-pitch-yaw). */
            inline std::string poseText(const model::Transform &T)
            {
                const Eigen::Vector3d ypr = T.R.eulerAngles(2, 1, 0);
                Eigen::Vector3d rpy(ypr[2], ypr[1], ypr[0]);
                for (int i = 0; i < 3; ++i)
                    if (std::abs(rpy[i]) < 1e-12)
                        rpy[i] = 0.0;
                return "{xyz: " + vectorText(T.p) + ", rpy: " + vectorText(rpy) + "}";
            }

            /** `<file>: <key>: <what> "<value>": <hint> (line <n>)`; empty parts are left out. */
            inline std::string formatError(const std::string &file, const std::string &key, const std::string &what,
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
            inline int lineOf(const std::map<std::string, int> &lines, std::string key)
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

            inline std::string trim(const std::string &s)
            {
                const auto b = s.find_first_not_of(" \t");
                if (b == std::string::npos)
                    return "";
                const auto e = s.find_last_not_of(" \t");
                return s.substr(b, e - b + 1);
            }

            /** "g > h" → (g, h); empty strings if the text is not of that form. */
            inline std::pair<std::string, std::string> splitGrasp(const std::string &text)
            {
                const auto gt = text.find('>');
                if (gt == std::string::npos || text.find('>', gt + 1) != std::string::npos)
                    return {};
                return {trim(text.substr(0, gt)), trim(text.substr(gt + 1))};
            }
        }  // namespace detail
    }  // namespace tools
}  // namespace ompl_manip

#endif
