#!/usr/bin/env bash
# Configure and build swarmpaint into ./build (Release; another folder with
# SWARMPAINT_BUILD_DIR). Options:
#   --target T   build only target T (e.g. swarmpaint); default: everything
#   other args   go to CMake's configure step, e.g. -DSWARMPAINT_SANITIZE=ON
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${SWARMPAINT_BUILD_DIR:-build}"
jobs="$(nproc 2>/dev/null || echo 2)"
target=()
configure=()
while [ $# -gt 0 ]; do
    case "$1" in
        --target) target=(--target "$2"); shift 2 ;;
        *) configure+=("$1"); shift ;;
    esac
done
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${configure[@]}" >/dev/null
cmake --build "$build_dir" -j "$jobs" "${target[@]}"
