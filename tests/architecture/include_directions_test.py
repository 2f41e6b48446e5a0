#!/usr/bin/python3
"""Include directions between the folders of src/: each folder includes only the layers below it.

Reads every #include "..." in src/ (a quoted include names a folder of src/, or a file of its own folder)
and fails on an include the table below does not allow. The table allows no cycle between folders but
the one in KNOWN_CYCLES, so no other cycle can form. app/lecture counts as its own folder.
Usage: include_directions_test.py SRC_DIR
"""
import os
import re
import sys

# Folder → the folders it may include (besides itself). The layers of docs/architecture.md.
ALLOWED = {
    "sys": set(),
    "pixels": set(),  # the RGBA8 image type, below render and image
    "orient": set(),
    "measure": {"orient"},
    "scene": {"orient", "sys"},
    "render": {"orient", "pixels", "scene", "sys"},  # scene only in frame_from_scene (its own target, orientlab_render_scene)
    "platform": {"orient", "pixels", "render", "sys"},
    "image": {"pixels", "sys"},
    "app": {"pixels", "sys", "orient", "scene", "render", "platform", "image", "measure", "app/lecture"},
    "app/lecture": {"pixels", "sys", "orient", "scene", "render", "platform", "image", "measure", "app"},
    "cli": {"pixels", "sys", "orient", "measure", "scene", "render", "platform", "image", "app", "app/lecture"},
    "gl_module": {"sys", "app", "cli"},
    "web": {"pixels", "sys", "orient", "scene", "render", "platform", "measure", "app", "app/lecture"},  # the browser front end
    ".": {"cli", "gl_module"},  # src/main.cpp
}
# The files of cli/ that build/orientlab itself links (the calculator) include only these.
CALCULATOR_MAY_INCLUDE = {"cli", "orient", "measure", "sys"}
OFFSCREEN_CLI = re.compile(r"^cli/(render|figures|golden|golden_compare|golden_report|scene_render)\.(cpp|hpp)$")
# The demo's views and the app's presentation code include each other; the views' plug-in seam is to end it.
KNOWN_CYCLES = [{"app", "app/lecture"}]

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def folder_of(rel):
    d = os.path.dirname(rel)
    return d if d else "."


def main(src):
    edges = {}  # (from, to) → an example "file: include"
    problems = []
    for root, _, files in os.walk(src):
        for name in files:
            if not name.endswith((".cpp", ".hpp", ".h")):
                continue
            rel = os.path.relpath(os.path.join(root, name), src)
            here = folder_of(rel)
            with open(os.path.join(root, name), encoding="utf-8") as f:
                for line in f:
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    inc = m.group(1)
                    target = folder_of(inc) if "/" in inc else here
                    if not os.path.exists(os.path.join(src, inc)) and "/" not in inc:
                        target = here  # a file of its own folder (or a generated one)
                    elif not os.path.exists(os.path.join(src, inc)):
                        continue  # not ours (e.g. a system header written with quotes)
                    if target == here:
                        continue
                    edges.setdefault((here, target), f"{rel}: {inc}")
                    if target not in ALLOWED.get(here, set()):
                        problems.append(f"{rel} includes {inc}: {here} may not include {target}")
                    if here == "cli" and not OFFSCREEN_CLI.match(rel) and target not in CALCULATOR_MAY_INCLUDE:
                        problems.append(f"{rel} includes {inc}: the calculator's code may include only "
                                        f"{sorted(CALCULATOR_MAY_INCLUDE)}")
    for cycle in KNOWN_CYCLES:
        a, b = sorted(cycle)
        if (a, b) in edges and (b, a) in edges:
            print(f"note: known cycle {a} ⇄ {b} ({edges[(a, b)]}; {edges[(b, a)]})")
    print(f"{len(edges)} include directions between folders checked")
    for p in problems:
        print("FAIL: " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
