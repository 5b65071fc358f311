#!/usr/bin/env bash
# generate_sculpt.sh OROGEN OUTDIR DATADIR: `orogen generate` applies the strokes of data/sculpt_small.xml (a
# plateau flattened at 300 m, a mound raised 120 m, a smooth and a ramp; a painted mask on a thermal node):
# the flattened core is at 300 m within 1 cm, the mound's top 120 m above the same document without strokes,
# which is equal far from every stroke; the paint node's mask exports as a 16-bit PNG and an EXR (the bake);
# the saved project keeps the strokes byte for byte and saves again identically; a bad stroke is one usage
# error (exit 2) naming the node, the parameter and the stroke. Prints "ok".
set -u
o=$1; d=$2/sculpt; data=$3
rm -rf "$d"; mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
p=$data/sculpt_small.xml
"$o" generate "$p" -o "$d/final.asc" --export shape="$d/shape.asc" --export brush:mask="$d/mask.png" \
  --export brush:mask="$d/mask.exr" --save-project "$d/saved.xml" || fail "generate exited with $?"
"$o" generate "$p" --set shape.strokes= --export shape="$d/bare.asc" -o "$d/bare-final.asc" || fail "no strokes: exit $?"
python3 - "$d/shape.asc" "$d/bare.asc" <<'PY' || fail "heights"
import math, sys
def grid(f):
    lines = open(f).read().split("\n")
    return [[float(v) for v in l.split()] for l in lines[6:] if l.strip()]
s, b = grid(sys.argv[1]), grid(sys.argv[2])
h = 4000 / 128
def seg(px, py, ax, ay, bx, by):
    dx, dy = bx - ax, by - ay
    t = max(0, min(1, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)))
    return math.hypot(ax + t * dx - px, ay + t * dy - py)
core = far = 0
for y in range(129):
    for x in range(129):
        px, py = x * h, y * h
        if seg(px, py, 2000, 2000, 2200, 2100) <= 480:
            assert abs(s[y][x] - 300) <= 0.01, (x, y, s[y][x])
            core += 1
        near = [math.hypot(px - 2100, py - 2050) < 1000, math.hypot(px - 800, py - 3200) < 400,
                seg(px, py, 3000, 800, 3400, 1000) < 500 + 240 + 32, seg(px, py, 500, 500, 1500, 500) < 200]
        if not any(near):
            assert s[y][x] == b[y][x], (x, y, s[y][x], b[y][x])
            far += 1
top = (round(3200 / h), round(800 / h))
assert abs(s[top[0]][top[1]] - b[top[0]][top[1]] - 120) < 0.01, (s[top[0]][top[1]], b[top[0]][top[1]])
assert core > 700 and far > 8000, (core, far)
PY
side() { sed -n "s/^  \"$2\": \"*\([^\",]*\)\"*,*$/\1/p" "$1"; }
[ "$(side "$d/mask.png.json" kind)" = mask ] || fail "mask.png is not a mask"
[ "$(side "$d/mask.png.json" sample_type)" = uint16 ] || fail "mask.png is not 16-bit"
[ "$(od -An -tu1 -j24 -N1 "$d/mask.png" | tr -d ' ')" = 16 ] || fail "mask.png's IHDR bit depth is not 16"
[ -s "$d/mask.exr" ] && [ "$(side "$d/mask.exr.json" kind)" = mask ] || fail "mask.exr missing or not a mask"
[ "$(side "$d/mask.png.json" max_height_m)" = 1.0 ] || fail "the mask does not reach 1"
grep -F 'value="flatten r=600 f=0.2 s=1 h=300: 2000 2000, 2200 2100; raise r=400 f=0.6 s=120: 800 3200;' "$d/saved.xml" >/dev/null ||
  fail "the saved project lost the strokes' text"
[ "$(grep -F 'key="strokes"' "$p")" = "$(grep -F 'key="strokes"' "$d/saved.xml")" ] || fail "the strokes' lines differ"
"$o" generate "$d/saved.xml" -o "$d/again.asc" --save-project "$d/saved2.xml" || fail "the saved project: exit $?"
cmp -s "$d/saved.xml" "$d/saved2.xml" || fail "saving the saved project changed it"
cmp -s "$d/final.asc" "$d/again.asc" || fail "the saved project evaluates differently"
msg=$("$o" generate "$p" -o "$d/x.asc" --set 'shape.strokes=raise r=10: 1 1; raise r=0: 1 1' 2>&1); rc=$?
[ "$rc" = 2 ] || fail "a zero radius exited with $rc"
case $msg in *"node 'shape': parameter 'strokes': stroke 2: radius must be > 0 and at most 1e+06 m, found 0") ;; *) fail "zero radius: $msg" ;; esac
[ -e "$d/x.asc" ] && fail "a bad stroke wrote its output"
[ $bad = 0 ] && echo ok
