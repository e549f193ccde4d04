#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# The explorer's warm server against a `rotviz render` process, interleaved (issue 25): for each
# of REPEATS new states, one /render.png of the 1280×720 figure from the warm server, one
# `rotviz render` process of the same figure, and one preview as the page asks for it while the
# user plays or drags (WIDTH×HEIGHT, supersample=1, no panel). Medians, the ratio, and the
# server's own draw times (Server-Timing) beside the round trips. Then previews one after another
# as play asks for them, in alternating blocks: all of one size, or each of a new size (the
# renderer makes its framebuffers anew for a new size; the page keeps one while it can). Only 127.0.0.1.
# usage: bench/explore_warm_vs_process.py ROTVIZ_BINARY [REPEATS=15] [PREVIEW=640x360]
import http.client
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time

ROTVIZ = os.path.abspath(sys.argv[1])
REPEATS = int(sys.argv[2]) if len(sys.argv) > 2 else 15
PREVIEW = sys.argv[3] if len(sys.argv) > 3 else "640x360"
STATE = "axis=0.3,0.5,0.81&angle=%r&width=1280&height=720"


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
    try:
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
        get(conn, "/render.png?" + STATE % 99.5)  # warm: shaders, fonts
        for k in range(REPEATS):
            angle = 100 + (k + 1) * 0.001  # a new state each time: no cache hit
            took, draw = get(conn, "/render.png?" + STATE % angle)
            warm.append(took)
            warm_draw.append(draw)
            t0 = time.perf_counter()
            subprocess.run([ROTVIZ, "render", "--axis", "0.3,0.5,0.81", "--angle", repr(angle), "--width", "1280",
                            "--height", "720", "-o", out, "-q"], check=True)
            process.append(time.perf_counter() - t0)
            took, draw = get(conn, "/render.png?axis=0.3,0.5,0.81&angle=%r&width=%s&height=%s&supersample=1&no-overlay=1"
                             % (angle + 0.0005, pw, ph))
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
    print("  preview      %s no panel, ss 1     median %7.1f ms (drawn in %.1f ms)" % (PREVIEW, med(preview), med(preview_draw)))
    print("  previews in a row, drawn in: one size %.1f ms, a new size each time %.1f ms (%.2fx)"
          % (med(same_size), med(new_size), statistics.median(new_size) / statistics.median(same_size)))


if __name__ == "__main__":
    sys.exit(main())
