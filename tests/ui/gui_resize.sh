#!/usr/bin/env bash
# GUI resize test: the real editor under Xvfb on lavapipe with validation on; the window is resized three
# times during the first frames (OROGEN_TEST_WINDOW_SIZES, a test hook in ui/platform_glfw.cpp), so the
# swapchain is recreated while the 3D view is being drawn; then an edit, a screenshot and a clean exit.
# Fails on a crash, any validation message, a screenshot not of the final window size, or a picture
# without panels and terrain.
#   gui_resize.sh OROGEN GUI_SHOT_CHECK OUT_DIR
set -u
BIN=$1 CHECK=$2 OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
export OROGEN_TEST_WINDOW_SIZES="900x600,1500x860,1040x720"
gui_xvfb 180 1600x900x24 "$BIN" --preset fbm --frames 8 --window-width 1280 \
  --window-height 800 --edit fbm.octaves=5 --screenshot "$OUT/editor.png" >"$OUT/log.txt" 2>&1
rc=$?
cat "$OUT/log.txt"
fail() { echo "gui_resize: FAIL: $*"; exit 1; }
[ "$rc" -eq 0 ] || fail "orogen exited with $rc"
! grep -q '^vulkan:' "$OUT/log.txt" || fail "validation messages (lines starting with vulkan:)"
check_present "$OUT/log.txt"
[ "$(grep -c '^orogen: test resize to ' "$OUT/log.txt")" -eq 3 ] || fail "the window was not resized 3 times"
[ -s "$OUT/editor.png" ] || fail "no screenshot"
"$CHECK" "$OUT/editor.png" 380 >"$OUT/check.txt"
crc=$?
cat "$OUT/check.txt"
grep -q '^gui_shot_check: 1040x720,' "$OUT/check.txt" || fail "the screenshot is not of the final 1040x720 window"
[ "$crc" -eq 0 ] || fail "the screenshot does not show the panels and the terrain"
echo "gui_resize: ok"
