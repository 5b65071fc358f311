#!/usr/bin/env bash
# GUI smoke test: start the editor under Xvfb on lavapipe with validation on, drag a slider (previews, one
# undo step), apply one parameter edit, wait for the re-evaluation, save a screenshot of the whole window,
# exit 0; fail on any validation message.
#   gui_smoke.sh OROGEN GUI_SHOT_CHECK OUT_DIR
set -u
BIN=$1 CHECK=$2 OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
gui_xvfb 180 1280x800x24 "$BIN" --preset fbm --frames 5 --window-width 1280 \
  --window-height 800 --drag fbm.frequency=0.25:0.35:4 --edit fbm.octaves=5 --screenshot "$OUT/editor.png" \
  >"$OUT/log.txt" 2>&1
rc=$?
cat "$OUT/log.txt"
fail() { echo "gui_smoke: FAIL: $*"; exit 1; }
[ "$rc" -eq 0 ] || fail "orogen exited with $rc"
! grep -q '^vulkan:' "$OUT/log.txt" || fail "validation messages (lines starting with vulkan:)"
check_present "$OUT/log.txt"
grep -q 'edits 1; undo steps 2;' "$OUT/log.txt" || fail "the drag and the edit were not two undo steps"
grep -Eq 'drag of fbm.frequency over [0-9]+ frames: .* [1-9][0-9]* previews shown' "$OUT/log.txt" ||
  fail "the drag showed no preview"
[ -s "$OUT/editor.png" ] || fail "no screenshot"
"$CHECK" "$OUT/editor.png" 380 || fail "the screenshot does not show the panels and the terrain"
[ ! -e "$OUT/config/recovery.xml" ] || fail "a clean exit left a recovery file"
echo "gui_smoke: ok"
