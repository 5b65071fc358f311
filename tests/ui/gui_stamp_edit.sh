#!/usr/bin/env bash
# GUI stamp-handle test: the real editor under Xvfb on lavapipe with validation on, driven by real X11 input
# (OROGEN_TEST_INPUT, see gui_camera.sh), on tests/ui/data/stamp_edit.xml: a slope seen from straight above
# whose selected `stamp` node (x 1000, y 1000, rotation 0) shows its handle. Each run prints the stamp at exit
# ("orogen: stamp ID x X y Y rotation R") and where its centre and knob handles were drawn, which aims the drags
# (so the test follows the editor's layout).
#   dragging the centre 120 px right moves the stamp east (screen right is east in this view), not south;
#   dragging the knob to straight below the centre turns it to 90° (south);
#   Ctrl+Z after both drags undoes only the turn (one step per drag); a second Ctrl+Z the move, exactly.
#   gui_stamp_edit.sh OROGEN OUT_DIR
set -u
BIN=$1 OUT=$2
DATA=$(cd "$(dirname "$0")/data" && pwd)
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_stamp_edit: FAIL: $*"; exit 1; }
# run NAME STEPS: prints "X Y ROTATION" of the stamp at exit; the handle's place goes to $OUT/NAME.handle
run() {
  gui_scripted "$1" "$DATA/stamp_edit.xml" "$2"
  sed -n 's/^orogen: stamp handle centre \(.*\) \(.*\) knob \(.*\) \(.*\)$/\1 \2 \3 \4/p' "$OUT/$1.txt" >"$OUT/$1.handle"
  sed -n 's/^orogen: stamp rock x \(.*\) y \(.*\) rotation \(.*\)$/\1 \2 \3/p' "$OUT/$1.txt"
}
near() { awk -v a="$1" -v b="$2" -v d="$3" 'BEGIN { exit !(a - b <= d && b - a <= d) }'; }
start=$(run probe "wait; wait")
[ "$start" = "1000 1000 0" ] || fail "the project's stamp should be at 1000 1000 0, got '$start'"
read -r cx cy kx ky <"$OUT/probe.handle" || fail "no handle drawn for the selected stamp"
echo "handle: centre $cx,$cy knob $kx,$ky"
awk -v a="$kx" -v b="$cx" 'BEGIN { exit !(a > b + 20) }' || fail "the knob should be east of the centre (rotation 0)"
r=$((kx - cx))  # the knob's distance on screen: 1.25 x the half size
move="move $cx $cy; wait; wait; down 1; move $((cx + 40)) $cy; move $((cx + 80)) $cy; move $((cx + 120)) $cy; up 1; wait; wait"
turn="move $((cx + 120 + r)) $cy; wait; wait; down 1; move $((cx + 120 + r / 2)) $((cy + r / 2)); move $((cx + 120)) $((cy + r)); up 1; wait; wait"
read -r x y rot <<<"$(run move "$move")"
echo "after the centre drag: x $x y $y rotation $rot"
awk -v x="$x" 'BEGIN { exit !(x > 1150) }' || fail "the centre drag should move the stamp east by ~300 m: x $x"
near "$y" 1000 15 || fail "the centre drag should keep y: $y"
[ "$rot" = 0 ] || fail "the centre drag turned the stamp: $rot"
read -r x2 y2 rot2 <<<"$(run turn "$move; $turn")"
echo "after the knob drag: x $x2 y $y2 rotation $rot2"
[ "$x2 $y2" = "$x $y" ] || fail "the knob drag moved the stamp: $x2 $y2 vs $x $y"
near "$rot2" 90 5 || fail "the knob dragged below the centre should turn it to ~90 (south): $rot2"
u1=$(run undo "$move; $turn; ctrl z; wait; wait")
echo "one Ctrl+Z: $u1"
[ "$u1" = "$x $y 0" ] || fail "Ctrl+Z after both drags should undo the turn only: '$u1' vs '$x $y 0'"
u2=$(run undo2 "$move; $turn; ctrl z; wait; ctrl z; wait; wait")
echo "two: $u2"
[ "$u2" = "1000 1000 0" ] || fail "a second Ctrl+Z should undo the move: '$u2'"
echo "gui_stamp_edit: ok"
