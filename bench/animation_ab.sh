#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A/B frame time of one scene's animation for two builds, interleaved in one run so both see the
# same machine load (a change's cost, e.g. issue 11's depth peeling and hidden-line pass, against
# main's binary). Reports the median whole-process wall and CPU time (user + sys, llvmpipe's
# threads included) per frame and the ratio B / A.
#   bash bench/animation_ab.sh A_BINARY B_BINARY [SCENE] [RUNS]
#   (binaries: rotviz-draw or rotviz; SCENE default assets/scenes/reference.toml, `default` the
#   built-in default figure (60 frames); RUNS default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
[[ $# -ge 2 ]] || { echo "usage: bench/animation_ab.sh A_BINARY B_BINARY [SCENE] [RUNS]" >&2; exit 2; }
a=$1 b=$2 scene=${3:-assets/scenes/reference.toml} runs=${4:-5}
scene_args=("$scene")
[[ $scene == default ]] && scene_args=(--frames-count 60)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# One run: wall and CPU seconds of the whole process, on one line.
run() {
  python3 - "$@" <<'PY'
import resource, subprocess, sys, time
r0 = resource.getrusage(resource.RUSAGE_CHILDREN); t0 = time.monotonic()
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
t1 = time.monotonic(); r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
print(t1 - t0, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime))
PY
}
"$a" animate "${scene_args[@]}" -q -o "$tmp/warm" --frames 0:1 >/dev/null  # page cache, not timed
frames=60
[[ $scene == default ]] || frames=$(grep -E '^frames *=' "$scene" | head -1 | sed 's/[^0-9]*\([0-9]*\).*/\1/')
frames=${frames:-60}
for ((i = 0; i < runs; i++)); do
  for side in a b; do
    bin=$a; [[ $side == b ]] && bin=$b
    rm -rf "$tmp/out"
    run "$bin" animate "${scene_args[@]}" -q -o "$tmp/out" >>"$tmp/$side.times"
  done
done
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
wa=$(cut -d' ' -f1 "$tmp/a.times" | median) wb=$(cut -d' ' -f1 "$tmp/b.times" | median)
ca=$(cut -d' ' -f2 "$tmp/a.times" | median) cb=$(cut -d' ' -f2 "$tmp/b.times" | median)
printf '%s, %s frames, %d runs each, load average %s, median whole process per frame:\n' "$scene" "$frames" "$runs" "$(cut -d' ' -f1-3 /proc/loadavg)"
printf '  A %-50s wall %7.1f ms  cpu %7.1f ms\n' "$a" "$(echo "$wa $frames" | awk '{print 1000*$1/$2}')" "$(echo "$ca $frames" | awk '{print 1000*$1/$2}')"
printf '  B %-50s wall %7.1f ms  cpu %7.1f ms\n' "$b" "$(echo "$wb $frames" | awk '{print 1000*$1/$2}')" "$(echo "$cb $frames" | awk '{print 1000*$1/$2}')"
printf '  B / A  wall %.3f  cpu %.3f\n' "$(echo "$wb $wa" | awk '{print $1/$2}')" "$(echo "$cb $ca" | awk '{print $1/$2}')"
