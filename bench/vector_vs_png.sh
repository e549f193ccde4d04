#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The reference figure (assets/scenes/reference.toml, 1280×720) as PDF, SVG and EPS against its
# PNG: each a whole `rotviz render` process, interleaved in one run so all see the same machine
# load. Reports medians of wall and CPU time, the ratios to the PNG (issue 10: PDF ≤ 3×) and the
# file sizes (PDF ≤ 500 KB, SVG ≤ 1.5 MB).
#   bash bench/vector_vs_png.sh [RUNS]        (default 7)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-7}
cmake --preset release >/dev/null && cmake --build --preset release --target rotviz >/dev/null
rotviz=./build/release/app/rotviz
scene=assets/scenes/reference.toml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
timed() { /usr/bin/time -f '%e %U %S' -o "$1" "${@:2}" >/dev/null; awk '{print $1, $2 + $3}' "$1"; }

formats=(png pdf svg eps)
for f in "${formats[@]}"; do $rotviz render "$scene" -q -o "$tmp/warm.$f"; done  # page cache, not timed
for ((i = 0; i < runs; i++)); do
  for f in "${formats[@]}"; do timed "$tmp/t" $rotviz render "$scene" -q -o "$tmp/fig.$f" >>"$tmp/$f.times"; done
done
pw=$(cut -d' ' -f1 "$tmp/png.times" | median); pc=$(cut -d' ' -f2 "$tmp/png.times" | median)
printf 'reference figure 1280x720, %d runs each, medians of whole processes (load average %s):\n' "$runs" "$(cut -d' ' -f1 /proc/loadavg)"
printf '         wall      CPU       wall/PNG  CPU/PNG   size\n'
for f in "${formats[@]}"; do
  w=$(cut -d' ' -f1 "$tmp/$f.times" | median); c=$(cut -d' ' -f2 "$tmp/$f.times" | median)
  printf '  %-5s %6.3f s  %6.3f s  %6.2fx   %6.2fx   %7d bytes\n' "$f" "$w" "$c" \
    "$(echo "$w $pw" | awk '{print $1 / $2}')" "$(echo "$c $pc" | awk '{print $1 / $2}')" "$(stat -c %s "$tmp/fig.$f")"
done
printf 'stages: '
$rotviz render "$scene" -o "$tmp/s.pdf" --times 2>&1 | sed -n 's/^rotviz: times (ms): //p'
