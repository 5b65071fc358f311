#!/usr/bin/env bash
# GUI path-editing test: the real editor under Xvfb on lavapipe with validation on, driven by real X11 input
# (OROGEN_TEST_INPUT, see gui_camera.sh), on tests/ui/data/path_edit.xml: a slope seen from straight above
# whose selected `path` node has no points. Each run prints the path's points at exit ("orogen: path ID
# points TEXT").
#   three clicks on the view add three points, in click order (each click extends the path at its end);
#   dragging the middle handle moves only that point, as one undo step;
#   Ctrl+Z after the drag gives the three clicked points back exactly, and a second Ctrl+Z removes the last
#   click (each click is its own step).
#   gui_path_edit.sh OROGEN OUT_DIR
set -u
BIN=$1 OUT=$2
DATA=$(cd "$(dirname "$0")/data" && pwd)
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_path_edit: FAIL: $*"; exit 1; }
# run NAME STEPS: prints the trail's points text
run() {
  gui_scripted "$1" "$DATA/path_edit.xml" "$2"
  sed -n 's/^orogen: path trail points \(.*\)$/\1/p' "$OUT/$1.txt"
}
npoints() { awk -F', ' '{ print NF }' <<<"$1"; }
point() { awk -F', ' -v i="$2" '{ print $i }' <<<"$1"; }
# Each click waits a few frames, so two clicks are never one double-click's halves for the slow ones.
clicks="move 900 450; wait; down 1; up 1; wait; wait; wait; move 1000 380; wait; down 1; up 1; wait; wait; wait;"
clicks="$clicks move 1120 500; wait; down 1; up 1; wait; wait; wait"
drag="move 1000 380; wait; wait; down 1; move 1000 360; move 1000 330; move 1000 300; up 1; wait; wait"
a=$(run clicks "$clicks; wait")
echo "three clicks: $a"
[ "$(npoints "$a")" = 3 ] || fail "want 3 points, got '$a'"
awk -F'[ ,]+' '{ for (i = 1; i <= NF; ++i) if ($i < 0 || $i > 2000) exit 1 }' <<<"$a" || fail "a point lies off the 2 km terrain: $a"
read -r x1 y1 <<<"$(point "$a" 1)"; read -r x2 y2 <<<"$(point "$a" 2)"; read -r x3 y3 <<<"$(point "$a" 3)"
# The clicks went right, then further right: screen right is east in this view, so x grows in click order.
awk -v a="$x1" -v b="$x2" -v c="$x3" 'BEGIN { exit !(a < b && b < c) }' || fail "points not in click order: $a"
b=$(run drag "$clicks; $drag; wait")
echo "after the drag: $b"
[ "$(npoints "$b")" = 3 ] || fail "the drag changed the number of points: '$b'"
[ "$(point "$b" 1)" = "$(point "$a" 1)" ] && [ "$(point "$b" 3)" = "$(point "$a" 3)" ] || fail "the drag moved another point"
read -r dx2 dy2 <<<"$(point "$b" 2)"
awk -v y="$y2" -v d="$dy2" 'BEGIN { exit !((y - d) > 50 || (d - y) > 50) }' || fail "the dragged point moved less than 50 m: $y2 -> $dy2"
c=$(run undo "$clicks; $drag; ctrl z; wait; wait")
echo "drag undone: $c"
[ "$c" = "$a" ] || fail "Ctrl+Z after the drag should give the clicked points back: '$c' vs '$a'"
e=$(run undo2 "$clicks; $drag; ctrl z; wait; ctrl z; wait; wait")
echo "and one click undone: $e"
[ "$e" = "$(point "$a" 1), $(point "$a" 2)" ] || fail "a second Ctrl+Z should remove the last click: '$e'"
echo "gui_path_edit: ok"
