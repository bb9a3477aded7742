#!/usr/bin/env bash
# The main job on the shipped North Sea barge: installs what is missing, builds
# the CLI, and prints what a user wants to see first.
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
"$seastrip" rao "$case" | head -45
echo "   ... (the full table: $seastrip rao $case)"
echo
echo "== seastrip barge: the seed report's closed forms for the same barge, H = 2 m, T = 8 s"
"$seastrip" barge --length 91.44 --breadth 27.43 --draft 4.0 --kg 6.7 --roll-gyration 9.6 \
  --wave-height 2 --wave-period 8
echo
echo "== seastrip sections $case --plot build/north-sea-barge-body-plan.svg (first strips)"
"$seastrip" sections "$case" --plot build/north-sea-barge-body-plan.svg | head -8
echo "body plan written to build/north-sea-barge-body-plan.svg"
