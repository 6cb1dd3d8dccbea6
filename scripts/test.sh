#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite (ctest).
#   scripts/test.sh [ctest options, e.g. -L unit or -R Voronoi]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
jobs="$(nproc 2>/dev/null || echo 2)"
ctest --test-dir build --output-on-failure -j "$jobs" "$@"
