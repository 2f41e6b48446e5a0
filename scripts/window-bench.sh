#!/usr/bin/env bash
# The interactive demo's frame-time benchmark (issue 4 §6; a benchmark, not a test): 1280×720, MSAA 4,
# the panel shown, Euler angles with the gimbal rings, while xdotool drags the arcball the whole time.
# Prints --frame-stats: frame-time p50/p95/p99 and start to first frame. No vsync, so the figures are the
# cost of a frame, not the display's refresh. Usage: scripts/window-bench.sh [FRAMES]   (default 600)
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/orientlab ] || scripts/build.sh release
frames=${1:-600}
xvfb-run -a -s '-screen 0 1280x720x24' bash -c '
  build/orientlab --no-settings --no-vsync --size 1280x720 --frame-stats --quit-after-frames "$1" &
  app=$!
  xdotool search --sync --name orientlab >/dev/null
  sleep 0.5
  xdotool key 2
  xdotool mousemove 300 360 mousedown 1
  while kill -0 $app 2>/dev/null; do
    for i in $(seq 0 20); do xdotool mousemove $((300 + i * 8)) $((360 + (i % 7) * 6)) 2>/dev/null || true; sleep 0.02; done
    for i in $(seq 20 -1 0); do xdotool mousemove $((300 + i * 8)) $((360 - (i % 5) * 6)) 2>/dev/null || true; sleep 0.02; done
  done
  wait $app
' _ "$frames"
