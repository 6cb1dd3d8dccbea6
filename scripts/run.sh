#!/usr/bin/env bash
# The main job: install what is missing, build, and paint the bundled demo.
# (Until the GUI lands this is a headless render to a PNG.)
#   scripts/run.sh [extra options for 'swarmpaint simulate']
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh --target swarmpaint
mkdir -p out
./build/src/swarmpaint simulate assets/scenarios/demo.json --out out/demo.png "$@"
echo "The painting is in $(pwd)/out/demo.png"
