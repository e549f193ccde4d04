#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A first figure: installs only what the build and the run need (install-deps.sh), builds only
# the programs (the `user` preset: no tests, benchmarks or fuzzers), then analyses the default
# rotation and writes the default figure to out/default.png and the default animation (60
# frames, a video) to out/animation/ and out/animation.mp4.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh user rotviz
./build/user/app/rotviz analyze
mkdir -p out
./build/user/app/rotviz render -o out/default.png
./build/user/app/rotviz animate -o out/animation --video out/animation.mp4
