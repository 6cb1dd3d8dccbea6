#!/usr/bin/env bash
# The main job: install what is missing, build, and paint the bundled demo
# piece (Bach's Prelude in C major, played through swarmpaint's own synth and
# analysed as audio) into out/demo.png.
#   scripts/run.sh [extra options for 'swarmpaint render']
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh --target swarmpaint
mkdir -p out
./build/src/swarmpaint render assets/music/bach-prelude-c-major-bwv846.mid --via-audio --out out/demo.png "$@"
echo "The painting is in $(pwd)/out/demo.png"
