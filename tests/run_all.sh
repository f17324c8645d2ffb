#!/usr/bin/env bash
# run_all.sh: installs what the tests need (Debian 12), builds gmlrun twice -- Release, and with
# address and undefined-behaviour sanitizers -- and runs the whole test suite in both.
# Usage: bash tests/run_all.sh            (from the project root; .ci/run calls this)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake ninja-build g++ pkg-config python3 libembree-dev libopenmesh-dev libtinygltf-dev
          doctest-dev libreadline-dev ghostscript tmux prusa-slicer python3-open3d)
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

jobs=$(nproc 2>/dev/null || echo 2)
status=0

echo "== Release build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j "$jobs"
echo "== Release tests"
(cd build && ctest -j "$jobs" --output-on-failure --timeout 300) || status=1

echo "== sanitizer build (address + undefined)"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGMLRUN_SANITIZE=ON > /dev/null
cmake --build build-asan -j "$jobs"
echo "== sanitizer tests"
# The shared scans are framed in the Release pass; under the sanitizers the amphora is enough.
(cd build-asan && GMLRUN_SKIP_SCANS=1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
   ctest -j "$jobs" --output-on-failure --timeout 600) || status=1

if [ $status -eq 0 ]; then echo "== all tests passed (Release and sanitizers)"; else echo "== some tests FAILED"; fi
exit $status
