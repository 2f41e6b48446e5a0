#!/usr/bin/python3
"""The lecture views in the real window under Xvfb, driven with xdotool.

`lecture_window_test.py NAME --orientlab BIN` re-runs itself inside `xvfb-run -a`, starts the
window, sends real keys and checks the state it prints at exit (--print-state-on-quit). No fixed
sleeps: each step waits for the window's own state (driver.py).
  pagedown       PageDown x3 from the start: lecture mode on, slide 3, its view; PageUp back one.
  interpolation  --view interpolation: SLERP's measured speed is flat within 1 %, NLERP's is not;
                 Space pauses; V switches to the next view; a drag turns key B; K shows more keys
                 (SQUAD's angular velocity continuous at the keys, piecewise SLERP's not).
  vtow           --view v-to-w: a drag from v's tip moves v (its tip ends under the cursor), w
                 stays; a drag from w's tip moves w, v stays; θ and r follow.
  integration    --view integration, P × 5: the precessing-axis ω(t) runs, ω(t) ≠ ω₀.
  integration_rate  --view integration for 4 simulated seconds at 60 and at 15 frames per second
                 (--fixed-dt): the same steps, plot samples and trail points, and the same picture.
  fixed_dt       --slide 18 --fixed-dt 0.05 --quit-after-frames 20, twice: t = 20 × 0.05 s / 4 s
                 exactly, and the two screenshots are the same bytes; the comparison slide (24) has its
                 table at once (no background timing) under --fixed-dt, measured ns included.
  panelfocus     --slide 19 / 15 / 16 / 20: the panel opens scrolled so the section the caption
                 points at is in view; the mouse wheel then scrolls freely (no snap back); a step
                 with no focus opens at the panel's top, PageUp back to 16 scrolls to its section (the
                 lecture's drawer opened with Tab first); a step opened while the drawer is closed is
                 scrolled in the drawer's first frame.
  allslides      PageDown through every slide, S (a screenshot with the UI) at each: every step is
                 reached in order with nothing on stderr, PageDown stops at the last, each screenshot
                 carries its step ("lecture": {"slide": N}) and `orientlab render --from-png` redraws
                 one; and the window at step 3 (--fixed-dt, 2 frames) equals its offscreen golden
                 within the golden thresholds.
  partial_frames drawn only where it changed (window_damage.hpp), slides 18, 22, 13, 3 and 10 after
                 N frames of --fixed-dt are the same pixels as with --full-redraw, which draws the
                 whole window; on the races less than 60 % of the window is drawn a frame; and the
                 screen (the X server's copy of the window, paused) is the app's own screenshot.
  partial_resize the window grown, shrunk and grown again (xdotool windowsize): it keeps running, and
                 at each size the screen is the app's own screenshot.
"""
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from driver import TIMEOUT, Window, check, run_test, xdo  # noqa: E402


def drag(x0, y0, dx, steps=10, dy=0):
    """A step of run_window: a left drag by (dx, dy) from (x0, y0), each position handled in turn."""
    return lambda w: w.drag(x0, y0, x0 + dx, y0 + dy, steps)


def run_window(binary, workdir, args, keys):
    """The window with ARGS; each of KEYS is a key chord or a function of the Window; then Ctrl+Q.
    Returns the state printed at exit (the window exits 0)."""
    w = Window(binary, workdir, ["--no-settings", *args])
    for k in keys:
        if callable(k):
            k(w)
        else:
            w.key(k)
    s = w.quit()
    print(f"ok: window exits 0 (stderr: {w.stderr.strip()})")
    return s


def test_pagedown(binary, workdir):
    s = run_window(binary, workdir, [], ["Next", "Next", "Next", "Next", "Prior"])
    check(s["lecture"]["on"], "PageDown turns lecture mode on")
    check(s["lecture"]["slide"] == 3, f"4 × PageDown, 1 × PageUp → slide 3 (got {s['lecture']['slide']})")
    check(s["lecture"]["title"] == "Rotation Matrices", "slide 3 is the lecture's third slide")
    check(s["rep"] == "matrix", "the slide stores the orientation as a matrix")


def test_interpolation(binary, workdir):
    s = run_window(binary, workdir, ["--view", "interpolation"], ["space"])
    v = s["view_state"]
    check(s["view"] == "interpolation", "--view interpolation opens the view")
    check(v["speed"]["SLERP"]["max_deviation"] < 0.01, "SLERP's angular speed is flat within 1 %")
    check(v["speed"]["NLERP"]["max_deviation"] > 0.01, "NLERP's is not")
    check(not v["playing"], "Space pauses")
    s = run_window(binary, workdir, ["--view", "interpolation"], ["v"])
    check(s["view"] == "integration", "V switches to the next view")
    # A drag in the 3D view turns key B (the default), starting from the preset's B.
    preset_b = v["keys"]["b"]
    s = run_window(binary, workdir, ["--view", "interpolation"], [drag(400, 360, 120)])
    b = s["view_state"]["keys"]["b"]
    dot = abs(sum(x * y for x, y in zip(b, preset_b)))
    check(dot < 0.99, f"dragging turns key B (|q_B·q_B'| = {dot:.3f})")
    check(s["view_state"]["keys"]["a"] == v["keys"]["a"], "key A stays")
    # K: more keys, piecewise SLERP beside SQUAD.
    c = run_window(binary, workdir, ["--view", "interpolation"], ["k"])["view_state"]
    check(c["chain_mode"], "K switches to more keys")
    check(c["chain"]["SQUAD"]["max_velocity_jump"] < 1e-3, "SQUAD's angular velocity is continuous at the keys")
    check(c["chain"]["piecewise SLERP"]["max_velocity_jump"] > 0.1, "piecewise SLERP's jumps")


def test_vtow(binary, workdir):
    s = run_window(binary, workdir, ["--view", "v-to-w"], [])["view_state"]
    check(abs(sum(a * b for a, b in zip(s["v"], s["w"]))) < 0.9, "v and w start apart")
    for name, other in (("v", "w"), ("w", "v")):
        x, y = (round(c) for c in s[name + "_tip_px"])
        dx, dy = (70, 60) if name == "v" else (-80, 40)  # towards the middle: the tips start near the rim
        d = run_window(binary, workdir, ["--view", "v-to-w"], [drag(x + 3, y - 2, dx, dy=dy)])["view_state"]
        moved = sum((a - b) ** 2 for a, b in zip(d[name], s[name])) ** 0.5
        check(moved > 0.1, f"a drag from {name}'s tip moves {name} (by {moved:.3f})")
        check(d[other] == s[other], f"{other} stays")
        ex, ey = d[name + "_tip_px"]
        check(abs(ex - (x + 3 + dx)) < 3 and abs(ey - (y - 2 + dy)) < 3,
              f"{name}'s tip ends under the cursor ({ex:.0f}, {ey:.0f}) vs ({x + 3 + dx}, {y - 2 + dy})")
        dot = sum(a * b for a, b in zip(d["v"], d["w"]))
        check(abs(d["theta_deg"] - math.degrees(math.acos(max(-1, min(1, dot))))) < 1e-6, "θ = arccos(v · w) follows")


def test_integration(binary, workdir):
    def omega_moved(v):
        return v["steps"] > 0 and sum((a - b) ** 2 for a, b in zip(v["omega"], v["omega_now"])) ** 0.5 > 0.05

    s = run_window(binary, workdir, ["--view", "integration"],
                   ["p", "p", "p", "p", "p",
                    lambda w: w.wait("the integration running, ω(t) away from ω₀", lambda s: omega_moved(s["view_state"]))]
                   )["view_state"]
    check(s["time_varying"] and s["precession"] == [0.0, 0.0, 0.7], "P × 5: the precessing-axis preset")
    check(s["steps"] > 0, f"it runs ({s['steps']} steps)")
    w0, wn = s["omega"], s["omega_now"]
    check(sum((a - b) ** 2 for a, b in zip(w0, wn)) ** 0.5 > 0.05, f"ω(t) = {wn} is not ω₀ = {w0}")
    check(max(s["error_deg"].values()) < 45, "every integrator still tracks the exact answer")


def test_integration_rate(binary, workdir):
    states, shots = [], []
    for fps in (60, 15):
        shot = os.path.join(workdir, f"integration_{fps}.png")
        s = run_frames(binary, workdir, ["--view", "integration", "--fixed-dt", repr(1 / fps),
                                         "--quit-after-frames", str(4 * fps), "--screenshot-on-quit", shot])
        states.append(s["view_state"])
        shots.append(shot)
    a, b = states
    check(a["steps"] == b["steps"] == 200, f"4 s at 60 fps and at 15 fps: 200 steps each ({a['steps']}, {b['steps']})")
    check(a["samples"] == b["samples"] and a["trail_points"] == b["trail_points"],
          f"the same plot samples ({a['samples']}, {b['samples']}) and trail points ({a['trail_points']}, {b['trail_points']})")
    check(a["matrix_drift"] == b["matrix_drift"] and a["error_deg"] == b["error_deg"], "the same figures")
    c = subprocess.run(["compare", "-metric", "AE", *shots, "null:"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    check(float(c.stderr.split()[0]) == 0, f"the same picture ({c.stderr.strip()} pixels differ)")


def run_frames(binary, workdir, args):
    """The window for a fixed number of frames (it quits by itself); its printed state."""
    env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(workdir, "config"))
    p = subprocess.run([binary, "--no-settings", "--print-state-on-quit", *args], cwd=workdir, env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=TIMEOUT)
    check(p.returncode == 0, f"{' '.join(args)}: exit 0 (stderr: {p.stderr.strip()})")
    return json.loads(p.stdout)


def test_fixed_dt(binary, workdir):
    shots = []
    for i in range(2):
        shot = os.path.join(workdir, f"step18_{i}.png")
        s = run_frames(binary, workdir, ["--slide", "18", "--fixed-dt", "0.05", "--quit-after-frames", "20",
                                         "--screenshot-on-quit", shot])
        check(s["lecture"]["slide"] == 18 and s["view"] == "interpolation", "--slide 18 opens the LERP step")
        t = s["view_state"]["t"]
        check(abs(t - 0.25) < 1e-9, f"20 frames of 0.05 s on a 4 s interpolation: t = 0.25 (got {t!r})")
        with open(shot, "rb") as f:
            shots.append(f.read())
    check(len(shots[0]) > 1000 and shots[0] == shots[1], "the same step and frame count: the same screenshot bytes")
    s = run_frames(binary, workdir, ["--slide", "24", "--fixed-dt", "0.05", "--quit-after-frames", "2"])
    check(s["view"] == "comparison" and s["view_state"]["measured"], "the comparison table is there at frame 2")
    # The tiles' titles and notes cover no axis letter with the real fonts (the composition figure's
    # top-right z sat under its title; the integration race's letters under its notes).
    for slide, frames in ((13, 70), (22, 120), (12, 40)):  # (the four-method race: step 18 opens NLERP enlarged)
        c = run_frames(binary, workdir, ["--slide", str(slide), "--fixed-dt", "0.016666666666666666",
                                         "--quit-after-frames", str(frames)])["tile_captions"]
        covered = [(i, b, l) for i, t in enumerate(c) for b in t["boxes"] for l in t["letters"]
                   if b[0] < l[2] and l[0] < b[2] and b[1] < l[3] and l[1] < b[3]]
        check(len(c) >= 2 and not covered, f"slide {slide}: no tile caption over an axis letter ({covered[:2]})")
    ns = s["view_state"]["reps"]["quat"]["compose_ns"]
    check(s["view_state"]["times_shown"] and ns > 0,
          f"with its measured ns (a docs figure shows real times; quat compose {ns:.1f} ns)")


def wheel(x, y, button, times):
    """A step of run_window: the mouse wheel clicked TIMES at (x, y), and scrolled (two frames after
    the clicks are taken in: ImGui sets the scroll target in one frame, the window scrolls in the next)."""
    def step(w):
        w.move(x, y)
        for _ in range(times):
            xdo("click", button)
        w.sync()
        w.wait_frames(2)
    return step


def test_panelfocus(binary, workdir):
    def focus_in_view(s, what):
        p = s["panel"]
        check(p["focus"] != "" and 0 <= p["focus_y"] <= p["height"] * 0.55,
              f"{what}: the '{p['focus']}' section starts in the panel's upper half (at {p['focus_y']:.0f} of "
              f"{p['height']:.0f} px, scrolled {p['scroll']:.0f})")
        return p

    for slide in (15, 16):
        focus_in_view(run_window(binary, workdir, ["--slide", str(slide)], ["Tab"]), f"slide {slide}")
    p = focus_in_view(run_window(binary, workdir, ["--slide", "19"], ["Tab"]), "slide 19")
    check(p["scroll"] > 0, "the panel is scrolled to reach it")
    up = run_window(binary, workdir, ["--slide", "19"], ["Tab", wheel(1000, 300, "4", 15)])["panel"]
    check(up["scroll"] == 0 and up["focus_y"] > p["focus_y"], f"the wheel then scrolls up freely (scroll {up['scroll']:.0f})")
    down = run_window(binary, workdir, ["--slide", "19"], ["Tab", wheel(1000, 300, "4", 15),
                                                          wheel(1000, 300, "5", 1)])["panel"]
    check(0 < down["scroll"] < p["scroll"], f"and down again without snapping to the section ({down['scroll']:.0f})")
    s = run_window(binary, workdir, ["--slide", "19"], ["Tab", "Next"])
    check(s["lecture"]["slide"] == 20 and s["view_state"]["chain_mode"], "PageDown: the SQUAD step, more keys")
    focus_in_view(s, "slide 20 (SQUAD)")
    s = run_window(binary, workdir, ["--slide", "19"], ["Tab", "Next", "Next"])
    check(s["lecture"]["slide"] == 21 and s["panel"]["scroll"] == 0 and not s["view_state"]["chain_mode"],
          "the next step (no focus, two keys again) opens at the panel's top")
    s = run_window(binary, workdir, ["--slide", "19"], ["Tab", "Next", "Prior", "Prior", "Prior", "Prior"])
    check(s["lecture"]["slide"] == 16, "PageUp back to slide 16")
    focus_in_view(s, "slide 16 again")
    # Opened while the drawer is closed: the first frame it shows (Tab) is scrolled already.
    s = run_window(binary, workdir, ["--slide", "18"], ["Next", "Tab"])
    p = focus_in_view(s, "slide 19 opened with the drawer closed, then Tab")
    check(s["lecture"]["slide"] == 19 and p["scroll_when_shown"] == p["scroll"] > 0,
          f"the first frame the panel appears in is scrolled there (scroll {p['scroll_when_shown']:.0f}, then "
          f"{p['scroll']:.0f})")


def test_allslides(binary, workdir):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from window_test import png_text_chunks  # the PNG's embedded scene
    env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(workdir, "config"))
    shots = os.path.join(workdir, "shots")
    # The lecture's length, from the window itself (a one-frame run, before the real one opens).
    total = run_frames(binary, workdir, ["--quit-after-frames", "1"])["lecture"]["slides"]
    check(total >= 12, f"the lecture has {total} slides")
    w = Window(binary, workdir, ["--no-settings", "--screenshots-dir", shots])
    for i in range(total):
        w.key("Next", "s")
        # The next PageDown only once this step's screenshot is written.
        w.wait(f"step {i + 1}'s screenshot written", lambda s: len(s["screenshots"]) == i + 1)
    w.key("Next")  # past the last slide: stays there
    s = w.quit()
    errors = w.stderr.strip()
    check(errors == "", f"nothing on stderr through the whole lecture ({errors!r})")
    check(s["lecture"]["slides"] == total, "the same lecture")
    check(s["lecture"]["on"] and s["lecture"]["slide"] == total, f"PageDown stops at the last slide ({s['lecture']['slide']})")
    files = sorted(os.listdir(shots))
    check(len(files) == total, f"one screenshot per step ({len(files)})")
    steps = {}
    for f in files:
        scene = json.loads(png_text_chunks(os.path.join(shots, f))["orientlab:scene"])
        steps[scene["lecture"]["slide"]] = f
    check(sorted(steps) == list(range(1, total + 1)), f"the screenshots show steps 1 … {total}, each once")
    again = os.path.join(workdir, "again.png")
    r = subprocess.run([binary, "render", "--from-png", os.path.join(shots, steps[12]), "--out", again],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    check(r.returncode == 0 and os.path.getsize(again) > 10000, f"render --from-png redraws step 12 ({r.stdout.strip()})")

    # Parity: the window at step 3 after 2 frames of 1/60 s is the offscreen golden of that step.
    shot = os.path.join(workdir, "step3.png")
    run_frames(binary, workdir, ["--slide", "3", "--fixed-dt", repr(1 / 60), "--quit-after-frames", "2",
                                 "--screenshot-on-quit", shot])
    golden = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "golden", "lecture_03_rotation_matrices.png")
    c = subprocess.run(["compare", "-fuzz", "10%", "-metric", "AE", shot, golden, "null:"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    differing = float(c.stderr.split()[0])
    check(differing <= 1280 * 720 * 0.0005, f"the window's step 3 equals its golden within the thresholds ({differing:.0f} px)")


def test_board_replay(binary, workdir):
    # The Explore boards (slides 2, 8, 9, 11: the airplane beside a board of the slide's numbers, the
    # slide's own body and ghosts): S and Shift+S (--screenshot-no-ui) of each, redrawn by
    # `orientlab render --from-png`, are the same picture — Shift+S's is the step's 3D view alone.
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from window_test import png_size, png_text_chunks  # the PNG's size and embedded scene
    for slide in (2, 8, 9, 11):
        for mode in ("with_ui", "view_only"):
            shot = os.path.join(workdir, f"board_{slide}_{mode}.png")
            again = os.path.join(workdir, f"board_{slide}_{mode}_again.png")
            run_frames(binary, workdir, ["--slide", str(slide), "--fixed-dt", repr(1 / 60), "--quit-after-frames", "20",
                                         "--screenshot-on-quit", shot] + (["--screenshot-no-ui"] if mode == "view_only" else []))
            scene = json.loads(png_text_chunks(shot)["orientlab:scene"])
            check(scene["lecture"]["slide"] == slide and scene["lecture"].get("view_only", False) == (mode == "view_only"),
                  f"slide {slide}, {mode}: the screenshot carries its step ({scene['lecture']})")
            r = subprocess.run([binary, "render", "--from-png", shot, "--out", again], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, env=dict(os.environ, DISPLAY=""))
            check(r.returncode == 0, f"slide {slide}, {mode}: render --from-png ({r.stdout.strip()})")
            # (the window's text and the offscreen frame's differ in a few glyph pixels: the goldens' threshold)
            c = subprocess.run(["compare", "-fuzz", "10%", "-metric", "AE", "-alpha", "off", shot, again, "null:"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            n = float(c.stderr.split()[0])
            w, h = png_size(shot)
            check(n <= w * h * 0.0005, f"slide {slide}, {mode}: the replay is the screenshot ({n:.0f} px differ)")


def pixels_differing(a, b):
    """How many pixels of two images differ at all (ImageMagick; alpha ignored: a screen grab has none)."""
    c = subprocess.run(["compare", "-metric", "AE", "-alpha", "off", a, b, "null:"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return float(c.stderr.split()[0])


def test_partial_frames(binary, workdir):
    # The same frames drawn only where they changed and drawn whole: the same pixels, to the bit.
    for slide, frames in ((18, 50), (22, 130), (13, 70), (3, 40), (10, 60)):
        shots, shares = {}, {}
        for mode in ("parts", "whole"):
            shots[mode] = os.path.join(workdir, f"partial_{slide}_{mode}.png")
            s = run_frames(binary, workdir, ["--slide", str(slide), "--fixed-dt", repr(1 / 60), "--quit-after-frames",
                                             str(frames), "--screenshot-on-quit", shots[mode]]
                           + (["--full-redraw"] if mode == "whole" else []))
            check(s["window"]["in_parts"] == (mode == "parts"), f"slide {slide}: {mode}")
            shares[mode] = s["window"]["drawn_share"]
        check(shares["whole"] == 1.0, f"slide {slide}: --full-redraw draws the whole window every frame")
        if slide in (18, 22):
            check(shares["parts"] < 0.6, f"slide {slide}: drawn where it changed, {100 * shares['parts']:.0f} % a frame")
        n = pixels_differing(shots["parts"], shots["whole"])
        check(n == 0, f"slide {slide} after {frames} frames: the same picture either way ({n:.0f} px differ)")
    # What the screen shows is the frame: the interpolation paused (Space), the window grabbed from
    # the X server, then S — the app's own screenshot of the same frame.
    shots = os.path.join(workdir, "shots")
    grab = os.path.join(workdir, "grab.png")

    def grab_window(w):
        w.move(5, 5)  # (no hover anywhere)
        w.wait("no toast", lambda s: s["toast"] == "")
        w.wait_frames(2)  # the frame without hover or toast drawn and shown
        subprocess.run(["import", "-window", w.window_id(), grab], check=True)

    def screenshot(w):
        w.key("s")
        w.wait("the screenshot written", lambda s: len(s["screenshots"]) == 1)

    s = run_window(binary, workdir, ["--slide", "18", "--screenshots-dir", shots], ["space", grab_window, screenshot])
    check(s["window"]["in_parts"], "the window ran in parts")
    shot = os.path.join(shots, os.listdir(shots)[0])
    n = pixels_differing(grab, shot)
    check(n == 0, f"the screen shows what the frame holds ({n:.0f} px differ)")


def test_partial_resize(binary, workdir):
    # Resized, a window drawn in parts shows the frame, not the old buffer's (Mesa's back buffer
    # follows the window's size only at a swap: growing it once killed the window, shrinking it
    # showed the frame shifted).
    shots = os.path.join(workdir, "shots")
    grabs = []

    def resize_and_compare(w, h):
        def step(win):
            xdo("windowsize", win.window_id(), w, h)
            win.move(1, 1)
            # Laid out at the new size, and no toast (a small window says for 4 s that the UI scale
            # was lowered; S leaves the toast out, the screen grab would not): then the frame after.
            win.wait(f"the window laid out at {w}x{h} without a toast",
                     lambda s: s["ui"]["view_width"] + s["ui"]["panel_width"] == w and s["toast"] == "")
            win.wait_frames(2)
            grab = os.path.join(workdir, f"grab_{w}x{h}.png")
            subprocess.run(["import", "-window", win.window_id(), grab], check=True)
            before = len(win.state()["screenshots"])
            win.key("s")
            win.wait("the screenshot written", lambda s: len(s["screenshots"]) > before)
            grabs.append((w, h, grab))
        return step

    s = run_window(binary, workdir, ["--size", "900x500", "--screenshots-dir", shots],
                   [resize_and_compare(1200, 700), resize_and_compare(700, 450), resize_and_compare(1000, 600)])
    check(s["window"]["in_parts"], "the window ran in parts")
    files = sorted(os.path.join(shots, f) for f in os.listdir(shots))
    check(len(files) == len(grabs), f"one screenshot per size ({len(files)})")
    for (w, h, grab), shot in zip(grabs, files):
        n = pixels_differing(grab, shot)
        check(n == 0, f"resized to {w}x{h}: the screen shows the frame ({n:.0f} px differ)")


def main():
    run_test({"pagedown": test_pagedown, "interpolation": test_interpolation, "vtow": test_vtow,
              "integration": test_integration, "fixed_dt": test_fixed_dt, "allslides": test_allslides,
              "panelfocus": test_panelfocus, "integration_rate": test_integration_rate,
              "partial_frames": test_partial_frames, "partial_resize": test_partial_resize,
              "board_replay": test_board_replay},
             tools=("xvfb-run", "xdotool", "compare"))


if __name__ == "__main__":
    main()
