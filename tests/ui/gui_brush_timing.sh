#!/usr/bin/env bash
# The brush's speed in the real editor (issue 29: while a stroke is drawn, >= 30 fps and <= 50 ms from a mouse
# move to the stroke on screen at 1025^2, >= 20 fps at 4097^2, on lavapipe): one 60-move raise stroke by real X11
# input (a move a frame) over fBm hills seen from above, at each size; prints the editor's own figures
# ("orogen: brush: ... fps ... move to screen mean ... max ..."). The fps is over the frames presented while the
# stroke was drawn; move to screen runs from the start of the frame that took a mouse move to the end of the
# present that shows it (an event that arrives mid-frame also waits for that frame to end).
# Fails only below loose floors (a shared machine), so the figures are for reading:
#   [NO_VALIDATION=1] [SETTLE=FRAMES] [GROW=N] [NODE=paint] gui_brush_timing.sh OROGEN OUT_DIR [SIZES...]
# (default sizes: 1025 4097). NODE=paint: a paint node's stroke instead (the live view tints the terrain by its mask).
# GROW=N presses `]` N times first: the radius x 1.25^N. GROW=10 is the quarter-map case: 300 m -> 2.8 km, over a
# quarter of the 10 km map (about 5 M samples under the brush at 4097^2, 330 k at 1025^2), where the live view
# previews at a stride (ui/brush_stroke.hpp). Each size starts from the default brush (a fresh editor.ini).
set -u
BIN=$1 OUT=$2
shift 2
SIZES=${*:-1025 4097}
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
# NO_VALIDATION=1: the figures without the validation layer (what a user's editor runs with).
[ -z "${NO_VALIDATION:-}" ] || unset OROGEN_VALIDATION
fail() { echo "gui_brush_timing: FAIL: $*"; exit 1; }
moves=""
# Across the middle of the 3D view (view 395,19 1205x503 at 1600x900, the graph below it).
for i in $(seq 0 59); do moves="$moves move $((820 + i * 6)) $((260 + (i % 7) * 3));"; done
# The start-up pictures first (the live view needs the fine picture on screen), then the stroke.
settle=$(printf 'wait; %.0s' $(seq "${SETTLE:-150}"))
grow=""
for i in $(seq 1 "${GROW:-0}"); do grow="$grow key bracketright; wait;"; done
steps="move 820 260; $settle $grow down 1; $moves up 1; wait; wait"
for n in $SIZES; do
  rm -rf "$OUT/config"  # the brush radius is kept in editor.ini: each size grows it from the default
  cat >"$OUT/p$n.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="2">
  <terrain width="$n" height="$n" size-m="10000" max-height-m="2000" seed="7"/>
  <node id="hills" type="fbm" name="Hills" enabled="true"/>
  <node id="shape" type="${NODE:-sculpt}" name="Shape" enabled="true"/>
  <view><camera yaw="0" pitch="60" distance="0"/></view>
</orogen-project>
XML
  OROGEN_TEST_INPUT="$steps" timeout 240 xvfb-run -a -s "-screen 0 1600x900x24" "$BIN" "$OUT/p$n.xml" --frames 3 \
    --window-width 1600 --window-height 900 >"$OUT/log$n.txt" 2>&1 || { tail -5 "$OUT/log$n.txt"; fail "$n: orogen failed"; }
  ! grep -q '^vulkan:' "$OUT/log$n.txt" || fail "$n: validation messages"
  line=$(sed -n 's/^orogen: brush: //p' "$OUT/log$n.txt")
  [ -n "$line" ] || fail "$n: no brush report (no stroke?)"
  echo "$n^2: $line ($(sed -n 's/^orogen: strokes shape \([a-z]* r=[0-9.]*\).*/\1 m/p' "$OUT/log$n.txt"))"
  fps=$(sed -n 's/.* \([0-9.]*\) fps .*/\1/p' <<<"$line")
  awk -v f="$fps" 'BEGIN { exit !(f >= 5) }' || fail "$n: $fps fps while stroking"
done
echo "gui_brush_timing: ok"
