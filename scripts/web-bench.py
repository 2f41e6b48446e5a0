#!/usr/bin/python3
"""The browser build's start and frame times in headless Chromium (SwiftShader), from window.orientlab:
for Explore and the busiest lecture step (slide 18), at 1280×720. A benchmark, not a test.

    scripts/web-bench.py [--web build-web/web] [--web OTHER ...] [--runs 3] [--frames 300]

For each page: `--runs` fresh browsers, each measuring navigation start → the end of the first frame
drawn, and every step before it (window.orientlab.startTimes(): orientlab.wasm compiled and
instantiated, the runtime ready, the WebGL2 context, the renderer's shaders, ImGui, main returned,
the first frame built and drawn); then, in the last, `--frames` more frames: the interval between
frames and the time spent drawing each in the program (p50/p95/p99, ms). Given several `--web`
folders (two builds to compare), their runs alternate, so a change of the shared machine's load falls
on both alike.
"""
import argparse
import os
import statistics
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(root, "tests", "web"))
from web_test import Page, Server  # noqa: E402  (the tests' browser and server)

PAGES = (("Explore", ""), ("slide 18", "slide=18"))


def start_times(server, query):
    page = Page(server, query)
    page.wait("the first frame", "return window.orientlab.frames() >= 1")
    page.wait("the first frame's mark", "return window.orientlab.startTimes().first_frame !== undefined")
    return page, page.js("return window.orientlab.startTimes()")


def steps(times):
    """'step ms, step ms, …' in the order they happened."""
    return ", ".join(f"{k} {v:.0f}" for k, v in sorted(times.items(), key=lambda kv: kv[1]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--web", action="append", help="a built page's folder (default build-web/web); repeat to compare")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--frames", type=int, default=300)
    args = ap.parse_args()
    webs = args.web or [os.path.join(root, "build-web", "web")]
    print(f"load average: {os.getloadavg()[0]:.2f}")
    with tempfile.TemporaryDirectory(prefix="orientlab-web-bench-") as wd:
        servers = [Server(w, os.path.join(wd, str(i))) for i, w in enumerate(webs)]
        try:
            for name, query in PAGES:
                firsts = {w: [] for w in webs}
                for run in range(args.runs):
                    for w, server in zip(webs, servers):
                        page, times = start_times(server, query)
                        firsts[w].append(times["first_frame"])
                        print(f"{name} [{w}]: first frame {times['first_frame']:.0f} ms ({steps(times)})")
                        if run == args.runs - 1 and args.frames > 0:
                            page.wait_frames(args.frames)
                            stats = page.js("return window.orientlab.frameStats()")
                            i, k = stats["interval_ms"], stats["work_ms"]
                            print(f"{name} [{w}]: {stats['frames']} frames, interval p50/p95/p99 "
                                  f"{i[0]:.1f}/{i[1]:.1f}/{i[2]:.1f} ms, in the program {k[0]:.1f}/{k[1]:.1f}/{k[2]:.1f} ms")
                        page.close()
                for w in webs:
                    print(f"{name} [{w}]: first frame median {statistics.median(firsts[w]):.0f} ms of {args.runs}")
        finally:
            for s in servers:
                s.close()
    print(f"load average: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
