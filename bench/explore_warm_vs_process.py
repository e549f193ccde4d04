#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# The explorer's warm server against a `rotviz render` process, interleaved: for each of REPEATS
# new states, one /render.png of the 1280×720 figure from the warm server and one `rotviz render`
# process of the same figure. Medians, the ratio, the server's own draw times (Server-Timing)
# beside the round trips, and the CPU time of each (the server's threads from
# /proc/PID/task/*/schedstat, the process's from its rusage: less bent by the load than a wall
# time). Then REPEATS previews as the page asks for them while the user plays or drags
# (WIDTH×HEIGHT, supersample=1, no panel), after the full figures rather than between them (the
# renderer makes its framebuffers anew for a new size, which the page does not ask for at every
# figure), and previews in alternating blocks: all of one size, or each of a new size (the page
# keeps one while it can). Only 127.0.0.1.
# usage: bench/explore_warm_vs_process.py ROTVIZ_BINARY [REPEATS=15] [PREVIEW=640x360]
import http.client
import os
import re
import resource
import signal
import statistics
import subprocess
import sys
import tempfile
import time

from process_cpu import cpu_seconds

ROTVIZ = os.path.abspath(sys.argv[1])
REPEATS = int(sys.argv[2]) if len(sys.argv) > 2 else 15
PREVIEW = sys.argv[3] if len(sys.argv) > 3 else "640x360"
STATE = "axis=0.3,0.5,0.81&angle=%r&width=1280&height=720"


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)  # children that ended and were waited for
    return r.ru_utime + r.ru_stime


def get(conn, path):
    t0 = time.perf_counter()
    conn.request("GET", path)
    r = conn.getresponse()
    r.read()
    took = time.perf_counter() - t0
    assert r.status == 200, (path, r.status)
    draw = re.fullmatch(r"draw;dur=([0-9.]+)", r.getheader("Server-Timing", ""))
    return took, float(draw.group(1)) / 1000 if draw else float("nan")


def main():
    pw, ph = PREVIEW.split("x")
    server = subprocess.Popen([ROTVIZ, "explore", "--port", "0"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    port = int(re.fullmatch(r"http://127\.0\.0\.1:(\d+)/", server.stdout.readline().strip()).group(1))
    out = tempfile.NamedTemporaryFile(suffix=".png", delete=False).name
    warm, warm_draw, process, preview, preview_draw = [], [], [], [], []
    warm_cpu, process_cpu = [], []
    try:
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
        get(conn, "/render.png?" + STATE % 99.5)  # warm: shaders, fonts
        for k in range(REPEATS):
            angle = 100 + (k + 1) * 0.001  # a new state each time: no cache hit
            cpu0 = cpu_seconds(server.pid)
            took, draw = get(conn, "/render.png?" + STATE % angle)
            warm_cpu.append(cpu_seconds(server.pid) - cpu0)
            warm.append(took)
            warm_draw.append(draw)
            cpu0, t0 = children_cpu(), time.perf_counter()
            subprocess.run([ROTVIZ, "render", "--axis", "0.3,0.5,0.81", "--angle", repr(angle), "--width", "1280",
                            "--height", "720", "-o", out, "-q"], check=True)
            process.append(time.perf_counter() - t0)
            process_cpu.append(children_cpu() - cpu0)
        for k in range(REPEATS):
            took, draw = get(conn, "/render.png?axis=0.3,0.5,0.81&angle=%r&width=%s&height=%s&supersample=1&no-overlay=1"
                             % (100.0005 + (k + 1) * 0.001, pw, ph))
            preview.append(took)
            preview_draw.append(draw)
        same_size, new_size = [], []
        for k in range(4 * REPEATS):
            block = (k // 5) % 2  # 5 of one kind, then 5 of the other
            w = int(pw) + (7 * (k + 1) if block else 0)
            _, draw = get(conn, "/render.png?axis=0.3,0.5,0.81&angle=%r&width=%d&height=%d&supersample=1&no-overlay=1"
                          % (200 + k * 0.001, w, round(w * int(ph) / int(pw))))
            (new_size if block else same_size).append(draw)
        conn.close()
    finally:
        os.unlink(out)
        server.send_signal(signal.SIGTERM)
        server.wait(timeout=30)
    med = lambda v: statistics.median(v) * 1000
    print("load average: %s; %d states, interleaved" % (" ".join(open("/proc/loadavg").read().split()[:3]), REPEATS))
    print("  warm server  1280x720 /render.png   median %7.1f ms (drawn in %.1f ms)" % (med(warm), med(warm_draw)))
    print("  process      1280x720 rotviz render median %7.1f ms" % med(process))
    print("  ratio        process / warm         %.2fx" % (statistics.median(process) / statistics.median(warm)))
    print("  CPU          warm %.1f ms, process %.1f ms: %.2fx" % (med(warm_cpu), med(process_cpu),
                                                                 statistics.median(process_cpu) / statistics.median(warm_cpu)))
    print("  preview      %s no panel, ss 1     median %7.1f ms (drawn in %.1f ms)" % (PREVIEW, med(preview), med(preview_draw)))
    print("  previews in a row, drawn in: one size %.1f ms, a new size each time %.1f ms (%.2fx)"
          % (med(same_size), med(new_size), statistics.median(new_size) / statistics.median(same_size)))


if __name__ == "__main__":
    sys.exit(main())
