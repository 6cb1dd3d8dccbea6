#!/usr/bin/env bash
# Configure and build swarmpaint into ./build (Release). Extra arguments go to
# CMake's configure step, e.g. scripts/build.sh -DSWARMPAINT_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${SWARMPAINT_BUILD_DIR:-build}"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build_dir" -j "$jobs"
