#!/usr/bin/env bash
# GUI history test (ui/history.hpp, docs/history.md): the real editor under Xvfb on lavapipe with validation
# on, driven by real X11 input (OROGEN_TEST_INPUT, see gui_camera.sh), on the fbm preset saved at 257^2.
#   run 1: --edit fbm.octaves=5 makes entries 1 (the opened terrain) and 2 (the edit); the sidebar is scrolled
#          to the History panel, a click on the older row shows entry 1 (the banner), the banner's Restore
#          makes it the document, Ctrl+Z undoes that. What is on screen is recorded when it changes, so the
#          saved index must read 1, 2, then 3 = entry 1's terrain (the restore) and 4 = entry 2's (the undo):
#          without the click, the restore or the undo those entries are not there;
#   run 2: the editor opened again reads that history (the opened terrain, entry 1's, becomes entry 5);
#   run 3: a damaged index is set aside as p.history.damaged-*, the project still opens and a new history
#          starts (entry 1);
#   run 4: without OROGEN_HISTORY_ON_DISK a scripted run leaves no q.history/ beside its project.
#   gui_history.sh OROGEN OUT_DIR
set -u
BIN=$1 OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_history: FAIL: $*"; exit 1; }
"$BIN" generate --preset fbm --size 257 --save-project "$OUT/p.xml" >/dev/null || fail "generate --save-project"
# run NAME STEPS ARGS...
run() {
  local name=$1 steps=$2
  shift 2
  OROGEN_HISTORY_ON_DISK=1 OROGEN_EDITOR_TRACE=1 OROGEN_TEST_INPUT="$steps" timeout 180 xvfb-run -a -s "-screen 0 1600x900x24" "$BIN" \
    "$OUT/p.xml" --frames 3 --window-width 1600 --window-height 900 "$@" >"$OUT/$name.txt" 2>&1 ||
    { tail -20 "$OUT/$name.txt"; fail "$name: orogen failed"; }
  ! grep -q '^vulkan:' "$OUT/$name.txt" || { grep '^vulkan:' "$OUT/$name.txt" | head; fail "$name: validation messages"; }
}
waits() { local s="" i; for i in $(seq 1 "$1"); do s="$s wait;"; done; printf '%s' "$s"; }
# key N: the content_key of entry N in the index
key() { tr -d ' \n' <"$OUT/p.history/index.json" | grep -o "\"content_key\":\"[0-9a-f]*\",\"eval_ms\":[^,]*,\"height\":[0-9]*,\"id\":$1," |
  sed 's/"content_key":"\([0-9a-f]*\)".*/\1/'; }
ids() { tr -d ' \n' <"$OUT/p.history/index.json" | grep -o '"id":[0-9]*' | cut -d: -f2 | tr '\n' ' '; }

# The sidebar scrolled to its end (History), entry 1's row (the lower of two) clicked, the banner's Restore
# clicked, then Ctrl+Z; each after enough frames for the terrain before it to be on screen.
steps="$(waits 150) move 150 500; wheel -30; $(waits 5) move 150 810; down 1; up 1; $(waits 40)"
steps="$steps move 689 44; down 1; up 1; $(waits 40) ctrl z; $(waits 40)"
run edit "$steps" --edit fbm.octaves=5 --screenshot "$OUT/history.png"
[ "$(ids)" = "1 2 3 4 " ] || { cat "$OUT/p.history/index.json"; fail "run 1: want entries 1 2 3 4, have $(ids)"; }
k1=$(key 1) k2=$(key 2) k3=$(key 3) k4=$(key 4)
[ -n "$k1" ] && [ "$k1" != "$k2" ] || fail "run 1: entries 1 and 2 must be two terrains ($k1, $k2)"
[ "$k3" = "$k1" ] || fail "run 1: the restore did not put entry 1's terrain on screen (entry 3 $k3, entry 1 $k1)"
[ "$k4" = "$k2" ] || fail "run 1: Ctrl+Z did not bring entry 2's terrain back (entry 4 $k4, entry 2 $k2)"
cmp -s "$OUT/p.history/1.xml" "$OUT/p.history/3.xml" || fail "run 1: entry 3's document is not entry 1's"
echo "run 1: entries $(ids); on screen after the edit, the pick, the restore and the undo (ms):" \
  $(sed -n 's/^terrain: on screen \([0-9.]*\) ms after the edit$/\1/p' "$OUT/edit.txt" | tr '\n' ' ')

run restart "$(waits 3)"
[ "$(ids)" = "1 2 3 4 5 " ] || fail "run 2: the history did not reload (entries $(ids))"
[ "$(key 5)" = "$k1" ] || fail "run 2: the reopened project's terrain is not entry 1's"
echo "run 2: entries $(ids) after a restart"

printf '{"format":"orogen-history","version":1,"entries":[' >"$OUT/p.history/index.json"
run damaged "$(waits 3)"
n=$(ls -d "$OUT"/p.history.damaged-* 2>/dev/null | wc -l)
[ "$n" = 1 ] || fail "run 3: want one p.history.damaged-* folder, have $n"
[ -f "$(ls -d "$OUT"/p.history.damaged-*)/5.xml" ] || fail "run 3: the damaged history's files were not kept"
[ "$(ids)" = "1 " ] || fail "run 3: want a new history with entry 1, have $(ids)"
echo "run 3: damaged index set aside as $(basename "$(ls -d "$OUT"/p.history.damaged-*)"), new history $(ids)"
cp "$OUT/p.xml" "$OUT/q.xml"
timeout 180 xvfb-run -a -s "-screen 0 1600x900x24" "$BIN" "$OUT/q.xml" --frames 3 --edit fbm.octaves=4 \
  >"$OUT/plain.txt" 2>&1 || { tail -5 "$OUT/plain.txt"; fail "run 4: orogen failed"; }
[ ! -e "$OUT/q.history" ] || fail "run 4: a scripted run without OROGEN_HISTORY_ON_DISK wrote q.history/"
echo "run 4: no q.history/ from a plain scripted run"
echo ok
