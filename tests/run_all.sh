#!/usr/bin/env bash
# run_all.sh: installs what the tests need (Debian 12), builds gmlrun twice and runs the whole
# test suite in both builds, then fuzzes:
#   1. Release;
#   2. address + undefined-behaviour sanitizers AND libstdc++ assertions (-D_GLIBCXX_ASSERTIONS,
#      bounds-checked operator[] and friends) in one build, so a single pass covers both;
#   3. the libFuzzer targets (clang, tests/fuzz/), each run on its seed corpus for
#      GMLRUN_FUZZ_SECONDS (default 20) seconds, two at a time; a crash fails the run and its
#      reproducer is kept in build-fuzz/crashes/TARGET/.
# Usage: bash tests/run_all.sh            (from the project root; .ci/run calls this)
#        GMLRUN_FUZZ_SECONDS=0 bash tests/run_all.sh    skips the fuzzing
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake ninja-build g++ pkg-config python3 libembree-dev libopenmesh-dev libtinygltf-dev
          doctest-dev libreadline-dev ghostscript tmux prusa-slicer python3-open3d
          clang libclang-rt-14-dev nlohmann-json3-dev nodejs chromium libpng-dev lib3mf-dev libtbb-dev ccache clang-format)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" > /dev/null
fi

# The outside oracles' Manifold (npm manifold-3d, the version pinned in tests/node/package-lock.json)
# runs under nodejs; the tests that need it fail, not skip, when it is missing.
# (Debian's nodejs comes without npm; NodeSource's bundles it.)
if ! command -v npm > /dev/null; then
  DEBIAN_FRONTEND=noninteractive $([ "$(id -u)" -ne 0 ] && echo sudo) apt-get install -y -qq npm > /dev/null
fi
if ! (cd tests/node && node -e 'const l = require("./package-lock.json").packages["node_modules/manifold-3d"];
     process.exit(require("./node_modules/manifold-3d/package.json").version === l.version ? 0 : 1)' 2> /dev/null); then
  echo "== installing the test oracles (npm ci --prefix tests/node)"
  npm ci --prefix tests/node --no-audit --no-fund --loglevel=error > /dev/null
fi

# ccache keeps the compiled objects between runs (in ~/.cache/ccache): the three builds below are
# most of a cold run's time, and a clean clone's sources hash the same as the last run's. CMake
# takes the launcher from the environment; BASEDIR and NOHASHDIR make the hashes independent of
# where the clone is.
if command -v ccache > /dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
fi

jobs=$(nproc 2>/dev/null || echo 2)
status=0

# The house style (.clang-format): a C++ file clang-format would change fails the run.
echo "== format (clang-format --dry-run)  [$(date -u +%T)]"
if [ -d .git ]; then sources=$(git ls-files '*.cpp' '*.h'); else sources=$(find interpreter ops tests bench -name '*.cpp' -o -name '*.h' | grep -v node_modules); fi
clang-format --dry-run --Werror $sources || { echo "== format: run clang-format -i on the files above"; status=1; }

echo "== Release build  [$(date -u +%T)]"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j "$jobs"
echo "== Release tests  [$(date -u +%T)]"
(cd build && ctest -j "$jobs" --output-on-failure --timeout 300) || status=1

echo "== sanitizer build (address + undefined, with libstdc++ assertions)  [$(date -u +%T)]"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGMLRUN_SANITIZE=ON -DGMLRUN_ASSERTIONS=ON > /dev/null
cmake --build build-asan -j "$jobs"
echo "== sanitizer tests  [$(date -u +%T)]"
# The shared scans are framed in the Release pass; under the sanitizers the amphora is enough,
# and of the catalogue's frames three that take every lattice kernel (rays: octet; a tiled cell:
# kelvin; seeded points and the Gabriel graph: foam); the goldens run every operator.
# Five whole-frame feature tests whose kernels have unit cases here (coverage, orient, bed pieces,
# the HTML report, the label: 270 s of the pass's ~840 s) run in the Release pass only.
# The solidify property sweeps (ctest -L props: 10,000 graphs each in the Release pass) take their
# first 1000 graphs here (GMLRUN_ASAN_PROP_N): the sanitizers look for memory errors, not new seeds.
(cd build-asan && GMLRUN_SKIP_SCANS=1 GMLRUN_PROP_N=${GMLRUN_ASAN_PROP_N:-1000} ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
   ctest -j "$jobs" --output-on-failure --timeout 600 \
     -E '^cli/test_lattices/(cubic|bcc|bccz|fcc|diamond|rhombic|graded_octet)$|^cli/test_(coverage|orient|bed|html|label)$') || status=1

# 20 s each keeps the whole run under 20 minutes on 2 cores (the fuzz build is ~1-3 min, the runs
# 9 x 20 s / 2 = 1.5 min); longer runs are for tests/fuzz/run.sh by hand.
fuzz_seconds=${GMLRUN_FUZZ_SECONDS:-20}
if [ "$fuzz_seconds" -gt 0 ]; then
  echo "== fuzzing: every target ${fuzz_seconds}s on its seed corpus, 2 at a time (tests/fuzz/run.sh)  [$(date -u +%T)]"
  GMLFUZZ_BUILD="$PWD/build-fuzz" GMLFUZZ_SAVE="$PWD/build-fuzz/crashes" \
    bash tests/fuzz/run.sh -j 2 "$fuzz_seconds" || status=1
fi

echo "== done  [$(date -u +%T)]"
if [ $status -eq 0 ]; then echo "== all tests passed (Release, sanitizers + assertions, fuzzing)"; else echo "== some tests FAILED"; fi
exit $status
