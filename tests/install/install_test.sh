#!/usr/bin/env bash
# The installed program, as a lecturer gets it: `cmake --install` into a prefix, the prefix moved elsewhere,
# orientlab run from another folder. One case per ctest test; `setup` installs and moves (the fixture).
# Usage: install_test.sh CASE BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
case_name=$1 build=$2 src=$3 work=$4
moved=$work/moved
exe=$moved/bin/orientlab
elsewhere=$work/elsewhere

fail() { echo "install_test $case_name: $*" >&2; exit 1; }
unset ORIENTLAB_IMAGE_PLUGIN  # the installed folder alone must be enough

case "$case_name" in
  setup)
    rm -rf "$work"
    mkdir -p "$work" "$elsewhere"
    cmake --install "$build" --prefix "$work/staged" >/dev/null
    mv "$work/staged" "$moved"  # nothing may remember where it was installed
    [ -x "$exe" ] || fail "no $exe"
    ;;
  files)
    for f in bin/orientlab lib/orientlab/orientlab-image.so lib/orientlab/orientlab-gl.so share/applications/orientlab.desktop \
             share/icons/hicolor/256x256/apps/orientlab.png share/man/man1/orientlab.1.gz \
             share/bash-completion/completions/orientlab share/orientlab/scenes/lecture_z90_quat.json \
             share/doc/orientlab/copyright share/doc/orientlab/changelog.gz; do
      [ -s "$moved/$f" ] || fail "missing or empty: $f"
    done
    # The icon is square and the size its folder names (rendered by orientlab itself).
    size=$(identify -format '%wx%h' "$moved/share/icons/hicolor/256x256/apps/orientlab.png")
    [ "$size" = 256x256 ] || fail "the 256x256 icon is $size"
    # The man page has a section per sub-command, from their --help texts.
    for sub in convert interpolate integrate compare compose rotate inverse between mean align render golden window; do
      zgrep -q "^\.SS $sub\$" "$moved/share/man/man1/orientlab.1.gz" || fail "man page has no section for $sub"
    done
    man -l "$moved/share/man/man1/orientlab.1.gz" 2>&1 >/dev/null | grep . && fail "man reports problems" || true
    grep -q '^Exec=orientlab$' "$moved/share/applications/orientlab.desktop" || fail "desktop entry runs something else"
    ;;
  version)
    cd "$elsewhere"
    out=$("$exe" --version)
    [[ "$out" =~ ^orientlab\ [0-9]+\.[0-9]+\.[0-9]+\ \(commit\ [^\)]+\)$ ]] || fail "unexpected --version: $out"
    want=$(git -C "$src" rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
    [[ "$out" == *"$want"* ]] || fail "--version names no commit $want: $out"
    ;;
  convert)
    cd "$elsewhere"
    out=$("$exe" convert --from axis-angle --to quat --degrees 0 0 1 90)
    [ "$out" = "0.70710678118654757 0 0 0.70710678118654757" ] || fail "convert printed: $out"
    ;;
  render)
    # The installed scenes against the repository's goldens; the user OBJ scene finds its installed mesh.
    cd "$elsewhere"
    "$exe" golden check --scenes "$moved/share/orientlab/scenes" --golden "$src/tests/golden" \
      --report "$work/report" lecture_z90_quat gimbal_ZYX_lock mesh_user_obj interp_slerp_050 \
      || fail "golden check of the installed program failed"
    rm -f z90.png
    "$exe" render --scene "$moved/share/orientlab/scenes/lecture_z90_quat.json" --out z90.png >/dev/null
    [ "$(identify -format '%wx%h' z90.png)" = 480x360 ] || fail "render wrote no 480x360 PNG"
    ;;
  window)
    cd "$elsewhere"
    command -v xvfb-run >/dev/null || { echo "no xvfb-run: skipped"; exit 77; }
    rm -f quit.png
    xvfb-run -a -s '-screen 0 1280x720x24' "$exe" --no-settings --quit-after-frames 3 --screenshot-on-quit quit.png \
      >/dev/null || fail "the installed window did not open and quit cleanly"
    [ "$(identify -format '%wx%h' quit.png)" = 1280x720 ] || fail "the window's last frame is not 1280x720"
    ;;
  completion)
    # The generated completion offers the sub-commands, their options and the REP names.
    # shellcheck disable=SC1091
    source "$moved/share/bash-completion/completions/orientlab"
    complete_words() { COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); COMPREPLY=(); _orientlab; echo "${COMPREPLY[*]}"; }
    [[ " $(complete_words orientlab con) " == *" convert "* ]] || fail "no sub-command convert"
    [[ " $(complete_words orientlab "") " == *" golden "* ]] || fail "no sub-command golden"
    [[ " $(complete_words orientlab convert --f) " == *" --from "* ]] || fail "no option --from"
    reps=" $(complete_words orientlab convert --from "") "
    for r in quat quat-xyzw matrix axis-angle rotvec euler-ZYX euler-zxz; do
      [[ "$reps" == *" $r "* ]] || fail "no REP $r after --from: $reps"
    done
    [[ " $(complete_words orientlab render --backend "") " == *" egl "* ]] || fail "no backend egl"
    ;;
  *) fail "unknown case" ;;
esac
