#!/usr/bin/env bash
# Downstream.BuildsAndRunsAgainstInstalledPackage (tests/CMakeLists.txt):
#
#   run_downstream_test.sh SOURCE_DIR BUILD_DIR
#
# installs BUILD_DIR into a fresh temporary prefix, copies demos/downstream out of the source tree,
# configures it with CMAKE_PREFIX_PATH = that prefix alone, builds and runs it (both parts: the
# torus and the benchmark), and checks
#   - that CMake found ompl_manip in the prefix, and the program loads the prefix's library;
#   - the program's exit status and summary, and that its .log holds both planners' runs;
#   - that the installed ompl-manip runs without LD_LIBRARY_PATH (its RPATH) and benchmarks an
#     installed scenario with the installed models, drawing its plot with the installed script;
#   - that no installed file holds the source or the build directory's path.
# Everything is written under one temporary directory, removed at the end.
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: $0 SOURCE_DIR BUILD_DIR" >&2
  exit 2
fi
SRC=$(cd "$1" && pwd -P)
BUILD=$(cd "$2" && pwd -P)
# The paths as given too, should they differ from the physical ones (a symbolic link on the way).
SRC_GIVEN=$(cd "$1" && pwd -L)
BUILD_GIVEN=$(cd "$2" && pwd -L)

TMP=$(mktemp -d "${TMPDIR:-/tmp}/ompl_manip_downstream.XXXXXX")
cleanup() { rm -rf "$TMP"; }
trap cleanup EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
step() { echo "== $*"; }

# Nothing from the caller's environment may point CMake or the loader at the trees under test.
unset CMAKE_PREFIX_PATH LD_LIBRARY_PATH ompl_manip_DIR
PREFIX=$TMP/prefix

step "install $BUILD into $PREFIX"
cmake --install "$BUILD" --prefix "$PREFIX" >"$TMP/install.txt" || { cat "$TMP/install.txt"; fail "cmake --install"; }
for f in lib/cmake/ompl_manip/ompl_manipConfig.cmake lib/cmake/ompl_manip/ompl_manipConfigVersion.cmake \
         lib/cmake/ompl_manip/ompl_manipTargets.cmake bin/ompl-manip include/ompl_manip/planners/MRRT.h \
         share/ompl_manip/scripts/plot_benchmark.py share/ompl_manip/benchmarks/scenarios/ur5_ball_in_box.yaml \
         share/ompl_manip/demos/models/ur5.urdf; do
  [ -e "$PREFIX/$f" ] || fail "not installed: $f"
done
if ls "$PREFIX"/share/ompl_manip/benchmarks/scenarios/_* >/dev/null 2>&1; then
  fail "scenario files starting with _ were installed"
fi
ls "$PREFIX"/lib/libompl_manip.so.* >/dev/null 2>&1 || fail "no versioned libompl_manip.so.* in $PREFIX/lib"
[ ! -e "$PREFIX/lib/libompl_manip_ndebug.so" ] || fail "ompl_manip_ndebug was installed"

step "no installed file holds $SRC or $BUILD"
if grep -rl -e "$SRC" -e "$BUILD" -e "$SRC_GIVEN" -e "$BUILD_GIVEN" "$PREFIX"; then
  fail "the files above hold the source or build directory's path"
fi

step "installed ompl-manip runs without LD_LIBRARY_PATH"
"$PREFIX/bin/ompl-manip" --help >"$TMP/help.txt" 2>&1 || { cat "$TMP/help.txt"; fail "ompl-manip --help"; }

step "installed ompl-manip finds the installed plugin (MRRT and ContinuousRRT)"
"$PREFIX/bin/ompl-manip" planners >"$TMP/planners.txt" 2>&1 || { cat "$TMP/planners.txt"; fail "ompl-manip planners"; }
grep -Eq "^MRRT +$PREFIX/lib/ompl_manip/plugins/libompl_manip_planners\.so" "$TMP/planners.txt" ||
  { cat "$TMP/planners.txt"; fail "ompl-manip planners does not list MRRT from the prefix's plugin"; }
grep -Eq "^ContinuousRRT +$PREFIX/lib/ompl_manip/plugins/" "$TMP/planners.txt" || fail "no ContinuousRRT from the prefix's plugin"
grep -q "^RRTConnect " "$TMP/planners.txt" || fail "ompl-manip planners does not list OMPL's RRTConnect"

step "installed ompl-manip benchmarks an installed scenario (models and plot script from the prefix)"
(cd "$TMP" && "$PREFIX/bin/ompl-manip" benchmark "$PREFIX/share/ompl_manip/benchmarks/scenarios/ur5_ball_in_box.yaml" \
   --runs 1 --time 1 --output "$TMP/bench") >"$TMP/bench.txt" 2>&1 || { cat "$TMP/bench.txt"; fail "ompl-manip benchmark"; }
[ -s "$TMP/bench/ur5_ball_in_box.log" ] || fail "ompl-manip benchmark wrote no log"
python=python3  # the one the program calls (src/cli/ExternalTools.cpp: /usr/bin/python3 first)
[ -x /usr/bin/python3 ] && python=/usr/bin/python3
if command -v ompl_benchmark_statistics >/dev/null 2>&1 && "$python" -c 'import matplotlib' >/dev/null 2>&1; then
  [ -s "$TMP/bench/ur5_ball_in_box.png" ] || { cat "$TMP/bench.txt"; fail "ompl-manip benchmark drew no plot (the installed script)"; }
else
  echo "(ompl_benchmark_statistics or matplotlib missing: the plot is not checked)"
fi

step "configure the downstream project (a copy, outside the source tree)"
cp -r "$SRC/demos/downstream" "$TMP/downstream"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=$TMP
fi
cmake -S "$TMP/downstream" -B "$TMP/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$PREFIX" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF "${launcher[@]}" >"$TMP/configure.txt" 2>&1 ||
  { cat "$TMP/configure.txt"; fail "configuring the downstream project"; }
found=$(sed -n 's/^ompl_manip_DIR:PATH=//p' "$TMP/build/CMakeCache.txt")
[ "$found" = "$PREFIX/lib/cmake/ompl_manip" ] || fail "CMake found ompl_manip in '$found', not in the prefix"

step "build it"
cmake --build "$TMP/build" -j2 >"$TMP/build.txt" 2>&1 || { cat "$TMP/build.txt"; fail "building the downstream project"; }
if grep -q -e "$SRC" -e "$BUILD" -e "$SRC_GIVEN" -e "$BUILD_GIVEN" "$TMP/build/CMakeFiles/ompl_manip_downstream.dir/flags.make" \
     "$TMP/build/CMakeFiles/ompl_manip_downstream.dir/link.txt"; then
  fail "the downstream compile or link line names the source or build tree"
fi
PROGRAM=$TMP/build/ompl_manip_downstream
lib=$(ldd "$PROGRAM" | awk '/libompl_manip\.so/ {print $3}')
case "$lib" in
  "$PREFIX"/*) ;;
  *) fail "the downstream program loads libompl_manip from '$lib', not from the prefix" ;;
esac

step "run it"
mkdir "$TMP/run"
status=0
(cd "$TMP/run" && "$PROGRAM" --runs 2 --time 2 --log downstream.log) >"$TMP/run.txt" 2>&1 || status=$?
cat "$TMP/run.txt"
[ "$status" -eq 0 ] || fail "ompl_manip_downstream exited with status $status"
grep -q "^torus: solved, .*: path OK$" "$TMP/run.txt" || fail "no checked torus path in the output"
grep -q "^benchmark ur5_ball_in_box " "$TMP/run.txt" || fail "no benchmark summary in the output"
grep -Eq "^  geometric_MRRT: solved [0-9]+/2 runs" "$TMP/run.txt" || fail "no MRRT line in the summary"
grep -Eq "^  geometric_RRTConnect: solved [0-9]+/2 runs" "$TMP/run.txt" || fail "no RRTConnect line in the summary"

LOG=$TMP/run/downstream.log
[ -s "$LOG" ] || fail "no benchmark log written"
# OMPL's log: "<n> planners", then per planner its name line and, later, "<n> runs".
grep -q "^2 planners$" "$LOG" || fail "the log does not hold 2 planners"
grep -q "^geometric_MRRT$" "$LOG" || fail "the log has no MRRT"
grep -q "^geometric_RRTConnect$" "$LOG" || fail "the log has no RRTConnect"
# "2 runs" after each planner's properties, and once more after MRRT's progress properties (a
# plain Benchmark records them: planners/MRRT.h).
[ "$(grep -c '^2 runs$' "$LOG")" -eq 3 ] || fail "the log does not hold 2 runs of each planner and MRRT's progress"
grep -q "^[0-9]* progress properties for each run$" "$LOG" || fail "the log has no progress properties (MRRT declares them)"
grep -q "^mrrt_nodes INTEGER$" "$LOG" || fail "the log has no mrrt_nodes column (MRRT's PlannerData properties)"

echo "PASS: the downstream project builds and runs against the package installed in a fresh prefix"
