#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job on the built-in default: set-up, build, analyse the default rotation and write
# the default figure to out/default.png and the default animation (60 frames, a video) to
# out/animation/ and out/animation.mp4.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
./build/release/app/rotviz analyze
mkdir -p out
./build/release/app/rotviz render -o out/default.png
./build/release/app/rotviz animate -o out/animation --video out/animation.mp4
