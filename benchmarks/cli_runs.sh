#!/usr/bin/env bash
# Whole-process cost of `seastrip rao` on the shipped hulls, with and without
# forward speed (docs/performance.md#cli-runs): what a user of the CLI gets,
# case reading, slicing, section solves, motions and output writing included.
#
#   benchmarks/cli_runs.sh [BIN] [REPEATS]        # CPU seconds, medians
#   CALLGRIND=1 benchmarks/cli_runs.sh [BIN]      # instruction counts instead
#   BASE=old/bin/seastrip benchmarks/cli_runs.sh build/release/bin/seastrip
#                                                  # paired runs, old and new interleaved
#
# BIN defaults to build/release/bin/seastrip, REPEATS to 5. Per case it prints
# the median user + system CPU time, the median system time alone and the
# median wall time of REPEATS runs (with BASE, the same for BASE, the runs
# alternating so that a change in the machine's load hits both alike). On a
# shared machine wall time is noisy; CPU time less so; callgrind's instruction
# counts (CALLGRIND=1, one run each, ~50x slower) are repeatable to 0.1%.
#
# Cases: the shipped case files as they are, and variants written to a
# temporary folder: Wigley I at zero speed only, Wigley I with Lewis sections
# (the same speeds), the S-175 at zero speed only, at zero speed and 20 kn
# (one forward speed: its cost over the zero-speed run is what forward speed
# adds, same strips, frequencies and headings), and with Lewis sections; the
# box with close-fit sections (the work PDStrip does on it).
# ONLY=REGEX runs the cases whose name matches.
set -euo pipefail
cd "$(dirname "$0")/.."

bin=$(realpath "${1:-build/release/bin/seastrip}")
repeats=${2:-5}
base=${BASE:+$(realpath "$BASE")}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The variants: the Wigley I hull folder copied, its case file edited.
cp hulls/wigley-1/wigley-1.offsets "$tmp/"
sed 's/^\(  speeds:\).*/\1 [0.0]/' hulls/wigley-1/wigley-1.yaml >"$tmp/wigley-1-zero-speed.yaml"
sed 's/^\(  method:\).*/\1 lewis/' hulls/wigley-1/wigley-1.yaml >"$tmp/wigley-1-lewis.yaml"
cp hulls/s175/s175.offsets "$tmp/"
sed 's/^\(  speeds:\).*/\1 [0.0]/' hulls/s175/s175.yaml >"$tmp/s175-zero-speed.yaml"
sed 's/^\(  speeds:\).*/\1 [0.0, 10.288889]/' hulls/s175/s175.yaml >"$tmp/s175-one-speed.yaml"
sed 's/^\(  method:\).*/\1 lewis/' hulls/s175/s175.yaml >"$tmp/s175-lewis.yaml"
# The box as PDStrip solves it (close-fit panels; docs/performance.md, PDStrip side by side).
sed -e 's/^\(  method:\).*/\1 closefit/' -e "s|^\(  mesh:\).*|\1 $PWD/hulls/box-100x20x5/box.stl|" \
  hulls/box-100x20x5/box-100x20x5.yaml >"$tmp/box-closefit.yaml"

cases=(
  "box 100x20x5, half-circle, 96 w x 2 headings, U = 0|hulls/box-100x20x5/box-100x20x5.yaml"
  "box 100x20x5, close-fit, 96 w x 2 headings, U = 0|$tmp/box-closefit.yaml"
  "North Sea barge, close-fit, 93 w x 13 headings, U = 0|hulls/north-sea-barge/north-sea-barge.yaml"
  "Wigley I, close-fit, 61 w, head seas, U = 0|$tmp/wigley-1-zero-speed.yaml"
  "Wigley I, close-fit, 61 w, head seas, Fn 0, 0.2, 0.3|hulls/wigley-1/wigley-1.yaml"
  "Wigley I, Lewis, 61 w, head seas, Fn 0, 0.2, 0.3|$tmp/wigley-1-lewis.yaml"
  "Wigley III mesh, close-fit, 61 w, head seas, Fn 0, 0.2, 0.3|hulls/wigley-3/wigley-3.yaml"
  "S-175, close-fit, 36 w x 7 headings, U = 0|$tmp/s175-zero-speed.yaml"
  "S-175, close-fit, 36 w x 7 headings, 0 and 20 kn|$tmp/s175-one-speed.yaml"
  "S-175, close-fit, 36 w x 7 headings, 0 to 20 kn (5 speeds)|hulls/s175/s175.yaml"
  "S-175, Lewis, 36 w x 7 headings, 0 to 20 kn (5 speeds)|$tmp/s175-lewis.yaml"
)
if [ -n "${ONLY:-}" ]; then
  kept=()
  for c in "${cases[@]}"; do [[ ${c%%|*} =~ $ONLY ]] && kept+=("$c"); done
  cases=("${kept[@]}")
fi

median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

# One timed run: "cpu sys wall" in seconds, to the millisecond (bash's time;
# /usr/bin/time prints hundredths, too coarse for the box's 30 ms).
timed() {
  local TIMEFORMAT='%3U %3S %3R'
  { time "$1" rao "$2" >/dev/null 2>&1; } 2>"$tmp/time"
  awk '{printf "%.3f %.3f %.3f\n", $1 + $2, $2, $3}' "$tmp/time"
}

if [ -n "${CALLGRIND:-}" ]; then
  printf '%-62s %16s\n' case instructions
  for c in "${cases[@]}"; do
    name=${c%%|*} file=${c#*|}
    n=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" rao "$file" 2>&1 >/dev/null |
      awk '/Collected/ {print $NF}')
    printf '%-62s %16s\n' "$name" "$n"
  done
  exit 0
fi

report() {  # label, file of "cpu sys wall" lines
  printf '  %-4s cpu %7.3f s  sys %6.3f s  wall %7.3f s\n' "$1" "$(cut -d' ' -f1 "$2" | median)" \
    "$(cut -d' ' -f2 "$2" | median)" "$(cut -d' ' -f3 "$2" | median)"
}
echo "medians of $repeats runs; cpu = user + system"
for c in "${cases[@]}"; do
  name=${c%%|*} file=${c#*|}
  : >"$tmp/new" >"$tmp/old"
  for ((r = 0; r < repeats; r++)); do
    [ -n "$base" ] && timed "$base" "$file" >>"$tmp/old"
    timed "$bin" "$file" >>"$tmp/new"
  done
  echo "$name"
  [ -n "$base" ] && report old "$tmp/old"
  report new "$tmp/new"
done
