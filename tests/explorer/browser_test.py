#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# `rotviz explore` in a real browser (issue 15): Debian's headless Chromium driven over the
# DevTools protocol (python3-websocket). The live page: load, change the angle (pixels change,
# the HTML panel shows the new φ), a bad matrix (the message appears, the figure stays), drag to
# orbit, download the scene, the PNG and the PDF (`rotviz render` of the scene gives the PNG's
# pixels, and with -o x.pdf a PDF that rasterises as the page's does), no console errors. Then the static export from file://: load, the slider swaps frames and
# numbers, the variations, no console errors. Issue 25: the URL query opens a state, a control
# changes the URL, back steps back, the alt text is `rotviz render --alt-text`'s, every control is
# labelled, arrow keys orbit, a drag shows previews and ends on the full figure, contrast in both
# themes, play at 1280×720 shows ≥ 20 distinct figures in 6 s, a new one in every second, its
# previews keep their size (at most every third one changes it), with no console error,
# prefers-reduced-motion, and the export page opens at the frame its query names.
# Screenshots go to $ROTVIZ_SCREENSHOTS (if set).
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
            # layer; any other failed load is an error (a 409 "superseded" too: the page keeps one
            # request in flight, so none of its answers is superseded).
            network = entry.get("source") == "network"
            expected = re.search(r"matrix=1(,|%2C)2(,|%2C)3", entry.get("url", "")) is not None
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
            try:
                if self.js(expression):
                    return True
            except RuntimeError:  # the page is still loading (a navigation)
                pass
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
        b.js("document.getElementById('download-svg').click()")
        want = ["default.pdf", "default.svg", "default.toml", "rotviz.png"]
        deadline = time.time() + 60
        while time.time() < deadline:
            names = [n for n in os.listdir(b.downloads) if not n.endswith(".crdownload")]
            if len(names) >= 4:
                break
            time.sleep(0.2)
        names = sorted(os.listdir(b.downloads))
        check(names == want, "the four downloads arrived: " + str(names))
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
            with open(os.path.join(b.downloads, "default.svg"), "rb") as f:
                svg = f.read()
            check(b"<svg" in svg[:400] and b"</svg>" in svg[-200:], "the SVG download is an SVG document")
        b.drain()
        check(b.console_errors == [], "no console errors (live): " + str(b.console_errors))
        learning_tests(b, url, workdir)
    finally:
        server.send_signal(signal.SIGTERM)
        try:
            _, err = server.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            server.kill()
            _, err = server.communicate()
        check(server.returncode == 0 and "stopped (SIGTERM)" in err, "SIGTERM stops the server cleanly: %s %s" % (server.returncode, err.strip()[-80:]))


# From now on, every figure the page shows: its kind (preview/full), natural width, and a hash of
# its pixels drawn at 64×36 (installed again after each navigation).
WATCH = """(() => {
  window.shownFigures = [];
  const img = document.getElementById('figure');
  img.addEventListener('load', () => {
    const c = document.createElement('canvas'); c.width = 64; c.height = 36;
    const g = c.getContext('2d'); g.drawImage(img, 0, 0, 64, 36);
    const d = g.getImageData(0, 0, 64, 36).data;
    let h = 2166136261;
    for (let i = 0; i < d.length; i += 1) { h ^= d[i]; h = Math.imul(h, 16777619) >>> 0; }
    window.shownFigures.push([img.dataset.kind, img.naturalWidth, h, Number(img.dataset.drawMs), performance.now()]);
  });
  return true;
})()"""

# The WCAG contrast of text and control borders against the page's background, in the current theme.
CONTRAST = """(() => {
  const rgb = (s) => s.match(/[0-9.]+/g).slice(0, 3).map(Number);
  const lum = (c) => { const l = c.map((v) => { v /= 255; return v <= 0.04045 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4); });
                       return 0.2126 * l[0] + 0.7152 * l[1] + 0.0722 * l[2]; };
  const ratio = (a, b) => { const x = lum(rgb(a)), y = lum(rgb(b)); return (Math.max(x, y) + 0.05) / (Math.min(x, y) + 0.05); };
  const bg = getComputedStyle(document.body).backgroundColor;
  const err = document.querySelector('.error'); err.textContent = 'x';
  const out = {};
  for (const sel of ['header .note', 'label', 'legend', 'button', '#status', 'input[type=text]', 'select', '.error', 'h1']) {
    out[sel] = ratio(getComputedStyle(document.querySelector(sel)).color, bg);
  }
  err.textContent = '';
  return [out, ratio(getComputedStyle(document.querySelector('input[type=text]')).borderTopColor, bg)];
})()"""


def figure_state(b):
    return b.js("[document.getElementById('figure').dataset.kind, document.getElementById('figure').naturalWidth]")


def learning_tests(b, url, workdir):
    """Issue 25: the URL query, the back button, alt text, keyboard orbit, previews while dragging
    and playing (at 1280×720), contrast in both themes."""
    # a URL with a query opens that state
    b.call("Page.navigate", url=url + "?axis=0,0,1&angle=30&azimuth=20&theme=dark")
    b.wait("document.getElementById('phi') !== null && document.getElementById('phi').textContent.startsWith('30.0000')",
           "the state of the URL")
    wait_idle(b)
    check(b.js("[document.getElementById('angle').value, document.getElementById('azimuth').value, "
               "document.body.classList.contains('dark'), document.getElementById('theme').value]") == ["30", "20", True, "dark"],
          "the URL's query sets the controls (angle, azimuth, theme)")
    check(figure_state(b) == ["full", 640], "the page shows the full figure of that state: " + str(figure_state(b)))
    alt = b.js("document.getElementById('figure').alt")
    out = os.path.join(workdir, "alt.png")
    r = subprocess.run([ROTVIZ, "render", "--axis", "0,0,1", "--angle", "30", "--azimuth", "20", "--theme", "dark",
                        "--width", "640", "--height", "360", "--no-overlay", "--alt-text", "-o", out], capture_output=True, text=True)
    check(r.returncode == 0 and alt == r.stdout.strip(), "the figure's alt text is `rotviz render --alt-text`'s: " + alt[:70] + "…")
    before = b.js(FIGURE_HASH)

    # a control changes the URL; back steps back
    set_input(b, "angle", "45")
    b.wait("document.getElementById('phi').textContent.startsWith('45.0000')", "φ = 45°")
    wait_idle(b)
    search = b.js("location.search")
    check("angle=45" in search and "azimuth=20" in search, "changing the angle changes the URL: " + search)
    check(b.js("document.getElementById('figure').alt") != alt, "the alt text follows the figure")
    b.js("history.back()")
    b.wait("document.getElementById('angle').value === '30' && document.getElementById('phi').textContent.startsWith('30.0000')",
           "the back button to step back to φ = 30°")
    wait_idle(b)
    check(b.js(FIGURE_HASH) == before and "angle=30" in b.js("location.search"), "back shows the earlier figure again")

    # the figure first: most of the page's width, its aspect kept when the window changes
    for width, height in ((1500, 1000), (1000, 800)):
        b.call("Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1, mobile=False)
        w, h, page = b.js("(() => { const r = document.getElementById('figure').getBoundingClientRect(); "
                          "return [r.width, r.height, window.innerWidth]; })()")
        check(w >= 0.6 * page and abs(h - w * 360 / 640) <= 1.5,
              "at %d×%d the figure is %.0f×%.0f: ≥ 60%% of the width, 16:9" % (width, height, w, h))
    b.call("Emulation.clearDeviceMetricsOverride")

    # the panel in downloads as the user chooses; the page's own figure never has it
    b.js("document.getElementById('imgui-panel').click()")
    wait_idle(b)
    check("no-overlay=1" in b.js("document.getElementById('download-png').href") and "no-overlay=1" in b.js("location.search"),
          "unticking 'panel in downloads' leaves the panel out of the downloads, and says so in the URL")
    b.js("history.back()")
    b.wait("document.getElementById('imgui-panel').checked", "back to the panel in downloads")
    wait_idle(b)

    # every control has a label (a <label>, or aria-label for a slider beside its labelled field)
    unlabelled = b.js("[...document.querySelectorAll('input, select, textarea')].filter((e) => e.labels.length === 0 && "
                      "!e.getAttribute('aria-label')).map((e) => e.id)")
    check(unlabelled == [], "every control has a label: unlabelled " + str(unlabelled))

    # keyboard orbit: the figure takes focus, the arrows turn the camera
    b.js("document.getElementById('figure').focus()")
    check(b.js("document.activeElement.id") == "figure", "the figure is focusable")
    for key, code in (("ArrowRight", 39), ("ArrowRight", 39), ("ArrowUp", 38)):
        b.call("Input.dispatchKeyEvent", type="rawKeyDown", key=key, code=key, windowsVirtualKeyCode=code)
        b.call("Input.dispatchKeyEvent", type="keyUp", key=key, code=key, windowsVirtualKeyCode=code)
    wait_idle(b)
    az, el = b.js("[Number(document.getElementById('azimuth').value), Number(document.getElementById('elevation').value)]")
    check(az == 30, "→ → turns the azimuth by 2 × 5°: %s" % az)
    check("azimuth=30" in b.js("location.search") and b.js(FIGURE_HASH) != before, "the orbit redraws the figure and reaches the URL")
    b.screenshot("live_keyboard.png")

    # a drag shows previews and ends on the full figure
    b.js(WATCH)
    x, y = b.js("(() => { const r = document.getElementById('figure').getBoundingClientRect(); return [r.x + r.width / 2, r.y + r.height / 2]; })()")
    b.call("Input.dispatchMouseEvent", type="mousePressed", x=x, y=y, button="left", clickCount=1)
    for i in range(1, 13):
        b.call("Input.dispatchMouseEvent", type="mouseMoved", x=x + 6 * i, y=y, button="left", buttons=1)
        time.sleep(0.1)
    b.call("Input.dispatchMouseEvent", type="mouseReleased", x=x + 72, y=y, button="left", clickCount=1)
    wait_idle(b)
    shown = b.js("window.shownFigures")
    # A preview is drawn without supersampling or panel, at the size the server's draw times allow:
    # on a fast machine that is the figure's own width, so the width is reported, not required.
    previews = [f for f in shown if f[0] == "preview"]
    check(len(previews) >= 2 and shown[-1][:2] == ["full", 640],
          "a drag shows previews (%d, %s px wide) and ends on the full figure: %s" % (len(previews), sorted({f[1] for f in previews}), shown[-1:]))

    # contrast in both page themes
    for theme in ("dark", "light"):
        b.js("document.body.classList.toggle('dark', %s)" % json.dumps(theme == "dark"))
        ratios, border = b.js(CONTRAST)
        low = {k: round(v, 2) for k, v in ratios.items() if v < 4.5}
        check(not low and border >= 3, "%s theme: text ≥ 4.5:1 (lowest %.2f), control borders ≥ 3:1 (%.2f) against the page %s"
              % (theme, min(ratios.values()), border, low or ""))

    play_test(b, url)

    # prefers-reduced-motion: play steps t by 0.25 a second and stops at the end (no loop)
    b.call("Emulation.setEmulatedMedia", features=[{"name": "prefers-reduced-motion", "value": "reduce"}])
    set_input(b, "t", "0.5")
    wait_idle(b)
    b.js("window.steps = []; document.getElementById('t').addEventListener('input', (e) => "
         "window.steps.push([Number(e.target.value), Math.round(performance.now())]))")
    b.js("document.getElementById('play').click()")
    b.wait("document.getElementById('play').textContent === 'play'", "reduced-motion play to stop at the end", timeout=30)
    steps = b.js("window.steps")
    check([v for v, _ in steps] == [0.75, 1] and steps[1][1] - steps[0][1] >= 900,
          "with prefers-reduced-motion play steps 0.5 → 0.75 → 1 a second apart and stops: %s" % steps)
    b.call("Emulation.setEmulatedMedia", features=[])
    wait_idle(b)


def play_test(b, url, seconds=6):
    """Play at 1280×720: the figure moves all the while. A frozen figure (every answer superseded
    before it arrives, or a lane that never frees) shows one figure, or none, in a second."""
    b.call("Page.navigate", url=url + "?axis=0.3,0.5,0.81&angle=100&width=1280&height=720")
    b.wait("document.getElementById('figure').naturalWidth === 1280", "the 1280×720 figure")
    wait_idle(b)
    b.drain()
    b.console_errors.clear()
    b.js(WATCH)
    stats0 = json.load(urllib.request.urlopen(url + "stats.json"))
    start = b.js("(() => { document.getElementById('play').click(); return performance.now(); })()")
    end = time.time() + seconds
    while time.time() < end:
        b.drain(0.2)
    stop = b.js("(() => { document.getElementById('play').click(); return performance.now(); })()")
    wait_idle(b)
    b.drain()
    stats1 = json.load(urllib.request.urlopen(url + "stats.json"))
    shown = b.js("window.shownFigures")
    playing = [f for f in shown if start <= f[4] <= stop]
    distinct = len({f[2] for f in playing})
    # new figures in each second of play: a figure that freezes after a good start fails too
    per_second = [len({f[2] for f in playing if start + 1000 * k <= f[4] < start + 1000 * (k + 1)}) for k in range(seconds)]
    previews = [f for f in playing if f[0] == "preview"]
    draws = sorted(f[3] for f in previews)
    # the renderer makes its framebuffers anew for every new size: previews keep one while they can
    resized = sum(1 for f, g in zip(previews, previews[1:]) if f[1] != g[1])
    print("     play %d s at 1280×720: %d figures shown (%d distinct, per second %s), preview widths %s (%d size changes), "
          "median draw %s ms, server drew %d, superseded %d; load average %s"
          % (seconds, len(playing), distinct, per_second, sorted({f[1] for f in previews}), resized,
             draws[len(draws) // 2] if draws else "-", stats1["drawn"] - stats0["drawn"],
             stats1["superseded"] - stats0["superseded"], open("/proc/loadavg").read().split()[0]))
    check(distinct >= 20, "play at 1280×720 shows at least 20 distinct figures in %d s: %d" % (seconds, distinct))
    check(min(per_second) >= 1, "and a new one in every second of it: %s" % per_second)
    # (jittering sizes, as before, changed 41–44 times in 44–48 at load 5, 16 in 31 at load 9, where
    # many hit the ¼ floor; repeating sizes 4–8 times in 28–45 at load 3–10)
    check(resized <= len(previews) // 3, "previews change their size at most every third figure: %d changes in %d"
          % (resized, len(previews)))
    check(shown[-1][:2] == ["full", 1280], "pausing ends on the full figure: " + str(shown[-1:]))
    check(b.console_errors == [], "no console errors during play: %d %s" % (len(b.console_errors), b.console_errors[:3]))
    b.screenshot("live_play_paused.png")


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
    # the export page honours the query for a frame it holds
    b.call("Page.navigate", url="file://" + os.path.join(out, "index.html") + "?angle=150&t=0.25")
    b.wait("document.getElementById('phi') !== null && document.getElementById('figure').complete && "
           "document.getElementById('figure').naturalWidth === 480", "the export page with a query")
    check(b.js("document.getElementById('figure').src").endswith("frames/f1_t01.png")
          and b.js("document.getElementById('phi').textContent").startswith("150.0000"),
          "?angle=150&t=0.25 opens that frame: " + b.js("document.getElementById('figure').src")[-18:])
    alt, own = b.js("[document.getElementById('figure').alt, "
                    "JSON.parse(document.getElementById('rotviz-export').textContent).variations[1].frames[1].alt]")
    check(alt == own and "150" in alt and "rotviz" not in alt, "the figure's alt text is the frame's own: " + alt[:70] + "…")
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
