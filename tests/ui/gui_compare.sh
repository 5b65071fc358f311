#!/usr/bin/env bash
# GUI comparison test: the real editor under Xvfb on lavapipe with validation on, driven by real X11 input
# (OROGEN_TEST_INPUT, see gui_camera.sh). The project is fbm at 257^2 saved by `orogen generate`; the editor opens it
# and, in most runs, edits fbm.octaves to 3 (--edit), so View > Compare... starts with A = the saved file and
# B = the current (edited) terrain. Each run ends with a screenshot and the comparison's state on stderr
# ("orogen: compare MODE, A ..., B ...: mean ... m, ...").
#   zero        Compare without the edit: the difference view, every statistic is 0, the legend's bar is the
#               red-white-blue ramp, the terrain is painted white (grey in the light, unlike the palette);
#   difference  the same with the edit: the statistics are not zero and against `zero` (the same geometry and
#               light) parts of the terrain are redder and parts bluer;
#   history     A = history entry #1 (the terrain as opened) against the edit: the same statistics as `difference`;
#   side        Side by side, then Compare: the second viewport is on, both halves show a terrain and differ;
#   orbit       side by side and a left-drag of (100, 40) px in the right half: the one camera orbits to yaw -75
#               pitch 47 (as gui_camera.sh), and the left half moved too (its pixels differ from `side`'s);
#   exit        Compare, then Exit: "compare off", the second viewport gone, no legend, the palette's colours back;
#   bonly/aonly B only is the same picture as `exit` (the current terrain in the normal view), A only is not.
#   gui_compare.sh OROGEN GUI_COMPARE_CHECK OUT_DIR
set -u
BIN=$1 CHECK=$2 OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_compare: FAIL: $*"; exit 1; }
"$BIN" generate --preset fbm --size 257 --save-project "$OUT/p.xml" >/dev/null 2>&1 || fail "cannot write the project"
# Layout at 1600x900, scale 1 (ui/editor_layout.hpp): the sidebar is 390 px wide and its splitter 5, the menu
# bar 19 px high; the view is x 395..1600, y 19..522, the graph canvas below it. The Compare window sits at the
# view's top left + 10 (panel_compare.cpp); the legend at 120 px from the view's right edge, 60 px below its
# top, 22 x 240 (kLegend* in panels_internal.hpp).
TERRAIN="900 250 1100 400"  # inside the fitted terrain, right of the Compare window
LEGEND="1480 79 22 240"
open_compare="move 113 10; down 1; up 1; wait; wait; move 140 50; wait; down 1; up 1; wait; wait"
press_compare="move 435 134; wait; down 1; up 1; wait; wait"
side_by_side="move 418 157; wait; down 1; up 1; wait"
press_exit="move 532 134; wait; down 1; up 1; wait; wait"
away="move 1000 860; wait"
# run NAME EDIT STEPS: the log in OUT/NAME.txt, the screenshot OUT/NAME.png; prints the "orogen: compare" line
run() {
  local edit=()
  [ "$2" = edit ] && edit=(--edit fbm.octaves=3)
  OROGEN_TEST_INPUT="$3" timeout 180 xvfb-run -a -s "-screen 0 1600x900x24" "$BIN" "$OUT/p.xml" "${edit[@]}" --frames 3 \
    --window-width 1600 --window-height 900 --screenshot "$OUT/$1.png" >"$OUT/$1.txt" 2>&1 ||
    { cat "$OUT/$1.txt"; fail "$1: orogen failed"; }
  ! grep -q '^vulkan:' "$OUT/$1.txt" || { cat "$OUT/$1.txt"; fail "$1: validation messages"; }
  grep '^orogen: compare' "$OUT/$1.txt"
}
stat() { sed -n "s/.* $2 \([-0-9.]*\) m.*/\1/p" <<<"$1"; }

c=$(run zero none "$open_compare; $press_compare; $away")
echo "zero: $c"
grep -q '^orogen: compare Difference, A p.xml, B Current: .*second view off$' <<<"$c" || fail "zero: not in the difference view"
for k in mean max min rmse; do [ "$(stat "$c" $k)" = 0.0000 ] || fail "zero: $k is $(stat "$c" $k), expected 0"; done
"$CHECK" legend "$OUT/zero.png" $LEGEND || fail "zero: legend"
"$CHECK" saturation "$OUT/zero.png" $TERRAIN 0 25 || fail "zero: a zero difference is not painted white"

c=$(run difference edit "$open_compare; $press_compare; $away")
echo "difference: $c"
grep -q '^orogen: compare Difference, A p.xml, B Current \*: .*second view off$' <<<"$c" || fail "difference: not in the difference view"
[ "$(stat "$c" rmse)" != 0.0000 ] || fail "difference: the edit gave a zero difference"
"$CHECK" legend "$OUT/difference.png" $LEGEND || fail "difference: legend"
"$CHECK" tinted "$OUT/difference.png" "$OUT/zero.png" $TERRAIN 0.03 || fail "difference: the terrain is not coloured by B - A"

# History (branch history's TerrainHistory): entry #1 is the opened terrain, #2 the edited one. A = History, the
# combo's second row (#1, newest first), against the current terrain: the same numbers as the saved file gave.
pick_entry1="wait; wait; wait; wait; wait; wait; wait; wait; move 635 65; wait; down 1; up 1; wait; move 600 88; wait; down 1; up 1; wait; move 484 130; wait; down 1; up 1; wait"
rm -rf "$OUT/p.history"  # the runs above recorded theirs beside the project
h=$(run history edit "$open_compare; $pick_entry1; $press_compare; $away")
echo "history: $h"
grep -q '^orogen: compare Difference, A History #1 [0-9:]*, B Current \*: ' <<<"$h" || fail "history: A is not history entry #1"
[ "${h#*: mean}" = "${c#*: mean}" ] || fail "history: entry #1 against the edit differs from the saved file against it"

c=$(run side edit "$open_compare; $side_by_side; $press_compare; $away")
echo "side: $c"
grep -q '^orogen: compare Side by side, .*second view on$' <<<"$c" || fail "side: not side by side with a second view"
"$CHECK" halves "$OUT/side.png" 390 300 1600 869 || fail "side: halves"

orbit="move 1300 450; down 1; move 1350 470; move 1400 490; up 1; wait"
c=$(run orbit edit "$open_compare; $side_by_side; $press_compare; $orbit; $away")
echo "orbit: $c"
cam=$(sed -n 's/^orogen: camera yaw \([-0-9.]*\) pitch \([-0-9.]*\) .*/\1 \2/p' "$OUT/orbit.txt")
echo "orbit: camera $cam"
[ "$cam" = "-75.00 47.00" ] || fail "orbit: want yaw -75.00 pitch 47.00 from the drag in the right half"
"$CHECK" halves "$OUT/orbit.png" 390 300 1600 869 || fail "orbit: halves"
"$CHECK" moved "$OUT/orbit.png" "$OUT/side.png" 390 300 990 869 || fail "orbit: the left half did not follow the camera"

c=$(run exit edit "$open_compare; $press_compare; $press_exit; $away")
echo "exit: $c"
[ "$c" = "orogen: compare off, second view off" ] || fail "exit: still comparing"
! "$CHECK" legend "$OUT/exit.png" $LEGEND >/dev/null || fail "exit: the legend is still drawn"
"$CHECK" saturation "$OUT/exit.png" $TERRAIN 28 255 || fail "exit: the terrain is not in the palette's colours again"
# A only and B only: B (the current terrain) alone is the normal view of it (`exit`); A (the saved file) is not.
c=$(run bonly edit "$open_compare; move 708 157; wait; down 1; up 1; wait; $press_compare; $away")
echo "bonly: $c"
grep -q '^orogen: compare B only, .*second view off$' <<<"$c" || fail "bonly: not B only"
"$CHECK" same "$OUT/bonly.png" "$OUT/exit.png" $TERRAIN || fail "bonly: B only is not the current terrain's view"
c=$(run aonly edit "$open_compare; move 634 157; wait; down 1; up 1; wait; $press_compare; $away")
echo "aonly: $c"
grep -q '^orogen: compare A only, .*second view off$' <<<"$c" || fail "aonly: not A only"
"$CHECK" moved "$OUT/aonly.png" "$OUT/exit.png" $TERRAIN || fail "aonly: A only shows the current terrain"
echo "gui_compare: ok"
