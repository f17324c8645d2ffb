#!/usr/bin/env bash
# tests/fuzz/campaign.sh: a long fuzzing campaign, N executions per target, in two passes:
#   1. explore with the targets built for speed (coverage + _GLIBCXX_ASSERTIONS +
#      GML_CHECK_EFFECTS, no ASan/UBSan: build-fuzz-fast/), up to N inputs per target;
#   2. replay every input that pass kept (the grown corpus) and any crash file under the
#      ASan+UBSan build (build-fuzz/), one process per batch of inputs.
# A memory error that pass 1 cannot see is caught in pass 2 as long as the input reaching it is
# in the corpus, which holds every input that found new coverage.
#
#   tests/fuzz/campaign.sh [-j N] EXECUTIONS [TARGET...]     (default: all targets, -j 1)
#
# The work directory (grown corpora, logs, crash files) is kept and named at the end; set
# GMLFUZZ_WORK=DIR to choose it. Exits 1 if either pass found anything.
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
JOBS=1
if [[ ${1:-} == -j ]]; then JOBS=$2; shift 2; fi
[[ $# -ge 1 && $1 =~ ^[0-9]+$ ]] || { sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
RUNS=$1
shift
TARGETS=("$@")
[[ ${#TARGETS[@]} -gt 0 ]] || TARGETS=(fuzz_reader fuzz_eval fuzz_stl fuzz_obj fuzz_ply fuzz_off fuzz_gltf fuzz_glb)
WORK=${GMLFUZZ_WORK:-$(mktemp -d "${TMPDIR:-/tmp}/gmlcampaign.XXXXXX")}
mkdir -p "$WORK"
FAST=$ROOT/build-fuzz-fast
SAN=$ROOT/build-fuzz

configure() {  # DIR SANITIZE
  grep -qs '^GMLRUN_FUZZ:BOOL=ON' "$1/CMakeCache.txt" && return
  local gen=()
  command -v ninja >/dev/null 2>&1 && gen=(-G Ninja)
  CXX=clang++ CC=clang cmake -S "$ROOT" -B "$1" "${gen[@]}" -DGMLRUN_FUZZ=ON \
    -DGMLRUN_FUZZ_SANITIZE="$2" -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$WORK/configure-${1##*/}.log" 2>&1 ||
    { tail -30 "$WORK/configure-${1##*/}.log" >&2; exit 2; }
}
configure "$FAST" OFF
configure "$SAN" ON
cmake --build "$SAN" --target "${TARGETS[@]}" >"$WORK/build-san.log" 2>&1 ||
  { tail -30 "$WORK/build-san.log" >&2; exit 2; }

# Pass 1. The time limit is only a backstop; -runs ends each target.
rc1=0
GMLFUZZ_BUILD=$FAST GMLFUZZ_WORK=$WORK/explore GMLFUZZ_FLAGS="-runs=$RUNS ${GMLFUZZ_FLAGS:-}" \
  bash "$HERE/run.sh" -j "$JOBS" 86400 "${TARGETS[@]}" | tee "$WORK/explore.txt" || rc1=$?

# Pass 2.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
rc2=0
printf '\n%-12s %8s  %s\n' target inputs "ASan+UBSan replay"
for t in "${TARGETS[@]}"; do
  dir=$WORK/explore/$t
  list=$WORK/$t.replay
  find "$dir/corpus" "$dir/artifacts" -type f 2>/dev/null | sort >"$list"
  n=$(wc -l <"$list")
  mask=1
  [[ $t == fuzz_eval ]] && mask=3
  if (cd "$dir" && xargs -a "$list" -n 500 "$SAN/fuzz/$t" -timeout=60 -rss_limit_mb=2048 \
        -close_fd_mask=$mask >"$WORK/$t.replay.log" 2>&1); then
    printf '%-12s %8s  %s\n' "$t" "$n" ok
  else
    rc2=1
    why=$(grep -m1 -o -E 'ERROR: [A-Za-z]+: [a-zA-Z -]+|runtime error: .*|fuzz_[a-z]+: .*' "$WORK/$t.replay.log" || echo "failed")
    printf '%-12s %8s  %s (see %s)\n' "$t" "$n" "$why" "$WORK/$t.replay.log"
  fi
done
echo "campaign.sh: kept $WORK"
[[ $rc1 -eq 0 && $rc2 -eq 0 ]]
