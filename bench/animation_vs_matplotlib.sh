#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The reference 60-frame animation (bench/mpl_reference.py describes it: k = 0..59, θ_k = φ k/59, 1280×720,
# overlay and labels) drawn by `rotviz animate` and by matplotlib's mplot3d, each as a whole
# process, interleaved in one run so both see the same machine load. Reports medians, the
# ratio, rotviz's frames per second (whole process, and sustained: after the first frame) and
# the peak memory of both.
#   bash bench/animation_vs_matplotlib.sh [RUNS]        (default 3)
#   ROTVIZ=build/other/app/rotviz bash bench/…          (that binary; builds nothing)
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

load0=$(cut -d' ' -f1-3 /proc/loadavg)
$rotviz animate assets/scenes/reference.toml -q -o "$tmp/warm" --frames 0:2   # page cache, not timed
for ((i = 0; i < runs; i++)); do
  rm -rf "$tmp/rv" "$tmp/mpl"
  t0=$(now); $rotviz animate assets/scenes/reference.toml -q -o "$tmp/rv"; t1=$(now)
  /usr/bin/python3 "$mpl" --frames "$tmp/mpl" >/dev/null; t2=$(now)
  rm -rf "$tmp/one"; $rotviz animate assets/scenes/reference.toml -q -o "$tmp/one" --frames 0:1; t3=$(now)
  echo "$t0 $t1" | awk '{print $2 - $1}' >>"$tmp/rotviz.times"
  echo "$t1 $t2" | awk '{print $2 - $1}' >>"$tmp/mpl.times"
  echo "$t2 $t3" | awk '{print $2 - $1}' >>"$tmp/one.times"
done
n=$(ls "$tmp/rv"/frame_*.png | wc -l)
[[ $n -eq 60 ]] || { echo "bench: rotviz wrote $n frames, not 60" >&2; exit 1; }
r=$(median <"$tmp/rotviz.times"); m=$(median <"$tmp/mpl.times")
printf 'reference animation, 60 frames 1280x720, %d runs each, median whole process:\n' "$runs"
printf '  rotviz      %6.3f s  (%5.1f frames/s)\n' "$r" "$(echo "$r" | awk '{print 60 / $1}')"
printf '  matplotlib  %6.3f s  (%5.1f frames/s)\n' "$m" "$(echo "$m" | awk '{print 60 / $1}')"
printf '  ratio       %6.2fx faster\n' "$(echo "$m $r" | awk '{print $1 / $2}')"
# Sustained: the 59 frames after the first, i.e. the whole run less a run of frame 0 alone
# (process start, context, shaders, first-touch memory).
o=$(median <"$tmp/one.times")
printf '  rotviz sustained %5.1f frames/s (a 1-frame run takes %.3f s)\n' "$(echo "$r $o" | awk '{print 59 / ($1 - $2)}')" "$o"
peak() { /usr/bin/time -f '%M' "$@" 2>&1 >/dev/null | tail -n 1; }
rm -rf "$tmp/rv" "$tmp/mpl"
printf 'peak RSS: rotviz %s MB, matplotlib %s MB\n' \
  "$(( $(peak $rotviz animate assets/scenes/reference.toml -q -o "$tmp/rv") / 1024 ))" \
  "$(( $(peak /usr/bin/python3 "$mpl" --frames "$tmp/mpl") / 1024 ))"
printf 'load average (1, 5, 15 min): %s at the start, %s at the end (2 cores)\n' "$load0" "$(cut -d' ' -f1-3 /proc/loadavg)"
