#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Start-up of the commands that do not draw: a whole `rotviz analyze --json` process beside a
# trivial process (/bin/true) and beside the same command in rotviz-draw, the program that holds
# the GL stack (what every command cost before the split, rotviz/app/cli/drawing_program.hpp).
# hyperfine runs the three in 5 rounds, one after the other in each, so that all see the same
# load; reports the median of the rounds' medians, rotviz's time above /bin/true's and the
# ratios. The aim: analyze ≤ 10 ms a whole process.
#   bash bench/analyze_startup.sh [RUNS]        (default 200 a command, in 5 rounds)
#   ROTVIZ=prefix/bin/rotviz bash bench/…       (that binary; builds nothing)
# It also counts the instructions each process executes (valgrind's callgrind, user space, with
# the dynamic loader): unlike times, they do not grow with the machine's load.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-200}
bash scripts/install-deps.sh --bench
[[ -n ${ROTVIZ:-} ]] || { cmake --preset release >/dev/null && cmake --build --preset release --target rotviz >/dev/null; }
rotviz=${ROTVIZ:-./build/release/app/rotviz}
draw=$(dirname "$rotviz")/../lib/rotviz/rotviz-draw
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

printf 'NEEDED of %s: %s\n' "$rotviz" "$(readelf -d "$rotviz" | sed -n 's/.*Shared library: \[\(.*\)\]/\1/p' | tr '\n' ' ')"
printf 'objects mapped at start (ldd, with the vDSO and the loader): rotviz %s, rotviz-draw %s\n' \
  "$(LD_TRACE_LOADED_OBJECTS=1 "$rotviz" | wc -l)" "$(LD_TRACE_LOADED_OBJECTS=1 "$draw" | wc -l)"
load0=$(cut -d' ' -f1-3 /proc/loadavg)
for round in 1 2 3 4 5; do
  hyperfine -N --style none --warmup 5 --runs $(((runs + 4) / 5)) --export-csv "$tmp/$round.csv" \
    '/bin/true' "$rotviz analyze --json" "$draw analyze --json" >/dev/null 2>&1
done
# CSV: command,mean,stddev,median,user,system,min,max (seconds); row k of each round is command k.
awk -F, -v load0="$load0" -v load1="$(cut -d' ' -f1-3 /proc/loadavg)" -v runs="$runs" '
  function median3(a, k,   v, n, i, j, t) {  # the median of the 5 rounds of command k
    n = 0; for (i = 1; i <= 5; i++) v[++n] = a[k, i]
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
    return v[3]
  }
  FNR == 1 { round++; next }
  { k = FNR - 1; m[k, round] = $4 * 1000; c[k, round] = ($5 + $6) * 1000; lo[k, round] = $7 * 1000 }
  END {
    for (k = 1; k <= 3; k++) { med[k] = median3(m, k); cpu[k] = median3(c, k); min[k] = median3(lo, k) }
    printf "whole processes, %d runs each in 5 rounds (load average %s → %s), milliseconds:\n", runs, load0, load1
    printf "                              median     min    user+sys\n"
    printf "  /bin/true                  %7.2f %7.2f %7.2f\n", med[1], min[1], cpu[1]
    printf "  rotviz analyze --json      %7.2f %7.2f %7.2f\n", med[2], min[2], cpu[2]
    printf "  rotviz-draw analyze --json %7.2f %7.2f %7.2f   (the GL stack loaded)\n", med[3], min[3], cpu[3]
    printf "rotviz analyze: %.2f× /bin/true (%.2f ms above it), %.1f× faster than with the GL stack; aim ≤ 10 ms: %s\n",
      med[2] / med[1], med[2] - med[1], med[3] / med[2], (med[2] <= 10 ? "met" : "NOT met")
  }' "$tmp"/[1-5].csv
instructions() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 >/dev/null | sed -n 's/.*refs: *//p' | tr -d ,; }
t=$(instructions /bin/true) a=$(instructions "$rotviz" analyze --json) d=$(instructions "$draw" analyze --json)
awk -v t="$t" -v a="$a" -v d="$d" 'BEGIN {
  printf "instructions executed (callgrind): /bin/true %.2f M, rotviz analyze --json %.2f M, rotviz-draw analyze --json %.2f M\n", t / 1e6, a / 1e6, d / 1e6 }'
