#!/usr/bin/env bash
# The main job on the built-in default: set-up, build, analyse the default rotation and write
# the default figure to out/default.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
./build/release/app/rotviz analyze
mkdir -p out
./build/release/app/rotviz render -o out/default.png
