#!/usr/bin/python3
"""Tests of the browser build in a real browser: Debian's headless Chromium (WebGL2 through
SwiftShader) driven by python3-selenium + chromium-driver, the page served from a local HTTP server.

`web_test.py NAME --web DIR [--orientlab BIN]` runs one test against the page in DIR (build-web/web/).
No fixed sleeps: every step waits for the page's own state (window.orientlab). Exit 77 (skipped)
when Chromium or selenium is missing.
"""
import argparse
import base64
import functools
import http.server
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import threading

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "window"))
from driver import check, check_rep_switches, fail  # noqa: E402  (the checks the page shares with the window's tests)

TIMEOUT = 180  # seconds, for a page that hangs; a loaded machine only makes the waits longer

try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys
    from selenium.webdriver.support.ui import WebDriverWait
except ImportError:
    print("skipped: python3-selenium is not installed (scripts/web-deps.sh)")
    sys.exit(77)

# The airplane's nose (+x) pointing at the viewer: an orbit camera on the +x axis, level.
FRONT_SCENE = {"format": "orientlab-scene", "version": 1, "camera": {"yaw": 0, "pitch": 0, "distance": 6}}


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


class Server:
    """The page's folder plus the test's own files, served on a free port of 127.0.0.1."""

    def __init__(self, web_dir, workdir):
        self.root = os.path.join(workdir, "site")
        shutil.copytree(web_dir, self.root)
        handler = functools.partial(QuietHandler, directory=self.root)
        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/"

    def add_json(self, name, obj):
        with open(os.path.join(self.root, name), "w") as f:
            json.dump(obj, f)

    def close(self):
        self.httpd.shutdown()


class Page:
    """One Chromium with the page open at URL?QUERY, its canvas 1280×720 CSS pixels at ratio 1."""

    def __init__(self, server, query="", width=1280, height=720):
        options = webdriver.ChromeOptions()
        options.binary_location = "/usr/bin/chromium"
        for a in ("--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                  "--force-device-scale-factor=1", f"--window-size={width},{height}", "--disable-gpu-vsync",
                  "--hide-scrollbars"):
            options.add_argument(a)
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        service = Service(executable_path="/usr/bin/chromedriver")
        self.driver = webdriver.Chrome(options=options, service=service)
        self.driver.set_script_timeout(TIMEOUT)
        # The viewport, not the window, is what the canvas fills: make it exactly width × height.
        inner = self.driver.execute_script("return [window.innerWidth, window.innerHeight]")
        self.driver.set_window_size(2 * width - inner[0], 2 * height - inner[1])
        self.driver.get(server.url + ("?" + query if query else ""))
        self.wait_ready()

    def wait_ready(self):
        self.wait("the page started", "return !!(window.orientlab && window.orientlab.ready())")
        self.canvas = self.driver.find_element("id", "canvas")

    def reload(self):
        self.driver.refresh()
        self.wait_ready()

    def js(self, script, *args):
        return self.driver.execute_script(script, *args)

    def wait(self, what, script, *args):
        try:
            WebDriverWait(self.driver, TIMEOUT, poll_frequency=0.05).until(lambda d: d.execute_script(script, *args))
        except Exception as e:  # noqa: BLE001 (a timeout or a script error: either fails the test)
            self.dump_console()
            fail(f"waiting for {what}: {type(e).__name__} {e}")

    def frames(self):
        return self.js("return window.orientlab.frames()")

    def wait_frames(self, n):
        """Until n more frames were drawn after now."""
        target = self.frames() + n
        self.wait(f"frame {target}", "return window.orientlab.frames() >= arguments[0]", target)

    def state(self):
        return self.js("return window.orientlab.state()")

    def console(self):
        return self.driver.get_log("browser")

    def dump_console(self):
        try:
            for entry in self.console():
                print("console:", entry["level"], entry["message"])
        except Exception:  # noqa: BLE001
            pass

    def screenshot_png(self, with_panel):
        url = self.js("return window.orientlab.screenshot(arguments[0])", with_panel)
        check(url.startswith("data:image/png;base64,"), "screenshot() gives a data: URL of a PNG")
        return base64.b64decode(url.split(",", 1)[1])

    def key(self, *keys):
        ActionChains(self.driver).send_keys_to_element(self.canvas, *keys).perform()

    def drag(self, x0, y0, x1, y1):
        """A left-button drag in canvas CSS pixels, in small steps; waits for the page to see each."""
        w, h = self.js("return [arguments[0].clientWidth, arguments[0].clientHeight]", self.canvas)
        chain = ActionChains(self.driver, duration=20)
        chain.move_to_element_with_offset(self.canvas, x0 - w // 2, y0 - h // 2).click_and_hold()
        steps = 8
        for i in range(1, steps + 1):
            chain.move_by_offset((x1 - x0) // steps, (y1 - y0) // steps)
        chain.perform()
        self.wait_frames(2)
        ActionChains(self.driver).release().perform()
        self.wait_frames(2)

    def close(self):
        self.driver.quit()


def png_text_chunks(data):
    chunks, pos = {}, 8
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"tEXt":
            k, v = body.split(b"\0", 1)
            chunks[k.decode("latin-1")] = v.decode("utf-8")
    return chunks


def png_size(data):
    return struct.unpack(">II", data[16:24])


def errors(page):
    """The console's errors and warnings (a WebGL call refused is a warning)."""
    return [e for e in page.console() if e["level"] in ("SEVERE", "WARNING")]


# ---------------------------------------------------------------------------------------------

def test_loads(server, args, wd):
    """The page starts with no console error and draws: frames advance and the canvas is not blank."""
    p = Page(server)
    p.wait_frames(3)
    png = p.screenshot_png(False)
    path = os.path.join(wd, "view.png")
    with open(path, "wb") as f:
        f.write(png)
    s = p.state()
    check(png_size(png)[0] == s["ui"]["view_width"] and png_size(png)[1] == 720, f"the 3D view is {png_size(png)}")
    with_panel = p.screenshot_png(True)
    check(png_size(with_panel) == (1280, 720), f"the whole canvas is {png_size(with_panel)}")
    ui = p.state()["ui"]
    check(ui["shown"] and ui["panel_width"] > 0, "the panel is laid out")
    # A 0×0 canvas (an embedding page hiding it) draws nothing, so there is no new screenshot to give.
    empty = p.js("""Module._orientlab_resize(0, 0, 1);
                    try { window.orientlab.screenshot(true); return 'a screenshot'; } catch (e) { return e.message; }""")
    check(empty == "orientlab: no frame to take", f"a 0×0 canvas gives no screenshot ({empty!r})")
    p.js("fitCanvas()")
    check(png_size(p.screenshot_png(True)) == (1280, 720), "and the canvas back at its size gives one again")
    bad = errors(p)
    p.close()
    check(not bad, f"no console errors ({bad})")
    # The comparison step opened first: the page, on one thread, measures its times at once (nothing
    # to wait for on another thread), and a browser's coarse clock still gives times above zero.
    p = Page(server, "slide=24")
    p.wait_frames(3)
    vs = p.state()["view_state"]
    bad = errors(p)
    p.close()
    check(vs.get("measured") and vs.get("times_shown"), f"slide 24 opened first is measured ({vs.get('measured')})")
    slowest = max(r["compose_ns"] for r in vs["reps"].values())
    fastest = min(r["compose_ns"] for r in vs["reps"].values())
    check(fastest > 0 and slowest > fastest, f"its compose times are measured (fastest {fastest} ns, slowest {slowest} ns)")
    check(not bad, f"no console errors on slide 24 ({bad})")


def test_drag(server, args, wd):
    """Dragging right turns the near side right: with the nose pointing at the viewer, a drag to
    the right brings the nose toward the viewer's right (world +y for a camera on +x)."""
    server.add_json("front.json", FRONT_SCENE)
    p = Page(server, "scene=front.json")
    s = p.state()
    check(s["scene"]["camera"]["yaw"] == 0, "?scene= opened the scene of the page's own origin")
    cx, cy = s["ui"]["view_width"] // 2, 360
    p.drag(cx, cy, cx + 120, cy)
    nose = p.state()["body_axes"]["nose"]
    print("nose after the drag:", nose)
    check(nose[1] > 0.3, "the nose moved toward the viewer's right (+y)")
    check(abs(nose[2]) < 0.05, "a horizontal drag did not tilt the nose up or down")
    check(nose[0] > 0.0, "the nose still faces the viewer's side")
    p.close()


def test_keys(server, args, wd):
    """Keys 1–4 select matrix / Euler / axis-angle / quaternion, each without a jump."""
    p = Page(server)
    w = p.state()["ui"]["view_width"]
    p.drag(w // 2 - 60, 300, w // 2 + 80, 420)  # somewhere general first
    for k in "1234":
        p.key(k)
        p.wait(f"key {k}", "return window.orientlab.state().rep_switches.length >= arguments[0]", "1234".index(k) + 1)
    s = p.state()
    p.close()
    check_rep_switches(s)  # the desktop window test's own check (tests/window/driver.py)


def test_pagedown(server, args, wd):
    """?slide=N opens lecture mode at slide N; PageDown steps to the next, PageUp back."""
    p = Page(server, "slide=3")
    p.wait_frames(2)
    first = p.state()["lecture"]
    print("lecture:", {k: first[k] for k in first if k in ("on", "slide")})
    check(first["on"] and first["slide"] == 3, "slide=3 opens lecture mode at the third slide")
    p.key(Keys.PAGE_DOWN)
    p.wait("PageDown", "return window.orientlab.state().lecture.slide === 4")
    p.key(Keys.PAGE_UP)
    p.wait("PageUp", "return window.orientlab.state().lecture.slide === 3")
    bad = errors(p)
    p.close()
    check(not bad, f"no console errors ({bad})")


def test_from_png(server, args, wd):
    """A screenshot of the page carries its scene: desktop `orientlab render --from-png` draws the
    same scene (the same JSON) at the same size."""
    server.add_json("front.json", FRONT_SCENE)
    p = Page(server, "scene=front.json")
    p.wait_frames(2)
    png = p.screenshot_png(False)
    p.close()
    shot = os.path.join(wd, "page.png")
    with open(shot, "wb") as f:
        f.write(png)
    chunks = png_text_chunks(png)
    check("orientlab:scene" in chunks, "the PNG carries orientlab:scene")
    embedded = json.loads(chunks["orientlab:scene"])
    check(embedded["camera"]["yaw"] == 0 and [embedded["width"], embedded["height"]] == list(png_size(png)),
          "the embedded scene is the page's, at the PNG's size")
    again = os.path.join(wd, "again.png")
    r = subprocess.run([args.orientlab, "render", "--from-png", shot, "--out", again], capture_output=True, text=True)
    check(r.returncode == 0, f"render --from-png read the page's PNG ({r.stderr.strip()})")
    check(png_size(open(again, "rb").read()) == png_size(png), "and drew it at the page's size")
    diff = compare(args.orientlab, shot, chunks["orientlab:scene"], wd, "page")
    print(f"page vs desktop render of its scene: {diff}")
    check(diff["over"] <= WEB_MAX_OVER, f"the desktop draws the page's scene alike ({diff['over']:.4%} of the "
          f"pixels over 0.1, allowed {WEB_MAX_OVER:.2%})")


# SwiftShader (the page) against llvmpipe (the desktop), measured first (docs/web.md): both
# anti-alias with 4 samples, at other sample positions and with other rounding, so edges differ; a
# pixel differing by more than 0.1 in a channel is "over" (the goldens' own pixel threshold), and
# the share of such pixels may be at most WEB_MAX_OVER: about three times the most measured (0.075 %
# on slide 8 at 1280×720 with the panel, 0.030 % for the Explore view alone).
WEB_MAX_OVER = 0.0025


def compare(orientlab, expected_png, scene_json, wd, name):
    """Renders scene_json on the desktop and compares it with expected_png through `golden check`:
    the share of pixels over the goldens' pixel threshold, and the largest difference."""
    d = os.path.join(wd, "cmp-" + name)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name + ".json"), "w") as f:
        f.write(scene_json)
    shutil.copy(expected_png, os.path.join(d, name + ".png"))
    r = subprocess.run([orientlab, "golden", "check", "--scenes", d, "--golden", d, "--report",
                        os.path.join(d, "report"), name], capture_output=True, text=True)
    m = re.search(r"(\d+) px over [0-9.e-]+ \(allowed \d+\), max ([0-9.]+)", r.stdout)
    if not m:
        fail(f"golden check said: {r.stdout.strip()} {r.stderr.strip()}")
    w, h = png_size(open(expected_png, "rb").read())
    return {"over": int(m.group(1)) / (w * h), "max": float(m.group(2)), "line": r.stdout.strip().splitlines()[0]}


# Slides whose first moment is still (no animation runs from the slide's start): the page's step and
# the desktop golden of it are then the same picture. FIXED_DT: the page's clock nearly stands.
# (Slide 10 plays its quarter turn from the start: its golden is a moment of that turn.)
STILL_SLIDES = (1, 2, 3, 8, 16, 24)
FIXED_DT = "0.001"


def test_lecture_steps(server, args, wd):
    """Lecture steps drawn in the page (1280×720, with the panel) match the desktop goldens of the
    same steps within WEB_MAX_OVER."""
    worst = 0.0
    for n in STILL_SLIDES:
        golden = [f for f in os.listdir(args.golden) if f.startswith(f"lecture_{n:02d}_") and f.endswith(".png")
                  and "_1024x768" not in f]  # the 1280×720 golden (the page opens at 1280×720)
        check(len(golden) == 1, f"slide {n} has one golden ({golden})")
        name = golden[0][:-4]
        p = Page(server, f"slide={n}&fixed_dt={FIXED_DT}")
        p.wait_frames(3)
        png = p.screenshot_png(True)
        bad = errors(p)
        p.close()
        check(not bad, f"no console errors ({bad})")
        shot = os.path.join(wd, name + ".page.png")
        with open(shot, "wb") as f:
            f.write(png)
        with open(os.path.join(args.golden, "scenes", name + ".json")) as f:
            scene = f.read()
        diff = compare(args.orientlab, shot, scene, wd, name)
        print(f"slide {n}: {diff['line']}")
        worst = max(worst, diff["over"])
        check(diff["over"] <= WEB_MAX_OVER, f"slide {n} in the page matches its golden ({diff['over']:.4%} of the "
              f"pixels over 0.1, allowed {WEB_MAX_OVER:.2%})")
    print(f"worst share over 0.1: {worst:.4%}")


def golden_scene(path):
    return json.loads(png_text_chunks(open(path, "rb").read())["orientlab:scene"])


def test_open_file(server, args, wd):
    """A scene JSON or an orientlab PNG picked with the file button or dropped on the page opens (the
    file's scene in the state); a bad one is refused with its error on the page, the scene kept."""
    p = Page(server)
    scene = dict(FRONT_SCENE, camera={"yaw": 40, "pitch": 10, "distance": 7})
    picked = os.path.join(wd, "picked.json")
    with open(picked, "w") as f:
        json.dump(scene, f)
    p.driver.find_element("id", "open-file").send_keys(picked)  # the toolbar's file button
    p.wait("the picked scene", "return window.orientlab.state().scene.camera.yaw === 40")
    png = os.path.abspath(os.path.join(args.golden, "euler_XYZ_30_20_10.png"))
    p.driver.find_element("id", "open-file").send_keys(png)
    want = golden_scene(png)["camera"]
    p.wait("the picked PNG's scene", "return window.orientlab.state().scene.camera.yaw === arguments[0]", want["yaw"])
    s = p.state()
    check(s["rep"] == "euler" and s["sequence"] == "XYZ", f"the PNG's orientation opened ({s['rep']} {s['sequence']})")
    message = p.driver.find_element("id", "message")
    check(not message.is_displayed(), "no message after files that opened")

    def drop(name, data):
        """Drops a file of bytes `data` on the canvas, as a drag from the desktop would."""
        p.js("""const [name, b64] = arguments;
                const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
                const dt = new DataTransfer();
                dt.items.add(new File([bytes], name));
                for (const type of ['dragover', 'drop'])
                  document.getElementById('canvas').dispatchEvent(
                      new DragEvent(type, {dataTransfer: dt, bubbles: true, cancelable: true}));""",
             name, base64.b64encode(data).decode())

    def refused(name, data, says):
        drop(name, data)
        p.wait(f"{name} refused", "return !document.getElementById('message').hidden")
        text = message.text
        print(f"{name}: {text}")
        check(text.startswith(name) and says in text, f"the page says what is wrong with {name}: {text!r}")
        check(p.state()["scene"]["camera"]["yaw"] == want["yaw"], f"{name} left the scene as it was")
        message.click()
        p.wait("the message closed", "return document.getElementById('message').hidden")

    real = open(png, "rb").read()
    refused("cut.png", real[:len(real) // 2], "runs past the end")
    refused("flipped.png", real[:40] + bytes([real[40] ^ 1]) + real[41:], "CRC")
    refused("mesh.json", json.dumps(dict(FRONT_SCENE, mesh="../../etc/passwd")).encode(), "/mesh")
    refused("broken.json", b'{"format": "orientlab-scene", "version": 1, "camera": {', "broken.json")
    drop("dropped.json", json.dumps(dict(FRONT_SCENE, camera={"yaw": -25, "pitch": 0, "distance": 6})).encode())
    p.wait("the dropped scene", "return window.orientlab.state().scene.camera.yaw === -25")
    p.close()


def touch(page, kind, points):
    """One touch event through the DevTools protocol (as a touch screen's), points in CSS pixels."""
    page.driver.execute_cdp_cmd("Input.dispatchTouchEvent",
                                {"type": kind, "touchPoints": [{"x": x, "y": y, "id": i} for i, (x, y) in enumerate(points)]})


def gesture(page, start, end, steps=8):
    """Fingers from `start` to `end` (lists of points) in small steps, each seen by the page."""
    touch(page, "touchStart", start)
    page.wait_frames(2)
    for k in range(1, steps + 1):
        touch(page, "touchMove", [(x0 + (x1 - x0) * k / steps, y0 + (y1 - y0) * k / steps)
                                  for (x0, y0), (x1, y1) in zip(start, end)])
        page.wait_frames(1)
    touch(page, "touchEnd", [])
    page.wait_frames(2)


def test_touch(server, args, wd):
    """One finger turns the airplane as the mouse's left button does (the near side follows the finger);
    two fingers moving together orbit the camera, spreading apart zoom in."""
    server.add_json("front.json", FRONT_SCENE)
    p = Page(server, "scene=front.json")
    p.driver.execute_cdp_cmd("Emulation.setTouchEmulationEnabled", {"enabled": True, "maxTouchPoints": 2})
    cx, cy = p.state()["ui"]["view_width"] // 2, 360
    gesture(p, [(cx, cy)], [(cx + 120, cy)])
    nose = p.state()["body_axes"]["nose"]
    print("nose after a one-finger swipe right:", nose)
    check(nose[1] > 0.3 and abs(nose[2]) < 0.05 and nose[0] > 0, "one finger: the nose turned to the viewer's right")
    camera = p.state()["scene"]["camera"]
    check(camera["yaw"] == 0 and camera["distance"] == 6, f"one finger moved the airplane only ({camera})")
    gesture(p, [(cx - 50, cy), (cx + 50, cy)], [(cx + 50, cy), (cx + 150, cy)])
    camera = p.state()["scene"]["camera"]
    print("camera after two fingers moved right:", camera)
    check(camera["yaw"] < -15 and abs(camera["distance"] - 6) < 0.3, "two fingers moving right orbit the camera")
    yaw = camera["yaw"]
    gesture(p, [(cx - 50, cy), (cx + 50, cy)], [(cx - 100, cy), (cx + 100, cy)])
    camera = p.state()["scene"]["camera"]
    print("camera after two fingers spread to twice their distance:", camera)
    check(2.5 < camera["distance"] < 3.5, "spreading two fingers to twice their distance zooms in about 2× (6 → 3)")
    check(abs(camera["yaw"] - yaw) < 1, "a spread without moving does not orbit")
    bad = errors(p)
    p.close()
    check(not bad, f"no console errors or warnings ({bad})")


def test_settings(server, args, wd):
    """The UI scale chosen with Ctrl + is kept in localStorage and comes back on reload, the settings
    file read only when the settings change (not every frame); a malformed stored value is ignored
    with a console warning, and the page starts with its default."""
    p = Page(server)
    default = p.state()["ui"]["scale"]
    # The settings file is looked at only when the settings change: count what reads it and what stores it.
    p.js("""window.settingsLooks = {stat: 0, read: 0, stored: 0};
            for (const [name, key] of [['stat', 'stat'], ['readFile', 'read']]) {
              const f = FS[name];
              FS[name] = function (...a) { if (a[0] === kSettingsFile) ++settingsLooks[key]; return f.apply(this, a); };
            }
            const setItem = Storage.prototype.setItem;
            Storage.prototype.setItem = function (...a) { ++settingsLooks.stored; return setItem.apply(this, a); };""")
    p.wait_frames(5)
    looks = p.js("return settingsLooks")
    check(looks == {"stat": 0, "read": 0, "stored": 0}, f"frames without a change leave the settings alone ({looks})")
    ActionChains(p.driver).key_down(Keys.CONTROL).send_keys("-").key_up(Keys.CONTROL).perform()
    p.wait("Ctrl -", "return window.orientlab.state().ui.scale < arguments[0]", default)
    chosen = p.state()["ui"]["scale"]
    p.wait("the scale kept", "const t = localStorage.getItem('orientlab.settings');"
           "return t && Math.abs(JSON.parse(t).ui_scale - arguments[0]) < 1e-4", chosen)
    p.wait_frames(5)
    looks = p.js("return settingsLooks")
    check(looks["read"] == 1 and looks["stored"] == 1, f"one change is read and stored once ({looks})")
    p.reload()
    check(abs(p.state()["ui"]["scale"] - chosen) < 1e-4, f"the kept scale {chosen} came back on reload")
    p.console()  # (read: only what follows counts)
    p.js("localStorage.setItem('orientlab.settings', '{\"ui_scale\": \"big\"')")
    p.reload()
    p.wait_frames(2)
    check(abs(p.state()["ui"]["scale"] - default) < 1e-4, "a malformed stored value gives the default scale")
    log = p.console()
    warned = [e for e in log if e["level"] == "WARNING" and "ignored" in e["message"]]
    check(warned and not [e for e in log if e["level"] == "SEVERE"], f"it is ignored with a warning ({log})")
    p.close()


TESTS = {"loads": test_loads, "drag": test_drag, "keys": test_keys, "pagedown": test_pagedown,
         "from_png": test_from_png, "lecture_steps": test_lecture_steps,
         "open_file": test_open_file, "touch": test_touch, "settings": test_settings}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("test", choices=sorted(TESTS))
    ap.add_argument("--web", required=True, help="the built page's folder (build-web/web)")
    ap.add_argument("--orientlab", help="the desktop orientlab (render --from-png, golden check)")
    ap.add_argument("--golden", help="tests/golden (the desktop goldens and their scenes)")
    args = ap.parse_args()
    for tool in ("/usr/bin/chromium", "/usr/bin/chromedriver"):
        if not os.path.exists(tool):
            print(f"skipped: {tool} is missing (scripts/web-deps.sh)")
            sys.exit(77)
    if not os.path.exists(os.path.join(args.web, "orientlab.wasm")):
        fail(f"{args.web} holds no built page (scripts/web.sh --build-only)")
    with tempfile.TemporaryDirectory(prefix="orientlab-web-") as wd:
        server = Server(args.web, wd)
        try:
            TESTS[args.test](server, args, wd)
        finally:
            server.close()
    print("PASS:", args.test)


if __name__ == "__main__":
    main()
