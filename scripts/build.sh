#!/usr/bin/env bash
# Installs the missing Debian packages, then configures and builds one preset
# (default: release, into build/). Usage: scripts/build.sh [release|debug|ci|asan]
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
scripts/setup-deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
