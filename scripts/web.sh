#!/usr/bin/env bash
# The browser build: installs what it needs (scripts/web-deps.sh: Debian packages only), builds
# build-web/web/ (index.html, page.js, orientlab.js, orientlab.wasm: one folder any static server can
# host) and serves it at http://127.0.0.1:8080/. `scripts/web.sh --build-only` only builds.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${ORIENTLAB_WEB_BUILD_DIR:-$root/build-web}"
build_only=0
[ "${1:-}" = "--build-only" ] && build_only=1

imgui_dir="$("$root/scripts/web-deps.sh" "$build/deps")"
# Debian's emscripten: its JavaScript optimizer finds Debian's acorn through NODE_PATH.
export NODE_PATH=/usr/share/nodejs
# -DORIENTLAB_WERROR=ON: warnings are errors, as in the ci preset.
emcmake cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DORIENTLAB_WERROR=ON \
  -DORIENTLAB_IMGUI_SOURCE_DIR="$imgui_dir" >/dev/null
cmake --build "$build" -j "${ORIENTLAB_WEB_JOBS:-2}"
echo "orientlab web: built $build/web/ ($(du -sh "$build/web" | cut -f1))"
if [ "$build_only" -eq 1 ]; then exit 0; fi
echo "orientlab web: serving http://127.0.0.1:8080/ (Ctrl-C stops)"
exec python3 -m http.server 8080 --bind 127.0.0.1 --directory "$build/web"
