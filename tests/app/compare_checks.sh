#!/usr/bin/env bash
# compare_checks.sh OROGEN OUTDIR CASE: `orogen compare` runs whose output is checked (python3 reads the PNG and
# the ESRI ASCII grids). Prints what it checked and "ok" when all passed.
#   self       fbm against itself: every statistic is exactly 0, range_m 1 (the automatic range of 0), every
#              map pixel of the image is the ramp's white, the legend bar runs from the ramp's red (top) to its
#              blue (bottom);
#   one_param  fbm against fbm with fbm.octaves=3 on B: the --stats match the statistics of B - A computed from
#              the two terrains exported by `orogen generate` as .asc (float metres), within 1e-3 m (the grids
#              hold float32 metres), and every map pixel is the ramp colour of its sample's difference (within
#              one level: the grids' rounding); --range 50 gives range_m 50;
#   resampled  fbm saved at 65^2 against itself saved at 33^2: B is resampled onto A's grid (65x65 in the stats,
#              b_resampled, a note on stderr), the difference small but not zero; the other way round 33x33.
set -u
o=$1; d=$2/compare; case=$3
mkdir -p "$d"
command -v python3 >/dev/null || { echo "FAIL: python3 is needed"; exit 1; }
fail() { echo "FAIL: $*"; exit 1; }

# check.py MODE JSON PNG [A.asc B.asc]
cat >"$d/check.py" <<'PY'
import json, math, struct, sys, zlib

def read_png(path):
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
    pos, idat, w = 8, b'', 0
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b'IHDR':
            w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
            assert depth == 8 and ctype in (2, 6), 'expected 8-bit RGB(A)'
            bpp = 3 if ctype == 2 else 4
        elif kind == b'IDAT':
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, lambda x, y: tuple(rows[y][x * bpp:x * bpp + 3])

def read_asc(path):
    vals, header = [], {}
    for line in open(path):
        parts = line.split()
        if not parts: continue
        if parts[0][0].isalpha(): header[parts[0].lower()] = parts[1]
        else: vals += [float(v) for v in parts]
    return int(header['ncols']), int(header['nrows']), vals

LOW, ZERO, HIGH = (33, 102, 172), (255, 255, 255), (178, 24, 43)
def ramp(d, r):
    t = max(-1.0, min(1.0, d / r))
    end = LOW if t < 0 else HIGH
    return tuple(int(math.floor(z + (e - z) * abs(t) + 0.5)) for z, e in zip(ZERO, end))

mode, stats = sys.argv[1], json.loads(open(sys.argv[2]).read())
w, h, px = read_png(sys.argv[3])
W, H = stats['width'], stats['height']
scale = max(1, (256 + max(W, H) - 1) // max(W, H))
bad = []
print('stats', json.dumps(stats))
print('image %dx%d, map %dx%d samples at %d px each' % (w, h, W, H, scale))
# The legend bar: 16 px right of the map, below the title.
bx, by = W * scale + 16 + 12, 16 + 7 * 2 + 14
top, bottom = px(bx, by), None
y = by
while px(bx, y + 1)[0:3] != (40, 40, 40) and y + 1 < h: y += 1
bottom = px(bx, y)
print('legend bar at x %d: top %s, bottom %s (rows %d..%d)' % (bx, top, bottom, by, y))
if top != HIGH: bad.append('legend top %s != ramp red %s' % (top, HIGH))
if bottom != LOW: bad.append('legend bottom %s != ramp blue %s' % (bottom, LOW))
mid = px(bx, (by + y) // 2)
if max(abs(a - b) for a, b in zip(mid, ZERO)) > 3: bad.append('legend middle %s is not white' % (mid,))
if mode == 'self':
    for k in ('mean_m', 'mean_abs_m', 'min_m', 'max_m', 'max_abs_m', 'rmse_m'):
        if stats[k] != 0: bad.append('%s = %r, expected 0' % (k, stats[k]))
    if stats['range_m'] != 1: bad.append('range_m %r, expected 1' % stats['range_m'])
    nonwhite = sum(1 for yy in range(H * scale) for xx in range(W * scale) if px(xx, yy) != ZERO)
    print('map pixels not white: %d' % nonwhite)
    if nonwhite: bad.append('%d map pixels are not white' % nonwhite)
else:
    wa, ha, a = read_asc(sys.argv[4])
    wb, hb, b = read_asc(sys.argv[5])
    assert (wa, ha) == (wb, hb) == (W, H), 'grid sizes differ'
    dd = [y - x for x, y in zip(a, b)]
    n = len(dd)
    ref = {'mean_m': sum(dd) / n, 'mean_abs_m': sum(abs(v) for v in dd) / n, 'min_m': min(dd), 'max_m': max(dd),
           'max_abs_m': max(abs(v) for v in dd), 'rmse_m': math.sqrt(sum(v * v for v in dd) / n)}
    for k, v in ref.items():
        print('%-10s compare %.6f  from the .asc grids %.6f' % (k, stats[k], v))
        if abs(stats[k] - v) > 1e-3: bad.append('%s: %r vs %r from the grids' % (k, stats[k], v))
    if ref['max_abs_m'] < 1: bad.append('the parameter changed nothing: the test proves nothing')
    r, off = stats['range_m'], 0
    for yy in range(H):
        for xx in range(W):
            want, got = ramp(dd[yy * W + xx], r), px(xx * scale + scale // 2, yy * scale + scale // 2)
            if max(abs(p - q) for p, q in zip(want, got)) > 1: off += 1
    print('map pixels off their sample\'s ramp colour: %d of %d' % (off, W * H))
    if off: bad.append('%d map pixels are not their difference\'s ramp colour' % off)
for b in bad: print('FAIL:', b)
sys.exit(1 if bad else 0)
PY

case $case in
self)
  "$o" compare fbm fbm --size 65 --stats -o "$d/self.png" >"$d/self.json" || fail "orogen compare exited with $?"
  python3 "$d/check.py" self "$d/self.json" "$d/self.png" || fail "self comparison"
  ;;
one_param)
  "$o" generate --preset fbm --size 65 -o "$d/a.asc" || fail "generate A"
  "$o" generate --preset fbm --size 65 --set fbm.octaves=3 -o "$d/b.asc" || fail "generate B"
  "$o" compare fbm fbm --size 65 --set-b fbm.octaves=3 --stats -o "$d/one.png" >"$d/one.json" ||
    fail "orogen compare exited with $?"
  python3 "$d/check.py" one "$d/one.json" "$d/one.png" "$d/a.asc" "$d/b.asc" || fail "one changed parameter"
  r=$("$o" compare fbm fbm --size 33 --set-b fbm.octaves=3 --stats --range 50 | sed -n 's/.*"range_m":\([^,]*\),.*/\1/p')
  echo "--range 50: range_m $r"
  [ "$r" = 50.0 ] || fail "--range 50 gave range_m '$r'"
  ;;
resampled)
  "$o" generate --preset fbm --size 65 --save-project "$d/fine.xml" >/dev/null || fail "save fine.xml"
  "$o" generate --preset fbm --size 33 --save-project "$d/coarse.xml" >/dev/null || fail "save coarse.xml"
  out=$("$o" compare "$d/fine.xml" "$d/coarse.xml" --stats 2>"$d/resampled.err") || fail "orogen compare exited with $?"
  echo "$out"; cat "$d/resampled.err"
  grep -q '"width":65,"height":65,.*"b_resampled":true}$' <<<"$out" || fail "B was not compared on A's 65x65 grid"
  grep -qx "note: B (33x33) resampled bilinearly onto A's 65x65 grid" "$d/resampled.err" || fail "no note on stderr"
  # The same terrain sampled coarser: close, not equal (fbm's finest octaves are lost at 33^2).
  awk -v r="$(sed -n 's/.*"rmse_m":\([^,]*\),.*/\1/p' <<<"$out")" 'BEGIN { exit !(r > 0 && r < 200) }' ||
    fail "rmse of the coarser sampling of the same terrain out of (0, 200) m"
  out=$("$o" compare "$d/coarse.xml" "$d/fine.xml" --stats 2>/dev/null) || fail "orogen compare exited with $?"
  grep -q '"width":33,"height":33,.*"b_resampled":true}$' <<<"$out" || fail "the other way round: not on A's 33x33 grid"
  ;;
*) fail "unknown case $case" ;;
esac
echo ok
