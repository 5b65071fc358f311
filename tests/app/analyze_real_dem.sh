#!/usr/bin/env bash
# analyze_real_dem.sh OROGEN OUTDIR NPZ: `orogen analyze` of a real DEM, the USGS 3-arc-second sample of the
# Jacksboro fault (Tennessee, 403 x 344) that python-matplotlib-data ships as jacksboro_fault_dem.npz (build.sh
# installs it). The .npz (int16 metres, spacing in degrees) is written as an ESRI .asc grid with square cells of
# the geometric mean of its 74.5 m x 92.1 m cells (83 m; theta and Hack's h do not depend on the cell size
# when it scales both ways). Issue 26 item 12: one-cell slopes read theta 0.34 on it; chi reads 0.562 and
# slope-area over 500 m 0.461. Checks theta by chi in 0.5..0.65, slope-area in 0.4..0.55, Hack in 0.5..0.6,
# and that its flat-bottomed depressions are found. Prints "ok" when all passed.
set -u
o=$1; d=$2/analyze_dem; npz=$3
mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
[ -f "$npz" ] || { echo "FAIL: $npz missing (build.sh installs python-matplotlib-data)"; exit 1; }
python3 - "$npz" "$d/jacksboro.asc" <<'PY' || { echo "FAIL: cannot convert $npz"; exit 1; }
import ast, math, struct, sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
def load(name):  # a .npy member: (header dict, data bytes); format version 1
    b = z.read(name)
    n = struct.unpack('<H', b[8:10])[0]
    return ast.literal_eval(b[10:10 + n].decode('latin1')), b[10 + n:]
h, b = load('elevation.npy')
assert h['descr'] == '<i2' and not h['fortran_order'], h
ny, nx = h['shape']
v = struct.unpack('<%dh' % (nx * ny), b)
dx = struct.unpack('<d', load('dx.npy')[1])[0]
lat = 0.5 * (struct.unpack('<d', load('ymin.npy')[1])[0] + struct.unpack('<d', load('ymax.npy')[1])[0])
cell = math.sqrt(dx * 111320.0 * math.cos(math.radians(lat)) * dx * 110574.0)
with open(sys.argv[2], 'w') as f:
    f.write('ncols %d\nnrows %d\nxllcorner 0\nyllcorner 0\ncellsize %.3f\n' % (nx, ny, cell))
    for r in range(ny):
        f.write(' '.join(str(x) for x in v[r * nx:(r + 1) * nx]) + '\n')
PY
j=$("$o" analyze "$d/jacksboro.asc" --json) || { echo "FAIL: analyze exited $?"; exit 1; }
py() { python3 -c "import json, sys; j = json.loads(sys.argv[1]); sys.exit(0 if ($1) else 1)" "$j"; }
show() { python3 -c "import json, sys; print(json.loads(sys.argv[1])$1)" "$j"; }
py "j['width'] == 403 and j['height'] == 344 and abs(j['spacing_m'] - 82.85) < 0.05" || fail "grid $(show "['spacing_m']")"
py "0.5 <= j['concavity']['theta'] <= 0.65" || fail "theta by chi $(show "['concavity']")"
py "0.4 <= j['concavity_slope_area']['theta'] <= 0.55" || fail "theta by slope-area $(show "['concavity_slope_area']")"
py "0.5 <= j['hack']['exponent'] <= 0.6" || fail "Hack $(show "['hack']")"
py "j['depressions']['count'] > 100 and 0.01 < j['depressions']['area_fraction'] < 0.1" || fail "depressions $(show "['depressions']")"
[ "$bad" = 0 ] && echo ok
exit "$bad"
