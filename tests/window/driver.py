"""Driving the real orientlab window under Xvfb without fixed sleeps (used by window_test.py and
lecture_window_test.py).

The window runs with --state-file: after every frame it rewrites its state (the JSON of
--print-state-on-quit, plus what it has taken in: key presses counted, the cursor and the mouse
buttons) atomically. Every step of a test waits for the state it needs — the window mapped, a key
handled, the cursor seen where xdotool put it, a button down, the demo at the lock, a screenshot
written — with a timeout that only a real failure reaches on a loaded machine.
"""
import json
import os
import subprocess
import sys
import time

# -noreset: Xvfb otherwise resets when its last client (the window) disconnects, and an xdotool
# started during that reset fails with "Can't open display" (seen in the second window of a test).
XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1280x720x24 -noreset"]
TIMEOUT = 120.0  # seconds for any one wait: far beyond a slow machine, reached only by a real failure


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def check(cond, msg):
    """One assertion of a test: "ok: MSG", or "FAIL: MSG" and exit 1."""
    if not cond:
        fail(msg)
    print("ok:", msg)


def check_rep_switches(state):
    """Keys 1, 2, 3, 4 (in that order, after a drag) switched to matrix, Euler, axis-angle and quaternion,
    each keeping the orientation (q or −q: the same rotation), and the drag had turned the airplane.
    `state` is the window's (or the page's) state JSON."""
    reps = [sw["to"] for sw in state["rep_switches"]]
    check(reps == ["matrix", "euler", "axis-angle", "quat"], f"keys 1-4 switched to {reps}")
    for sw in state["rep_switches"]:
        b, a = sw["before"], sw["after"]
        d = min(sum((x - y) ** 2 for x, y in zip(a, b)), sum((x + y) ** 2 for x, y in zip(a, b))) ** 0.5
        check(d < 1e-9, f"switching to {sw['to']} kept the orientation (|dq| = {d:.1e})")
    check(state["rotation_quat"][0] < 0.999, "the drag before the switches turned the airplane")


def wait_for(what, probe, timeout=TIMEOUT, interval=0.02):
    """Polls probe() until it returns something true; returns it. Fails naming `what` at the timeout."""
    deadline = time.monotonic() + timeout
    while True:
        got = probe()
        if got:
            return got
        if time.monotonic() > deadline:
            fail(f"timed out after {timeout:.0f} s waiting for {what}")
        time.sleep(interval)


def wait_display():
    """The X server answers (xvfb-run has started it; a reset or a busy machine can delay it)."""
    wait_for("the X display to answer",
             lambda: subprocess.run(["xdotool", "getmouselocation"], stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL).returncode == 0, interval=0.1)


def xdo(*args):
    subprocess.run(["xdotool", *map(str, args)], check=True)


def presses_in(chord):
    """How many key presses `xdotool key CHORD` delivers: one per key of ctrl+shift+s."""
    return len(chord.split("+"))


class Window:
    """The orientlab window as a subprocess: its state file, its stdout (the final state) and stderr."""

    def __init__(self, binary, workdir, args, name="window"):
        self.state_path = os.path.join(workdir, f"{name}-state.json")
        if os.path.exists(self.state_path):
            os.remove(self.state_path)
        self.out = open(os.path.join(workdir, f"{name}-stdout.txt"), "w+")
        self.err = open(os.path.join(workdir, f"{name}-stderr.txt"), "w+")
        env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(workdir, "config"))
        wait_display()
        self.proc = subprocess.Popen([binary, "--print-state-on-quit", "--state-file", self.state_path, *args],
                                     cwd=workdir, env=env, stdout=self.out, stderr=self.err)
        # Mapped (and not gone: state() fails at once if the window exited), then drawing: a few
        # frames written (the first ones also lay the UI out).
        wait_for("the window to be mapped",
                 lambda: self.state() is not None or subprocess.run(
                     ["xdotool", "search", "--onlyvisible", "--name", "orientlab"], stdout=subprocess.DEVNULL,
                     stderr=subprocess.DEVNULL).returncode == 0, interval=0.1)
        self.wait("three frames drawn", lambda s: s["frames"] >= 3)

    def state(self):
        """The last state the window wrote, or None (not yet written; the window gone)."""
        if self.proc.poll() is not None:
            self.err.seek(0)
            fail(f"the window exited early with {self.proc.returncode}: {self.err.read().strip()}")
        try:
            with open(self.state_path) as f:
                return json.load(f)
        except (FileNotFoundError, json.JSONDecodeError):
            return None

    def wait(self, what, pred, timeout=TIMEOUT):
        """The first state for which pred(state) holds."""
        def probe():
            s = self.state()
            return s if s is not None and pred(s) else None
        return wait_for(what, probe, timeout)

    def wait_frames(self, n, what="frames"):
        """n more frames drawn after the current one (an idle window still draws one every 0.5 s)."""
        f = self.state()["frames"]
        return self.wait(f"{n} {what}", lambda s: s["frames"] >= f + n)

    def key(self, *chords):
        """Each chord pressed and handled (its presses counted, the frame that handled them written)."""
        for chord in chords:
            seen = self.state()["input"]["key_presses"]
            xdo("key", chord)
            want = seen + presses_in(chord)
            # (counted while polling at a frame's start, handled in that frame, whose state follows)
            self.wait(f"key {chord} handled", lambda s: s["input"]["key_presses"] >= want)

    def sync(self):
        """Everything sent so far has been taken in: a key press that does nothing (Shift alone)
        queues behind it, and the frame that counts it has handled all that came before."""
        self.key("shift")

    def move(self, x, y):
        xdo("mousemove", x, y)
        self.wait(f"the cursor at ({x}, {y})", lambda s: s["input"]["cursor"] == [x, y])

    def button(self, button, down):
        xdo("mousedown" if down else "mouseup", button)
        self.wait(f"button {button} {'down' if down else 'up'}", lambda s: s["input"]["buttons"][button - 1] == down)

    def drag(self, x0, y0, x1, y1, steps=10, button=1):
        """A drag the window sees step by step: each position handled before the next is sent."""
        self.move(x0, y0)
        self.button(button, True)
        for i in range(1, steps + 1):
            self.move(round(x0 + (x1 - x0) * i / steps), round(y0 + (y1 - y0) * i / steps))
        self.button(button, False)
        self.wait_frames(1, "frame after the drag")

    def quit(self):
        """Ctrl+Q, then the final state it prints (--print-state-on-quit)."""
        xdo("key", "ctrl+q")
        return self.finish()

    def finish(self, expect_code=0):
        try:
            self.proc.wait(timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            fail("the window did not close")
        self.out.seek(0)
        self.err.seek(0)
        text = self.out.read()
        errors = self.err.read()
        self.stderr = errors
        if self.proc.returncode != expect_code:
            fail(f"orientlab exited with {self.proc.returncode}: {errors}")
        return json.loads(text) if text.strip() else None

    def window_id(self):
        return subprocess.run(["xdotool", "search", "--name", "orientlab"], stdout=subprocess.PIPE, text=True,
                              check=True).stdout.split()[0]


def run_test(tests, tools=("xvfb-run", "xdotool")):
    """A window test script's main: `SCRIPT NAME --orientlab BIN` re-runs itself inside xvfb-run
    (exit 77, skipped, without one of TOOLS), then runs tests[NAME](orientlab, a temporary folder)."""
    import argparse
    import tempfile
    ap = argparse.ArgumentParser()
    ap.add_argument("name", choices=sorted(tests))
    ap.add_argument("--orientlab", required=True)
    ap.add_argument("--inside", action="store_true")
    a = ap.parse_args()
    if not a.inside:
        for tool in tools:
            if subprocess.run(["which", tool], stdout=subprocess.DEVNULL).returncode != 0:
                print(f"skip: {tool} not installed")
                sys.exit(77)
        sys.exit(subprocess.run([*XVFB, sys.executable, sys.argv[0], a.name, "--orientlab", a.orientlab,
                                 "--inside"]).returncode)
    with tempfile.TemporaryDirectory() as d:
        tests[a.name](os.path.abspath(a.orientlab), d)
