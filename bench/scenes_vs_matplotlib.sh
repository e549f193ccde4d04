#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every scene of assets/scenes and the built-in default, each a 60-frame animation at 1280×720
# drawn by `rotviz animate` as a whole process, against matplotlib's reference animation
# (bench/mpl_reference.py) and the reference still against matplotlib's still, interleaved
# in one run so all see the same machine load (issue 19's targets). Then the peak memory of the
# built-in default's animation at 1920×1080, 60 frames against 240 (flat in the frame count).
#   bash bench/scenes_vs_matplotlib.sh [RUNS]          (default 3; medians)
#   ROTVIZ=build/other/app/rotviz bash bench/…          (that binary; builds nothing)
# A staged scene (its stages set its length) draws its first 60 frames (--frames 0:60).
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
bash scripts/install-deps.sh --bench
[[ -n ${ROTVIZ:-} ]] || bash scripts/build.sh release >/dev/null
rotviz=${ROTVIZ:-./build/release/app/rotviz}
mpl=bench/mpl_reference.py
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

now() { date +%s.%N; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
scenes=(default)
for f in assets/scenes/*.toml; do scenes+=("$(basename "$f" .toml)"); done
# animate's arguments for a scene: the file (none: the built-in default) and 60 frames.
args() {
  local s=$1
  [[ $s == default ]] || printf '%s\n' "assets/scenes/$s.toml"
  if [[ $s != default ]] && grep -qE '^\[\[animation\.stages\]\]|^euler_steps *= *true' "assets/scenes/$s.toml"; then
    printf '%s\n' --frames 0:60
  else
    printf '%s\n' --frames-count 60
  fi
  printf '%s\n' --width 1280 --height 720 -q
}
translucent() {  # opacity below 1 (the default body is translucent)
  [[ $1 == default ]] && { echo yes; return; }
  grep -qE '^opacity *= *1(\.0*)? *(#.*)?$' "assets/scenes/$1.toml" && echo no || echo yes
}
timed() { local t0; t0=$(now); "$@" >/dev/null; echo "$t0 $(now)" | awk '{print $2 - $1}'; }

load0=$(cut -d' ' -f1-3 /proc/loadavg)
$rotviz animate assets/scenes/reference.toml -q -o "$tmp/warm" --frames 0:2   # page cache, not timed
for ((i = 0; i < runs; i++)); do
  for s in "${scenes[@]}"; do
    rm -rf "$tmp/rv"
    mapfile -t a < <(args "$s")
    timed $rotviz animate "${a[@]}" -o "$tmp/rv" >>"$tmp/$s.times"
    n=$(ls "$tmp/rv"/frame_*.png | wc -l)
    [[ $n -eq 60 ]] || { echo "bench: $s wrote $n frames, not 60" >&2; exit 1; }
  done
  rm -rf "$tmp/mpl"
  timed /usr/bin/python3 "$mpl" --frames "$tmp/mpl" >>"$tmp/mpl.times"
  timed $rotviz render assets/scenes/reference.toml -q --width 1280 --height 720 -o "$tmp/still.png" >>"$tmp/still.times"
  timed /usr/bin/python3 "$mpl" --still "$tmp/mpl_still.png" >>"$tmp/mpl_still.times"
done
m=$(median <"$tmp/mpl.times")
printf '60 frames at 1280x720 per scene, %d runs, median whole process; matplotlib reference animation %.2f s\n\n' "$runs" "$m"
printf '| scene | translucent | rotviz | frames/s | × matplotlib |\n|---|---|---|---|---|\n'
for s in "${scenes[@]}"; do
  r=$(median <"$tmp/$s.times")
  printf '| %s | %s | %.2f s | %.1f | %.1f× |\n' "$s" "$(translucent "$s")" "$r" "$(echo "$r" | awk '{print 60 / $1}')" \
    "$(echo "$m $r" | awk '{print $1 / $2}')"
done
rs=$(median <"$tmp/still.times"); ms=$(median <"$tmp/mpl_still.times")
printf '| reference still | no | %.2f s | | %.1f× (matplotlib still %.2f s) |\n' "$rs" "$(echo "$ms $rs" | awk '{print $1 / $2}')" "$ms"
peak() { /usr/bin/time -f '%M' "$@" 2>&1 >/dev/null | tail -n 1; }
for n in 60 240; do
  rm -rf "$tmp/mem"
  printf '\npeak RSS, built-in default, %d frames at 1920x1080: %s MB' "$n" \
    "$(( $(peak $rotviz animate -q --frames-count "$n" --width 1920 --height 1080 -o "$tmp/mem") / 1024 ))"
done
printf '\nload average (1, 5, 15 min): %s at the start, %s at the end (2 cores)\n' "$load0" "$(cut -d' ' -f1-3 /proc/loadavg)"
