#!/usr/bin/env bash
# Instructions per frame for every lecture step at 1280×720 (the offscreen window frame: the 3D view
# and the UI over it, llvmpipe's raster threads included), counted by callgrind — deterministic,
# unlike wall time on a shared machine: the frames after the step's opening moment and two more
# (BM_StepFrames in tests/bench/lecture_bench.cpp). Prints a Markdown table (docs/performance.md).
#   scripts/lecture-instructions.sh [BUILD_DIR] [FILTER]     e.g. scripts/lecture-instructions.sh build '/22/'
# Needs valgrind (apt-get install valgrind); run it under `nice -n 10` on a shared machine.
set -euo pipefail
build=${1:-build}
filter=${2:-}
bench="$build/orientlab_lecture_bench"
[[ -x $bench ]] || { echo "$0: no $bench: cmake --build $build --target orientlab_lecture_bench" >&2; exit 2; }
command -v valgrind > /dev/null || { echo "$0: valgrind is not installed" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# One process per step: the renderer's caches carry over from one step to the next in a process,
# so a step measured after another is cheaper than the same step opened in a window.
mapfile -t steps < <("$bench" --benchmark_list_tests --benchmark_filter="BM_StepFrames${filter}")
for step in "${steps[@]}"; do
  n=${step#BM_StepFrames/}
  n=${n%%/*}
  valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$out/cg.$n" \
    "$bench" --benchmark_filter="^${step}\$" > "$out/bench.$n.txt" 2> "$out/valgrind.$n.txt" ||
    { cat "$out/valgrind.$n.txt" >&2; exit 1; }
done
echo "| step | instructions per frame |"
echo "|---|---|"
# Each dump: "desc: Trigger: Client Request: slide N frames F TITLE", then its "summary:" total.
for f in "$out"/cg.*; do
  awk '/^desc: Trigger: Client Request: slide /{sub(/^desc: Trigger: Client Request: slide /, ""); name=$0}
       /^summary:/{total=$2}
       END{if (name != "") {split(name, w, " "); frames=w[3]; title=name; sub(/^[0-9]+ frames [0-9]+ /, "", title);
           printf "%d\t| %d %s | %.1f M |\n", w[1], w[1], title, total / frames / 1e6}}' "$f"
done | sort -n | cut -f2-
