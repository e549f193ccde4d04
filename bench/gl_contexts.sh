#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# For a machine with a GPU (issue 19): which renderer each GL context API gets, and the frames
# per second of the built-in default's 60-frame animation at 1280×720 through it (whole
# process, median of RUNS, interleaved). On a machine without a GPU both say llvmpipe.
#   bash bench/gl_contexts.sh [RUNS]                 (default 3)
#   ROTVIZ=build/other/app/rotviz bash bench/…        (that binary; builds nothing)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
[[ -n ${ROTVIZ:-} ]] || bash scripts/build.sh release >/dev/null
rotviz=${ROTVIZ:-./build/release/app/rotviz}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
apis=()
for api in egl osmesa; do
  # `render --times` names the context, the renderer and the GL version on stderr.
  if line=$($rotviz render -q --times --gl "$api" --width 64 --height 36 -o "$tmp/probe.png" 2>&1 | grep 'GL context'); then
    echo "$api: ${line#rotviz: GL context: }"
    apis+=("$api")
  else
    echo "$api: not available: $($rotviz render -q --gl "$api" --width 64 --height 36 -o "$tmp/probe.png" 2>&1 | head -n 1)"
  fi
done
for ((i = 0; i < runs; i++)); do
  for api in "${apis[@]}"; do
    rm -rf "$tmp/f"
    t0=$(now); $rotviz animate -q --gl "$api" --frames-count 60 --width 1280 --height 720 -o "$tmp/f"; t1=$(now)
    echo "$t0 $t1" | awk '{print $2 - $1}' >>"$tmp/$api.times"
  done
done
for api in "${apis[@]}"; do
  t=$(median <"$tmp/$api.times")
  printf '%-7s built-in default, 60 frames 1280x720: %.2f s, %.1f frames/s (whole process, median of %d)\n' \
    "$api" "$t" "$(echo "$t" | awk '{print 60 / $1}')" "$runs"
done
