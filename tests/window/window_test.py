#!/usr/bin/python3
"""Tests of the real orientlab window under Xvfb, driven with xdotool.

Each test starts its own virtual display: `window_test.py NAME --orientlab BIN` re-runs itself
inside `xvfb-run -a -s '-screen 0 1280x720x24 -noreset'`, starts the window, sends real input
(mouse drags, keys), quits with Ctrl+Q and checks the state the window prints
(--print-state-on-quit) or the files it wrote. No fixed sleeps: every step waits for the window's
own state (driver.py). Only the standard library: the CI image has no numpy.
"""
import argparse
import json
import os
import struct
import signal
import subprocess
import sys
import tempfile
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from driver import TIMEOUT, XVFB, Window, check, check_rep_switches, fail, wait_display, xdo  # noqa: E402

# The airplane's nose (+x) pointing at the viewer: an orbit camera on the +x axis, level.
FRONT_SCENE = {"format": "orientlab-scene", "version": 1, "camera": {"yaw": 0, "pitch": 0, "distance": 6}}
# Something not symmetric for the parity test: a general orientation with rings off.
PARITY_SCENE = {"format": "orientlab-scene", "version": 1,
                "camera": {"yaw": 35, "pitch": 20, "distance": 6},
                "orientation": {"rep": "euler-ZYX", "value": [30, 20, 10], "degrees": True}}


def png_text_chunks(path):
    """The tEXt / zTXt / iTXt chunks of a PNG as a dict."""
    chunks = {}
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(f"{path} is not a PNG")
    pos = 8
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"tEXt":
            k, v = body.split(b"\0", 1)
            chunks[k.decode("latin-1")] = v.decode("latin-1")
        elif kind == b"zTXt":
            k, rest = body.split(b"\0", 1)
            chunks[k.decode("latin-1")] = zlib.decompress(rest[1:]).decode("latin-1")
        elif kind == b"iTXt":
            k, rest = body.split(b"\0", 1)
            compressed, _method = rest[0], rest[1]
            rest = rest[2:]
            _lang, rest = rest.split(b"\0", 1)
            _tkey, text = rest.split(b"\0", 1)
            chunks[k.decode("utf-8")] = (zlib.decompress(text) if compressed else text).decode("utf-8")
    return chunks


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    return struct.unpack(">II", head[16:24])


def write_json(workdir, name, obj):
    path = os.path.join(workdir, name)
    with open(path, "w") as f:
        json.dump(obj, f)
    return path


# ---------------------------------------------------------------------------------------------
# The tests (each runs inside its own Xvfb).

def test_drag(binary, wd):
    """Dragging right turns the near side right: with the nose pointing at the viewer, a drag to
    the right brings the nose toward the viewer's right (world +y for a camera on +x)."""
    scene = write_json(wd, "front.json", FRONT_SCENE)
    w = Window(binary, wd, ["--scene", scene, "--size", "1280x720"])
    view_w = 1280 - min(470, 1280 * 45 // 100)
    cx, cy = view_w // 2, 360
    w.drag(cx, cy, cx + 120, cy)
    s = w.quit()
    nose = s["body_axes"]["nose"]
    print("nose after the drag:", nose)
    check(nose[1] > 0.3, "the nose moved toward the viewer's right (+y)")
    check(abs(nose[2]) < 0.05, "a horizontal drag did not tilt the nose up or down")
    check(nose[0] > 0.0, "the nose still faces the viewer's side")
    # Dragging up from the centre lifts the nose toward the viewer's up (+z).
    w = Window(binary, wd, ["--scene", scene, "--size", "1280x720"])
    w.drag(cx, cy, cx, cy - 120)
    nose = w.quit()["body_axes"]["nose"]
    check(nose[2] > 0.3, "dragging up lifts the nose (+z)")


def test_keys(binary, wd):
    """Keys 1–4 select matrix / Euler / axis-angle / quaternion, each without a jump."""
    w = Window(binary, wd, [])
    view_w = 1280 - min(470, 1280 * 45 // 100)
    w.drag(view_w // 2 - 60, 300, view_w // 2 + 80, 420)  # somewhere general first
    w.key("1", "2", "3", "4")
    check_rep_switches(w.quit())


def test_gimbal_demo(binary, wd):
    """G runs the gimbal-lock demo: the middle angle reaches the lock and the panel says so."""
    w = Window(binary, wd, [])
    w.key("g")
    w.wait("the demo at the lock", lambda s: s["gimbal_demo"] in ("turn-first", "turn-third", "locked"))
    s = w.quit()
    check(s["rep"] == "euler", "the demo stores the orientation as Euler angles")
    g = s["gimbal"]
    print("gimbal:", g, "demo phase:", s["gimbal_demo"])
    check(g["distance_deg"] < 1e-6, "the middle angle is at its singular value")
    check(g["locked"], "the state reports gimbal lock")
    check(g["panel_message"] == "gimbal lock: one degree of freedom lost", "the panel says so")
    check(g["condition"] == "inf" or g["condition"] > 1e8, "the Euler-rate matrix is singular")
    # Esc stops it where it is, and it stays there. Frame-timed (--fixed-dt: 2.5 s into the lock is
    # 625 frames) so that Esc lands on the way however slow the machine is.
    w = Window(binary, wd, ["--fixed-dt", "0.004"])
    w.key("g")
    w.wait("the demo on its way into the lock", lambda s: s["gimbal_demo"] == "into-lock" and s["gimbal"]["distance_deg"] < 85)
    w.key("Escape")
    stopped = w.wait("the demo stopped", lambda s: s["gimbal_demo"] == "idle")
    later = w.wait_frames(5)
    check(later["gimbal"]["distance_deg"] == stopped["gimbal"]["distance_deg"], "five frames later it has not moved on")
    s = w.quit()
    print("after Esc:", s["gimbal"], "demo phase:", s["gimbal_demo"])
    check(s["gimbal_demo"] == "idle", "Esc stopped the gimbal demo")
    check(s["gimbal"]["distance_deg"] > 5.0, "stopped before the lock, it did not go on into it")
    # Half a degree from it: highlighted, but the words say "near", not "lock".
    scene = write_json(wd, "near.json", {"format": "orientlab-scene", "version": 1,
                                         "orientation": {"rep": "euler-ZYX", "value": [0, 89.5, 0], "degrees": True}})
    w = Window(binary, wd, ["--scene", scene])
    g = w.quit()["gimbal"]
    check(g["locked"] and g["panel_message"] == "near gimbal lock (0.5° from it)",
          f"0.5° from the lock: highlighted, and the panel and the banner say near ({g['panel_message']!r})")


def test_screenshot(binary, wd):
    """S writes a new PNG into screenshots/ with the scene state inside; a second never overwrites."""
    w = Window(binary, wd, [])
    w.key("s", "s", "shift+s")  # (the second while the first one's "saved …" toast shows)
    w.wait("three screenshots written", lambda s: len(s["screenshots"]) == 3)
    s = w.quit()
    shots = s["screenshots"]
    print("screenshots:", shots)
    check(len(shots) == 3 and len(set(shots)) == 3, "three presses wrote three different files")
    files = sorted(os.listdir(os.path.join(wd, "screenshots")))
    check(len(files) == 3, f"screenshots/ holds three files: {files}")
    for path in shots:
        full = os.path.join(wd, path)
        state = json.loads(png_text_chunks(full)["orientlab:scene"])
        check(state["format"] == "orientlab-scene", f"{path} carries the scene state")
        check(tuple(png_size(full)) == (state["width"], state["height"]), f"{path}: the state's size is the image's")
    states = [json.loads(png_text_chunks(os.path.join(wd, p))["orientlab:scene"]) for p in shots]
    with_ui = [st for st in states if st["overlays"]["ui_panel"]]
    view_only = [st for st in states if not st["overlays"]["ui_panel"]]
    check(len(with_ui) == 2 and all(st["width"] == 1280 for st in with_ui), "S: the whole window, panel included")
    check(len(view_only) == 1 and view_only[0]["width"] < 1280, "Shift+S: the 3D view only")
    # The second S came while the first one's "saved …" toast was showing: the toast is not in the picture.
    first, second = [os.path.join(wd, p) for p, st in zip(shots, states) if st["overlays"]["ui_panel"]]
    differ = subprocess.run(["compare", "-metric", "AE", first, second, "null:"], capture_output=True, text=True)
    check(differ.stderr.strip() == "0", f"the two S screenshots are the same picture, no toast: {differ.stderr.strip()} px differ")
    # S and at once `kill` (SIGTERM): the window closes as by its close button, the PNG is finished.
    w = Window(binary, wd, [])
    w.key("s")  # handled: the frame is read back, its PNG still being encoded
    w.proc.send_signal(signal.SIGTERM)
    w.finish()
    print("SIGTERM closes the window cleanly (exit 0)")
    files = sorted(os.listdir(os.path.join(wd, "screenshots")))
    check(len(files) == 4 and all(f.endswith(".png") for f in files),
          f"the screenshot taken just before SIGTERM was written, nothing half-written: {files}")


def test_parity(binary, wd):
    """The window's frame equals the offscreen render of the same state (same size, no UI)."""
    scene = write_json(wd, "parity.json", PARITY_SCENE)
    shot = os.path.join(wd, "window.png")
    proc = subprocess.run([binary, "--scene", scene, "--size", "900x600", "--quit-after-frames", "20",
                           "--screenshot-on-quit", shot, "--screenshot-no-ui", "--no-settings"],
                          cwd=wd, capture_output=True, text=True, timeout=TIMEOUT)
    check(proc.returncode == 0, f"the window ran 20 frames and quit ({proc.stderr.strip()})")
    again = os.path.join(wd, "offscreen.png")
    probe = subprocess.run([binary, "render", "--help"], capture_output=True, text=True)
    if probe.returncode != 0:
        print("SKIP: this build has no `orientlab render` yet")
        sys.exit(77)
    proc = subprocess.run([binary, "render", "--from-png", shot, "--out", again], cwd=wd,
                          capture_output=True, text=True, timeout=TIMEOUT, env=dict(os.environ, DISPLAY=""))
    check(proc.returncode == 0, f"orientlab render --from-png re-rendered it ({proc.stderr.strip()})")
    check(png_size(shot) == png_size(again), f"same size {png_size(shot)}")
    # The golden thresholds (tests/golden): no pixel off by more than 2/255 … counted by ImageMagick.
    cmp = subprocess.run(["compare", "-metric", "AE", "-fuzz", "1%", shot, again, "null:"],
                         capture_output=True, text=True)
    differing = float(cmp.stderr.split()[0])
    w, h = png_size(shot)
    print(f"pixels differing by more than 1%: {differing:.0f} of {w * h}")
    check(differing <= 0.0005 * w * h, "the window and the offscreen renderer agree")


def test_ui_scale(binary, wd):
    """Ctrl + / Ctrl − change the UI scale, which is remembered; resizing re-lays the window out."""
    w = Window(binary, wd, [])
    w.key("ctrl+equal", "ctrl+equal")
    s = w.quit()
    scale = s["ui"]["scale"]
    check(scale > 1.15, f"Ctrl + twice made the UI larger (scale {scale:.3f})")
    settings = os.path.join(wd, "config", "orientlab", "settings.json")
    check(os.path.exists(settings), "the scale was written to the settings file")
    # A new start remembers it, then Ctrl − brings it back down; a resize re-lays the panel and the view.
    w = Window(binary, wd, [])
    w.key("ctrl+minus")
    xdo("windowsize", w.window_id(), 900, 600)
    w.wait("the window laid out at 900 px", lambda s: s["ui"]["view_width"] + s["ui"]["panel_width"] == 900)
    s2 = w.quit()
    with open(settings) as f:
        saved = json.load(f)["ui_scale"]
    check(abs(saved * 1.1 - scale) < 1e-3, f"remembered, then Ctrl − (saved {saved:.3f})")
    # Made narrower (900 px) at 110 %: past the largest scale whose panel fits (0.45 · 900 / 434 ≈ 0.933) —
    # that one is used, as at start-up; the chosen 110 % stays saved.
    check(abs(s2["ui"]["scale"] - 0.45 * 900 / 434) < 1e-3,
          f"the window made narrower: the largest fitting scale (scale {s2['ui']['scale']:.3f})")
    total = s2["ui"]["view_width"] + s2["ui"]["panel_width"]
    check(total == 900, f"after the resize the view and the panel fill the new width ({total} px)")
    check(s2["ui"]["panel_width"] <= 900 * 45 // 100, "the panel keeps to at most 45 % of it")
    # A 1024 px projector: Ctrl + stops where the panel would be cut off (0.45 · 1024 / 434 ≈ 1.062).
    w = Window(binary, wd, ["--size", "1024x768", "--no-settings"])
    w.key(*["ctrl+equal"] * 6)
    s3 = w.quit()
    check(1.05 < s3["ui"]["scale"] <= 1.065, f"Ctrl + six times on 1024 px stops at the panel's limit (scale {s3['ui']['scale']:.3f})")
    # In lecture mode the panel is a drawer over the view: Ctrl + reaches past 200 % (0.96 · 1024 / 434 ≈ 2.265).
    w = Window(binary, wd, ["--size", "1024x768", "--no-settings", "--slide", "13"])
    w.key(*["ctrl+equal"] * 10)
    s5 = w.quit()
    check(2.0 <= s5["ui"]["scale"] <= 2.27 and s5["ui"]["view_width"] == 1024,
          f"lecture mode on 1024 px: Ctrl + reaches {s5['ui']['scale']:.3f}, the view keeps the whole width")
    # 150 % remembered (from a larger screen), opened at 1024 px: the largest that fits is used, 150 % stays saved.
    with open(settings, "w") as f:
        json.dump({"ui_scale": 1.5}, f)
    w = Window(binary, wd, ["--size", "1024x768"])
    s4 = w.quit()
    check(1.05 < s4["ui"]["scale"] <= 1.065, f"a remembered 150 % opens at the fitting scale on 1024 px ({s4['ui']['scale']:.3f})")
    with open(settings) as f:
        check(json.load(f)["ui_scale"] == 1.5, "and the remembered scale is kept")


def test_small_screen(binary, wd):
    """With no --size the window fits a small screen (a 1024×768 projector): it opens no wider than
    the screen, in lecture mode the view is the whole of that width; a --size is kept as given."""
    def run(size_args):
        proc = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", binary, "--no-settings", "--slide", "13",
                               "--quit-after-frames", "3", "--print-state-on-quit", *size_args],
                              cwd=wd, capture_output=True, text=True, timeout=TIMEOUT)
        check(proc.returncode == 0, f"the window ran on a 1024×768 screen (exit {proc.returncode}: {proc.stderr.strip()})")
        return json.loads(proc.stdout)["ui"]
    ui = run([])
    check(ui["view_width"] + ui["panel_width"] == 1024 and ui["view_width"] == 1024,
          f"default size on a 1024 px screen: the view is {ui['view_width']} px wide, the panel {ui['panel_width']}")
    ui = run(["--size", "1100x700"])
    check(ui["view_width"] == 1100, f"--size 1100x700 is kept as given ({ui['view_width']} px)")


def test_failed_writes(binary, wd):
    """A write the window cannot make stops nothing silently: exit status 1 and the OS's reason on stderr.
    The paths lie under a regular file (ENOTDIR), which fails for root too."""
    blocker = os.path.join(wd, "a-file")
    with open(blocker, "w") as f:
        f.write("not a folder\n")
    env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(wd, "config"))

    def run(*args):
        wait_display()
        proc = subprocess.run([binary, *args], cwd=wd, env=env, capture_output=True, text=True, timeout=TIMEOUT)
        print(f"{' '.join(args)}: exit {proc.returncode}: {proc.stderr.strip()}")
        return proc

    state = os.path.join(blocker, "state.json")
    proc = run("--state-file", state, "--quit-after-frames", "30")
    check(proc.returncode == 1, f"--state-file that cannot be written: exit 1 (got {proc.returncode})")
    check(f"--state-file: {state}: cannot create a temporary file beside it: Not a directory" in proc.stderr,
          "it names the option, the file and the OS's reason")
    shot = os.path.join(blocker, "shot.png")
    proc = run("--screenshot-on-quit", shot, "--quit-after-frames", "3")
    check(proc.returncode == 1, f"--screenshot-on-quit that cannot be written: exit 1 (got {proc.returncode})")
    check(f"screenshot failed: {shot}: cannot create a temporary file beside it: Not a directory" in proc.stderr,
          "it names the file and the OS's reason")
    # S into a folder that cannot be made: the toast says so at once, the exit status at quit.
    w = Window(binary, wd, ["--screenshots-dir", os.path.join(blocker, "shots")])
    w.key("s")
    w.wait("the failure shown", lambda s: s["toast"].startswith("screenshot failed: cannot create the folder"))
    xdo("key", "ctrl+q")
    w.finish(expect_code=1)
    check("screenshot failed: cannot create the folder" in w.stderr and "Not a directory" in w.stderr,
          f"S: the folder and the OS's reason on stderr: {w.stderr.strip()}")
    written = [os.path.join(d, f) for d, _, files in os.walk(wd) for f in files if ".png" in f or ".tmp" in f]
    check(not written, f"no picture and no temporary anywhere: {written}")


def test_no_display(binary, wd):
    """No display: one clear line naming the cause and the ways out, exit status 2."""
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    proc = subprocess.run([binary], cwd=wd, env=env, capture_output=True, text=True, timeout=TIMEOUT)
    err = proc.stderr.strip()
    print("stderr:", err)
    check(proc.returncode == 2, f"exit status 2 (got {proc.returncode})")
    check(len(err.splitlines()) == 1, "exactly one line")
    check("no display" in err and "DISPLAY" in err, "it names the cause")
    check("orientlab render" in err and "xvfb-run" in err, "it points to orientlab render and xvfb-run")


TESTS = {"drag": test_drag, "keys": test_keys, "gimbal_demo": test_gimbal_demo,
         "screenshot": test_screenshot, "parity": test_parity, "no_display": test_no_display,
         "ui_scale": test_ui_scale, "failed_writes": test_failed_writes,
         "small_screen": test_small_screen}
NEEDS_DISPLAY = {"drag", "keys", "gimbal_demo", "screenshot", "parity", "ui_scale", "failed_writes"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("test", choices=sorted(TESTS))
    ap.add_argument("--orientlab", required=True)
    ap.add_argument("--inside", metavar="RESULT_FILE", help=argparse.SUPPRESS)
    a = ap.parse_args()
    binary = os.path.abspath(a.orientlab)
    if a.test in NEEDS_DISPLAY and not a.inside:
        # Our own virtual display for this test alone. The verdict comes back through a file:
        # xvfb-run's own exit status also reflects its clean-up, which can fail on its own.
        with tempfile.TemporaryDirectory(prefix="orientlab-xvfb-") as d:
            result = os.path.join(d, "result")
            rc = subprocess.run([*XVFB, sys.executable, os.path.abspath(__file__), a.test,
                                 "--orientlab", binary, "--inside", result]).returncode
            if os.path.exists(result):
                with open(result) as f:
                    rc = int(f.read())
            sys.exit(rc)
    code = 0
    try:
        with tempfile.TemporaryDirectory(prefix=f"orientlab-window-{a.test}-") as wd:
            TESTS[a.test](binary, wd)
        print("PASS")
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else 1
    except Exception:  # a crash of the test itself is a failure, with its traceback
        import traceback
        traceback.print_exc()
        code = 1
    if a.inside:
        with open(a.inside, "w") as f:
            f.write(str(code))
    sys.exit(code)


if __name__ == "__main__":
    main()
