#!/usr/bin/env bash
# GUI smoke test: start the editor under Xvfb on lavapipe with validation on, drag a slider (previews, one
# undo step), apply one parameter edit, wait for the re-evaluation, save a screenshot of the whole window,
# exit 0; fail on any validation message.
#   gui_smoke.sh OROGEN GUI_SHOT_CHECK OUT_DIR
set -u
BIN=$1 CHECK=$2 OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"
export VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
export OROGEN_VALIDATION=1
export OROGEN_CONFIG_DIR="$OUT/config"
export XDG_RUNTIME_DIR="$OUT/runtime" && mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
timeout 180 xvfb-run -a -s "-screen 0 1280x800x24" "$BIN" --preset fbm --frames 5 --window-width 1280 \
  --window-height 800 --drag fbm.frequency=0.25:0.35:4 --edit fbm.octaves=5 --screenshot "$OUT/editor.png" \
  >"$OUT/log.txt" 2>&1
rc=$?
cat "$OUT/log.txt"
fail() { echo "gui_smoke: FAIL: $*"; exit 1; }
[ "$rc" -eq 0 ] || fail "orogen exited with $rc"
! grep -q '^vulkan:' "$OUT/log.txt" || fail "validation messages (lines starting with vulkan:)"
# Frames reach the window through MIT-SHM on lavapipe under X11, or through the Vulkan swapchain when
# OROGEN_PRESENT=swapchain (ctest runs both: gui.*_swapchain).
if [ "${OROGEN_PRESENT:-}" = swapchain ]; then
  ! grep -q 'presenting through MIT-SHM' "$OUT/log.txt" || fail "OROGEN_PRESENT=swapchain did not use the swapchain"
elif grep -q 'no MIT-SHM present:' "$OUT/log.txt"; then
  echo "note: this X server/container cannot share memory with orogen; the swapchain path was tested instead"
else
  grep -q 'presenting through MIT-SHM' "$OUT/log.txt" || fail "lavapipe on X11 did not present through MIT-SHM"
fi
grep -q 'edits 1; undo steps 2;' "$OUT/log.txt" || fail "the drag and the edit were not two undo steps"
grep -Eq 'drag of fbm.frequency over [0-9]+ frames: .* [1-9][0-9]* previews shown' "$OUT/log.txt" ||
  fail "the drag showed no preview"
[ -s "$OUT/editor.png" ] || fail "no screenshot"
"$CHECK" "$OUT/editor.png" 380 || fail "the screenshot does not show the panels and the terrain"
[ ! -e "$OUT/config/recovery.xml" ] || fail "a clean exit left a recovery file"
echo "gui_smoke: ok"
