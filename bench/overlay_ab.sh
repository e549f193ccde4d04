#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A/B of a still's overlay stage (labels and panel: layout, font atlas, stamping) for two builds,
# interleaved in one run so both see the same machine load (issue 19: the atlas of every printable
# glyph at every size against one of the glyphs printed). Reports, per scene, the medians of the
# overlay stage (`rotviz render --times`) and of the whole process's wall and CPU time (user +
# sys, llvmpipe's threads included), and the ratios B / A.
#   bash bench/overlay_ab.sh A_BINARY B_BINARY [SCENE|all] [RUNS]
#   (binaries: rotviz-draw or rotviz; SCENE default assets/scenes/reference.toml, `all` every
#   scene of assets/scenes; RUNS default 11)
set -euo pipefail
cd "$(dirname "$0")/.."
[[ $# -ge 2 ]] || { echo "usage: bench/overlay_ab.sh A_BINARY B_BINARY [SCENE|all] [RUNS]" >&2; exit 2; }
a=$1 b=$2 scene=${3:-assets/scenes/reference.toml} runs=${4:-11}
scenes=("$scene")
[[ $scene == all ]] && scenes=(assets/scenes/*.toml)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# One run: the overlay stage (ms), wall and CPU seconds of the whole process, on one line.
run() {
  python3 - "$@" <<'PY'
import re, resource, subprocess, sys, time
r0 = resource.getrusage(resource.RUSAGE_CHILDREN); t0 = time.monotonic()
p = subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
t1 = time.monotonic(); r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
overlay = re.search(r"overlay ([0-9.]+)", p.stderr)
print(overlay.group(1) if overlay else "nan", t1 - t0, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime))
PY
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
printf '%d runs each, load average at the start %s; medians (ms): overlay stage, process wall, process CPU\n' "$runs" "$(cut -d' ' -f1-3 /proc/loadavg)"
for s in "${scenes[@]}"; do
  "$a" render "$s" -q -o "$tmp/warm.png" >/dev/null 2>&1  # page cache and shader cache, not timed
  rm -f "$tmp/a.times" "$tmp/b.times"
  for ((i = 0; i < runs; i++)); do
    for side in a b; do
      bin=$a; [[ $side == b ]] && bin=$b
      run "$bin" render "$s" -o "$tmp/out.png" --times >>"$tmp/$side.times"
    done
  done
  col() { cut -d' ' -f"$1" "$tmp/$2.times" | median; }
  oa=$(col 1 a) ob=$(col 1 b) wa=$(col 2 a) wb=$(col 2 b) ca=$(col 3 a) cb=$(col 3 b)
  printf '%-40s overlay %6.1f → %6.1f (%.2f)  wall %6.0f → %6.0f (%.2f)  cpu %6.0f → %6.0f (%.2f)\n' "$(basename "$s")" \
    "$oa" "$ob" "$(echo "$ob $oa" | awk '{print $1/$2}')" \
    "$(echo "$wa" | awk '{print 1000*$1}')" "$(echo "$wb" | awk '{print 1000*$1}')" "$(echo "$wb $wa" | awk '{print $1/$2}')" \
    "$(echo "$ca" | awk '{print 1000*$1}')" "$(echo "$cb" | awk '{print 1000*$1}')" "$(echo "$cb $ca" | awk '{print $1/$2}')"
done
printf 'load average at the end %s\n' "$(cut -d' ' -f1-3 /proc/loadavg)"
