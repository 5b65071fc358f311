#!/usr/bin/env bash
# generate_paths.sh OROGEN OUTDIR DATADIR: `orogen generate --export-paths` on data/path_small.xml (a descend-only
# ski run and a two-way road). The GeoJSON is valid JSON with one LineString per path node and its properties;
# along each polyline the grade (rise over the segment's length) never exceeds max_grade and the descend-only
# run never climbs; the CSV holds the same points; a bad extension is a usage error (exit 2) that writes
# nothing. Prints "ok".
set -u
o=$1; d=$2/paths; data=$3
rm -rf "$d"; mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
"$o" generate "$data/path_small.xml" -o "$d/final.png" --export-paths "$d/beds.geojson" || fail "geojson run exited with $?"
"$o" generate "$data/path_small.xml" --export-paths "$d/beds.CSV" || fail "csv run exited with $?"
python3 - "$d/beds.geojson" "$d/beds.CSV" <<'PY' || fail "geojson/csv checks"
import csv, json, math, sys
fc = json.load(open(sys.argv[1]))
assert fc["type"] == "FeatureCollection", fc["type"]
feats = {f["properties"]["node"]: f for f in fc["features"]}
assert sorted(feats) == ["road", "run"], sorted(feats)
run, road = feats["run"], feats["road"]
assert run["properties"] == {"node": "run", "width": 30, "max_grade": 35, "descend_only": True}, run["properties"]
assert road["properties"]["descend_only"] is False and road["properties"]["max_grade"] == 8
for f in (run, road):
    g = f["properties"]["max_grade"] / 100.0
    c = f["geometry"]["coordinates"]
    assert f["geometry"]["type"] == "LineString" and len(c) > 1000, len(c)
    assert all(len(p) == 3 for p in c)
    climbs = 0
    for a, b in zip(c, c[1:]):
        run_len = math.hypot(b[0] - a[0], b[1] - a[1])
        assert 0 < run_len <= 1.0 + 1e-9, run_len  # sampled every <= 1 m (the world is 4 km)
        rise = b[2] - a[2]
        assert abs(rise) <= g * run_len * (1 + 1e-9) + 1e-9, (a, b, rise / run_len)
        if f is run: assert rise <= 0, (a, b)
        climbs += rise > 0
    if f is road: assert climbs > 0, "the road never climbs: the test terrain does not exercise it"
    # Heights in metres on this 1500 m terrain, and the run really descends.
    zs = [p[2] for p in c]
    assert 0 < min(zs) and max(zs) < 1500, (min(zs), max(zs))
assert run["geometry"]["coordinates"][0][2] - run["geometry"]["coordinates"][-1][2] > 200
rows = list(csv.reader(open(sys.argv[2])))
assert rows[0] == ["node", "index", "x", "y", "z"], rows[0]
byNode = {}
for r in rows[1:]: byNode.setdefault(r[0], []).append([float(v) for v in r[2:]])
for n, f in feats.items():
    assert byNode[n] == f["geometry"]["coordinates"], n
PY
msg=$("$o" generate "$data/path_small.xml" --export-paths "$d/beds.kml" 2>&1); rc=$?
[ "$rc" = 2 ] || fail "a .kml export exited with $rc"
case $msg in *"--export-paths"*"unknown path export extension '.kml' (known: .geojson .csv)"*) ;; *) fail "bad extension: $msg" ;; esac
[ -e "$d/beds.kml" ] && fail "a refused export wrote a file"
ls "$d" | grep -q '\.tmp\|~' && fail "temporary files left in $d"
[ "$bad" = 0 ] && echo ok
