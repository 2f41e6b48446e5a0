#!/usr/bin/env bash
# Regenerates screenshots/lecture-*.png, the docs' pictures of the lecture views, under a virtual
# display (Xvfb): each is a lecture-mode slide (its view, settings and caption) a fixed number of
# frames in, written by the window itself (--screenshot-on-quit, the scene state embedded).
# Deterministic: --fixed-dt advances every animation by exactly 1/60 s a frame (the offscreen
# renderer's step), whatever the machine's frame rate, so a rerun gives the same pixels — except the
# comparison figure's measured ns, which the window measures on this machine (the goldens leave them out).
# Usage: scripts/lecture-screenshots.sh   (builds the release preset first if build/orientlab is missing)
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/orientlab ] || scripts/build.sh release
dt=0.016666666666666666  # 1/60 s
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# name:slide:frames — slide numbers as in docs/demo-and-lecture.md; frame k shows the
# step's animation (k + 1)/60 s after it opened.
for shot in interpolation:21:40 matrix-lerp:17:20 negation:12:180 composition:13:70 v-to-w:7:20 \
            squad:20:360 integration:22:120 integration-lock:23:200 comparison:24:60 slerp-arc:19:120 \
            quarter-turn:10:60; do
  IFS=: read -r name slide frames <<<"$shot"
  xvfb-run -a -s '-screen 0 1280x720x24' build/orientlab --no-settings --slide "$slide" --fixed-dt "$dt" \
    --quit-after-frames "$frames" --screenshot-on-quit "$work/$name.png"
  mv "$work/$name.png" "screenshots/lecture-$name.png"
  echo "screenshots/lecture-$name.png"
done
