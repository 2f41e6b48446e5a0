#!/usr/bin/env bash
# The interactive demo's frame-time benchmark (a benchmark, not a test): 1280×720, MSAA 4,
# the panel shown, Euler angles with the gimbal rings, while xdotool drags the arcball the whole time.
# Prints --frame-stats: frame-time p50/p95/p99 and start to first frame. No vsync, so the figures are the
# cost of a frame, not the display's refresh. Usage: scripts/window-bench.sh [FRAMES] [ARGS...]
# (default 600 frames that drew anything — a window drawn in parts skips the still ones; ARGS go to
# orientlab, e.g. --view interpolation).
# The drag is ONE xdotool process reading a script of moves (every 20 ms, 50 Hz like a mouse): starting
# an xdotool per move cost the 2-core machine several ms of CPU 50 times a second, measured as the app's.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/orientlab ] || scripts/build.sh release
frames=${1:-600}
shift || true
moves=$(mktemp)
trap 'rm -f "$moves"' EXIT
{
  echo "key 2"
  echo "mousemove 300 360"
  echo "mousedown 1"
  for round in $(seq 1 200); do
    for i in $(seq 0 20); do echo "mousemove $((300 + i * 8)) $((360 + (i % 7) * 6))"; echo "sleep 0.02"; done
    for i in $(seq 20 -1 0); do echo "mousemove $((300 + i * 8)) $((360 - (i % 5) * 6))"; echo "sleep 0.02"; done
  done
} > "$moves"
xvfb-run -a -s '-screen 0 1280x720x24' bash -c '
  build/orientlab --no-settings --no-vsync --size 1280x720 --frame-stats --quit-after-drawn-frames "$1" "${@:3}" &
  app=$!
  xdotool search --sync --name orientlab >/dev/null
  sleep 0.5
  xdotool - < "$2" 2>/dev/null &
  drag=$!
  wait $app
  kill $drag 2>/dev/null || true
' _ "$frames" "$moves" "$@"
