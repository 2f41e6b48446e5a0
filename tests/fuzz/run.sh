#!/usr/bin/env bash
# Builds the `fuzz` preset and runs every libFuzzer harness for SECONDS (default 60) over its committed
# seed corpus, two at a time (the CI machine has two cores). A crash, a sanitizer report, a leak, a
# timeout (> 60 s for one input: a loaded machine can stall a process for seconds) or running out of
# memory (> 2 GB) fails the run; the input that did
# it is left in build-fuzz/findings/NAME/ and the harness's log is printed.
# Usage: tests/fuzz/run.sh [SECONDS] [NAME...]     (NAME: scene calc number obj png png_scene; default all)
# New inputs that reach new code go to build-fuzz/corpus/NAME/, never into the committed seeds.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/setup-deps.sh  # (Clang 14 and its libFuzzer runtime are among them)
seconds=${1:-60}
shift || true
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(scene calc number obj png png_scene)
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j 2 --target "${names[@]/%/_fuzz}"

run_one() {
  local name=$1 work=build-fuzz/corpus/$1 found=build-fuzz/findings/$1
  mkdir -p "$work" "$found"
  local extra=()
  [ "$name" = calc ] && extra+=(-close_fd_mask=2)  # the calculator's own messages about bad lines
  if "build-fuzz/${name}_fuzz" -max_total_time="$seconds" -timeout=60 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$found/" "${extra[@]}" "$work" "tests/fuzz/corpus/$name" >"build-fuzz/$name.log" 2>&1; then
    echo "fuzz $name: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-fuzz/$name.log" | grep -o '[0-9]*$') runs in ${seconds} s, no finding"
  else
    echo "fuzz $name: FINDING (input in $found/)"
    tail -n 60 "build-fuzz/$name.log"
    return 1
  fi
}

status=0
for ((i = 0; i < ${#names[@]}; i += 2)); do
  pids=()
  for name in "${names[@]:i:2}"; do
    run_one "$name" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid" || status=1; done
done
exit $status
