#!/usr/bin/env bash
# The main job on the built-in default: set-up, build, then analyse the default rotation.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
./build/release/app/rotviz analyze
