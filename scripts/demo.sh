#!/usr/bin/env bash
# The main job on the shipped North Sea barge: installs what is missing, builds
# the CLI, prints what a user wants to see first and writes the HTML report.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh --target seastrip_cli >/dev/null
seastrip=build/release/bin/seastrip
case=hulls/north-sea-barge/north-sea-barge.yaml

echo "== seastrip hydrostatics $case"
"$seastrip" hydrostatics "$case"
echo
echo "== seastrip rao $case (strip theory, close-fit sections; --format json or csv for scripts)"
# Whole outputs go to files first: `seastrip ... | head` would end the run with
# SIGPIPE (exit 141 under pipefail) once the table outgrows the pipe.
"$seastrip" rao "$case" > build/north-sea-barge-rao.txt
head -45 build/north-sea-barge-rao.txt
echo "   ... (the full table: build/north-sea-barge-rao.txt)"
echo
echo "== seastrip barge: the seed report's closed forms for the same barge, H = 2 m, T = 8 s"
"$seastrip" barge --length 91.44 --breadth 27.43 --draft 4.0 --kg 6.7 --roll-gyration 9.6 \
  --wave-height 2 --wave-period 8
echo
echo "== seastrip sections $case --plot build/north-sea-barge-body-plan.svg (first strips)"
"$seastrip" sections "$case" --plot build/north-sea-barge-body-plan.svg > build/north-sea-barge-sections.txt
head -8 build/north-sea-barge-sections.txt
echo "body plan written to build/north-sea-barge-body-plan.svg"
echo
echo "== seastrip report $case -o build/north-sea-barge-report.html"
"$seastrip" report "$case" -o build/north-sea-barge-report.html
echo "report written to build/north-sea-barge-report.html (one self-contained page: open it in any browser)"
echo
echo "== the same case from Python (import seastrip; Debian's /usr/bin/python3)"
PYTHONPATH=build/release/python /usr/bin/python3 - "$case" <<'PY'
import sys
import seastrip
case = seastrip.load_case(sys.argv[1])
ds = seastrip.solve(case, sectional=False)
roll = ds["seastrip_natural_period"].sel(seastrip_natural_mode="Roll")
print(f"{case.name}: {ds.sizes['omega']} frequencies x {ds.sizes['wave_direction']} headings, "
      f"roll natural period {float(roll):.2f} s")
PY
