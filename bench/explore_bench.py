#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# `rotviz explore` benchmarks (issue 15), side by side in one run, only on 127.0.0.1, every loop
# bounded in count and time:
#   latency  /render.png at 1280×720 from the warm server vs `rotviz render` of the same figure as
#            a process (p50, p95, the ratio; the issue asks ≥ 5×)
#   load     8 clients moving a slider as fast as they can for SECONDS: p95 of the answered
#            requests, the server's peak RSS, drawn vs superseded (only the newest is drawn)
#   faults   clients that leave mid-response, slowloris, oversized headers, garbage, 10 000
#            bad-parameter requests: the server survives each, RSS before and after
# usage: bench/explore_bench.py ROTVIZ_BINARY [REPEATS=10] [SECONDS=10]   (0 skips that part)
import http.client
import json
import os
import re
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time

ROTVIZ = os.path.abspath(sys.argv[1])
REPEATS = int(sys.argv[2]) if len(sys.argv) > 2 else 10
SECONDS = float(sys.argv[3]) if len(sys.argv) > 3 else 10.0
QUERY = "axis=0.3,0.5,0.81&angle=100&width=1280&height=720"


def pct(values, p):
    v = sorted(values)
    return v[min(len(v) - 1, int(round(p / 100 * (len(v) - 1))))]


def rss_kb(pid, key="VmRSS"):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith(key + ":"):
                return int(line.split()[1])
    return 0


def get(port, path, conn=None):
    c = conn or http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    c.request("GET", path)
    r = c.getresponse()
    body = r.read()
    if conn is None:
        c.close()
    return r.status, body


def alive(port):
    try:
        return get(port, "/scenes.json")[0] == 200
    except OSError:
        return False


def main():
    server = subprocess.Popen([ROTVIZ, "explore", "--port", "0"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    port = int(re.fullmatch(r"http://127\.0\.0\.1:(\d+)/", server.stdout.readline().strip()).group(1))
    pid = server.pid
    try:
        print("load average: %s" % open("/proc/loadavg").read().split()[:3])
        # ---- latency: warm server vs a rotviz render process, interleaved ----------------------
        if REPEATS > 0:
            latency(port)
        if SECONDS > 0:
            load(port, pid)
        faults(port, pid)
    finally:
        server.send_signal(signal.SIGTERM)
        server.wait(timeout=30)
        print("server stopped by SIGTERM: exit %d; peak RSS (VmHWM) not readable after exit" % server.returncode)


def latency(port):
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    get(port, "/render.png?" + QUERY + "&angle=1", conn)  # warm: shaders, fonts
    served, process = [], []
    scene = tempfile.NamedTemporaryFile(suffix=".png", delete=False).name
    for k in range(REPEATS):
        angle = 100 + (k + 1) * 0.001  # a new state each time: no cache hit
        t0 = time.perf_counter()
        status, body = get(port, "/render.png?axis=0.3,0.5,0.81&angle=%r&width=1280&height=720" % angle, conn)
        served.append(time.perf_counter() - t0)
        assert status == 200, status
        t0 = time.perf_counter()
        subprocess.run([ROTVIZ, "render", "--axis", "0.3,0.5,0.81", "--angle", repr(angle), "--width", "1280",
                        "--height", "720", "-o", scene, "-q"], check=True)
        process.append(time.perf_counter() - t0)
    os.unlink(scene)
    conn.close()
    ms = lambda s: s * 1000
    print("latency 1280x720, %d each, interleaved:" % REPEATS)
    print("  server  /render.png     p50 %7.1f ms  p95 %7.1f ms" % (ms(pct(served, 50)), ms(pct(served, 95))))
    print("  process rotviz render   p50 %7.1f ms  p95 %7.1f ms" % (ms(pct(process, 50)), ms(pct(process, 95))))
    print("  ratio (p50)             %.1fx faster" % (pct(process, 50) / pct(served, 50)))


def load(port, pid):
    ms = lambda s: s * 1000

    # ---- load: 8 clients on a slider ------------------------------------------------------
    before = json.loads(get(port, "/stats.json")[1])
    rss_before = rss_kb(pid)
    answered, dropped, sent = [], [0], [0]
    lock = threading.Lock()
    deadline = time.time() + SECONDS
    peak = [rss_before]

    def client(cid):
        # A slider dragged faster than frames come: a new position every 10 ms, up to 4 in flight.
        seq = [0]
        inflight = threading.Semaphore(4)

        def one(n):
            try:
                t = (n % 101) / 100
                t0 = time.perf_counter()
                status, _ = get(port, "/render.png?%s&t=%.2f&client=c%d&seq=%d" % (QUERY, t, cid, n))
                with lock:
                    sent[0] += 1
                    if status == 200:
                        answered.append(time.perf_counter() - t0)
                    elif status == 409:
                        dropped[0] += 1
            finally:
                inflight.release()
        workers = []
        while time.time() < deadline and seq[0] < 5000:
            seq[0] += 1
            inflight.acquire()
            w = threading.Thread(target=one, args=(seq[0],))
            w.start()
            workers.append(w)
            time.sleep(0.01)
        for w in workers:
            w.join()

    def sampler():
        while time.time() < deadline:
            peak[0] = max(peak[0], rss_kb(pid))
            time.sleep(0.05)
    threads = [threading.Thread(target=client, args=(i,)) for i in range(8)] + [threading.Thread(target=sampler)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    after = json.loads(get(port, "/stats.json")[1])
    t0 = time.perf_counter()
    get(port, "/analysis.json?" + QUERY)
    idle_ms = ms(time.perf_counter() - t0)
    print("load: 8 clients, %.0f s, each sending a new slider position every 10 ms (at most 4 in flight):" % SECONDS)
    print("  requests %d, drawn %d, superseded %d (409), cache hits %d" %
          (sent[0], after["drawn"] - before["drawn"], after["superseded"] - before["superseded"], after["cached"] - before["cached"]))
    if answered:
        print("  answered with a frame: %d, p50 %.1f ms, p95 %.1f ms" % (len(answered), ms(pct(answered, 50)), ms(pct(answered, 95))))
    print("  /analysis.json right after: %.1f ms; RSS %d MB before, peak %d MB" % (idle_ms, rss_before // 1024, peak[0] // 1024))


def slowloris(port, n, seconds):
    """n connections each sending a header byte a second for `seconds` (never finishing the
    header block), while a client asks for /analysis.json every 0.5 s: its latencies."""
    slow, refused = [], 0
    for _ in range(n):
        try:
            s = socket.create_connection(("127.0.0.1", port), timeout=5)
            s.sendall(b"GET / HTTP/1.1\r\nHost: x\r\n")
            slow.append(s)
        except OSError:
            refused += 1
    t_end = time.time() + seconds
    stop = threading.Event()

    def trickle():  # until t_end, even while a request waits (else the stall would be endless)
        while not stop.is_set() and time.time() < t_end:
            for s in slow:
                try:
                    s.send(b"X")
                except OSError:
                    pass
            stop.wait(1)
    trickler = threading.Thread(target=trickle)
    trickler.start()
    waits, failed = [], 0
    while time.time() < t_end:
        t0 = time.perf_counter()
        try:
            c = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
            status, _ = get(port, "/analysis.json?" + QUERY, c)
            c.close()
            failed += status != 200
        except OSError:
            failed += 1
        waits.append(time.perf_counter() - t0)
        time.sleep(0.5)
    stop.set()
    trickler.join()
    cut = 0
    for s in slow:
        try:
            s.settimeout(0.01)
            cut += s.recv(1) == b""  # the server closed it
        except OSError:
            pass
        s.close()
    print("  slowloris, %d connections (%d not connected) trickling for %d s: %d requests meanwhile, %d failed, "
          "p50 %.0f ms, max %.0f ms; %d trickling connections closed by the server" %
          (n, refused, seconds, len(waits), failed, pct(waits, 50) * 1000, max(waits) * 1000, cut))


def faults(port, pid):
    ms = lambda s: s * 1000

    # ---- faults ---------------------------------------------------------------------------
    rss0 = rss_kb(pid)
    print("faults (RSS %d MB before):" % (rss0 // 1024))

    def report(name):
        print("  %-44s alive %-5s RSS %d MB" % (name, alive(port), rss_kb(pid) // 1024))

    for _ in range(200):  # leave mid-response
        s = socket.create_connection(("127.0.0.1", port))
        s.sendall(("GET /render.png?%s&angle=%d HTTP/1.1\r\nHost: x\r\n\r\n" % (QUERY, _ % 7)).encode())
        s.recv(100)
        s.close()
    report("200 clients gone mid-response")
    for n in (40, 150):
        slowloris(port, n, 8)
    report("after slowloris")
    for _ in range(100):
        s = socket.create_connection(("127.0.0.1", port))
        s.sendall(b"GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + b"a" * 65536 + b"\r\n\r\n")
        try:
            s.recv(100)
        except OSError:
            pass
        s.close()
    report("100 oversized (64 kB) headers")
    for k in range(200):
        s = socket.create_connection(("127.0.0.1", port))
        s.sendall(os.urandom(512 + k))
        try:
            s.settimeout(5)
            s.recv(100)
        except OSError:
            pass
        s.close()
    report("200 connections of random bytes")
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    t0 = time.perf_counter()
    bad = 0
    for k in range(10000):
        status, _ = get(port, "/render.png?matrix=%d,2,3" % k, c)
        bad += status == 400
    c.close()
    print("  10 000 bad-parameter requests: %d answered 400 in %.1f s" % (bad, time.perf_counter() - t0))
    report("after them")
    print("  RSS %d MB before the faults, %d MB after" % (rss0 // 1024, rss_kb(pid) // 1024))


if __name__ == "__main__":
    main()
