#!/usr/bin/env bash
# Regenerates screenshots/window.png, the README's picture of the interactive demo, under a virtual
# display (Xvfb): Euler angles ZYX approaching gimbal lock, the rings drawn, caught in the middle of an
# arcball drag (rim and drag arc visible). The PNG carries its scene state like every screenshot.
# Usage: scripts/window-screenshot.sh   (builds the release preset first if build/orientlab is missing)
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/orientlab ] || scripts/build.sh release
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/scene.json" <<'JSON'
{"format": "orientlab-scene", "version": 1,
 "orientation": {"rep": "euler-ZYX", "value": [35, 74, 15], "degrees": true},
 "overlays": {"gimbal_rings": {"show": true}}}
JSON
xvfb-run -a -s '-screen 0 1280x720x24' bash -c '
  set -e
  build/orientlab --no-settings --scene "$1/scene.json" --screenshots-dir "$1/shots" &
  app=$!
  xdotool search --sync --name orientlab >/dev/null
  sleep 1.5
  xdotool mousemove 330 420 mousedown 1
  for i in $(seq 1 12); do xdotool mousemove $((330 + i * 7)) $((420 + i * 2)); sleep 0.05; done
  sleep 0.3
  xdotool key s
  sleep 0.3
  xdotool mouseup 1
  sleep 2
  xdotool keydown ctrl key q keyup ctrl
  wait $app
' _ "$work"
shot=$(ls "$work"/shots/*.png | head -1)
mv "$shot" screenshots/window.png
echo screenshots/window.png
