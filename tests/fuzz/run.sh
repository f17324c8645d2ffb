#!/usr/bin/env bash
# tests/fuzz/run.sh: builds the libFuzzer targets (build-fuzz/) if needed and runs each one for
# SECONDS seconds on a copy of its seed corpus, then prints per target the executions and
# whether it crashed. Exits 1 if any target crashed, timed out, ran out of memory or leaked, or
# if a saved reproducer under tests/fuzz/crashes/ still fails; 2 for a usage or build problem.
#
#   tests/fuzz/run.sh [-j N] [-k] SECONDS [TARGET...]
#     -j N     run N targets at a time (default 1; each target uses one core)
#     -k       keep the temporary directory (grown corpora, logs, crash files) and print its path
#     TARGET   fuzz_reader fuzz_eval fuzz_stl fuzz_obj fuzz_ply fuzz_off fuzz_gltf fuzz_glb
#              fuzz_solidify
#              (default: all)
#
# Environment: GMLFUZZ_BUILD (build directory, default build-fuzz in the repository),
# GMLFUZZ_FLAGS (extra libFuzzer flags, e.g. "-runs=1000000" or "-fork=2"), GMLFUZZ_SKIP_REPLAY=1
# (do not replay the saved reproducers in tests/fuzz/crashes/TARGET/ first), GMLFUZZ_SAVE=DIR
# (copy the crash files of a failed run into DIR/TARGET/, e.g. for CI to keep), GMLFUZZ_TIMEOUT
# (seconds an input may take before it counts as a hang, default 30), GMLFUZZ_WORK=DIR (work in
# DIR and keep it, instead of a temporary directory).
#
# On a fresh Debian 12 as root it installs what is missing: clang, libclang-rt-14-dev (libFuzzer
# and the sanitizer runtimes), ninja-build and nlohmann-json3-dev (tinygltf's JSON parser, so
# it can be compiled with coverage). The repository is never written except build-fuzz/.
set -euo pipefail

usage() {
  sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

JOBS=1
# Wall-clock seconds one input may take. An input the evaluator finishes in 0.5 s of CPU can take
# 12 s on a loaded 2-core machine, so the default leaves room; a real hang still trips it.
TIMEOUT=${GMLFUZZ_TIMEOUT:-30}
KEEP=0
while getopts "j:kh" opt; do
  case $opt in
    j) JOBS=$OPTARG ;;
    k) KEEP=1 ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[[ $# -ge 1 && $1 =~ ^[0-9]+$ && $JOBS =~ ^[1-9][0-9]*$ ]] || usage
SECONDS_PER_TARGET=$1
shift

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
BUILD=${GMLFUZZ_BUILD:-$ROOT/build-fuzz}
ALL_TARGETS=(fuzz_reader fuzz_eval fuzz_stl fuzz_obj fuzz_ply fuzz_off fuzz_gltf fuzz_glb fuzz_solidify)
if [[ $# -gt 0 ]]; then TARGETS=("$@"); else TARGETS=("${ALL_TARGETS[@]}"); fi
for t in "${TARGETS[@]}"; do
  [[ " ${ALL_TARGETS[*]} " == *" $t "* ]] || { echo "run.sh: unknown target '$t'" >&2; exit 2; }
done

# ---------------------------------------------------------------- tools
have_fuzzer() {
  command -v clang++ >/dev/null 2>&1 || return 1
  echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' |
    clang++ -x c++ -fsanitize=fuzzer,address,undefined - -o /dev/null >/dev/null 2>&1
}
missing=()
have_fuzzer || missing+=(clang libclang-rt-14-dev)
command -v ninja >/dev/null 2>&1 || missing+=(ninja-build)
[[ -f /usr/include/nlohmann/json.hpp ]] || missing+=(nlohmann-json3-dev)
if [[ ${#missing[@]} -gt 0 ]]; then
  if [[ $(id -u) -eq 0 ]] && command -v apt-get >/dev/null 2>&1; then
    echo "run.sh: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get install -y -qq "${missing[@]}" >/dev/null 2>&1 ||
      { apt-get update -qq >/dev/null && apt-get install -y -qq "${missing[@]}" >/dev/null; }
  else
    echo "run.sh: missing ${missing[*]} (install them, or run as root on Debian)" >&2
  fi
  have_fuzzer || { echo "run.sh: clang with libFuzzer is not usable" >&2; exit 2; }
fi

# ---------------------------------------------------------------- build
if [[ -n ${GMLFUZZ_WORK:-} ]]; then
  mkdir -p "$GMLFUZZ_WORK" && WORK=$(cd "$GMLFUZZ_WORK" && pwd) && KEEP=1
else
  WORK=$(mktemp -d "${TMPDIR:-/tmp}/gmlfuzz.XXXXXX")
fi
cleanup() { if [[ $KEEP -eq 0 ]]; then rm -rf "$WORK"; else echo "run.sh: kept $WORK"; fi; }
trap cleanup EXIT
trap 'exit 130' INT TERM

if ! grep -qs '^GMLRUN_FUZZ:BOOL=ON' "$BUILD/CMakeCache.txt"; then
  gen=()
  command -v ninja >/dev/null 2>&1 && gen=(-G Ninja)
  CXX=clang++ CC=clang cmake -S "$ROOT" -B "$BUILD" "${gen[@]}" -DGMLRUN_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$WORK/configure.log" 2>&1 ||
    { tail -40 "$WORK/configure.log" >&2; echo "run.sh: configure failed" >&2; exit 2; }
fi
echo "run.sh: building ${TARGETS[*]} in $BUILD"
cmake --build "$BUILD" --target "${TARGETS[@]}" >"$WORK/build.log" 2>&1 ||
  { grep -E 'error|Error' -A5 "$WORK/build.log" | head -60 >&2; echo "run.sh: build failed" >&2; exit 2; }

# ---------------------------------------------------------------- run
# A smaller quarantine than ASan's 256 MB default: use-after-free is still caught for recently
# freed memory, and the loaders run ~30% faster.
export ASAN_OPTIONS=${ASAN_OPTIONS:-quarantine_size_mb=64:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}

dict_for() {
  case $1 in
    fuzz_reader | fuzz_eval) echo gml ;;
    fuzz_gltf | fuzz_glb) echo gltf ;;
    *) echo "${1#fuzz_}" ;;
  esac
}

# Runs one target; writes WORK/T.result as "status execs seconds detail".
run_target() {
  local t=$1 bin=$BUILD/fuzz/$1 dir=$WORK/$1 name=${1#fuzz_}
  mkdir -p "$dir/corpus" "$dir/artifacts"
  [[ -d $HERE/corpus/$name ]] && cp -r "$HERE/corpus/$name/." "$dir/corpus/"
  # Saved reproducers of past crashes must not crash any more.
  if [[ -z ${GMLFUZZ_SKIP_REPLAY:-} && -d $HERE/crashes/$t ]]; then
    local f
    for f in "$HERE/crashes/$t"/*; do
      [[ -f $f ]] || continue
      if ! (cd "$dir" && "$bin" -timeout="$TIMEOUT" -rss_limit_mb=2048 "$f" >"$dir/replay.log" 2>&1); then
        local why
        why=$(grep -m1 -o -E 'ERROR: [A-Za-z]+: [a-zA-Z -]+(\([^)]*\))?|runtime error: .*' "$dir/replay.log" || echo "exit status")
        echo "FAIL 0 0 saved reproducer tests/fuzz/crashes/$t/${f##*/} still fails: $why" >"$WORK/$t.result"
        [[ $KEEP -eq 1 ]] || { echo "---- $t replay of ${f##*/} (tail)" >&2; tail -40 "$dir/replay.log" >&2; }
        return
      fi
    done
  fi
  local dict=$HERE/dict/$(dict_for "$t").dict dictflag=()
  [[ -f $dict ]] && dictflag=(-dict="$dict")
  local mask=1
  [[ $t == fuzz_eval ]] && mask=3  # scripts print and warn; sanitizer reports still go through
  local start=$SECONDS rc=0
  (cd "$dir" && "$bin" -max_total_time="$SECONDS_PER_TARGET" \
      -rss_limit_mb=2048 -timeout="$TIMEOUT" -print_final_stats=1 -close_fd_mask=$mask "${dictflag[@]}" \
      -artifact_prefix="$dir/artifacts/" ${GMLFUZZ_FLAGS:-} "$dir/corpus" >"$dir/log" 2>&1) || rc=$?
  local execs
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$dir/log" | grep -o '[0-9]*$' | tail -1 || true)
  [[ -n $execs ]] || execs=$(grep -o '^#[0-9]*' "$dir/log" | tr -d '#' | tail -1 || true)
  local found
  found=$(find "$dir/artifacts" -type f -not -name 'slow-unit-*' | head -1)
  if [[ $rc -ne 0 || -n $found ]]; then
    local kind
    kind=$(grep -m1 -o -E 'ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|libFuzzer): [a-zA-Z -]+|runtime error: .*|ALARM: .*|fuzz_[a-z]+(\([^)]*\))?: .*' "$dir/log" || echo "exit status $rc")
    echo "CRASH ${execs:-0} $((SECONDS - start)) ${kind} [${found:-no artifact}]" >"$WORK/$t.result"
    [[ $KEEP -eq 1 ]] || { echo "---- $t log (tail)" >&2; tail -80 "$dir/log" >&2; }
  else
    echo "ok ${execs:-0} $((SECONDS - start))" >"$WORK/$t.result"
  fi
}

echo "run.sh: ${#TARGETS[@]} target(s), ${SECONDS_PER_TARGET}s each, $JOBS at a time, in $WORK"
running=0
for t in "${TARGETS[@]}"; do
  run_target "$t" &
  running=$((running + 1))
  if [[ $running -ge $JOBS ]]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

failed=0
printf '%-12s %14s %8s  %s\n' target executions seconds result
for t in "${TARGETS[@]}"; do
  read -r status execs secs detail <"$WORK/$t.result" || { status=FAIL execs=0 secs=0 detail="no result"; }
  printf '%-12s %14s %8s  %s %s\n' "$t" "$execs" "$secs" "$status" "$detail"
  [[ $status == ok ]] || failed=1
done
if [[ $failed -ne 0 ]]; then
  KEEP=1  # keep the crash files
  if [[ -n ${GMLFUZZ_SAVE:-} ]]; then
    for t in "${TARGETS[@]}"; do
      if compgen -G "$WORK/$t/artifacts/*" >/dev/null; then
        mkdir -p "$GMLFUZZ_SAVE/$t" && cp "$WORK/$t/artifacts/"* "$GMLFUZZ_SAVE/$t/"
        echo "run.sh: reproducers of $t saved in $GMLFUZZ_SAVE/$t/" >&2
      fi
    done
  fi
  echo "run.sh: FAILED: crash files are under $WORK/<target>/artifacts/; reproduce one with" >&2
  echo "  $BUILD/fuzz/TARGET FILE            (add -minimize_crash=1 -runs=100000 to shrink it)" >&2
  exit 1
fi
exit 0
