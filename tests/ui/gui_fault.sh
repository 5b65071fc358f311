#!/usr/bin/env bash
# The editor under failure injection (OROGEN_TEST_FAIL_AT=N, src/render/vk_handle.hpp): for every STEP-th
# Vulkan creation point of the editor's start-up and first frames (window, swapchain or MIT-SHM present,
# ImGui backend, viewport, renderers), the run must end with exit 1 and one "error:" line, no validation
# message (nothing leaked) and no abort, until a run passes every point and exits 0.
#   gui_fault.sh OROGEN OUT_DIR [STEP]
set -u
BIN=$1 OUT=$2 STEP=${3:-9}
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_fault: FAIL: $*"; exit 1; }
n=1 failed=0
while :; do
  log="$OUT/point-$n.log"
  for try in 1 2 3; do
    OROGEN_TEST_FAIL_AT=$n timeout 90 xvfb-run -a -s "-screen 0 800x500x24" "$BIN" --preset fbm --frames 2 \
      --window-width 800 --window-height 500 >"$log" 2>&1
    rc=$?
    # Exit 5 is xvfb-run's own, when removing its temporary folder fails (its cleanup races the server it has
    # not yet stopped, seen on loaded machines): orogen's exit code is lost, so that run is repeated.
    [ "$rc" -eq 5 ] && grep -q '^xvfb-run: error: problem while cleaning up temporary directory$' "$log" || break
  done
  if [ "$rc" -eq 0 ]; then
    grep -q '^error:' "$log" && fail "point $n: exit 0 but an error line"
    break
  fi
  [ "$rc" -eq 1 ] || { cat "$log"; fail "point $n: exit code $rc (1 expected; 134 is an abort)"; }
  [ "$(grep -c '^error:' "$log")" -eq 1 ] || { cat "$log"; fail "point $n: expected exactly one error line"; }
  ! grep -q '^vulkan:' "$log" || { cat "$log"; fail "point $n: validation messages (something leaked)"; }
  failed=$((failed + 1))
  [ "$n" -lt 2000 ] || fail "no run succeeded up to point $n"
  n=$((n + STEP))
done
[ "$failed" -ge 5 ] || fail "only $failed failure points were exercised"
echo "gui_fault: ok ($failed failure points, every ${STEP}th, then a clean run at point $n)"
