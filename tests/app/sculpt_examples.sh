#!/usr/bin/env bash
# sculpt_examples.sh OROGEN OUTDIR EXAMPLESDIR: the example projects of docs/sculpting.md (docs/examples/)
# evaluate with `orogen generate`, each in under 10 s at its 513², and do what the docs say:
#   valley-town.xml:     the sculpt node's output is flat at 690 m within 1 cm over the plateau's core (radius
#                        r (1 - f) = 292.5 m around 5200, 6400); the final terrain, after the thermal node, too
#                        within 250 m; without the strokes the same core spans more than 20 m;
#   painted-erosion.xml: the hydraulic node changes nothing where the painted mask is 0 (bit for bit) and
#                        lowers or raises some painted samples by more than 1 m;
#   stamps.xml:          the mesa's top is at 450 m (blend max), the crater's centre lies 0.4 x 180 m below
#                        the plains there (blend add; within 5 cm: the nearest sample is 9 m off centre).
# Prints "ok".
set -u
o=$1; d=$2/sculpt-examples; ex=$3
rm -rf "$d"; mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
gen() {  # gen NAME ARGS...: orogen generate within 10 s
  local t0=$SECONDS; "$o" generate "$ex/$1.xml" "${@:2}" > "$d/$1.log" 2>&1 || fail "$1: exit $? ($(tail -1 "$d/$1.log"))"
  (( SECONDS - t0 <= 10 )) || fail "$1: took $((SECONDS - t0)) s"
}
gen valley-town -o "$d/town-final.asc" --export town="$d/town.asc" --export stream-power="$d/town-before.asc"
gen painted-erosion -o "$d/eroded.asc" --export where="$d/uneroded.asc" --export where:mask="$d/mask.asc"
gen stamps -o "$d/stamps.asc" --export plains="$d/plains.asc"
python3 - "$d" <<'PY' || fail "heights"
import math, sys
d = sys.argv[1]
def grid(name):
    lines = open(f"{d}/{name}.asc").read().split("\n")
    return [[float(v) for v in l.split()] for l in lines[6:] if l.strip()]
def disk(g, size_m, cx, cy, r):
    n = len(g); h = size_m / (n - 1)
    return [g[j][i] for j in range(n) for i in range(n) if math.hypot(i * h - cx, j * h - cy) <= r]
def at(g, size_m, x, y):
    h = size_m / (len(g) - 1)
    return g[round(y / h)][round(x / h)]
town, final, before = grid("town"), grid("town-final"), grid("town-before")
core = disk(town, 10000, 5200, 6400, 292.5)
assert len(core) > 600 and max(abs(v - 690) for v in core) <= 0.01, ("sculpt core", len(core), min(core), max(core))
fin = disk(final, 10000, 5200, 6400, 250)
assert max(abs(v - 690) for v in fin) <= 0.01, ("final core", min(fin), max(fin))
bef = disk(before, 10000, 5200, 6400, 292.5)
assert max(bef) - min(bef) > 20, ("the slope was already flat", min(bef), max(bef))
eroded, uneroded, mask = grid("eroded"), grid("uneroded"), grid("mask")
n = len(mask); unpainted = changed = 0
for j in range(n):
    for i in range(n):
        if mask[j][i] == 0:
            unpainted += 1
            assert eroded[j][i] == uneroded[j][i], ("erosion outside the mask", i, j, eroded[j][i], uneroded[j][i])
        elif abs(eroded[j][i] - uneroded[j][i]) > 1:
            changed += 1
assert unpainted > n * n // 3 and changed > 1000, (unpainted, changed)
stamps, plains = grid("stamps"), grid("plains")
assert abs(at(stamps, 10000, 7200, 3600) - 450) <= 0.01, ("mesa top", at(stamps, 10000, 7200, 3600))
dip = at(plains, 10000, 3600, 5600) - at(stamps, 10000, 3600, 5600)
assert abs(dip - 0.4 * 180) <= 0.05, ("crater floor", dip)
PY
[ $bad = 0 ] && echo ok
