#!/usr/bin/env bash
# The reference still (shared/peers/REFERENCE.md, 1280×720) drawn by rotviz and by matplotlib's
# mplot3d, each as a whole process, interleaved in one run so both see the same machine load.
# Reports medians, the ratio, rotviz's per-stage breakdown and peak memory (1280×720 and 4K).
#   bash bench/still_vs_matplotlib.sh [RUNS]        (default 7)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-7}
bash scripts/install-deps.sh --bench
cmake --preset release >/dev/null && cmake --build --preset release --target rotviz >/dev/null
rotviz=./build/release/app/rotviz
mpl=../shared/peers/mpl_reference.py
[[ -f $mpl ]] || { echo "bench: $mpl not found (it lives in the shared/ folder beside the checkout)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

now() { date +%s.%N; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

$rotviz render assets/scenes/reference.toml -q -o "$tmp/warm.png"   # page cache, not timed
for ((i = 0; i < runs; i++)); do
  t0=$(now); $rotviz render assets/scenes/reference.toml -q -o "$tmp/rotviz.png"; t1=$(now)
  /usr/bin/python3 "$mpl" --still "$tmp/mpl.png"; t2=$(now)
  echo "$t0 $t1" | awk '{print $2 - $1}' >>"$tmp/rotviz.times"
  echo "$t1 $t2" | awk '{print $2 - $1}' >>"$tmp/mpl.times"
done
r=$(median <"$tmp/rotviz.times"); m=$(median <"$tmp/mpl.times")
printf 'reference still 1280x720, %d runs each, median whole process:\n' "$runs"
printf '  rotviz      %6.3f s\n  matplotlib  %6.3f s\n  ratio       %6.2fx faster\n' "$r" "$m" "$(echo "$m $r" | awk '{print $1 / $2}')"
printf 'rotviz stages: '
$rotviz render assets/scenes/reference.toml -o "$tmp/stages.png" --times 2>&1 | sed -n 's/^rotviz: times (ms): //p'
peak() { /usr/bin/time -f '%M' "$@" 2>&1 >/dev/null | tail -n 1; }
printf 'peak RSS: rotviz 1280x720 %s MB, rotviz 3840x2160 %s MB, matplotlib 1280x720 %s MB\n' \
  "$(( $(peak $rotviz render assets/scenes/reference.toml -q -o "$tmp/m1.png") / 1024 ))" \
  "$(( $(peak $rotviz render assets/scenes/reference.toml -q --width 3840 --height 2160 -o "$tmp/m2.png") / 1024 ))" \
  "$(( $(peak /usr/bin/python3 "$mpl" --still "$tmp/m3.png") / 1024 ))"
