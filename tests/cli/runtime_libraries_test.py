#!/usr/bin/python3
"""The calculator's process maps no window system, GL, ImGui or OpenImageIO library.

Two views of it: `ldd build/orientlab` (what the executable is linked against) must list only the C/C++
runtime, and a running `orientlab convert` (waiting on stdin) must have none of the heavy libraries in
/proc/PID/maps (which also shows anything loaded at run time). And without its module beside it, a GL
sub-command fails in one line naming where it looked, with exit status 2.
Usage: runtime_libraries_test.py linked|missing_module ORIENTLAB
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

# The C/C++ runtime: what any C++ program on Debian 12 is linked against.
# (The asan preset adds the sanitizers' runtimes.)
ALLOWED = re.compile(r"^(linux-vdso\.so|ld-linux[-\w.]*\.so|libc\.so|libm\.so|libstdc\+\+\.so|libgcc_s\.so"
                     r"|libasan\.so|libubsan\.so)")
# What must never be there (the window, X11, EGL/GL, OSMesa, ImGui, OpenImageIO, and the module).
FORBIDDEN = re.compile(r"lib(glfw|X11|xcb|EGL|GL|GLX|GLdispatch|OSMesa|imgui|OpenImageIO|tinyobjloader|stb)\b"
                       r"|orientlab-(gl|image)\.so")

failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def linked_libraries(binary):
    out = subprocess.run(["ldd", binary], stdout=subprocess.PIPE, text=True, check=True).stdout
    return [line.split()[0] for line in out.splitlines() if line.strip()]


def mapped_libraries(pid):
    with open(f"/proc/{pid}/maps") as f:
        paths = {line.split()[-1] for line in f if "/" in line.split()[-1]}
    return sorted(os.path.basename(p) for p in paths if ".so" in p)


def test_linked(binary):
    libs = linked_libraries(binary)
    check(len(libs) > 0, f"ldd lists the executable's libraries: {' '.join(libs)}")
    for lib in libs:
        check(ALLOWED.match(os.path.basename(lib)) is not None and not FORBIDDEN.search(lib),
              f"linked: {lib} is part of the C/C++ runtime")
    # A convert reading stdin stays alive until stdin closes: its maps are the process as it computes.
    p = subprocess.Popen([binary, "convert", "--from", "quat", "--to", "euler-ZYX"], stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, text=True)
    try:
        p.stdin.write("1 0 0 0\n")
        p.stdin.flush()
        check(p.stdout.readline().split() == ["0", "0", "0"], "convert answers the first line before stdin closes")
        mapped = mapped_libraries(p.pid)
    finally:
        p.stdin.close()
        p.wait()
    check(p.returncode == 0, "convert exits 0")
    bad = [m for m in mapped if FORBIDDEN.search(m)]
    check(not bad, f"a running convert maps none of the window/GL/ImGui/OpenImageIO libraries (mapped: {' '.join(mapped)})")


def test_missing_module(binary):
    with tempfile.TemporaryDirectory() as d:
        alone = os.path.join(d, "orientlab")
        shutil.copy(binary, alone)
        env = {k: v for k, v in os.environ.items() if k != "ORIENTLAB_GL_MODULE"}
        for args in (["render", "--help"], ["golden", "check"], []):
            r = subprocess.run([alone] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                               stdin=subprocess.DEVNULL)
            what = " ".join(["orientlab"] + args)
            check(r.returncode == 2, f"{what} without orientlab-gl.so exits 2 (got {r.returncode})")
            lines = r.stderr.splitlines()
            check(len(lines) == 1 and os.path.join(d, "orientlab-gl.so") in lines[0] and r.stdout == "",
                  f"{what}: one line naming the path looked at: {r.stderr.strip()!r}")
        r = subprocess.run([alone, "convert", "--from", "quat", "--to", "matrix", "1", "0", "0", "0"],
                           stdout=subprocess.PIPE, text=True, env=env)
        check(r.returncode == 0 and r.stdout.split() == "1 0 0 0 1 0 0 0 1".split(),
              "the calculator needs no module")


if __name__ == "__main__":
    {"linked": test_linked, "missing_module": test_missing_module}[sys.argv[1]](sys.argv[2])
    sys.exit(1 if failures else 0)
