#!/usr/bin/env bash
# The main job: install what is missing, build, then
#  - with a display: open the artist's window on the bundled demo piece
#    (Bach's Prelude in C major, played through swarmpaint's own synth);
#  - with none (no DISPLAY / WAYLAND_DISPLAY): paint the same piece headless,
#    through the synth and the audio analysis, into out/demo.png.
#   scripts/run.sh [extra options for 'swarmpaint gui' or 'swarmpaint render']
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh --target swarmpaint
demo=assets/music/bach-prelude-c-major-bwv846.mid
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    echo "Opening the window on $demo (close it to stop)"
    exec ./build/src/swarmpaint gui --music "$demo" "$@"
fi
mkdir -p out
echo "No display: painting $demo headless"
./build/src/swarmpaint render "$demo" --via-audio --out out/demo.png "$@"
echo "The painting is in $(pwd)/out/demo.png"
