/* ompl_manip — reading and writing the numbers of input files (URDF, documentation, meshes).
 *
 * Input files give numbers as text; a loader that trusts strtod accepts "nan", "inf", "0x10" and
 * "1.5abc". These helpers are the one strict reading the loaders share, and the one way their
 * error messages print a value.
 */
#ifndef OMPL_MANIP_UTIL_TEXT_
#define OMPL_MANIP_UTIL_TEXT_

#include <string>
#include <vector>

namespace ompl_manip
{
    namespace util
    {
        /** \brief The whitespace-separated tokens of `text` (any std::isspace character separates). */
        std::vector<std::string> splitWhitespace(const std::string &text);

        /** \brief A decimal number as in XML Schema's xs:double minus its special values: optional
            sign, digits with at most one '.', optional exponent, finite. No hexadecimal, nan or inf,
            nothing after the number (the "C" locale is assumed). False (and `value` untouched) otherwise. */
        bool parseStrictDouble(const std::string &token, double &value);

        /** \brief The shortest decimal form of `x` that reads back as the same double ("nan", "inf",
            "1e+300", "0.1"). */
        std::string shortestDecimal(double x);
    }  // namespace util
}  // namespace ompl_manip

#endif
