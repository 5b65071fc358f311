#!/usr/bin/env bash
# GUI brush test (issue 29, items 4 and 6): the real editor under Xvfb on lavapipe with validation on, driven by
# real X11 input (OROGEN_TEST_INPUT, see gui_camera.sh), on tests/ui/data/brush_edit.xml: hills seen from
# straight above whose selected `sculpt` node has no strokes. Each run prints the node's strokes at exit
# ("orogen: strokes ID TEXT") and the brush's speed ("orogen: brush: ...").
#   a left drag paints one raise stroke: Ctrl+S saves it, the editor's export differs from the terrain before
#   (raised, nothing lowered) and equals `orogen generate` on the saved project byte for byte;
#   a Ctrl drag over it adds a smooth stroke; Shift with `]` pressed first lowers with a 1.25x radius;
#   Ctrl+Z removes the smooth stroke (one stroke, one undo step), Ctrl+Y puts it back;
#   the brush settings are kept in editor.ini (a new run brushes with the radius `]` gave);
#   reopening the saved project gives the same strokes text, and saving it again the same bytes.
#   gui_brush.sh OROGEN OUT_DIR
set -u
BIN=$1 OUT=$2
DATA=$(cd "$(dirname "$0")/data" && pwd)
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_brush: FAIL: $*"; exit 1; }
# run NAME PROJECT STEPS [ARGS...]: prints the sculpt node's strokes text
run() {
  gui_scripted "$@"
  sed -n 's/^orogen: strokes shape \(.*\)$/\1/p' "$OUT/$1.txt"
}
nstrokes() { awk -F'; ' '{ print NF }' <<<"$1"; }
stroke() { awk -F'; ' -v i="$2" '{ print $i }' <<<"$1"; }
# The 3D view is the rectangle right of the sidebar above the graph (view 395,19 1205x503 at 1600x900): the
# strokes run across the middle of the terrain there.
line="move 900 272; move 925 275; move 950 270; move 975 265; move 1000 270; move 1025 275; move 1050 270; move 1075 270"
raise="move 875 270; wait; wait; down 1; $line; up 1; wait; wait"
smooth="move 875 270; wait; ctrldown; wait; down 1; $line; up 1; wait; ctrlup; wait"
lower="move 875 220; wait; wait; key bracketright; wait; keydown Shift_L; wait; down 1; move 940 220; move 1000 220; up 1; wait; keyup Shift_L; wait"

cp "$DATA/brush_edit.xml" "$OUT/p.xml"
a=$(run raise "$OUT/p.xml" "$raise; ctrl s; wait; wait" --export "$OUT/editor.png")
echo "raise: $a"
grep '^orogen: brush:' "$OUT/raise.txt"
[ "$(nstrokes "$a")" = 1 ] || fail "want 1 stroke, got '$a'"
[[ "$a" == "raise r=60 f=0.5 s=20: "* ]] || fail "not a raise stroke of the default brush: '$a'"
grep -qF "value=\"$a\"" "$OUT/p.xml" || fail "Ctrl+S did not save the stroke into p.xml"
# The heights changed under the stroke: raised by up to its strength, nowhere lowered.
stats=$("$BIN" compare "$DATA/brush_edit.xml" "$OUT/p.xml" --stats) || fail "orogen compare"
echo "before -> after: $stats"
awk -v s="$stats" 'BEGIN { match(s, /"max_m":[-0-9.e+]*/); mx = substr(s, RSTART + 8, RLENGTH - 8);
  match(s, /"min_m":[-0-9.e+]*/); mn = substr(s, RSTART + 8, RLENGTH - 8); exit !(mx > 15 && mx <= 20.001 && mn >= 0) }' ||
  fail "the stroke should raise the terrain by up to 20 m and lower nothing: $stats"
"$BIN" generate "$OUT/p.xml" -o "$OUT/generated.png" >/dev/null || fail "orogen generate on the saved project"
cmp "$OUT/editor.png" "$OUT/generated.png" || fail "the editor's export differs from orogen generate on the saved project"

cp "$DATA/brush_edit.xml" "$OUT/q.xml"
b=$(run smooth "$OUT/q.xml" "$raise; $smooth; wait")
echo "raise + smooth: $b"
[ "$(nstrokes "$b")" = 2 ] && [ "$(stroke "$b" 1)" = "$a" ] || fail "want the raise stroke then a second one: '$b'"
[[ "$(stroke "$b" 2)" == "smooth r=60 f=0.5 s=0.5 scale=15: "* ]] || fail "Ctrl did not make a smooth stroke: '$b'"
c=$(run undo "$OUT/q.xml" "$raise; $smooth; ctrl z; wait; wait")
echo "smooth undone: $c"
[ "$c" = "$a" ] || fail "Ctrl+Z should remove the whole smooth stroke: '$c'"
d=$(run redo "$OUT/q.xml" "$raise; $smooth; ctrl z; wait; ctrl y; wait; wait")
echo "and redone: $d"
[ "$d" = "$b" ] || fail "Ctrl+Y should put the smooth stroke back: '$d'"
e=$(run lower "$OUT/q.xml" "$lower")
echo "Shift with ]: $e"
[[ "$e" == "raise r=75 f=0.5 s=-20: "* ]] || fail "Shift should lower and ] grow the radius to 75 m: '$e'"

# The brush settings are kept in editor.ini: a new run draws with the 75 m radius `]` gave.
grep -q '^brush_radius_m=75$' "$OUT/config/editor.ini" || fail "editor.ini does not keep the brush radius: $(grep brush_ "$OUT/config/editor.ini" | tr '\n' ' ')"
cp "$DATA/brush_edit.xml" "$OUT/r.xml"
g=$(run kept "$OUT/r.xml" "$raise")
[[ "$g" == "raise r=75 "* ]] || fail "a new run should brush with the kept 75 m radius: '$g'"

cp "$OUT/p.xml" "$OUT/saved.xml"
f=$(run reopen "$OUT/p.xml" "wait; ctrl s; wait")
[ "$f" = "$a" ] || fail "reopening gives other strokes: '$f' vs '$a'"
cmp "$OUT/p.xml" "$OUT/saved.xml" || fail "saving the reopened project changed its bytes"
echo "gui_brush: ok"
