#!/usr/bin/env bash
# Install the Debian packages swarmpaint needs to build, test and run.
# Only packages that are missing are installed, so a second run takes a second.
# Runs apt-get directly as root (CI), through sudo otherwise.
#
#   scripts/install-deps.sh [--with-eval]
#     --with-eval   also the tools that render and score the evaluation corpus
set -euo pipefail

packages=(
    build-essential cmake pkg-config git
    libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev
    libbox2d-dev
    libopencv-dev
    libaubio-dev
    libimgui-dev libstb-dev libglfw3-dev libosmesa6-dev libgl-dev
    librtaudio-dev
    libpng-dev
    nlohmann-json3-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    xvfb xauth
    sox             # the audio-format tests write FLAC, Ogg Vorbis and AIFF with it
)
if [ "${1:-}" = "--with-eval" ]; then
    packages+=(fluidsynth fluid-soundfont-gm python3-numpy python3-mido python3-mir-eval)   # sox is above
fi

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all ${#packages[@]} packages present"
    exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
