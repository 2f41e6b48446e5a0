#!/usr/bin/env bash
# Regenerates the docs' figures in screenshots/ offscreen (no display needed), from golden scenes at a larger
# size. Each PNG carries its scene: `build/orientlab render --from-png screenshots/NAME.png --out again.png`.
# Usage: scripts/make-screenshots.sh   (builds the release preset first if build/orientlab is missing)
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/orientlab ] || scripts/build.sh release
mkdir -p screenshots
for name in lecture_z90_quat gimbal_ZYX_lock ghosts_matrix_lerp_fan ghosts_slerp_fan \
            integ_matrix_drift mesh_user_obj; do
  build/orientlab render --scene "tests/golden/scenes/$name.json" --out "screenshots/$name.png" \
    --width 800 --height 600 --force >/dev/null
  echo "screenshots/$name.png"
done
