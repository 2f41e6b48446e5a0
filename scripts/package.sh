#!/usr/bin/env bash
# Builds the Debian package orientlab_VERSION_amd64.deb with CPack from a preset's build (default: release),
# then runs lintian on it. Prints the package's path on the last line.
# Usage: scripts/package.sh [release|ci]
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
case "$preset" in
  release) build=build ;;
  ci) build=build-ci ;;
  *) echo "scripts/package.sh: package a release build: release or ci, not '$preset'" >&2; exit 2 ;;
esac
scripts/build.sh "$preset"
rm -f "$build"/package/orientlab_*.deb
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls "$build"/package/orientlab_*_amd64.deb)
# Findings that stay are overridden in packaging/lintian-overrides with their reason (docs/install.md).
lintian --fail-on error,warning --info "$deb" >&2
echo "$deb"
