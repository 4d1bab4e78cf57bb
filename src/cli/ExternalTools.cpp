#include "ExternalTools.h"

#include "ompl_manip/util/InstallLayout.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace ompl_manip
{
    namespace cli
    {
        namespace fs = std::filesystem;

        std::optional<std::string> findProgram(const std::string &name)
        {
            if (name.empty())
                return std::nullopt;
            if (name.find('/') != std::string::npos)
                return ::access(name.c_str(), X_OK) == 0 ? std::optional<std::string>(name) : std::nullopt;
            const char *path = std::getenv("PATH");
            std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
            std::size_t begin = 0;
            while (begin <= dirs.size())
            {
                const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
                const std::string dir = dirs.substr(begin, end - begin);
                const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
                std::error_code ec;
                if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
                    return candidate.string();
                begin = end + 1;
            }
            return std::nullopt;
        }

        int runProgram(const std::vector<std::string> &argv, std::string *error)
        {
            auto fail = [error](const std::string &why) {
                if (error)
                    *error = why;
                return -1;
            };
            if (error)
                error->clear();
            if (argv.empty())
                return fail("no program given");
            std::vector<char *> args;
            for (const std::string &a : argv)
                args.push_back(const_cast<char *>(a.c_str()));
            args.push_back(nullptr);

            posix_spawn_file_actions_t actions;
            posix_spawn_file_actions_init(&actions);
            posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
            posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
            posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
            pid_t pid = 0;
            const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
            posix_spawn_file_actions_destroy(&actions);
            if (rc != 0)
                return fail("cannot start '" + argv[0] + "': " + std::strerror(rc));
            int status = 0;
            while (::waitpid(pid, &status, 0) < 0)
                if (errno != EINTR)
                    return fail("waiting for '" + argv[0] + "': " + std::strerror(errno));
            if (WIFEXITED(status))
            {
                if (WEXITSTATUS(status) != 0 && error)
                    *error = "'" + argv[0] + "' exited with status " + std::to_string(WEXITSTATUS(status));
                return WEXITSTATUS(status);
            }
            return fail("'" + argv[0] + "' was stopped by signal " +
                        std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0));
        }

        std::string findScript(const std::string &name, std::vector<std::string> *searched)
        {
            std::vector<fs::path> dirs;
            if (const char *env = std::getenv("OMPL_MANIP_SCRIPTS_DIR"); env && *env)
                dirs.emplace_back(env);
            try
            {
                dirs.push_back(util::dataDirectory() / "scripts");
            }
            catch (const std::exception &)
            {
                // The library cannot tell where it was loaded from: only the environment is left.
            }
            for (const fs::path &dir : dirs)
            {
                const fs::path candidate = (dir / name).lexically_normal();
                if (searched)
                    searched->push_back(dir.lexically_normal().string());
                std::error_code ec;
                if (fs::is_regular_file(candidate, ec))
                    return candidate.string();
            }
            return "";
        }

        bool writeStatisticsDatabase(const std::vector<std::string> &logs, const std::string &database,
                                     std::ostream &messages)
        {
            std::error_code ec;
            fs::remove(database, ec);
            const auto tool = findProgram("ompl_benchmark_statistics");
            if (!tool)
            {
                messages << "ompl_benchmark_statistics not found (Debian package ompl-demos): no database written"
                         << std::endl;
                return false;
            }
            std::vector<std::string> argv{*tool};
            argv.insert(argv.end(), logs.begin(), logs.end());
            argv.insert(argv.end(), {"-d", database});
            std::string error;
            if (runProgram(argv, &error) != 0 || !fs::exists(database, ec))
            {
                messages << "ompl_benchmark_statistics failed on " << (logs.empty() ? "" : logs.front())
                         << (error.empty() ? "" : ": " + error) << ": no database written" << std::endl;
                fs::remove(database, ec);
                return false;
            }
            return true;
        }

        bool runPlotScript(const std::string &database, const std::vector<std::string> &arguments,
                           const std::vector<std::string> &outputs, std::ostream &messages)
        {
            std::error_code ec;
            for (const std::string &out : outputs)
                fs::remove(out, ec);
            std::vector<std::string> searched;
            const std::string script = findScript("plot_benchmark.py", &searched);
            if (script.empty())
            {
                std::string dirs;
                for (const std::string &d : searched)
                    dirs += (dirs.empty() ? "" : ", ") + d;
                messages << "plot_benchmark.py not found (searched " << (dirs.empty() ? "nothing" : dirs)
                         << "; set OMPL_MANIP_SCRIPTS_DIR): no plot written" << std::endl;
                return false;
            }
            // Debian's python3 first (python3-matplotlib installs there), then the one on $PATH (a
            // virtual environment's or pyenv's may lack matplotlib).
            std::optional<std::string> python;
            for (const std::string candidate : {"/usr/bin/python3", "python3"})
            {
                const auto found = findProgram(candidate);
                if (found && runProgram({*found, "-c", "import matplotlib"}) == 0)
                {
                    python = found;
                    break;
                }
            }
            if (!python)
            {
                messages << "python3 with matplotlib not found (Debian package python3-matplotlib): no plot written"
                         << std::endl;
                return false;
            }
            std::vector<std::string> argv{*python, script, database};
            argv.insert(argv.end(), arguments.begin(), arguments.end());
            std::string error;
            bool ok = runProgram(argv, &error) == 0;
            for (const std::string &out : outputs)
                ok = ok && fs::exists(out, ec);
            if (!ok)
            {
                messages << "plot_benchmark.py failed on " << database << (error.empty() ? "" : ": " + error)
                         << ": no plot written" << std::endl;
                for (const std::string &out : outputs)
                    fs::remove(out, ec);
            }
            return ok;
        }

        std::optional<std::string> findChromium()
        {
            for (const char *name : {"chromium", "chromium-browser", "google-chrome"})
                if (auto found = findProgram(name))
                    return found;
            return std::nullopt;
        }

        bool renderPage(const std::string &page, const std::string &png, std::ostream &messages, int width, int height)
        {
            std::error_code ec;
            fs::remove(png, ec);
            const auto chromium = findChromium();
            if (!chromium)
            {
                messages << "headless Chromium not found (Debian package chromium): no snapshot written" << std::endl;
                return false;
            }
            std::string error;
            const int status = runProgram({*chromium, "--headless", "--no-sandbox", "--disable-gpu",
                                           "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
                                           "--hide-scrollbars",
                                           "--window-size=" + std::to_string(width) + "," + std::to_string(height),
                                           "--virtual-time-budget=5000",
                                           "--screenshot=" + fs::absolute(png).string(), "file://" + page},
                                          &error);
            if (status != 0 || !fs::exists(png, ec))
            {
                messages << "headless Chromium did not write '" << png << "' (" << (error.empty() ? "exit status " +
                                                                                                      std::to_string(status)
                                                                                                : error)
                         << ")" << std::endl;
                return false;
            }
            return true;
        }
    }  // namespace cli
}  // namespace ompl_manip
