#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# `rotviz explore` in a real browser (issue 15): Debian's headless Chromium driven over the
# DevTools protocol (python3-websocket). The live page: load, change the angle (pixels change,
# the HTML panel shows the new φ), a bad matrix (the message appears, the figure stays), drag to
# orbit, download the scene, the PNG and the PDF (`rotviz render` of the scene gives the PNG's
# pixels, and with -o x.pdf a PDF that rasterises as the page's does), no console errors. Then the static export from file://: load, the slider swaps frames and
# numbers, the variations, no console errors. Screenshots go to $ROTVIZ_SCREENSHOTS (if set).
# usage: browser_test.py ROTVIZ_BINARY
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request

import websocket

ROTVIZ = os.path.abspath(sys.argv[1])
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
SHOTS = os.environ.get("ROTVIZ_SCREENSHOTS")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


class Browser:
    def __init__(self, workdir):
        self.profile = os.path.join(workdir, "profile")
        self.downloads = os.path.join(workdir, "downloads")
        os.makedirs(self.downloads)
        self.proc = subprocess.Popen(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--user-data-dir=" + self.profile, "--remote-debugging-port=0", "--remote-allow-origins=*",
             "--window-size=1500,1000", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = os.path.join(self.profile, "DevToolsActivePort")
        deadline = time.time() + 60
        while not (os.path.exists(port_file) and open(port_file).read().count("\n") >= 1):
            if time.time() > deadline or self.proc.poll() is not None:
                raise RuntimeError("chromium did not start")
            time.sleep(0.1)
        port = int(open(port_file).read().split("\n")[0])
        targets = json.load(urllib.request.urlopen("http://127.0.0.1:%d/json/list" % port))
        page = next(t for t in targets if t["type"] == "page")
        self.ws = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=60)
        self.next_id = 0
        self.console_errors = []
        for domain in ("Page", "Runtime", "Log"):
            self.call(domain + ".enable")
        self.call("Browser.setDownloadBehavior", behavior="allow", downloadPath=self.downloads)

    def _event(self, msg):
        method = msg.get("method", "")
        p = msg.get("params", {})
        if method == "Runtime.exceptionThrown":
            self.console_errors.append(p["exceptionDetails"].get("text", "") + " " +
                                       str(p["exceptionDetails"].get("exception", {}).get("description", "")))
        elif method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            self.console_errors.append(" ".join(str(a.get("value", a.get("description", ""))) for a in p["args"]))
        elif method == "Log.entryAdded" and p["entry"]["level"] == "error":
            entry = p["entry"]
            # The one 400 the test asks for on purpose (the bad matrix) is logged by the network
            # layer, and so is a 409 "superseded" (a newer state of the same client was already
            # asked for: by design only the newest is drawn, and the page ignores it; seen when
            # the machine is busy); any other failed load is an error.
            network = entry.get("source") == "network"
            expected = "matrix=1%2C2%2C3" in entry.get("url", "") or "status of 409" in entry.get("text", "")
            if not (network and expected):
                self.console_errors.append(entry["text"] + " " + entry.get("url", ""))

    def call(self, method, **params):
        self.next_id += 1
        my = self.next_id
        self.ws.send(json.dumps({"id": my, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == my:
                if "error" in msg:
                    raise RuntimeError(method + ": " + str(msg["error"]))
                return msg.get("result", {})
            self._event(msg)

    def js(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, awaitPromise=True, returnByValue=True)
        if "exceptionDetails" in r:
            raise RuntimeError("js: " + expression[:80] + ": " + str(r["exceptionDetails"]))
        return r["result"].get("value")

    def wait(self, expression, what, timeout=60):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if self.js(expression):
                return True
            time.sleep(0.1)
        check(False, "timed out waiting for " + what)
        return False

    def drain(self, seconds=0.3):
        self.ws.settimeout(seconds)
        try:
            while True:
                self._event(json.loads(self.ws.recv()))
        except websocket.WebSocketTimeoutException:
            pass
        self.ws.settimeout(60)

    def screenshot(self, name):
        if not SHOTS:
            return
        import base64
        os.makedirs(SHOTS, exist_ok=True)
        data = self.call("Page.captureScreenshot", format="png")["data"]
        with open(os.path.join(SHOTS, name), "wb") as f:
            f.write(base64.b64decode(data))

    def close(self):
        try:
            self.call("Browser.close")
        except Exception:
            pass
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()


# The figure's decoded pixels as a hash (the live page's figure is a same-origin blob).
FIGURE_HASH = """(async () => {
  const img = document.getElementById('figure');
  await img.decode();
  const c = document.createElement('canvas'); c.width = img.naturalWidth; c.height = img.naturalHeight;
  const g = c.getContext('2d'); g.drawImage(img, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data;
  let h = 2166136261;
  for (let i = 0; i < d.length; i += 1) { h ^= d[i]; h = Math.imul(h, 16777619) >>> 0; }
  return c.width + 'x' + c.height + ':' + h;
})()"""


def set_input(b, element_id, value):
    b.js("(() => { const e = document.getElementById(%s); e.value = %s; e.dispatchEvent(new Event('input')); })()"
         % (json.dumps(element_id), json.dumps(value)))


def wait_idle(b):
    """Until the page's newest request is answered (the busy dot is off)."""
    b.wait("!document.getElementById('busy').classList.contains('on')", "the page to be idle")


def live_tests(b, workdir):
    server = subprocess.Popen([ROTVIZ, "explore", "--port", "0", "--width", "640", "--height", "360"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    url = server.stdout.readline().strip()
    check(url.startswith("http://127.0.0.1:") and url.endswith("/"), "startup prints the URL on a line of its own: " + url)
    try:
        b.call("Page.navigate", url=url)
        b.wait("document.getElementById('phi') !== null && document.getElementById('figure').naturalWidth > 0",
               "the page to load and draw")
        wait_idle(b)
        check(b.js("document.getElementById('figure').naturalWidth") == 640, "the figure is 640 px wide")
        check(b.js("document.getElementById('phi').textContent").startswith("100.0000"), "the panel shows φ = 100°")
        check(b.js("document.querySelector('#panel math') !== null"), "the HTML panel is MathML")
        b.screenshot("live_loaded.png")
        before = b.js(FIGURE_HASH)

        # change the angle: the pixels change and the panel shows the new φ
        set_input(b, "angle", "30")
        b.wait("document.getElementById('phi').textContent.startsWith('30.0000')", "φ = 30° in the panel")
        wait_idle(b)
        after = b.js(FIGURE_HASH)
        check(after != before, "changing the angle changes the figure's pixels")
        check(b.js("document.getElementById('quaternion').value").startswith("0.965926"),
              "the quaternion input follows the new angle (cos 15° = 0.965926)")
        b.screenshot("live_angle30.png")

        # a bad matrix: the message next to the input, the last good figure stays
        src = b.js("document.getElementById('figure').src")
        set_input(b, "matrix", "1,2,3")
        b.wait("document.querySelector('.error[data-for=matrix]').textContent !== ''", "the matrix error")
        message = b.js("document.querySelector('.error[data-for=matrix]').textContent")
        check(message == '--matrix: expected 9 numbers, got 3 in "1,2,3"', "the CLI's one-line message: " + message)
        wait_idle(b)
        check(b.js("document.getElementById('figure').src") == src and b.js(FIGURE_HASH) == after,
              "after a bad matrix the last good figure stays")
        b.screenshot("live_bad_matrix.png")
        set_input(b, "angle", "30")  # back to a good rotation
        b.wait("document.querySelector('.error[data-for=matrix]').textContent === ''", "the error to clear")
        wait_idle(b)

        # Euler angles: typed in one order, re-expressed in others, always the same matrix
        b.js("(() => { const s = document.getElementById('euler-order'); s.value = 'ZYX'; s.dispatchEvent(new Event('change')); })()")
        set_input(b, "euler-angles", "30,20,10")
        b.wait("document.getElementById('phi').textContent !== '30.0000°'", "the Euler rotation")
        wait_idle(b)
        typed = b.js("document.getElementById('matrix').value")
        for order in ("xyz", "ZXZ", "yxy", "XZY", "zyz"):
            b.js("(() => { const s = document.getElementById('euler-order'); s.value = %s; s.dispatchEvent(new Event('change')); })()"
                 % json.dumps(order))
            wait_idle(b)
            back = b.js("document.getElementById('matrix').value")
            same = all(abs(float(x) - float(y)) < 2e-4 for x, y in zip(re.split("[,;] *", typed), re.split("[,;] *", back)))
            check(same and b.js("document.querySelector('.error[data-for=euler]').textContent") == "",
                  "Euler %s re-expresses the same rotation (%s)" % (order, b.js("document.getElementById('euler-angles').value")))
        set_input(b, "angle", "30")  # axis + angle again
        b.wait("document.getElementById('phi').textContent.startsWith('30.0000')", "φ = 30° again")
        wait_idle(b)
        after = b.js(FIGURE_HASH)

        # drag to orbit
        azimuth = b.js("document.getElementById('azimuth').value")
        box = b.js("(() => { const r = document.getElementById('figure').getBoundingClientRect(); return [r.x + r.width / 2, r.y + r.height / 2]; })()")
        x, y = box
        b.call("Input.dispatchMouseEvent", type="mousePressed", x=x, y=y, button="left", clickCount=1)
        for i in range(1, 6):
            b.call("Input.dispatchMouseEvent", type="mouseMoved", x=x + 16 * i, y=y + 4 * i, button="left", buttons=1)
        b.call("Input.dispatchMouseEvent", type="mouseReleased", x=x + 80, y=y + 20, button="left", clickCount=1)
        b.wait("document.getElementById('azimuth').value !== %s" % json.dumps(azimuth), "the azimuth to change")
        wait_idle(b)
        orbited = b.js(FIGURE_HASH)
        check(b.js("Number(document.getElementById('azimuth').value)") == float(azimuth) - 40,
              "dragging 80 px right turns the azimuth by −40°")
        check(orbited != after, "the orbit redraws the figure")
        b.screenshot("live_orbit.png")

        # the path slider: t and φ(t)
        set_input(b, "t", "0.5")
        b.wait("document.getElementById('panel').textContent.includes('15.0000°')", "φ(t) = 15° at t = ½ (geodesic)")
        wait_idle(b)
        check(b.js(FIGURE_HASH) != orbited, "moving t redraws the figure")
        b.screenshot("live_t05.png")
        set_input(b, "t", "1")
        b.js("document.getElementById('use-path').click()")  # back to the still (`rotviz render` draws it)
        wait_idle(b)

        # downloads: the scene TOML, the PNG and the PDF, and `rotviz render` of that scene
        b.js("document.getElementById('download-scene').click()")
        b.js("document.getElementById('download-png').click()")
        b.js("document.getElementById('download-pdf').click()")
        want = ["default.pdf", "default.toml", "rotviz.png"]
        deadline = time.time() + 60
        while time.time() < deadline:
            names = [n for n in os.listdir(b.downloads) if not n.endswith(".crdownload")]
            if len(names) >= 3:
                break
            time.sleep(0.2)
        names = sorted(os.listdir(b.downloads))
        check(names == want, "the three downloads arrived: " + str(names))
        if names == want:
            scene_file, pdf_file = os.path.join(b.downloads, "default.toml"), os.path.join(b.downloads, "default.pdf")
            remade = os.path.join(workdir, "remade.png")
            r = subprocess.run([ROTVIZ, "render", scene_file, "-o", remade, "-q"], capture_output=True, text=True)
            check(r.returncode == 0, "rotviz render of the downloaded scene: " + r.stderr.strip())
            d = subprocess.run([ROTVIZ, "diff", os.path.join(b.downloads, "rotviz.png"), remade], capture_output=True, text=True)
            check(d.returncode == 0 and d.stdout.startswith("identical"), "rotviz render of it gives the page's PNG: " + d.stdout.strip())
            # the PDF: valid, recording the same scene, and drawn as `rotviz render -o x.pdf` of that scene draws it
            q = subprocess.run(["qpdf", "--check", pdf_file], capture_output=True, text=True)
            check(q.returncode == 0, "the page's PDF passes qpdf --check" + ("" if q.returncode == 0 else ": " + (q.stdout + q.stderr).strip()[-200:]))
            sc = subprocess.run([ROTVIZ, "scene", pdf_file], capture_output=True, text=True)
            with open(scene_file) as f:
                check(sc.returncode == 0 and sc.stdout == f.read(), "the PDF records the downloaded scene: " + sc.stderr.strip())
            remade_pdf = os.path.join(workdir, "remade.pdf")
            r = subprocess.run([ROTVIZ, "render", scene_file, "-o", remade_pdf, "-q"], capture_output=True, text=True)
            pages = []
            for name, path in (("page", pdf_file), ("cli", remade_pdf)):
                subprocess.run(["pdftoppm", "-r", "96", "-png", "-singlefile", path, os.path.join(workdir, name)], check=True)
                pages.append(os.path.join(workdir, name + ".png"))
            if SHOTS:
                shutil.copy(pages[0], os.path.join(SHOTS, "live_pdf.png"))
            d = subprocess.run([ROTVIZ, "diff", pages[0], pages[1]], capture_output=True, text=True)
            check(r.returncode == 0 and d.returncode == 0 and d.stdout.startswith("identical"),
                  "the page's PDF looks as `rotviz render -o x.pdf` of the scene: " + (r.stderr + d.stdout).strip())
        b.drain()
        check(b.console_errors == [], "no console errors (live): " + str(b.console_errors))
    finally:
        server.send_signal(signal.SIGTERM)
        try:
            _, err = server.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            server.kill()
            _, err = server.communicate()
        check(server.returncode == 0 and "stopped (SIGTERM)" in err, "SIGTERM stops the server cleanly: %s %s" % (server.returncode, err.strip()[-80:]))


def export_tests(b, workdir):
    scene = os.path.join(workdir, "vary.toml")
    with open(scene, "w") as f:
        f.write('[rotation]\naxis = [0, 0, 1]\nangle = 60\n[output]\nwidth = 480\nheight = 270\n'
                '[explore]\nangles = [60, 150]\nsteps = 5\n')
    out = os.path.join(workdir, "site")
    r = subprocess.run([ROTVIZ, "explore", scene, "--export", out], capture_output=True, text=True)
    check(r.returncode == 0 and "10 frames" in r.stderr, "--export writes 5 steps × 2 angles: " + r.stderr.strip())
    check(sorted(os.listdir(out)) == [".rotviz-export", "frames", "index.html"], "the export folder's files")
    check(len(os.listdir(os.path.join(out, "frames"))) == 20, "10 PNGs and 10 analyses")
    check(not any(n.startswith(".site.tmp") for n in os.listdir(workdir)), "no temporary folder left")
    b.console_errors.clear()
    b.call("Page.navigate", url="file://" + os.path.join(out, "index.html"))
    b.wait("document.getElementById('phi') !== null && document.getElementById('figure').complete && "
           "document.getElementById('figure').naturalWidth === 480", "the export page to load")
    check(b.js("document.body.classList.contains('static')"), "the export page runs without a server")
    src0 = b.js("document.getElementById('figure').src")
    check(src0.endswith("frames/f0_t04.png"), "it starts at t = 1: " + src0)
    b.screenshot("export_t1.png")
    set_input(b, "t", "0.5")
    b.wait("document.getElementById('figure').src.endsWith('frames/f0_t02.png') && document.getElementById('figure').complete",
           "the slider to swap the frame")
    check(b.js("document.getElementById('panel').textContent.includes('30.0000°')"), "the panel shows φ(t) = 30° at t = ½")
    b.screenshot("export_t05.png")
    b.js("(() => { const s = document.getElementById('variation'); s.value = '1'; s.dispatchEvent(new Event('change')); })()")
    b.wait("document.getElementById('phi').textContent.startsWith('150.0000')", "the second variation (φ = 150°)")
    check(b.js("document.getElementById('figure').src").endswith("frames/f1_t02.png"), "the variation swaps frames")
    b.wait("document.getElementById('figure').complete && document.getElementById('figure').naturalWidth === 480", "frame loaded")
    b.screenshot("export_150.png")
    b.drain()
    check(b.console_errors == [], "no console errors (export): " + str(b.console_errors))


def main():
    if CHROMIUM is None:
        print("chromium is not installed (scripts/install-deps.sh installs it)")
        return 1
    workdir = tempfile.mkdtemp(prefix="rotviz_browser_")
    b = Browser(workdir)
    try:
        live_tests(b, workdir)
        export_tests(b, workdir)
    finally:
        b.close()
        shutil.rmtree(workdir, ignore_errors=True)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
