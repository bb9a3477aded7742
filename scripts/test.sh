#!/usr/bin/env bash
# Installs what is missing, builds everything (Release, warnings as errors) and
# runs every test, validation included. `ctest -L validation` runs those alone.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir build/release --output-on-failure -j"$jobs"
