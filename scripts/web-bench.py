#!/usr/bin/python3
"""The browser build's start and frame times in headless Chromium (SwiftShader), from window.orientlab:
for Explore and the busiest lecture step (slide 18), at 1280×720. A benchmark, not a test.

    scripts/web-bench.py [--web build-web/web] [--runs 3] [--frames 300]

For each page: `--runs` fresh browsers, each measuring navigation start → the end of the first frame
drawn (and the steps before it: orientlab.wasm fetched, compiled and instantiated; the runtime ready;
main returned: the WebGL2 context, the renderer's shaders, ImGui); then, in the last, `--frames` more frames: the interval between frames and the time spent
drawing each in the program (p50/p95/p99, ms).
"""
import argparse
import os
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(root, "tests", "web"))
from web_test import Page, Server  # noqa: E402  (the tests' browser and server)

PAGES = (("Explore", ""), ("slide 18", "slide=18"))


def measure(server, query, runs, frames):
    starts, page = [], None
    for _ in range(runs):
        if page:
            page.close()
        page = Page(server, query)
        page.wait("the first frame", "return window.orientlab.frames() >= 1")
        starts.append(page.js("return window.orientlab.startTimes()"))
    page.wait_frames(frames)
    stats = page.js("return window.orientlab.frameStats()")
    page.close()
    return starts, stats


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--web", default=os.path.join(root, "build-web", "web"))
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--frames", type=int, default=300)
    args = ap.parse_args()
    print(f"load average: {os.getloadavg()[0]:.2f}")
    with tempfile.TemporaryDirectory(prefix="orientlab-web-bench-") as wd:
        server = Server(args.web, wd)
        try:
            for name, query in PAGES:
                starts, stats = measure(server, query, args.runs, args.frames)
                for s in starts:
                    print(f"{name}: first frame {s['first_frame']:.0f} ms (wasm compiled and instantiated {s['wasm_ready']:.0f}, "
                          f"runtime ready {s['runtime_ready']:.0f}, main returned {s['main_returned']:.0f})")
                i, w = stats["interval_ms"], stats["work_ms"]
                print(f"{name}: {stats['frames']} frames, interval p50/p95/p99 {i[0]:.1f}/{i[1]:.1f}/{i[2]:.1f} ms, "
                      f"in the program {w[0]:.1f}/{w[1]:.1f}/{w[2]:.1f} ms")
        finally:
            server.close()
    print(f"load average: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
