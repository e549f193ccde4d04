#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerates tests/golden/<scene>.png from assets/scenes/<scene>.toml — the only way goldens
# change — and the gallery's docs/gallery/<scene>.pdf, .svg and .tikz beside them. Look at every changed golden at full size before committing it, and say why it changed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
for scene in assets/scenes/*.toml; do
  name=$(basename "$scene" .toml)
  ./build/release/app/rotviz render "$scene" -q --width 480 --height 270 -o "tests/golden/$name.png"
  echo "tests/golden/$name.png"
  # The gallery (docs/guide/vector-output.md) shows the same figure as vector files beside the golden (.tikz: to \input in LaTeX).
  for ext in pdf svg tikz; do
    ./build/release/app/rotviz render "$scene" -q --width 480 --height 270 -o "docs/gallery/$name.$ext"
  done
done
# Animation goldens: keyframes and fingerprints of every animated scene (tests/cli/animation_golden_test.cpp).
ROTVIZ_UPDATE_GOLDENS=1 ./build/release/tests/cli/rotviz_animation_golden_tests --gtest_filter='AnimationGolden.Every*'
echo "tests/golden/animations/"
