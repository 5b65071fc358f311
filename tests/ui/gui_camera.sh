#!/usr/bin/env bash
# GUI camera test: the real editor under Xvfb on lavapipe with validation on, driven by real X11 input
# (OROGEN_TEST_INPUT, a test hook in ui/platform_glfw.cpp: pointer warps and button/key events that go
# through GLFW, the ImGui backend and the camera controller). Each run prints the final camera:
#   left-drag by (100, 40) px orbits: yaw -45 - 0.3*100 = -75, pitch 35 + 0.3*40 = 47;
#   two wheel notches zoom by 0.85^2 toward the point under the cursor (the target moves);
#   right-drag pans: the target moves, yaw, pitch and distance stay;
#   F frames the terrain again (distance 0: fitted);
#   a double-click sets the orbit target on the terrain (a point at terrain height, 521..1487 m for fbm).
# The pointer positions lie in the 3D view of the default layout at 1600x900 (x 395..1600, y 19..522, the
# graph canvas below it; ui/editor_layout.hpp).
#   gui_camera.sh OROGEN OUT_DIR
set -u
BIN=$1 OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_camera: FAIL: $*"; exit 1; }
# run NAME STEPS: prints the "yaw pitch distance tx ty tz" of the final camera
run() {
  OROGEN_TEST_INPUT="$2" timeout 120 xvfb-run -a -s "-screen 0 1600x900x24" "$BIN" --preset fbm --frames 3 \
    --window-width 1600 --window-height 900 >"$OUT/$1.txt" 2>&1 || { cat "$OUT/$1.txt"; fail "$1: orogen failed"; }
  ! grep -q '^vulkan:' "$OUT/$1.txt" || { cat "$OUT/$1.txt"; fail "$1: validation messages"; }
  sed -n 's/^orogen: camera yaw \(.*\) pitch \(.*\) distance \(.*\) target \(.*\),\(.*\),\(.*\)$/\1 \2 \3 \4 \5 \6/p' "$OUT/$1.txt"
}
orbit="move 900 230; down 1; move 950 250; move 1000 270; up 1"
read -r y p d tx ty tz <<<"$(run orbit "$orbit; wait")"
echo "orbit: yaw $y pitch $p distance $d target $tx,$ty,$tz"
[ "$y" = -75.00 ] && [ "$p" = 47.00 ] || fail "orbit: want yaw -75.00 pitch 47.00"
d0=$d
read -r y p d tx ty tz <<<"$(run zoom "$orbit; wheel 2; wait")"
echo "zoom: distance $d target $tx,$ty,$tz"
awk -v d="$d" -v d0="$d0" 'BEGIN { exit !(d > 0.7225 * d0 - 1 && d < 0.7225 * d0 + 1) }' || fail "zoom: want $d0 * 0.7225"
[ "$tx,$tz" != "0.0,0.0" ] || fail "zoom: the target did not move toward the cursor"
read -r y p d tx ty tz <<<"$(run pan "move 900 270; down 3; move 1000 270; up 3; wait")"
echo "pan: yaw $y pitch $p distance $d target $tx,$ty,$tz"
[ "$y" = -45.00 ] && [ "$p" = 35.00 ] || fail "pan: yaw/pitch changed"
[ "$tx,$tz" != "0.0,0.0" ] || fail "pan: the target did not move"
read -r y p d tx ty tz <<<"$(run frame "$orbit; key f; wait")"
echo "frame: yaw $y distance $d"
[ "$y" = -75.00 ] && [ "$d" = 0.0 ] || fail "F: want the orbit kept and the distance refitted (0)"
# The double-click waits for the start-up pictures first: its two clicks must fall within ImGui's 0.3 s, and a
# frame of the first refinement on a loaded machine can take longer than that.
settle=$(printf 'wait; %.0s' $(seq 30))
read -r y p d tx ty tz <<<"$(run pick "${settle}move 1000 290; click2; wait")"
echo "double-click: target $tx,$ty,$tz"
awk -v y="$ty" 'BEGIN { exit !(y > 521 && y < 1487) }' || fail "double-click: the target is not on the terrain"
echo "gui_camera: ok"
