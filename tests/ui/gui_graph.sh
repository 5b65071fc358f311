#!/usr/bin/env bash
# GUI graph canvas test: the real editor under Xvfb on lavapipe with validation on, driven by real X11 input
# (OROGEN_TEST_INPUT, see gui_camera.sh), on a copy of tests/ui/data/graph_edit.xml (Hills -> Out). The
# canvas is the split below the 3D view (1600x900: x 395..1600, y 527..865; framed with the Output box right of Out:
# Hills' box at about 715,637, Out's at 935,637, both at zoom 1; their height outputs at 875,667 and 1095,667, Out's input at 935,667). Each
# run ends with Ctrl+S, so the project file says what the canvas did.
#   add: a right-click on empty canvas, "terrace" typed into the menu's search, Enter: a Terracing node
#     where the menu opened (its input at 815,807, its output at 975,807), before Out in the order;
#     dragging Hills' output to its input and its output onto Out's input links Hills -> Terracing -> Out:
#     three undo steps, and the saved project's terrain (orogen generate) differs from the original's;
#   refuse: then Out's output dragged onto Hills' input (a cycle) and Terracing's output onto Hills' output
#     (output to output) change nothing; dragging Out's input link off to empty space unlinks it (one
#     step); Ctrl+D duplicates the selected Terracing (keeping its input: terrace-2 reads hills);
#   move: dragging Hills' header moves it on the grid, one undo step, saved in the file; so does the Output box;
#   delete: a box drawn from empty space over Hills selects it, Delete removes it: Out has no input left.
#   gui_graph.sh OROGEN OUT_DIR
set -u
BIN=$1 OUT=$2
DATA=$(cd "$(dirname "$0")/data" && pwd)
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_graph: FAIL: $*"; exit 1; }
# run NAME STEPS: the editor on OUT/NAME.xml (a fresh copy), the log in OUT/NAME.txt; prints the undo steps
run() {
  cp "$DATA/graph_edit.xml" "$OUT/$1.xml"
  OROGEN_TEST_INPUT="$2" timeout 120 xvfb-run -a -s "-screen 0 1600x900x24" "$BIN" "$OUT/$1.xml" --frames 3 \
    --window-width 1600 --window-height 900 --screenshot "$OUT/$1.png" >"$OUT/$1.txt" 2>&1 ||
    { cat "$OUT/$1.txt"; fail "$1: orogen failed"; }
  ! grep -q '^vulkan:' "$OUT/$1.txt" || { cat "$OUT/$1.txt"; fail "$1: validation messages"; }
  sed -n 's/^orogen: editor ran .* undo steps \([0-9]*\);.*$/\1/p' "$OUT/$1.txt"
}
# node FILE ID: the node's <node ...> line
node() { grep "<node id=\"$2\"" "$1"; }
input_of() { node "$1" "$2" | sed -n 's/.* input="\([^"]*\)".*/\1/p'; }

add="move 810 780; wait; down 3; up 3; wait; wait; type terrace; key Return; wait; wait"
link1="move 875 667; wait; down 1; move 850 720; move 815 800; move 815 807; wait; up 1; wait"
link2="move 975 807; wait; down 1; move 950 740; move 935 667; wait; up 1; wait"
save="wait; ctrl s; wait; wait"

steps=$(run add "$add; $link1; $link2; $save")
echo "add: undo steps $steps; $(grep '<node' "$OUT/add.xml" | tr -s ' ' | tr '\n' ' ')"
[ "$steps" = 3 ] || fail "add: want 3 undo steps (add, link, link), got '$steps'"
node "$OUT/add.xml" terrace | grep -q 'type="terrace"' || fail "add: no terrace node saved"
[ "$(input_of "$OUT/add.xml" terrace)" = hills ] || fail "add: Terracing should read Hills"
[ "$(input_of "$OUT/add.xml" out)" = terrace ] || fail "add: Out should read Terracing"
order=$(grep -o '<node id="[a-z0-9-]*"' "$OUT/add.xml" | cut -d'"' -f2 | tr '\n' ' ')
[ "$order" = "hills out terrace " ] || fail "add: the new node goes at the end of the order: order $order"
grep -q '<output input="out"' "$OUT/add.xml" || fail "add: the terrain output should stay Out (issue 27)"
"$BIN" generate "$DATA/graph_edit.xml" -o "$OUT/before.r16" >/dev/null 2>&1 || fail "generate the original"
"$BIN" generate "$OUT/add.xml" -o "$OUT/after.r16" >/dev/null 2>&1 || fail "generate the edited project"
! cmp -s "$OUT/before.r16" "$OUT/after.r16" || fail "add: the terrain did not change"
echo "add: the saved project's terrain differs from the original's"

cycle="move 1095 667; wait; down 1; move 910 600; move 715 667; wait; up 1; wait"
outout="move 975 807; wait; down 1; move 910 700; move 875 667; wait; up 1; wait"
detach="move 935 667; wait; down 1; move 1010 560; move 1060 550; wait; up 1; wait"
dup="ctrl d; wait"
steps=$(run refuse "$add; $link1; $link2; $cycle; $outout; $detach; $dup; $save")
echo "refuse: undo steps $steps; $(grep '<node' "$OUT/refuse.xml" | tr -s ' ' | tr '\n' ' ')"
[ "$steps" = 5 ] || fail "refuse: want 5 undo steps (3, the unlink, the duplicate), got '$steps'"
[ -z "$(input_of "$OUT/refuse.xml" hills)" ] || fail "refuse: the cycle was linked"
[ "$(input_of "$OUT/refuse.xml" terrace)" = hills ] || fail "refuse: Terracing lost its input"
[ -z "$(input_of "$OUT/refuse.xml" out)" ] || fail "refuse: the link dragged off Out's input is still there"
[ "$(input_of "$OUT/refuse.xml" terrace-2)" = hills ] || fail "refuse: Ctrl+D should copy Terracing with its input"

# move: Hills dragged by its header 60 px right and 40 px down (snapped to the 20-unit grid at zoom 1): one
# undo step for the whole drag, and the new position in the saved file.
drag="move 760 645; wait; down 1; move 770 650; move 790 660; move 810 672; move 820 685; wait; up 1; wait"
steps=$(run move "$drag; $save")
echo "move: undo steps $steps; $(node "$OUT/move.xml" hills | tr -s ' ')"
[ "$steps" = 1 ] || fail "move: want 1 undo step for the drag, got '$steps'"
node "$OUT/move.xml" hills | grep -q 'x="60" y="40"' || fail "move: Hills should be saved at x=60 y=40"

# output: the Output box (right of Out, at canvas 440,0) dragged by its header 40 px right and 60 px down: one
# undo step, its position in the saved <output> element.
odrag="move 1175 645; wait; down 1; move 1185 655; move 1200 680; move 1215 705; wait; up 1; wait"
steps=$(run output "$odrag; $save")
echo "output: undo steps $steps; $(grep '<output' "$OUT/output.xml" | tr -s ' ')"
[ "$steps" = 1 ] || fail "output: want 1 undo step for the drag, got '$steps'"
grep -q '<output input="out" x="480" y="60"' "$OUT/output.xml" || fail "output: the Output box should be saved at x=480 y=60"

box="move 610 600; wait; down 1; move 670 650; move 790 700; wait; up 1; wait; key Delete; wait"
steps=$(run delete "$box; $save")
echo "delete: undo steps $steps; $(grep '<node' "$OUT/delete.xml" | tr -s ' ' | tr '\n' ' ')"
[ "$steps" = 1 ] || fail "delete: want 1 undo step, got '$steps'"
! node "$OUT/delete.xml" hills >/dev/null || fail "delete: Hills is still there"
[ -z "$(input_of "$OUT/delete.xml" out)" ] || fail "delete: Out still reads the deleted node"
echo "gui_graph: ok"
