#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A/B whole-process time of a still and of commands that draw nothing, for two builds, interleaved
# in one run so both see the same machine load (a start-up change against main's binary, issue 19).
# Each round runs every case once with A, then with B; reports per case the median wall and CPU
# time (user + sys of the process and its threads, llvmpipe's included) and B / A.
#   bash bench/startup_ab.sh A_ROTVIZ B_ROTVIZ [RUNS]      (default 15 rounds)
# (the binaries are `rotviz`, which execs its rotviz-draw as an installed or built tree has it).
set -euo pipefail
cd "$(dirname "$0")/.."
[[ $# -ge 2 ]] || { echo "usage: bench/startup_ab.sh A_ROTVIZ B_ROTVIZ [RUNS]" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$1" "$2" "${3:-15}" "$tmp" <<'PY'
import os, statistics, subprocess, sys, time
a, b, runs, tmp = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
cases = [
    ("reference still (PNG)", ["render", "assets/scenes/reference.toml", "-q", "-o", f"{tmp}/r.png"]),
    ("default still (PNG)", ["render", "-q", "-o", f"{tmp}/d.png"]),
    ("reference still (PDF)", ["render", "assets/scenes/reference.toml", "-q", "-o", f"{tmp}/r.pdf"]),
    ("render --help (draws nothing)", ["render", "--help"]),
    ("analyze --json (light program)", ["analyze", "--axis", "0,0,1", "--angle", "90", "--json"]),
]

def run(argv):
    """Wall and CPU seconds of one whole process (its rusage, threads included)."""
    t0 = time.monotonic()
    p = subprocess.Popen(argv, stdout=subprocess.DEVNULL)
    _, status, ru = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit(f"startup_ab: {' '.join(argv)} failed ({status})")
    return time.monotonic() - t0, ru.ru_utime + ru.ru_stime

for _, args in cases:  # page cache and Mesa's shader cache, not timed
    run([a] + args); run([b] + args)
times = {(c, s): [] for c, _ in cases for s in "ab"}
for _ in range(runs):
    for name, args in cases:
        for side, binary in (("a", a), ("b", b)):
            times[(name, side)].append(run([binary] + args))
load = open("/proc/loadavg").read().split()[:3]
print(f"{runs} rounds, interleaved, medians of whole processes (load average {' '.join(load)}):")
print(f"  A {a}\n  B {b}")
print(f"  {'case':32s} {'A wall':>8s} {'B wall':>8s} {'B/A':>6s}   {'A cpu':>8s} {'B cpu':>8s} {'B/A':>6s}")
for name, _ in cases:
    wa, wb = (statistics.median(t[0] for t in times[(name, s)]) * 1000 for s in "ab")
    ca, cb = (statistics.median(t[1] for t in times[(name, s)]) * 1000 for s in "ab")
    print(f"  {name:32s} {wa:6.1f}ms {wb:6.1f}ms {wb / wa:6.2f}   {ca:6.1f}ms {cb:6.1f}ms {cb / ca:6.2f}")
PY
