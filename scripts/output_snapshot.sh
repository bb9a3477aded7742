#!/usr/bin/env bash
# Writes every output of the CLI on the shipped hulls into DIR: the proof that a
# refactor keeps behaviour. Run it with the binary before and after a change and
# compare the two folders byte for byte:
#
#   scripts/output_snapshot.sh old/bin/seastrip /tmp/before
#   scripts/output_snapshot.sh build/release/bin/seastrip /tmp/after
#   diff -r /tmp/before /tmp/after && echo identical
#
# (`scripts/output_snapshot.sh --compare OLD_BIN NEW_BIN` does all three.) The
# commands cover every subcommand and every format: text, JSON, CSV, SVG, HTML,
# WAMIT, netCDF (dumped with ncdump when it is installed, else compared as
# bytes), PDStrip, panel meshes, hull files. stderr is kept too, so a changed
# warning shows. Fields a change adds on purpose are listed in its commit.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${1:-}" = "--compare" ]; then
  old=$2 new=$3
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  "$0" "$old" "$tmp/old" >/dev/null
  "$0" "$new" "$tmp/new" >/dev/null
  if diff -r "$tmp/old" "$tmp/new"; then
    echo "output_snapshot: identical ($(find "$tmp/new" -type f | wc -l) files)"
  else
    echo "output_snapshot: outputs differ" >&2
    exit 1
  fi
  exit 0
fi

bin=$(realpath "$1")
out=$2
rm -rf "$out"
mkdir -p "$out"

n=0
# run NAME ARGS...: stdout to NAME.out, stderr to NAME.err, exit status to NAME.rc
run() {
  local name=$1
  shift
  set +e
  "$bin" "$@" >"$out/$name.out" 2>"$out/$name.err"
  echo $? >"$out/$name.rc"
  set -e
  n=$((n + 1))
}

barge=hulls/north-sea-barge/north-sea-barge.yaml
for hull in hulls/*/; do
  h=$(basename "$hull")
  c=$hull$h.yaml
  run "$h.hydrostatics" hydrostatics "$c"
  run "$h.hydrostatics.json" hydrostatics "$c" --format json
  run "$h.sections" sections "$c" --plot "$out/$h.body-plan.svg"
  run "$h.sections.json" sections "$c" --format json
  run "$h.coefficients" coefficients "$c"
  run "$h.coefficients.json" coefficients "$c" --format json
  run "$h.rao" rao "$c" --plot "$out/$h.rao.svg"
  run "$h.rao.json" rao "$c" --format json
  run "$h.rao.csv" rao "$c" --format csv
  run "$h.response" response "$c" --hs 3 --tp 8
  run "$h.response.json" response "$c" --hs 3 --tp 8 --format json
  run "$h.response.spread.json" response "$c" --hs 2 --tp 9 --spectrum torsethaugen --spreading 2 --format json
  run "$h.report" report "$c" -o "$out/$h.report.html" --hs 3 --tp 8
  mkdir -p "$out/$h.pdstrip"
  run "$h.export.wamit" export "$c" --format wamit -o "$out/$h.wamit"
  run "$h.export.netcdf" export "$c" --format netcdf -o "$out/$h.nc"
  run "$h.export.csv" export "$c" --format csv -o "$out/$h.tables"
  run "$h.export.pdstrip" export "$c" --format pdstrip -o "$out/$h.pdstrip"
  run "$h.export.gdf" export "$c" --format gdf -o "$out/$h.gdf"
  run "$h.export.nemoh" export "$c" --format nemoh -o "$out/$h.dat"
done
run barge.operability operability "$barge" --plot "$out/barge.operability.svg"
run barge.operability.json operability "$barge" --format json
run barge.case barge "$barge"
run barge.case.compare.json barge "$barge" --compare --format json
run barge.closed barge --length 91.44 --breadth 27.43 --draft 4 --kg 6.7 --roll-gyration 9.6 --wave-height 2 --wave-period 8
run barge.closed.json barge --length 91.44 --breadth 27.43 --draft 4 --kg 6.7 --roll-gyration 9.6 --wave-height 2 --wave-period 8 --format json
run barge.compare barge --length 91.44 --breadth 27.43 --draft 4 --kg 6.7 --roll-gyration 9.6 --compare
run barge.sweep barge --length 91.44 --breadth 27.43 --draft 4 --kg 6.7 --roll-gyration 9.6 --wave-height 2 --wave-period 8 \
  --sweep kg=5:9:5 --plot "$out/barge.sweep.svg"
run barge.variants.radiated barge --length 91.44 --breadth 27.43 --draft 4 --kg 6.7 --wave-period 8 --heave-radiated-damping --roll-added-lewis
run barge.variants.inertia.json barge --length 91.44 --breadth 27.43 --draft 4 --kg 6.7 --roll-added-inertia 1e7 --wave-period 9 --heading 135 --format json
run barge.variants.sweep.csv barge --length 91.44 --breadth 27.43 --draft 4 --kg 6.7 --sweep wave-period=4:16:7 --format csv
run barge.variants.sweep.json barge --length 91.44 --breadth 27.43 --draft 4 --kg 6.7 --sweep kg=5:20:4 --roll-added-coefficient 0.2 --format json
run section.closefit section --method closefit --rectangle 20,5 --omega 0.3,0.6,0.9 --plot "$out/section.svg"
run section.lewis.json section --method lewis --lewis 20,5,0.9 --omega 0.3,0.6,0.9 --format json
run section.halfcircle section --method halfcircle --semicircle 5 --omega 0.3,0.6,0.9
run hull.box hull box --length 100 --breadth 20 --depth 10 -o "$out/box.stl"
run hull.wigley hull wigley --form 1 -o "$out/wigley.offsets"
# Errors: the message and the exit status are behaviour too.
run error.missing rao hulls/does-not-exist.yaml
run error.section section --method closefit --omega -1 --rectangle 20,5

# netCDF (HDF5) files are compared by their content where ncdump is installed.
if command -v ncdump >/dev/null 2>&1; then
  for f in "$out"/*.nc; do
    [ -e "$f" ] || continue
    ncdump "$f" >"$f.cdl"
    rm "$f"
  done
fi
# The folder's own name, which the CLI echoes in "wrote PATH" lines, is not behaviour.
for f in "$out"/*.out "$out"/*.err; do
  sed -i "s|$out|OUT|g" "$f"
done
echo "output_snapshot: $n runs written to $out"
