#!/usr/bin/env bash
# Runs every libFuzzer harness (fuzz/) with the address and undefined-
# behaviour sanitizers for SECONDS each (default 600), from the seed corpus
# of fuzz/corpus/<target>/, and counts the findings by class.
#   scripts/fuzz.sh [SECONDS] [TARGET...]      e.g. scripts/fuzz.sh 60 mesh_ply
# Needs clang-14 and libclang-rt-14-dev (scripts/setup.sh installs them).
# The growing corpus and the findings go to build/fuzz/corpus/<target>/ and
# build/fuzz/findings/<target>/ (crash-*, leak-*, timeout-*, oom-*); the seed
# corpus in the repository is only read. A finding, once fixed, is saved as
# tests/data/fuzz/<target>/<name> with <name>.expected (README "Fuzzing").
# Exits 1 if any harness found anything. FORK=0 runs in one process (stops at
# the first finding); JOBS sets the build's parallelism.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(case_yaml offsets_seastrip offsets_pdstrip mesh_stl mesh_obj mesh_ply mesh_gdf
                                     mesh_dat contour scatter)

if [ -z "${NO_BUILD:-}" ]; then  # NO_BUILD=1: run the harnesses as built
  if [ ! -f build/fuzz/build.ninja ]; then
    cmake --preset fuzz ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER}
  fi
  cmake --build build/fuzz -j"${JOBS:-2}" --target $(printf 'fuzz_%s ' "${targets[@]}")
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
printf '%-18s %8s %8s %6s %6s %8s %5s %9s\n' target seconds runs crash leak timeout oom corpus
for t in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$t findings=build/fuzz/findings/$t
  mkdir -p "$corpus" "$findings"
  log=build/fuzz/$t.log
  # -timeout: an input taking 10 s is a hang; -rss_limit_mb: 2 GB is a blow-up.
  build/fuzz/fuzz/fuzz_"$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$findings/" -fork="${FORK:-1}" -ignore_crashes=1 -ignore_timeouts=1 \
    -ignore_ooms=1 "$corpus" "fuzz/corpus/$t" >"$log" 2>&1 || true
  # fork mode (the default: a crash does not end the campaign) prints "#<runs>: cov: ..." lines.
  runs=$(grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#')
  count() { find "$findings" -name "$1-*" | wc -l; }
  c=$(count crash) l=$(count leak) h=$(count timeout) o=$(count oom)
  printf '%-18s %8s %8s %6s %6s %8s %5s %9s\n' "$t" "$seconds" "$runs" "$c" "$l" "$h" "$o" "$(ls "$corpus" | wc -l)"
  [ $((c + l + h + o)) -eq 0 ] || status=1
done
exit $status
