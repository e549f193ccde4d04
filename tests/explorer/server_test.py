#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# `rotviz explore` over HTTP (issue 15): the endpoints, 400 with the CLI's one-line message, the
# newest-state-wins render queue (stale and superseded requests get 409), the limits, malformed
# requests (garbage, oversized headers, a client that leaves mid-response, a trickled header cut
# at the deadline), /render.pdf (qpdf --check), /render.svg, the draw time (Server-Timing) and
# the alt text (X-Alt-Text, as `rotviz render --alt-text`) of /render.png, scenes only by name from the folder given at
# start, and a clean stop on SIGINT, also with a request on its way. Only 127.0.0.1.
# usage: server_test.py ROTVIZ_BINARY
import http.client
import json
import os
import re
import signal
import socket
import struct
import subprocess
import sys
import threading
import time

ROTVIZ = os.path.abspath(sys.argv[1])
SCENES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets", "scenes")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def get(port, path, method="GET"):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    c.request(method, path)
    r = c.getresponse()
    body = r.read()
    c.close()
    return r.status, r.getheader("Content-Type", ""), body


def raw(port, data, read=True):
    s = socket.create_connection(("127.0.0.1", port), timeout=30)
    s.sendall(data)
    reply = b""
    if read:
        try:
            while True:
                chunk = s.recv(65536)
                if not chunk:
                    break
                reply += chunk
        except (socket.timeout, ConnectionResetError):
            pass
    s.close()
    return reply


def responses(data):
    """The HTTP/1.1 responses in `data`, in order: (status, headers, body) each (Content-Length framed)."""
    out = []
    while data:
        head, sep, rest = data.partition(b"\r\n\r\n")
        if not sep:
            break
        lines = head.decode("latin-1").split("\r\n")
        headers = {k.strip().lower(): v.strip() for k, _, v in (l.partition(":") for l in lines[1:])}
        n = int(headers.get("content-length", "0"))
        out.append((int(lines[0].split()[1]), headers, rest[:n]))
        data = rest[n:]
    return out


def pipelined(port, requests, half_close=False):
    """Sends `requests` in one write, as a pipelining client does; returns what came back."""
    s = socket.create_connection(("127.0.0.1", port), timeout=30)
    s.sendall(b"".join(requests))
    if half_close:
        s.shutdown(socket.SHUT_WR)  # done sending; still reading the answers
    reply = b""
    try:
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            reply += chunk
    except (socket.timeout, ConnectionResetError):
        pass
    s.close()
    return reply


def png_size(body):
    if body[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return struct.unpack(">II", body[16:24])


def hostile_names_and_stop():
    """A folder of scenes whose names a header or a comment line cannot hold as they are, and a
    stop while requests wait in the render queue."""
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(SCENES, "reference.toml")) as f:
            text = f.read()
        for name in ('q"uote', "new\nline"):
            with open(os.path.join(d, name + ".toml"), "w") as f:
                f.write(text)
        server = subprocess.Popen([ROTVIZ, "explore", os.path.join(d, 'q"uote.toml'), "--port", "0"],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        url = server.stdout.readline().strip()
        port = int(re.fullmatch(r"http://127\.0\.0\.1:(\d+)/", url).group(1))
        try:
            def disposition(path):
                c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
                c.request("GET", path)
                r = c.getresponse()
                body = r.read()
                c.close()
                return r.status, r.getheader("Content-Disposition", ""), body
            status, cd, body = disposition("/scene.toml")
            check(status == 200 and cd == "attachment; filename=\"q_uote.toml\"; filename*=UTF-8''q%22uote.toml",
                  "a scene named q\"uote: Content-Disposition " + cd)
            status, cd, _ = disposition("/render.svg?width=64&height=36")
            check(status == 200 and cd == "attachment; filename=\"q_uote.svg\"; filename*=UTF-8''q%22uote.svg",
                  "… and its SVG download: " + cd)
            status, cd, body = disposition("/scene.toml?scene=new%0Aline")
            lines = body.decode().split("\n")
            check(status == 200 and cd == "attachment; filename=\"new_line.toml\"; filename*=UTF-8''new%0Aline.toml"
                  and lines[0].startswith("# ") and lines[1].startswith("#") and "new\\nline" in lines[0],
                  "a scene named new⏎line: %s; its comment shows the name escaped: %s" % (cd, lines[0][:70]))
            # SIGTERM with requests waiting in the render queue: those are answered 503 (documented),
            # never 409 or left hanging; the one being drawn may still finish with 200.
            results, lock = {}, threading.Lock()

            def slow(k):
                c = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
                try:
                    c.request("GET", "/render.png?width=1920&height=1080&supersample=2&angle=%d&axis=0,0,1" % (40 + k))
                    r = c.getresponse()
                    answer = (r.status, r.read())
                except OSError as e:
                    answer = (None, str(e).encode())
                with lock:
                    results[k] = answer
            threads = [threading.Thread(target=slow, args=(k,)) for k in range(6)]
            for t in threads:
                t.start()
            while True:  # the first frame drawn: the others are queued behind the render thread
                with lock:
                    if results:
                        break
                time.sleep(0.01)
            with lock:
                answered_before = len(results)
            server.send_signal(signal.SIGTERM)
            for t in threads:
                t.join()
            statuses = [results[k][0] for k in range(6)]
            late = [results[k] for k in range(6) if results[k][0] != 200]
            check(all(s in (200, 503) for s in statuses) and answered_before < 6 and len(late) >= 6 - answered_before - 1
                  and all(b"the server is stopping" in body for _, body in late),
                  "SIGTERM with %d requests queued: each 200 or 503 \"stopping\": %s" % (6 - answered_before, statuses))
        finally:
            try:
                _, err = server.communicate(timeout=180)
            except subprocess.TimeoutExpired:
                server.kill()
                _, err = server.communicate()
            check(server.returncode == 0 and "stopped (SIGTERM)" in err, "… and it stops cleanly (exit %s)" % server.returncode)


def main():
    server = subprocess.Popen([ROTVIZ, "explore", os.path.join(SCENES, "reference.toml"), "--port", "0"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    url = server.stdout.readline().strip()
    m = re.fullmatch(r"http://127\.0\.0\.1:(\d+)/", url)
    check(m is not None, "the URL line, on loopback by default: " + url)
    port = int(m.group(1))
    host = b"Host: 127.0.0.1:%d\r\n" % port  # the explorer answers requests for itself only
    try:
        status, ctype, page = get(port, "/")
        text = page.decode()
        check(status == 200 and ctype.startswith("text/html"), "GET / is the page")
        check(re.search(r"(src|href|action)\s*=\s*[\"']?\s*(https?:)?//", text) is None and "url(http" not in text
              and "@import" not in text, "the page loads no external URL")

        status, ctype, names = get(port, "/scenes.json")
        names = json.loads(names)
        check(names[0] == "reference" and "cayley_rhombus" in names, "the folder's scenes are offered, the given one first: " + str(names[:3]))

        status, ctype, body = get(port, "/render.png?axis=0,0,1&angle=30&width=640&height=360&theme=dark&no-overlay=1")
        check(status == 200 and ctype == "image/png" and png_size(body) == (640, 360), "/render.png draws 640×360")
        # what the page reads beside the pixels: the draw time and the figure's own alt text
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        c.request("GET", "/render.png?axis=0,0,1&angle=31&width=320&height=180&theme=dark&no-overlay=1")
        r = c.getresponse()
        r.read()
        c.close()
        timing = r.getheader("Server-Timing", "")
        check(re.fullmatch(r"draw;dur=\d+\.\d", timing) is not None and float(timing[9:]) > 0, "/render.png says its draw time: " + timing)
        import tempfile
        import urllib.parse
        alt = urllib.parse.unquote(r.getheader("X-Alt-Text", ""))
        out = tempfile.NamedTemporaryFile(suffix=".png", delete=False).name
        cli = subprocess.run([ROTVIZ, "render", os.path.join(SCENES, "reference.toml"), "--axis", "0,0,1", "--angle", "31",
                              "--width", "320", "--height", "180", "--theme", "dark", "--no-overlay", "--alt-text",
                              "-o", out], capture_output=True, text=True)
        os.unlink(out)
        check(cli.returncode == 0 and alt == cli.stdout.strip() and len(alt) > 40,
              "X-Alt-Text is the alt text of `rotviz render --alt-text`: " + alt[:60] + "…")
        status, ctype, body = get(port, "/render.svg?axis=0,0,1&angle=30&width=320&height=180")
        check(status == 200 and ctype == "image/svg+xml" and b"<svg" in body[:400], "/render.svg is the view as an SVG")
        status, _, body2 = get(port, "/render.png?scene=cayley_rhombus&width=320&height=180")
        check(status == 200 and png_size(body2) == (320, 180), "another scene of the folder, by name")

        for query, message in [
            ("matrix=1,2,3", '--matrix: expected 9 numbers, got 3 in "1,2,3"'),
            ("axis=0,0,0&angle=30", "--axis: "),
            ("width=0", "--width: must be in 1..8192, got 0"),
            ("width=8192&height=8192", "--width/--height: 8192×8192 × supersample 1² = 67108864 pixels to render (the limit is"),
            ("scene=../../etc/passwd", 'scene: no scene named "../../etc/passwd"'),
            ("allow-path=/", "allow-path: not accepted by the explorer"),
            ("foo=1", 'unknown parameter "foo"'),
        ]:
            for endpoint in ("/render.png", "/render.pdf", "/render.svg", "/analysis.json", "/scene.toml"):
                status, ctype, body = get(port, endpoint + "?" + query)
                line = body.decode(errors="replace")
                ok = status == 400 and line.startswith(message) and line.count("\n") == 1
                if endpoint == "/render.png" or not ok:
                    check(ok, "%s?%s → 400 %s" % (endpoint, query, line.strip()))

        # /render.pdf: the view as `rotviz render -o x.pdf` writes it (vector backend)
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            for query, size in [("axis=0,0,1&angle=30&width=640&height=360&theme=dark", "480 x 270 pts"),
                                ("axis=0,0,1&angle=30&t=0.5&width=320&height=180", "240 x 135 pts")]:
                c = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
                c.request("GET", "/render.pdf?" + query)
                r = c.getresponse()
                body = r.read()
                c.close()
                pdf = os.path.join(d, "view.pdf")
                with open(pdf, "wb") as f:
                    f.write(body)
                ok = (r.status == 200 and r.getheader("Content-Type") == "application/pdf" and body.startswith(b"%PDF-")
                      and 'filename="reference.pdf"' in r.getheader("Content-Disposition", ""))
                qpdf = subprocess.run(["qpdf", "--check", pdf], capture_output=True, text=True)
                info = subprocess.run(["pdfinfo", pdf], capture_output=True, text=True).stdout
                check(ok and qpdf.returncode == 0 and re.search(r"Page size:\s+" + size, info) is not None,
                      "/render.pdf?%s → a valid PDF of %s (%s, qpdf %d)" % (query, size, r.status, qpdf.returncode))
            scene = subprocess.run([ROTVIZ, "scene", pdf], capture_output=True, text=True).stdout
            check("t = 0.5" in scene and "matrix = [" in scene, "the PDF records the scene that remakes the view")

        status, _, body = get(port, "/analysis.json?quaternion=1,0,0,1")
        a = json.loads(body)
        check(status == 200 and abs(a["angle_deg"] - 90) < 1e-9 and "checks" in a and a["explore"]["forms"]["axis"][2] > 0.99,
              "/analysis.json is analyze --json plus the forms")
        status, ctype, toml = get(port, "/scene.toml?axis=0,0,1&angle=30&t=0.5")
        check(status == 200 and "matrix = [" in toml.decode() and "t = 0.5" in toml.decode(), "/scene.toml says which t the page showed")

        # newest state wins: an older seq than the newest seen is dropped at once
        status, _, _ = get(port, "/render.png?angle=10&axis=0,0,1&width=64&height=36&client=c1&seq=5")
        check(status == 200, "client c1 seq 5 is drawn")
        status, _, body = get(port, "/render.png?angle=11&axis=0,0,1&width=64&height=36&client=c1&seq=3")
        check(status == 409, "client c1 seq 3 after seq 5 → 409 superseded")

        # a burst of one client: only the newest is sure to be drawn, the rest are dropped
        before = json.loads(get(port, "/stats.json")[2])
        results = {}

        def one(k):
            results[k] = get(port, "/render.png?axis=0,0,1&angle=%d&width=1280&height=720&client=burst&seq=%d" % (20 + k, k))[0]
        threads = [threading.Thread(target=one, args=(k,)) for k in range(8)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        after = json.loads(get(port, "/stats.json")[2])
        drawn = after["drawn"] - before["drawn"]
        check(results[7] == 200, "the newest of a burst is drawn")
        check(all(s in (200, 409) for s in results.values()) and list(results.values()).count(409) >= 1,
              "the older ones get 200 or 409: " + str(sorted(results.items())))
        check(drawn < 8 and after["superseded"] - before["superseded"] == list(results.values()).count(409),
              "fewer frames drawn than asked for (%d of 8)" % drawn)

        # a hostile web page: it can make the browser send anything, but must not read or kill
        def hget(path, headers):
            c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
            c.request("GET", path, headers=headers)
            r = c.getresponse()
            body = r.read()
            c.close()
            return r.status, body, r
        for headers, what in [({"Host": "evil.example:%d" % port}, "another Host (DNS rebinding)"),
                              ({"Host": "evil.example"}, "another Host without a port"),
                              ({"Host": "127.0.0.1:%d" % (port + 1)}, "another port"),
                              ({"Host": "127.0.0.1:%d.evil.example" % port}, "a Host that only starts like ours"),
                              ({"Origin": "http://evil.example"}, "another Origin"),
                              ({"Origin": "null"}, "Origin null (a sandboxed page)"),
                              ({"Origin": "https://127.0.0.1:%d" % port}, "an https Origin"),
                              ({"Sec-Fetch-Site": "cross-site"}, "a cross-site request (an <img> of another site)")]:
            for path in ("/scene.toml", "/render.png?width=64&height=36", "/"):
                status, body, _ = hget(path, headers)
                ok = status == 403 and b"matrix" not in body and body.count(b"\n") == 1
                if path == "/scene.toml" or not ok:
                    check(ok, "%s: %s → 403 %s" % (what, path, body.decode(errors="replace").strip()))
        for headers, what in [({"Host": "localhost:%d" % port}, "Host localhost"),
                              ({"Origin": "http://127.0.0.1:%d" % port}, "its own Origin"),
                              ({"Sec-Fetch-Site": "same-origin"}, "a same-origin fetch")]:
            status, body, _ = hget("/scene.toml", headers)
            check(status == 200 and b"matrix" in body, "%s is served" % what)
        reply = raw(port, b"GET /scene.toml HTTP/1.1\r\n\r\n")
        check(reply.startswith(b"HTTP/1.1 403") or reply.startswith(b"HTTP/1.1 400"), "no Host header → refused")
        status, body, r = hget("/render.png?width=1920&height=1080", {"Range": "bytes=" + ",".join(["0-"] * 2700)})
        check(status == 416 and len(body) < 1000, "2700 ranges → 416, not a 600 MB answer (%d, %d bytes)" % (status, len(body)))
        status, body, r = hget("/render.png?width=64&height=36", {"Range": "bytes=0-9"})
        check(status == 206 and len(body) == 10, "one range is served (%d, %d bytes)" % (status, len(body)))
        # a header block of many 8 KB lines is cut long before it is whole
        s = socket.create_connection(("127.0.0.1", port), timeout=30)
        sent, cut = 0, False
        try:
            s.sendall(b"GET / HTTP/1.1\r\n" + host)
            line = b"X-Pad: " + b"a" * 8000 + b"\r\n"
            for _ in range(4000):  # 32 MB at most
                s.sendall(line)
                sent += len(line)
        except OSError:
            cut = True
        s.close()
        check(cut and sent < 8 << 20, "a 32 MB header block is cut (after %d bytes)" % sent)
        # label fonts from a request: families only, never files; every error a 400 naming no file
        answers = {}
        for font in ("/etc/passwd", "/nonexistent/x", "../../etc/passwd", "x.ttf", "STIXGeneral:weight=200"):
            status, body, _ = hget("/render.png?width=64&height=36&label-font=" + font, {})
            answers[font] = (status, body)
            check(status == 400 and body.count(b"\n") == 1, "label-font=%s → 400 %s" % (font, body.decode(errors="replace").strip()))
        check(answers["/etc/passwd"] == answers["/nonexistent/x"], "an existing and a missing file get the same answer")
        status, body, _ = hget("/render.png?width=64&height=36&label-font=No%20Such%20Family", {})
        check(status == 400 and b"/usr" not in body and b"looked in" not in body,
              "an unknown family → 400 naming no folder: " + body.decode(errors="replace").strip())
        for family in ("STIXVariants", "STIXIntegralsD", "STIXNonUnicode", "STIXSizeOneSym"):
            status, body, _ = hget("/render.png?width=320&height=180&label-font=" + family, {})
            after, _, _ = get(port, "/render.png?width=320&height=180&angle=12&axis=0,0,1")
            check(status in (200, 400) and after == 200 and server.poll() is None,
                  "label-font=%s (a family without the label letters): %d, and the next figure is drawn" % (family, status))
        # a second explorer on the same port is refused (no SO_REUSEPORT split)
        second = subprocess.run([ROTVIZ, "explore", os.path.join(SCENES, "reference.toml"), "--port", str(port)],
                                capture_output=True, text=True, timeout=120)
        check(second.returncode != 0 and "cannot listen" in second.stderr, "a second explorer on port %d: %s" % (port, second.stderr.strip()))

        # pipelining: three requests in one write get three answers, in order (httplib 0.11 alone
        # answered the first and dropped the rest with its per-request read-ahead buffer)
        three = [b"GET /scene.toml?axis=0,0,1&angle=%d HTTP/1.1\r\n" % a + host + b"\r\n" for a in (11, 22)]
        three.append(b"GET /analysis.json?axis=0,0,1&angle=33 HTTP/1.1\r\n" + host + b"Connection: close\r\n\r\n")
        start = time.time()
        answers = responses(pipelined(port, three))
        took = time.time() - start
        check(len(answers) == 3 and all(a[0] == 200 for a in answers), "three pipelined requests → three answers: %s"
              % [a[0] for a in answers])
        if len(answers) == 3:
            import math
            cosines = [re.search(rb"matrix = \[ ([0-9.]+),", answers[k][2]) for k in (0, 1)]
            check(all(cosines) and [round(math.degrees(math.acos(float(m.group(1))))) for m in cosines] == [11, 22]
                  and abs(json.loads(answers[2][2])["angle_deg"] - 33) < 1e-9,
                  "… in the order they were sent (the scenes of 11° and 22°, then the analysis of 33°)")
        check(took < 4, "… at once, not after a keep-alive timeout (%.2f s)" % took)
        # a client that half-closes after its requests still gets every answer
        two = [b"GET /scenes.json HTTP/1.1\r\n" + host + b"\r\n", b"GET /stats.json HTTP/1.1\r\n" + host + b"\r\n"]
        answers = responses(pipelined(port, two, half_close=True))
        check([a[0] for a in answers] == [200, 200] and answers[0][2].startswith(b"[") and b"drawn" in answers[1][2],
              "two pipelined requests, then the client's write side closed → both answered")
        # a refused request in the middle is answered in its place; the next one is still served
        mixed = [b"GET /scene.toml HTTP/1.1\r\n" + host + b"\r\n",
                 b"GET /scene.toml HTTP/1.1\r\nHost: evil.example:%d\r\n\r\n" % port,
                 b"GET /render.png?width=0 HTTP/1.1\r\n" + host + b"\r\n",
                 b"GET /scenes.json HTTP/1.1\r\n" + host + b"Connection: close\r\n\r\n"]
        answers = responses(pipelined(port, mixed))
        check([a[0] for a in answers] == [200, 403, 400, 200], "pipelined 200, 403 (Host), 400 (width), 200 in order: %s"
              % [a[0] for a in answers])
        # many requests in one write: all answered, in order
        many = [b"GET /scenes.json HTTP/1.1\r\n" + host + b"\r\n"] * 40 + [b"GET / HTTP/1.1\r\n" + host + b"Connection: close\r\n\r\n"]
        answers = responses(pipelined(port, many))
        check(len(answers) == 41 and all(a[0] == 200 for a in answers[:40]) and answers[40][2].startswith(b"<!"),
              "41 pipelined requests → 41 answers (%d)" % len(answers))

        # malformed requests: the server answers or closes, and keeps serving
        reply = raw(port, b"\x00\xff garbage \r\n\r\n")
        check(reply == b"" or reply.startswith(b"HTTP/1.1 400"), "garbage bytes → 400 or closed")
        reply = raw(port, b"GET / HTTP/1.1\r\n" + host + b"X-Big: " + b"a" * 20000 + b"\r\n\r\n")
        check(not reply.startswith(b"HTTP/1.1 200"), "a 20 kB header is refused")
        reply = raw(port, b"GET /render.png?" + b"a=1&" * 5000 + b" HTTP/1.1\r\n" + host + b"\r\n")
        check(not reply.startswith(b"HTTP/1.1 200"), "a 20 kB request line is refused")
        raw(port, b"GET /render.png?width=1280&height=720&angle=33&axis=1,0,0 HTTP/1.1\r\n" + host + b"\r\n", read=False)
        # slowloris: a header sent a byte at a time is cut at the 10 s header deadline (httplib
        # alone would wait for as long as bytes keep coming), and the server serves meanwhile
        before = json.loads(get(port, "/stats.json")[2])["header_timeouts"]
        s = socket.create_connection(("127.0.0.1", port), timeout=30)
        s.sendall(b"GET / HTTP/1.1\r\n" + host)
        cut, sent = False, 0
        for _ in range(120):  # at most 60 s
            try:
                s.sendall(b"X")
                sent += 1
                s.settimeout(0.5)
                cut = s.recv(1) == b""
            except socket.timeout:
                pass
            except OSError:
                cut = True
            if cut:
                break
        s.close()
        after = json.loads(get(port, "/stats.json")[2])["header_timeouts"]
        check(cut and after == before + 1, "a trickled header is cut by the server (after %d bytes; header_timeouts %d → %d)" % (sent, before, after))
        status, _, _ = get(port, "/render.png?..=1", method="POST")
        check(status != 200, "POST is not served")
        status, _, _ = get(port, "/")
        check(status == 200 and server.poll() is None, "the server survives all of them")
    finally:
        # SIGINT while a request is on its way: a keep-alive connection sends half a request, the
        # server is told to stop, then the request is completed. It is answered 503 (the render
        # thread is gone) instead of waiting for a render that never comes, and the server exits.
        # (It used to wait forever: a job queued after the render thread's last drain.)
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        c.request("GET", "/scenes.json")
        c.getresponse().read()
        c.sock.sendall(b"GET /render.png?width=64&height=36&angle=44&axis=0,0,1 HTTP/1.1\r\n" + host)
        time.sleep(1)  # the connection's thread is past its keep-alive check, reading the header
        server.send_signal(signal.SIGINT)
        deadline = time.time() + 120
        while time.time() < deadline:  # the listening socket closes first, then the queue stops
            try:
                socket.create_connection(("127.0.0.1", port), timeout=5).close()
                time.sleep(0.05)
            except OSError:
                break
        time.sleep(0.3)
        c.sock.sendall(b"\r\n")
        reply = b""
        try:
            while True:
                chunk = c.sock.recv(65536)
                if not chunk:
                    break
                reply += chunk
        except OSError:
            pass
        c.close()
        # Its header was still open when the stop began: the server either answers 503 or, when
        # its stop closes the connection first (as it closes idle keep-alives: which comes first
        # depends on timing, slower under the sanitizers), sends nothing. Never a 409 or a figure.
        check(reply == b"" or (reply.startswith(b"HTTP/1.1 503") and b"the server is stopping" in reply),
              "a request completed after SIGINT gets 503 or a closed connection: " + repr(reply[:40]))
        try:
            # Generous: under ASan, LeakSanitizer symbolises Mesa's never-freed state at exit.
            _, err = server.communicate(timeout=180)
        except subprocess.TimeoutExpired:
            server.kill()
            _, err = server.communicate()
        check(server.returncode == 0 and "stopped (SIGINT)" in err, "SIGINT stops it cleanly (exit %s): %s" % (server.returncode, err[-3000:]))

    hostile_names_and_stop()

    r = subprocess.run([ROTVIZ, "explore", "--port", "70000"], capture_output=True, text=True)
    check(r.returncode == 2 and r.stderr.strip() == "rotviz: error: --port: must be in 0..65535, got 70000", "--port 70000: " + r.stderr.strip())
    r = subprocess.run([ROTVIZ, "explore", "--steps", "5"], capture_output=True, text=True)
    check(r.returncode == 2 and "--steps: only with --export" in r.stderr, "--steps without --export: " + r.stderr.strip())
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "notes.txt"), "w") as f:
            f.write("mine")
        r = subprocess.run([ROTVIZ, "explore", "--export", d], capture_output=True, text=True)
        check(r.returncode == 2 and "is a folder that is not a rotviz export" in r.stderr and os.listdir(d) == ["notes.txt"],
              "--export never replaces a folder that is not an export: " + r.stderr.strip())
        half = os.path.join(d, "half.toml")
        with open(half, "w") as f:
            f.write('[rotation]\naxis = [0, 0, 1]\nangle = 180\n[animation]\npath = "geodesic"\ncompare = true\n')
        r = subprocess.run([ROTVIZ, "explore", half, "--export", os.path.join(d, "site")], capture_output=True, text=True)
        check(r.returncode == 2 and "Cayley path does not exist" in r.stderr and not os.path.exists(os.path.join(d, "site"))
              and sorted(os.listdir(d)) == ["half.toml", "notes.txt"], "a bad export writes nothing: " + r.stderr.strip())
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
