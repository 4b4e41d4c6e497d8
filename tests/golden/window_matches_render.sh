#!/bin/sh
# The previewer shows what `render` writes: the window's screenshot (`view --screenshot`, under a
# private Xvfb) and the headless PNG of the same scene and settings must be bit-identical,
# coverage (A) included. Exit 77 (skipped) without xvfb-run.
# usage: window_matches_render.sh PENUMBRA OUTDIR SCENE [shadow flags...]
set -u
penumbra=$1 dir=$2 scene=$3
shift 3
# Exit 77 is ctest's SKIP_RETURN_CODE here: reported as skipped, with this line in its output.
for tool in xvfb-run Xvfb xauth; do
  command -v "$tool" >/dev/null || { echo "window_matches_render.sh: skipped: $tool is not installed" >&2; exit 77; }
done
mkdir -p "$dir" || exit 1
"$penumbra" render "$scene" --width 160 --height 120 "$@" --out "$dir/headless.png" >/dev/null || exit 1
rm -f "$dir/window.png"
xvfb-run -a "$penumbra" view "$scene" --no-settings --width 160 --height 120 "$@" \
  --quit-after-frames 10 --screenshot "$dir/window.png" >/dev/null 2>&1 || exit 1
"$penumbra" compare "$dir/headless.png" "$dir/window.png" --max-diff 0 --channel R,G,B,A
