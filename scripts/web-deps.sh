#!/usr/bin/env bash
# Installs what the browser build and its tests need, only what is missing (idempotent): Debian's
# emscripten, chromium + chromium-driver + python3-selenium, and Dear ImGui's source package (its core
# sources are not in libimgui-dev) unpacked into $1 (default build-web/deps/). Every piece is a Debian package.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
deps_dir="${1:-$root/build-web/deps}"

packages=(emscripten chromium chromium-driver python3-selenium dpkg-dev)
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# deb-src for the machine's own Debian archive: the same URIs, suites and components as its deb
# entries, from the deb822 list (Debian 12's default) or the one-line sources.list. Written only once
# it is known, so a machine with neither is told so and not left with an empty list.
src_list=/etc/apt/sources.list.d/orientlab-deb-src.sources
need_update=0
if [ ! -s "$src_list" ]; then
  entries=""
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    entries=$(awk 'BEGIN { RS = ""; ORS = "\n\n" } /Types: deb/ && /debian/ { sub(/Types: deb/, "Types: deb-src"); print }' \
      /etc/apt/sources.list.d/debian.sources)
  fi
  if [ -z "$entries" ] && [ -f /etc/apt/sources.list ]; then
    entries=$(awk '$1 == "deb" && /debian/ { o = $0; sub(/^deb[ \t]+/, "", o); if (o ~ /^\[/) sub(/^\[[^]]*\][ \t]+/, "", o);
                 split(o, f, /[ \t]+/); comps = ""; for (i = 3; i <= length(f); i++) comps = comps " " f[i];
                 printf "Types: deb-src\nURIs: %s\nSuites: %s\nComponents:%s\n\n", f[1], f[2], comps }' /etc/apt/sources.list)
  fi
  if [ -z "$entries" ]; then
    echo "orientlab web: no Debian 'deb' entry found in /etc/apt/sources.list.d/debian.sources or /etc/apt/sources.list;" \
         "add a deb-src entry for your Debian archive to $src_list" >&2
    exit 1
  fi
  printf '%s\n' "$entries" | "${sudo_cmd[@]}" tee "$src_list" >/dev/null
  need_update=1
fi
if [ ${#missing[@]} -gt 0 ] || [ "$need_update" -eq 1 ]; then
  echo "orientlab web: installing missing Debian packages: ${missing[*]:-none}" >&2
  "${sudo_cmd[@]}" apt-get update -qq >&2  # (stdout is the ImGui folder's name, for web.sh)
fi
if [ ${#missing[@]} -gt 0 ]; then
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if ! ls -d "$deps_dir"/imgui-*/ >/dev/null 2>&1; then
  mkdir -p "$deps_dir"
  (cd "$deps_dir" && apt-get source -qq imgui >/dev/null)
fi
ls -d "$deps_dir"/imgui-*/ | head -1
