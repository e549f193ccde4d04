#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Two builds' explorers side by side: both servers warm at once, and for each of REPEATS new
# states one /render.png of the 1280×720 figure from each, in alternating order. Medians of the
# round trips, of the server's own draw time (Server-Timing; "-" for a build without it) and of the
# server's CPU time per request (all its threads, /proc/PID/task/*/schedstat: less bent by the
# load than a wall time), with the new/old ratios and the load average. Only 127.0.0.1.
# usage: bench/explore_ab.py OLD_ROTVIZ NEW_ROTVIZ [REPEATS=15] [WIDTHxHEIGHT=1280x720]
import http.client
import math
import os
import re
import signal
import statistics
import subprocess
import sys
import time

from process_cpu import cpu_seconds

OLD, NEW = (os.path.abspath(p) for p in sys.argv[1:3])
REPEATS = int(sys.argv[3]) if len(sys.argv) > 3 else 15
WIDTH, HEIGHT = (sys.argv[4] if len(sys.argv) > 4 else "1280x720").split("x")
STATE = "/render.png?axis=0.3,0.5,0.81&angle=%r&width=" + WIDTH + "&height=" + HEIGHT


class Server:
    def __init__(self, name, binary):
        self.name = name
        self.proc = subprocess.Popen([binary, "explore", "--port", "0"], stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, text=True)
        line = self.proc.stdout.readline().strip()
        port = re.fullmatch(r"http://127\.0\.0\.1:(\d+)/", line)
        if not port:
            raise SystemExit("%s: expected the explorer's URL on stdout, got %r" % (binary, line))
        self.conn = http.client.HTTPConnection("127.0.0.1", int(port.group(1)), timeout=120)
        self.trip, self.draw, self.cpu = [], [], []

    def get(self, angle):
        cpu0, t0 = cpu_seconds(self.proc.pid), time.perf_counter()
        self.conn.request("GET", STATE % angle)
        r = self.conn.getresponse()
        r.read()
        took, cpu = time.perf_counter() - t0, cpu_seconds(self.proc.pid) - cpu0
        if r.status != 200:
            raise SystemExit("%s: /render.png answered %d" % (self.name, r.status))
        draw = re.fullmatch(r"draw;dur=([0-9.]+)", r.getheader("Server-Timing", ""))
        return took, float(draw.group(1)) / 1000 if draw else math.nan, cpu

    def record(self, angle):
        for values, value in zip((self.trip, self.draw, self.cpu), self.get(angle)):
            values.append(value)

    def stop(self):
        self.conn.close()
        self.proc.send_signal(signal.SIGTERM)
        self.proc.wait(timeout=30)


def ms(values):
    m = statistics.median(values) * 1000
    return "      -" if math.isnan(m) else "%7.1f" % m


def main():
    load0 = " ".join(open("/proc/loadavg").read().split()[:3])
    servers = [Server("old", OLD), Server("new", NEW)]
    try:
        for s in servers:
            s.get(99.5)  # warm: shaders, fonts, the first framebuffers
        for k in range(REPEATS):
            angle = 100 + (k + 1) * 0.001  # a new state each time: no cache hit
            for s in servers if k % 2 == 0 else reversed(servers):
                s.record(angle)
    finally:
        for s in servers:
            s.stop()
    load1 = " ".join(open("/proc/loadavg").read().split()[:3])
    print("load average %s → %s; %d new states at %sx%s, interleaved" % (load0, load1, REPEATS, WIDTH, HEIGHT))
    print("        round trip   drawn (Server-Timing)   server CPU   (median ms)")
    for s in servers:
        print("  %s   %s        %s                 %s" % (s.name, ms(s.trip), ms(s.draw), ms(s.cpu)))
    old, new = servers
    ratio = lambda a, b: statistics.median(b) / statistics.median(a)
    print("  new/old  round trip %.3f (1/%.2f), server CPU %.3f (1/%.2f)"
          % (ratio(old.trip, new.trip), 1 / ratio(old.trip, new.trip), ratio(old.cpu, new.cpu), 1 / ratio(old.cpu, new.cpu)))


if __name__ == "__main__":
    sys.exit(main())
