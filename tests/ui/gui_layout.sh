#!/usr/bin/env bash
# GUI layout test (issue 29 item 5): the real editor under Xvfb on lavapipe with validation on, driven by real
# X11 input (OROGEN_TEST_INPUT, see gui_camera.sh). Each run prints its panels' rects ("orogen: layout sidebar
# X,Y WxH view X,Y WxH graph X,Y WxH (below|beside|hidden)", ui/editor_layout.hpp) and its camera.
#   default: the graph canvas below the 3D view, not over it; the pieces side by side with no overlap, and
#     together they fill the window between the menu and status bars; the view's picture is a terrain, the
#     graph's split the canvas's dark background (the 3D picture is not drawn under it);
#   input: a left drag in the graph split does not orbit the camera, one in the view does;
#   drag: the graph's splitter dragged 100 px up gives the graph 100 px more and the view 100 px less; the
#     sidebar's splitter dragged 100 px right widens the sidebar;
#   restart: the next run (same config folder) opens with the dragged layout, read from editor.ini;
#   beside: layout_graph_place=beside in editor.ini puts the graph right of the view, full height, no overlap;
#   damaged: nonsense layout values in editor.ini give the default layout and a clean run.
#   gui_layout.sh OROGEN GUI_SHOT_CHECK OUT_DIR
set -u
BIN=$1 CHECK=$2 OUT=$3
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_layout: FAIL: $*"; exit 1; }
INI=$OUT/config/editor.ini
# run NAME [STEPS]: the editor at 1600x900 on the fbm preset, the log in OUT/NAME.txt, a screenshot in
# OUT/NAME.png; prints the layout line's numbers: "sx sy sw sh vx vy vw vh gx gy gw gh place"
run() {
  OROGEN_TEST_INPUT="${2:-}" timeout 120 xvfb-run -a -s "-screen 0 1600x900x24" "$BIN" --preset fbm --frames 3 \
    --window-width 1600 --window-height 900 --screenshot "$OUT/$1.png" >"$OUT/$1.txt" 2>&1 ||
    { cat "$OUT/$1.txt"; fail "$1: orogen failed"; }
  ! grep -q '^vulkan:' "$OUT/$1.txt" || { cat "$OUT/$1.txt"; fail "$1: validation messages"; }
  grep '^orogen: layout ' "$OUT/$1.txt" | sed 's/^orogen: layout //; s/[a-z]* \([0-9-]*\),\([0-9-]*\) \([0-9]*\)x\([0-9]*\)/\1 \2 \3 \4/g; s/[()]//g'
}
yaw() { sed -n 's/^orogen: camera yaw \([^ ]*\) .*/\1/p' "$OUT/$1.txt"; }
# check_tiling NAME "LAYOUT": no two of sidebar, view and graph overlap; with the splitters between them they
# fill the area from the menu bar (y 19) to the status bar (y 865) of the 1600x900 window.
check_tiling() {
  awk -v name="$1" '{
    sx=$1; sy=$2; sw=$3; sh=$4; vx=$5; vy=$6; vw=$7; vh=$8; gx=$9; gy=$10; gw=$11; gh=$12; place=$13
    n = 3; X[1]=sx; Y[1]=sy; W[1]=sw; H[1]=sh; X[2]=vx; Y[2]=vy; W[2]=vw; H[2]=vh; X[3]=gx; Y[3]=gy; W[3]=gw; H[3]=gh
    for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j)
      if (W[i] > 0 && H[i] > 0 && W[j] > 0 && H[j] > 0 && X[i] < X[j] + W[j] && X[j] < X[i] + W[i] &&
          Y[i] < Y[j] + H[j] && Y[j] < Y[i] + H[i]) { print name ": rects " i " and " j " overlap"; exit 1 }
    if (sx != 0 || sy != 19 || sy + sh != 865) { print name ": the sidebar does not span the area"; exit 1 }
    if (place == "below") {
      if (gx != vx || gw != vw || vx + vw != 1600 || gy + gh != 865 || gy - (vy + vh) > 8 || gy < vy + vh) {
        print name ": the view and the graph below it do not fill the right side"; exit 1 }
    } else if (place == "beside") {
      if (gy != vy || gh != vh || vh != sh || gx + gw != 1600 || gx - (vx + vw) > 8 || gx < vx + vw) {
        print name ": the view and the graph beside it do not fill the right side"; exit 1 }
    }
    if (vx - (sx + sw) > 8 || vx < sx + sw) { print name ": a gap between the sidebar and the view"; exit 1 }
  }' <<<"$2" || fail "$1: $2"
}

# default
def=$(run default)
echo "default: $def"
read -r sx sy sw sh vx vy vw vh gx gy gw gh place <<<"$def"
[ "$place" = below ] || fail "default: the graph should be below the view: $def"
check_tiling default "$def"
[ "$vh" -ge 300 ] && [ "$gh" -ge 200 ] || fail "default: view ${vh} px and graph ${gh} px high: want >= 300 and >= 200"
"$CHECK" "$OUT/default.png" "$sw" || fail "default: the screenshot does not show the panels and the terrain"
# The graph's split is the canvas (dark: 22,24,28 and grid lines), not the 3D picture under a window; the view
# (sky and terrain) is not dark.
gdark=$("$CHECK" "$OUT/default.png" --dark-share "$gx" "$gy" "$gw" "$gh" | sed 's/dark share //')
vdark=$("$CHECK" "$OUT/default.png" --dark-share "$vx" "$vy" "$vw" "$vh" | sed 's/dark share //')
echo "default: dark share of the graph split $gdark, of the view $vdark"
awk -v g="$gdark" -v v="$vdark" 'BEGIN { exit !(g > 0.8 && v < 0.2) }' || fail "default: the graph split is not the canvas, or the view not the picture"

# input: a drag on the graph's empty canvas leaves the camera; the same drag in the view orbits it.
run ingraph "move $((gx + 60)) $((gy + 60)); wait; down 1; move $((gx + 110)) $((gy + 80)); move $((gx + 160)) $((gy + 100)); up 1; wait" >/dev/null
[ "$(yaw ingraph)" = -45.00 ] || fail "input: a drag in the graph moved the camera (yaw $(yaw ingraph))"
run inview "move $((vx + 300)) $((vy + 200)); wait; down 1; move $((vx + 350)) $((vy + 220)); move $((vx + 400)) $((vy + 240)); up 1; wait" >/dev/null
[ "$(yaw inview)" = -75.00 ] || fail "input: a drag in the view did not orbit (yaw $(yaw inview))"
echo "input: a drag in the graph keeps yaw -45.00, in the view it orbits to $(yaw inview)"

# drag: the graph's splitter (between the view's bottom and the graph's top) 100 px up, the sidebar's 100 px right.
my=$(((vy + vh + gy) / 2)) mx=$(((sx + sw + vx) / 2))
steps="move 1000 $my; wait; down 1; move 1000 $((my - 30)); move 1000 $((my - 70)); move 1000 $((my - 100)); wait; up 1; wait"
steps="$steps; move $mx 400; wait; down 1; move $((mx + 50)) 400; move $((mx + 100)) 400; wait; up 1; wait"
drag=$(run drag "$steps")
echo "drag: $drag"
check_tiling drag "$drag"
read -r dsx dsy dsw dsh dvx dvy dvw dvh dgx dgy dgw dgh dplace <<<"$drag"
[ "$dgh" -eq $((gh + 100)) ] && [ "$dvh" -eq $((vh - 100)) ] ||
  fail "drag: want the graph $((gh + 100)) px and the view $((vh - 100)) px high, got $dgh and $dvh"
[ "$dsw" -ge $((sw + 98)) ] && [ "$dsw" -le $((sw + 102)) ] || fail "drag: want the sidebar about $((sw + 100)) px wide, got $dsw"
grep -q '^layout_graph_fraction=0\.5' "$INI" || fail "drag: editor.ini: $(grep layout_ "$INI" | tr '\n' ' ')"

# restart: the dragged layout comes back from editor.ini.
again=$(run restart)
echo "restart: $again ($(grep '^layout_' "$INI" | tr '\n' ' '))"
[ "$again" = "$drag" ] || fail "restart: the layout after a restart is not the dragged one: '$again' vs '$drag'"

# beside
sed -i 's/^layout_graph_place=.*/layout_graph_place=beside/' "$INI"
beside=$(run beside)
echo "beside: $beside"
read -r bsx bsy bsw bsh bvx bvy bvw bvh bgx bgy bgw bgh bplace <<<"$beside"
[ "$bplace" = beside ] || fail "beside: the graph is $bplace"
check_tiling beside "$beside"

# damaged values: the default layout, a clean run.
printf 'layout_sidebar_width=nan\nlayout_graph_fraction=1e999\nlayout_graph=maybe\nlayout_graph_place=upside-down\n' >"$INI"
dmg=$(run damaged)
echo "damaged editor.ini: $dmg"
[ "$dmg" = "$def" ] || fail "damaged: want the default layout '$def', got '$dmg'"
echo "gui_layout: ok"
