#include "ompl_manip/util/Text.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ompl_manip
{
    namespace util
    {
        std::vector<std::string> splitWhitespace(const std::string &text)
        {
            std::vector<std::string> tokens;
            std::string current;
            for (char c : text)
            {
                if (std::isspace(static_cast<unsigned char>(c)))
                {
                    if (!current.empty())
                        tokens.push_back(current);
                    current.clear();
                }
                else
                    current += c;
            }
            if (!current.empty())
                tokens.push_back(current);
            return tokens;
        }

        bool parseStrictDouble(const std::string &token, double &value)
        {
            std::size_t i = 0;
            const std::size_t n = token.size();
            auto digitsFrom = [&]() {
                std::size_t count = 0;
                while (i < n && std::isdigit(static_cast<unsigned char>(token[i])))
                {
                    ++i;
                    ++count;
                }
                return count;
            };
            if (i < n && (token[i] == '+' || token[i] == '-'))
                ++i;
            std::size_t digits = digitsFrom();
            if (i < n && token[i] == '.')
            {
                ++i;
                digits += digitsFrom();
            }
            if (digits == 0)
                return false;
            if (i < n && (token[i] == 'e' || token[i] == 'E'))
            {
                ++i;
                if (i < n && (token[i] == '+' || token[i] == '-'))
                    ++i;
                if (digitsFrom() == 0)
                    return false;
            }
            if (i != n)
                return false;
            // The syntax is checked; strtod converts (and refuses an overflow to ±inf).
            char *end = nullptr;
            const double v = std::strtod(token.c_str(), &end);
            if (end != token.c_str() + n || !std::isfinite(v))
                return false;
            value = v;
            return true;
        }

        std::string shortestDecimal(double x)
        {
            char buffer[40];
            for (int precision = 6; precision <= 17; ++precision)
            {
                std::snprintf(buffer, sizeof buffer, "%.*g", precision, x);
                if (!std::isfinite(x) || std::strtod(buffer, nullptr) == x)
                    break;
            }
            return buffer;
        }
    }  // namespace util
}  // namespace ompl_manip
