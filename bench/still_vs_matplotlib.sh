#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The reference still (bench/mpl_reference.py describes it; 1280×720) drawn by rotviz and by matplotlib's
# mplot3d, each as a whole process, interleaved in one run so both see the same machine load.
# Reports medians, the ratio, rotviz's per-stage breakdown and peak memory (1280×720 and 4K).
#   bash bench/still_vs_matplotlib.sh [RUNS]        (default 7)
#   ROTVIZ=build/other/app/rotviz bash bench/…      (that binary; builds nothing)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-7}
bash scripts/install-deps.sh --bench
[[ -n ${ROTVIZ:-} ]] || { cmake --preset release >/dev/null && cmake --build --preset release --target rotviz >/dev/null; }
rotviz=${ROTVIZ:-./build/release/app/rotviz}
mpl=bench/mpl_reference.py
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

$rotviz render assets/scenes/reference.toml -q -o "$tmp/warm.png"   # page cache, not timed
# Each run records wall time and CPU time (user + sys); on a loaded machine the CPU ratio is the
# steadier of the two, since waiting for a core is not counted.
timed() { /usr/bin/time -f '%e %U %S' -o "$1" "${@:2}" >/dev/null; awk '{print $1, $2 + $3}' "$1"; }
for ((i = 0; i < runs; i++)); do
  timed "$tmp/t" $rotviz render assets/scenes/reference.toml -q -o "$tmp/rotviz.png" >>"$tmp/rotviz.times"
  timed "$tmp/t" /usr/bin/python3 "$mpl" --still "$tmp/mpl.png" >>"$tmp/mpl.times"
done
rw=$(cut -d' ' -f1 "$tmp/rotviz.times" | median); rc=$(cut -d' ' -f2 "$tmp/rotviz.times" | median)
mw=$(cut -d' ' -f1 "$tmp/mpl.times" | median); mc=$(cut -d' ' -f2 "$tmp/mpl.times" | median)
printf 'reference still 1280x720, %d runs each, medians of whole processes (load average %s):\n' "$runs" "$(cut -d' ' -f1 /proc/loadavg)"
printf '              wall      CPU\n'
printf '  rotviz      %6.3f s  %6.3f s\n  matplotlib  %6.3f s  %6.3f s\n' "$rw" "$rc" "$mw" "$mc"
printf '  ratio       %6.2fx    %6.2fx faster\n' "$(echo "$mw $rw" | awk '{print $1 / $2}')" "$(echo "$mc $rc" | awk '{print $1 / $2}')"
printf 'rotviz stages: '
$rotviz render assets/scenes/reference.toml -o "$tmp/stages.png" --times 2>&1 | sed -n 's/^rotviz: times (ms): //p'
peak() { /usr/bin/time -f '%M' "$@" 2>&1 >/dev/null | tail -n 1; }
printf 'peak RSS: rotviz 1280x720 %s MB, rotviz 3840x2160 %s MB, matplotlib 1280x720 %s MB\n' \
  "$(( $(peak $rotviz render assets/scenes/reference.toml -q -o "$tmp/m1.png") / 1024 ))" \
  "$(( $(peak $rotviz render assets/scenes/reference.toml -q --width 3840 --height 2160 -o "$tmp/m2.png") / 1024 ))" \
  "$(( $(peak /usr/bin/python3 "$mpl" --still "$tmp/m3.png") / 1024 ))"
