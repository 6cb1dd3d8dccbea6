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
# given OPTION...: true when the extra options hold one of them (an option
# given twice is an error, so the user's replaces the default).
given() {
    local arg name
    for arg in "${extra[@]}"; do
        for name in "$@"; do
            [ "$arg" = "$name" ] || [ "${arg%%=*}" = "$name" ] && return 0
        done
    done
    return 1
}
extra=("$@")
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    defaults=()
    if given --music; then
        echo "Opening the window (close it to stop)"
    else
        defaults+=(--music "$demo")
        echo "Opening the window on $demo (close it to stop)"
    fi
    exec ./build/src/swarmpaint gui "${defaults[@]}" "$@"
fi
out=out/demo.png
for ((i = 0; i < ${#extra[@]}; i++)); do
    case "${extra[$i]}" in
        --out=*) out="${extra[$i]#--out=}" ;;
        --out|-o) out="${extra[$((i + 1))]:-$out}" ;;
    esac
done
defaults=()
given --via-audio || defaults+=(--via-audio)
given --out -o || defaults+=(--out "$out")
mkdir -p "$(dirname "$out")"
echo "No display: painting $demo headless"
./build/src/swarmpaint render "$demo" "${defaults[@]}" "$@"
echo "The painting is in $(cd "$(dirname "$out")" && pwd)/$(basename "$out")"
