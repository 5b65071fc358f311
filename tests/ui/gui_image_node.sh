#!/usr/bin/env bash
# The image node in the editor (regression, issue 11): a project whose image node `orogen generate` evaluates
# must show in the editor too (the image loader was registered by the command line only, so the editor
# waited 120 s); a project whose image file is missing must show the error and end a scripted run at once,
# naming the node and the file, with exit code 1.
#   gui_image_node.sh OROGEN OUT_DIR
set -u
BIN=$1 OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT/project"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_image_node: FAIL: $*"; exit 1; }

# A heightmap to load, and a project beside it that loads it by a relative path.
"$BIN" generate --preset fbm --size 65 -o "$OUT/project/dem.png" >/dev/null || fail "could not write dem.png"
cat >"$OUT/project/image.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="1">
  <terrain width="65" height="65" size-m="2000" max-height-m="500" seed="1"/>
  <node id="dem" type="image" name="DEM">
    <param key="path" value="dem.png"/>
  </node>
</orogen-project>
XML
sed 's/value="dem.png"/value="missing.png"/' "$OUT/project/image.xml" >"$OUT/project/missing.xml"

# The command line evaluates it (from another folder: the path is relative to the project).
(cd / && "$BIN" generate "$OUT/project/image.xml" -o "$OUT/generated.png") || fail "orogen generate failed"

start=$(date +%s)
timeout 150 xvfb-run -a -s "-screen 0 1024x640x24" "$BIN" "$OUT/project/image.xml" --frames 3 --window-width 1024 \
  --window-height 640 --screenshot "$OUT/image.png" >"$OUT/image.log" 2>&1
rc=$?
cat "$OUT/image.log"
[ "$rc" -eq 0 ] || fail "the editor exited with $rc on a project that orogen generate evaluates"
! grep -q '^vulkan:' "$OUT/image.log" || fail "validation messages"
grep -q 'not available' "$OUT/image.log" && fail "the editor has no image loader"
[ -s "$OUT/image.png" ] || fail "no screenshot"

timeout 150 xvfb-run -a -s "-screen 0 1024x640x24" "$BIN" "$OUT/project/missing.xml" --frames 3 --window-width 1024 \
  --window-height 640 --screenshot "$OUT/missing.png" >"$OUT/missing.log" 2>&1
rc=$?
cat "$OUT/missing.log"
[ "$rc" -eq 1 ] || fail "a failing node: expected exit code 1, got $rc"
grep -q "^error: evaluation failed: .*missing.png: node 'dem'" "$OUT/missing.log" ||
  fail "the error does not name the file and the node"
grep -q 'not ready after 120 s' "$OUT/missing.log" && fail "the scripted run waited for a terrain that never came"
[ -s "$OUT/missing.png" ] || fail "no screenshot of the error"
! grep -q '^vulkan:' "$OUT/missing.log" || fail "validation messages"
[ $(( $(date +%s) - start )) -lt 140 ] || fail "the two runs took too long"
echo "gui_image_node: ok"
