#!/usr/bin/python3
"""The lecture hall in the real window under Xvfb, driven with xdotool.

`tile_arcball_window_test.py NAME --orientlab BIN` re-runs itself inside `xvfb-run -a`, starts the window
through driver.py and checks the state it prints at exit (--print-state-on-quit). It waits for the
program's state (--state-file), never for a fixed time: where the tiles are, and each step of a drag
taken in before the next is sent.
  tile_arcball   in every tiled view (the interpolation race, matrix lerp beside SLERP, piecewise
                 SLERP beside SQUAD, the integration race, quaternion algebra, q beside −q) a drag to the right
                 through the middle of each tile takes that tile's ball and turns about that tile's
                 camera up: the near side of its airplane moves right, with no roll.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from driver import Window, check, run_test  # noqa: E402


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
             ("quaternion algebra", ["--view", "quaternion"]), ("q beside −q", ["--slide", "12"])]
    for name, args in views:
        w = Window(binary, workdir, ["--no-settings", "--size", "1280x720", *args])
        tiles = w.wait("the tiles drawn", lambda s: len(s["tiles"]) >= 2)["tiles"]
        check(len(tiles) >= 2, f"{name}: {len(tiles)} tiles")
        for x0, y0, x1, y1 in tiles:
            cx, cy, tw = (x0 + x1) / 2, (y0 + y1) / 2, x1 - x0
            w.drag(round(cx - 0.12 * tw), round(cy), round(cx + 0.12 * tw), round(cy), steps=8)
        s = w.quit()
        drags = s["drags"]
        check(len(drags) == len(tiles), f"{name}: one drag recorded per tile ({len(drags)})")
        for i, (d, rect) in enumerate(zip(drags, tiles)):
            check_drag(name, i, d, rect)


if __name__ == "__main__":
    run_test({"tile_arcball": test_tile_arcball})
