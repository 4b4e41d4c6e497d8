#!/bin/bash
# The previewer's frame rate (a benchmark, not a test): 1280x720 window, panels open, LAM
# shadows, under a private Xvfb (llvmpipe here). Per scene it measures, from the viewer's
# --stats-file frame log:
#   orbit     the camera orbiting continuously (left drag), LAM complete; adaptive resolution on
#   orbit-full  the same at full resolution (--set adaptive-resolution=false)
#   slider    the "light samples" slider dragged back and forth: every frame restarts the
#             precompute and rebuilds progressively (the rebuild budget per frame)
#   idle      nothing changes: the last image and the panels are drawn again
# Usage: tests/ui/fps_bench.sh [scene.json ...]   (default: scenes/default.json scenes/boxes.json)
#   PHASES="orbit slider" runs only those phases (default: all four); PENUMBRA=binary picks the
#   build, so two builds compare side by side in interleaved calls.
# Needs xvfb-run, xdotool, python3. Prints per scene and phase the frame intervals (count x
# median) over all frames, the frames that drew the 3-D view with a complete LAM, the frames
# that rebuilt it, and the idle ones (no input arrived in the frame: nothing changed), each with
# the median parts: CPU time in the precompute and in submitting the render, the swap (where
# llvmpipe rasterizes what was queued), and the 3-D view's width (adaptive resolution).
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${PENUMBRA:-build/penumbra}
SECONDS_PER_PHASE=${SECONDS_PER_PHASE:-8}
scenes=("$@")
[ ${#scenes[@]} -eq 0 ] && scenes=(scenes/default.json scenes/boxes.json)
work=$(mktemp -d /tmp/penumbra-fps-XXXXXX)
trap 'rm -rf "$work"' EXIT

# One phase in its own X server: prints "<scene> <phase> <frames> <median ms> <fps> <p90 ms>".
phase() {
  local scene=$1 name=$2 extra=$3
  cat >"$work/drive.sh" <<EOF
#!/bin/bash
set -u
export XDG_CONFIG_HOME="$work/config"
stats="$work/stats.json"
rm -f "\$stats"
"$BIN" view "$scene" --width 1280 --height 720 --no-settings $extra --stats-file "\$stats" >"$work/log.txt" 2>&1 &
pid=\$!
wid=\$(timeout 60 xdotool search --sync --name '^penumbra' | head -1)
xdotool mousemove --window \$wid 1270 710
jq() { python3 -c "import json,sys; j=json.load(open('\$stats')); print(\$1)" 2>/dev/null || echo ""; }
for i in \$(seq 600); do [ "\$(jq "j['lam'] and j['lam']['complete']")" = "True" ] && break; sleep 0.1; done
sleep 1
start=\$(jq "j['frames']")
end_at=\$((SECONDS + $SECONDS_PER_PHASE))
case "$name" in
  orbit*)
    xdotool mousemove --window \$wid 800 500 mousedown 1
    x=800
    while [ \$SECONDS -lt \$end_at ]; do
      for dx in 4 4 4 4 4 -4 -4 -4 -4 -4; do x=\$((x + dx)); xdotool mousemove --window \$wid \$x 500; sleep 0.02; done
    done
    xdotool mouseup 1 ;;
  slider)
    rect=\$(jq "' '.join(str(int(v)) for v in j['widgets']['light samples'])")
    set -- \$rect
    y=\$((\$2 + \$4 / 2)); x0=\$((\$1 + \$3 * 55 / 100)); x1=\$((\$1 + \$3 * 75 / 100)); x=\$x0; step=3
    xdotool mousemove --window \$wid \$x \$y mousedown 1
    while [ \$SECONDS -lt \$end_at ]; do
      x=\$((x + step)); [ \$x -ge \$x1 ] && step=-3; [ \$x -le \$x0 ] && step=3
      xdotool mousemove --window \$wid \$x \$y; sleep 0.02
    done
    xdotool mouseup 1 ;;
  idle) sleep $SECONDS_PER_PHASE ;;
esac
sleep 0.7
python3 - "\$stats" "\$start" "$scene" "$name" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); start = int(sys.argv[2])
r = j['recent']; n = len(r['ms']); first = r['last_frame'] - n + 1
rows = list(zip(r['ms'], r['kind'], r['precompute_ms'], r['render_ms'], r['swap_ms'], r['render_width']))
sel = [row for i, row in enumerate(rows) if first + i > start]
def med(v):
    v = sorted(v)
    return v[len(v) // 2] if v else 0.0
def stat(kinds):
    f = [row for row in sel if row[1] in kinds]
    if not f:
        return "-"
    m = med([x[0] for x in f])
    w = med([x[5] for x in f if x[5] > 0])
    total = sum(x[0] for x in f)
    return (f"{len(f)} frames, median {m:.1f} ms ({1000 / m:.1f} fps), mean {1000 * len(f) / total:.1f} fps, "
            f"max {max(x[0] for x in f):.0f} ms [rebuild {med([x[2] for x in f]):.1f}, "
            f"render {med([x[3] for x in f]):.1f}, swap {med([x[4] for x in f]):.1f} ms; width {w:.0f}]")
print(f"{sys.argv[3]} {sys.argv[4]}: all {stat('rmi')}")
print(f"    drawn {stat('m')}\n    rebuilding {stat('r')}\n    idle {stat('i')}")
PY
xdotool key Escape
wait \$pid
EOF
  chmod +x "$work/drive.sh"
  xvfb-run -a -s "-screen 0 1280x800x24" "$work/drive.sh"
}

echo "penumbra view, 1280x720, panels open, LAM N=64 512^2 (defaults); $(nproc) CPU cores"
PHASES=${PHASES:-orbit orbit-full slider idle}
wanted() { [[ " $PHASES " == *" $1 "* ]]; }
for s in "${scenes[@]}"; do
  if wanted orbit; then phase "$s" orbit ""; fi
  if wanted orbit-full; then phase "$s" orbit-full "--set adaptive-resolution=false"; fi
  if wanted slider; then phase "$s" slider ""; fi
  if wanted idle; then phase "$s" idle ""; fi
done
