/* ompl_manip programs — the external tools a benchmark program hands its log to: OMPL's
 * `ompl_benchmark_statistics` (Debian package ompl-demos) for Planner Arena's SQLite database, and
 * the project's plot script (plot_benchmark.py, python3 with matplotlib) for the PNG; headless
 * Chromium for the viewer's snapshots (`ompl-manip view --snapshot`).
 *
 * This belongs to the programs (ompl-manip, bench_mrrt, bench_constrained_planning), never to the
 * shared library: a library that embeds in someone else's planner does not start processes. The
 * tools run without a shell (posix_spawnp: no quoting, no word splitting of file names), their
 * standard output and error discarded; a tool that is missing or fails is reported on `messages`
 * and the file it should have written is left out, never half-written (it is deleted first).
 *
 * The plot script is looked up in $OMPL_MANIP_SCRIPTS_DIR (if set), then in the scripts/ folder of
 * the library's data directory (util::dataDirectory(): <prefix>/share/ompl_manip/scripts when
 * installed, <build>/share/ompl_manip/scripts in the build tree, found from where the library was
 * loaded). No source or build path is compiled in.
 */
#ifndef OMPL_MANIP_CLI_EXTERNAL_TOOLS_
#define OMPL_MANIP_CLI_EXTERNAL_TOOLS_

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace cli
    {
        /** \brief The full path of an executable found on $PATH (or `name` itself if it contains a
            '/' and is executable); empty if there is none. */
        std::optional<std::string> findProgram(const std::string &name);

        /** \brief Runs argv[0] (searched on $PATH) with the arguments argv[1..], without a shell, its
            stdout and stderr discarded, and waits for it. Its exit status (0 success), or -1 if it
            could not be started or did not exit normally (`error` then says why). */
        int runProgram(const std::vector<std::string> &argv, std::string *error = nullptr);

        /** \brief A script of the project (e.g. "plot_benchmark.py") in the directories listed in the
            file comment; empty if none has it. `searched` (if given) receives the directories tried. */
        std::string findScript(const std::string &name, std::vector<std::string> *searched = nullptr);

        /** \brief `ompl_benchmark_statistics LOG... -d DB` after deleting DB (the tool appends to an
            existing database). True if DB was written; otherwise a line on `messages` says why. */
        bool writeStatisticsDatabase(const std::vector<std::string> &logs, const std::string &database,
                                     std::ostream &messages);

        /** \brief `python3 plot_benchmark.py DB ARGS...` (the first of /usr/bin/python3 and the
            python3 on $PATH that imports matplotlib) (ARGS e.g. {"--nodes", "--output", png}). True
            if the script ran and each file of `outputs` exists (each is deleted first); otherwise a
            line on `messages` says why (no script, no python3 with matplotlib, the script failed). */
        bool runPlotScript(const std::string &database, const std::vector<std::string> &arguments,
                           const std::vector<std::string> &outputs, std::ostream &messages);

        /** \brief The headless Chromium of this machine (chromium, chromium-browser, google-chrome on
            $PATH, in that order; Debian package chromium); empty if none. */
        std::optional<std::string> findChromium();
        /** \brief A page (an absolute file path, with a query string if wanted) rendered by headless
            Chromium (WebGL by SwiftShader) to `png` (width × height, deleted first). True if the file was
            written; otherwise a line on `messages` says why. */
        bool renderPage(const std::string &page, const std::string &png, std::ostream &messages, int width = 1280,
                        int height = 720);
    }  // namespace cli
}  // namespace ompl_manip

#endif
