#!/usr/bin/python3
"""The lecture hall in the real window under Xvfb, driven with xdotool.

`hall_window_test.py NAME --orientlab BIN` re-runs itself inside `xvfb-run -a`, starts the window
and checks the state it prints at exit (--print-state-on-quit). It waits for the program's state,
never for a fixed time: where the tiles are is read from a first run's state, and each drag waits
until the window shows the press (the drag's orange start dot under the cursor) and its release.
  tile_arcball   in every tiled view (the interpolation race, matrix lerp beside SLERP, piecewise
                 SLERP beside SQUAD, the integration race, quaternion algebra) a drag to the right
                 through the middle of each tile takes that tile's ball and turns about that tile's
                 camera up: the near side of its airplane moves right, with no roll.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1280x720x24"]
ORANGE = (235, 120, 0)  # the drag's start dot (overlay.cpp draw_arcball)
WAIT_S = 60.0           # the longest any one state is waited for (a loaded machine), then fail


def check(cond, msg):
    if not cond:
        print("FAIL:", msg)
        sys.exit(1)
    print("ok:", msg)


def xdo(*args):
    subprocess.run(["xdotool", *map(str, args)], check=True)


def pixel(x, y):
    raw = subprocess.run(["import", "-window", "root", "-crop", f"1x1+{x}+{y}", "-depth", "8", "rgb:-"],
                         check=True, stdout=subprocess.PIPE).stdout
    return tuple(raw[:3])


def is_orange(p):
    return all(abs(a - b) <= 8 for a, b in zip(p, ORANGE))  # (the lit nose is never this close)


def wait_for(what, cond):
    until = time.monotonic() + WAIT_S
    while not cond():
        if time.monotonic() > until:
            check(False, f"the window shows {what} within {WAIT_S:.0f} s")
        time.sleep(0.02)  # (a poll's pause, not a wait for the program: the condition is)


def start(binary, workdir, args):
    env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(workdir, "config"))
    out = open(os.path.join(workdir, "out.txt"), "w+")
    err = open(os.path.join(workdir, "err.txt"), "w+")
    proc = subprocess.Popen([binary, "--no-settings", "--print-state-on-quit", "--size", "1280x720", *args],
                            cwd=workdir, env=env, stdout=out, stderr=err)
    return proc, out, err


def finish(proc, out, err):
    code = proc.wait(timeout=WAIT_S)
    out.seek(0)
    err.seek(0)
    check(code == 0, f"window exits 0 (stderr: {err.read().strip()})")
    return json.loads(out.read())


def first_state(binary, workdir, args):
    """The state after a few frames, no input: where the tiles are."""
    return finish(*start(binary, workdir, [*args, "--quit-after-frames", "5"]))


def drag_right(x0, y, x1):
    xdo("mousemove", x0, y)
    xdo("mousedown", 1)
    wait_for(f"the press at ({x0}, {y})", lambda: is_orange(pixel(x0, y)))
    for i in range(1, 9):
        xdo("mousemove", round(x0 + (x1 - x0) * i / 8), y)
    xdo("mouseup", 1)
    wait_for(f"the release of the drag from ({x0}, {y})", lambda: not is_orange(pixel(x0, y)))


def camera_basis(yaw_deg, pitch_deg):
    """render/frame.hpp's orbit camera: right, up, toward the viewer (world coordinates)."""
    y, p = math.radians(yaw_deg), math.radians(pitch_deg)
    back = (math.cos(p) * math.cos(y), math.cos(p) * math.sin(y), math.sin(p))
    right = norm(cross((-back[0], -back[1], -back[2]), (0, 0, 1)))
    up = cross(right, (-back[0], -back[1], -back[2]))
    return right, up, back


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(a):
    n = math.sqrt(dot(a, a))
    return tuple(x / n for x in a)


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def rotate(q, v):
    w, x, y, z = q
    r = qmul(qmul(q, (0.0, *v)), (w, -x, -y, -z))
    return r[1:]


def check_drag(name, i, d, rect):
    check(d["tile"] == i, f"{name}: the drag in tile {i} took tile {d['tile']}'s ball")
    check(all(abs(a - b) < 1.0 for a, b in zip(d["rect"], rect)), f"{name}: the ball is that tile's ({d['rect']})")
    before, after = d["before"], d["after"]
    delta = qmul(after, (before[0], -before[1], -before[2], -before[3]))  # after · before⁻¹, world frame
    if delta[0] < 0:
        delta = tuple(-c for c in delta)
    angle = 2 * math.degrees(math.acos(max(-1.0, min(1.0, delta[0]))))
    check(angle > 5.0, f"{name}, tile {i}: the drag turned the airplane ({angle:.1f}°)")
    axis = norm(delta[1:])
    right, up, back = camera_basis(d["camera"]["yaw"], d["camera"]["pitch"])
    tilt = math.degrees(math.acos(max(-1.0, min(1.0, dot(axis, up)))))
    check(tilt < 8.0, f"{name}, tile {i}: about the tile camera's up, no roll (axis {tilt:.1f}° from up)")
    near = rotate(delta, back)  # the point nearest the viewer, after the turn
    check(dot(near, right) > 0.05, f"{name}, tile {i}: the near side moved right ({dot(near, right):.3f})")


def test_tile_arcball(binary, workdir):
    views = [("interpolation race", ["--view", "interpolation"]), ("matrix lerp beside SLERP", ["--slide", "17"]),
             ("piecewise SLERP beside SQUAD", ["--slide", "20"]), ("integration race", ["--view", "integration"]),
             ("quaternion algebra", ["--view", "quaternion"])]
    for name, args in views:
        tiles = first_state(binary, workdir, args)["tiles"]
        check(len(tiles) >= 2, f"{name}: {len(tiles)} tiles")
        proc, out, err = start(binary, workdir, args)
        subprocess.run(["xdotool", "search", "--sync", "--name", "orientlab"], check=True,
                       stdout=subprocess.DEVNULL, timeout=WAIT_S)
        # The first frame on screen (the window is black before it): input from now on reaches the app.
        wait_for("its first frame", lambda: pixel(round(tiles[0][2]) // 2, round(tiles[0][3]) // 2) != (0, 0, 0))
        for x0, y0, x1, y1 in tiles:
            cx, cy, w = (x0 + x1) / 2, (y0 + y1) / 2, x1 - x0
            drag_right(round(cx - 0.12 * w), round(cy), round(cx + 0.12 * w))
        xdo("keydown", "ctrl", "key", "q", "keyup", "ctrl")
        s = finish(proc, out, err)
        drags = s["drags"]
        check(len(drags) == len(tiles), f"{name}: one drag recorded per tile ({len(drags)})")
        for i, (d, rect) in enumerate(zip(drags, tiles)):
            check_drag(name, i, d, rect)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("name", choices=["tile_arcball"])
    ap.add_argument("--orientlab", required=True)
    ap.add_argument("--inside", action="store_true")
    a = ap.parse_args()
    if not a.inside:
        for tool in ("xvfb-run", "xdotool", "import"):
            if subprocess.run(["which", tool], stdout=subprocess.DEVNULL).returncode != 0:
                print(f"skip: {tool} not installed")
                sys.exit(77)
        sys.exit(subprocess.run([*XVFB, sys.executable, __file__, a.name, "--orientlab", a.orientlab, "--inside"]).returncode)
    with tempfile.TemporaryDirectory() as d:
        {"tile_arcball": test_tile_arcball}[a.name](os.path.abspath(a.orientlab), d)


if __name__ == "__main__":
    main()
