#!/usr/bin/env bash
# generate_sculpt_bake.sh OROGEN OUTDIR DATADIR: sculpt and paint baked to 16-bit PNG / EXR and loaded back
# through `orogen generate` (issue 29 item 6, docs/sculpting.md "Images: bake and load"). data/sculpt_small.xml's
# sculpt node (layer_scale 1000 m: its plateau moves heights ~300 m) bakes its `delta` port, its paint node its
# `mask`; the same project with the strokes cleared and only the layers set evaluates, eroded end to end, within
# layer_scale / 32767 m of the strokes (16-bit PNG; `orogen compare --stats`) and within 1 mm from EXR; the
# reloaded mask re-exports to the same 16-bit samples (the sidecars' hashes); a project saved with the layers
# evaluates the same again; a missing layer is one line naming the node, the parameter and the file (exit 1).
# Prints "ok".
set -u
o=$1; d=$2/sculpt_bake; data=$3
rm -rf "$d"; mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
p=$data/sculpt_small.xml
scale="--set shape.layer_scale=1000"
"$o" generate "$p" $scale -o "$d/final.asc" --export brush:mask="$d/mask.png" --export shape:delta="$d/delta.png" \
  --export shape:delta="$d/delta.exr" || fail "the bake exited with $?"
side() { sed -n "s/^ *\"$2\": \"*\([^\",]*\)\"*,*$/\1/p" "$1" | head -1; }
[ "$(side "$d/delta.png.json" kind)" = mask ] && [ "$(side "$d/delta.png.json" sample_type)" = uint16 ] ||
  fail "delta.png is not a 16-bit mask"
# Load: no strokes, only the layers (absolute paths; relative ones resolve against the project's folder).
load() { echo "--set shape.strokes= --set shape.layer=$d/delta.$1 --set brush.strokes= --set brush.layer=$d/mask.png"; }
within() { python3 -c "import json,sys; s=json.loads(sys.stdin.read()); m=s['max_abs_m']; print(m); sys.exit(0 if m <= $1 else 1)"; }
pngmax=$("$o" compare "$p" "$p" $scale $(load png | sed 's/--set /--set-b /g') --stats | within "1000 / 32767") ||
  fail "the PNG layers differ by $pngmax m (at most 1000 / 32767)"
exrmax=$("$o" compare "$p" "$p" $scale $(load exr | sed 's/--set /--set-b /g') --stats | within 0.001) ||
  fail "the EXR layers differ by $exrmax m (at most 0.001)"
"$o" generate "$p" $scale $(load png) -o "$d/loaded.asc" --export brush:mask="$d/mask2.png" \
  --save-project "$d/loaded.xml" || fail "the load exited with $?"
[ "$(side "$d/mask.png.json" hash)" = "$(side "$d/mask2.png.json" hash)" ] || fail "the reloaded mask's samples differ"
grep -F "<param key=\"layer\" value=\"$d/delta.png\"/>" "$d/loaded.xml" >/dev/null || fail "the saved project lost the layer"
"$o" generate "$d/loaded.xml" -o "$d/again.asc" || fail "the saved project: exit $?"
cmp -s "$d/loaded.asc" "$d/again.asc" || fail "the saved project evaluates differently"
msg=$("$o" generate "$p" -o "$d/x.asc" --set "shape.layer=$d/nope.png" 2>&1); rc=$?
[ "$rc" = 1 ] || fail "a missing layer exited with $rc"
[ "$msg" = "error: $d/nope.png: node 'shape': parameter 'layer': no such file" ] || fail "missing layer: $msg"
[ -e "$d/x.asc" ] && fail "a missing layer wrote its output"
[ $bad = 0 ] && echo "ok"
