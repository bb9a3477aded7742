#!/usr/bin/env bash
# Configures and builds seastrip (Release, warnings as errors) in build/release.
# Usage: scripts/build.sh [cmake --build arguments, e.g. --target seastrip_cli]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
if [ ! -f build/release/CMakeCache.txt ]; then
  cmake --preset release >/dev/null
else
  # An earlier configure may have restricted the test folders or benchmarks: undo that.
  cmake -S . -B build/release -DSEASTRIP_TEST_MODULES= -DSEASTRIP_BUILD_BENCHMARKS=ON >/dev/null
fi
cmake --build build/release -j"$jobs" "$@"
