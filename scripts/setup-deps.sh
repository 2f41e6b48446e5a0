#!/usr/bin/env bash
# Installs the Debian 12 packages orientlab needs, only those missing (idempotent).
# Nothing else is downloaded: every dependency is a Debian package.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libglfw3-dev libglm-dev libosmesa6-dev libegl-dev
  libopenimageio-dev openimageio-tools libimgui-dev libtinyobjloader-dev
  nlohmann-json3-dev libcli11-dev python3-glad
  libgtest-dev libbenchmark-dev libeigen3-dev
  xvfb xauth xdotool imagemagick fonts-dejavu-core
  help2man man-db lintian
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "orientlab: installing missing Debian packages: ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
