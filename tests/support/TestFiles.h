/* ompl_manip tests — reading what a program under test wrote: a whole file, its lines, and whether
 * a command is on the PATH (to skip a check that needs a Debian tool that is not installed). */
#ifndef OMPL_MANIP_TESTS_SUPPORT_TEST_FILES_
#define OMPL_MANIP_TESTS_SUPPORT_TEST_FILES_

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ompl_manip_tests
{
    /** The whole text of a file ("" if it cannot be read). */
    inline std::string readFile(const std::filesystem::path &path)
    {
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    /** The lines of a text, without their line breaks. */
    inline std::vector<std::string> lines(const std::string &text)
    {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            out.push_back(line);
        return out;
    }

    /** Whether `name` is a command of the shell's PATH. */
    inline bool haveCommand(const std::string &name)
    {
        return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0;
    }
}  // namespace ompl_manip_tests

#endif
