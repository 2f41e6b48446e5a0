#!/usr/bin/env bash
# Builds orientlab and starts the main job: the interactive demo (built-in airplane scene).
# Extra arguments go to orientlab, e.g. scripts/demo.sh --fullscreen
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh release
exec build/orientlab "$@"
