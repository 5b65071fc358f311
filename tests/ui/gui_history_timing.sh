#!/usr/bin/env bash
# Timing of the history's cached paths in the real editor (not a ctest: numbers, no pass/fail).
#   gui_history_timing.sh OROGEN OUT_DIR [RUNS] [GAP_FRAMES] [SIZE]
# On the fbm preset saved at SIZE^2 (default 1025), with validation off and OROGEN_EDITOR_TRACE=1: open, --edit
# fbm.octaves=5, then by real X11 input (as gui_history.sh) a click on entry 1 (cached: viewed), the banner's
# Restore, Ctrl+Z (back to the edit's terrain, cached). Prints per run the "terrain: on screen N ms after the
# edit" lines (open, edit, pick, restore, undo) and the model's part of the three cached steps ("taken N ms
# after the edit, quick upload N ms"), the longest frame and the longest UI pass ("frame: N ms (ui N ...)"
# trace lines) from the first terrain on screen to the end, with the load average before the run.
set -u
BIN=$1 OUT=$2 RUNS=${3:-3} GAP=${4:-60} SIZE=${5:-1025}
mkdir -p "$OUT"
export VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json XDG_RUNTIME_DIR=$OUT/runtime
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
waits() { local s="" i; for i in $(seq 1 "$1"); do s="$s wait;"; done; printf '%s' "$s"; }
for r in $(seq 1 "$RUNS"); do
  rm -rf "$OUT"/p.history* "$OUT/p.xml"
  "$BIN" generate --preset fbm --size "$SIZE" --save-project "$OUT/p.xml" >/dev/null
  steps="$(waits 150) move 150 500; wheel -30; $(waits 5) move 150 810; down 1; up 1; $(waits "$GAP")"
  steps="$steps move 689 44; down 1; up 1; $(waits "$GAP") ctrl z; $(waits "$GAP")"
  echo "run $r, $(uptime | sed 's/.*\(load average\)/\1/')"
  OROGEN_HISTORY_ON_DISK=1 OROGEN_EDITOR_TRACE=1 OROGEN_TEST_INPUT="$steps" timeout 180 xvfb-run -a -s "-screen 0 1600x900x24" "$BIN" "$OUT/p.xml" \
    --frames 3 --window-width 1600 --window-height 900 --edit fbm.octaves=5 >"$OUT/run$r.txt" 2>&1
  echo "  on screen (ms) after open, edit, pick, restore, undo:" \
    $(sed -n 's/^terrain: on screen \([0-9.]*\) ms after the edit$/\1/p' "$OUT/run$r.txt" | tr '\n' ' ')
  echo "  cached steps, model side:" $(grep '^terrain: eval 0.0 ms' "$OUT/run$r.txt" | sed 's/terrain: eval 0.0 ms, //' | tr '\n' ';')
  awk '/^terrain: on screen/ { on = 1 } on && /^frame: / { f = $2 + 0; u = $5 + 0; if (f > mf) mf = f; if (u > mu) mu = u }
       END { printf "  after the first terrain: longest frame %.1f ms, longest UI pass %.1f ms\n", mf, mu }' "$OUT/run$r.txt"
done
