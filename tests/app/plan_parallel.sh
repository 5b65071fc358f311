#!/usr/bin/env bash
# plan_parallel.sh OROGEN DATA: a 3x3 plan of a small local/radius project (tiles of 33 samples) run end to end
# under GNU parallel by the plan's run-parallel.sh (docs/tiles.md "Running a plan"). In its own mktemp -d
# folder; prints "ok" when every check passed.
#   - every tile is written, and (with `orogen generate --tiles`) equals the same window of the whole world
#     evaluated at once (r16 --normalise range, the raw samples compared in python3);
#   - a second run runs nothing (the joblog: no tile rewritten, the joblog unchanged), and a job's own line
#     says "up to date: OUT" (--if-changed);
#   - a deleted tile is written again by the next run, and only it;
#   - a job that fails makes run-parallel.sh exit non-zero, and the next run runs it again;
#   - a plan of GeoTIFF tiles stitches itself into world.vrt, which GDAL reads back as the whole world's samples.
#   - a re-plan with another --overlap (a seam plan) drops the joblogs, so the next run runs every job; one
#     with the same jobs keeps them.
# The jobs run orogen through a recorder that counts the runs that evaluated something.
set -u
o=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); data=$(cd "$2" && pwd)
t=$(mktemp -d); [ -n "${KEEP:-}" ] && echo "$t" || trap 'rm -rf "$t"' EXIT
bad=0
fail() { echo "FAIL: $*"; bad=1; }

# The jobs run orogen through a recorder: every run that did work (not "up to date: OUT") is a line of
# runs.log, so the test can count what each run of the plan evaluated.
exe=$t/bin/orogen-recorder
mkdir -p "$t/bin"
cat >"$exe" <<EOF
#!/bin/bash
out=\$("$o" "\$@" 2>&1); rc=\$?
printf '%s\\n' "\$out"
case "\$out" in "up to date: "*) ;; *) [ "\$1" = generate ] && echo "\$*" >>"$t/runs.log" ;; esac
exit \$rc
EOF
chmod +x "$exe"
: >"$t/runs.log"
runs() { grep -c '' "$t/runs.log"; }

d=$t/plan
"$o" plan "$data/tiles_local.xml" --tiles 3,3 --tile-size 33 --out "$d" --runner parallel --format r16 --name hills \
  --orogen "$exe" --threads 1 >"$t/plan.txt" 2>&1 || { echo "FAIL: orogen plan: $(cat "$t/plan.txt")"; exit 1; }
passes=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['passes'])" "$d/tiles.json")
outs=$d/outputs_pass$passes.txt
jobs=$d/jobs_pass$passes.txt
[ "$(grep -c . "$outs")" = 9 ] || fail "want 9 tile files in $outs: $(cat "$outs")"

# The tiles' names and modification times (ns), to see which a run rewrote.
stamps() { while IFS= read -r f; do echo "$f $(stat -c %Y.%y "$f" 2>/dev/null || echo missing)"; done <"$outs"; }
joblines() { cat "$d/joblog" "$d/joblog-seam" 2>/dev/null | grep -c ''; }

# Compares every tile with its window of the whole world.
same_as_world() {
  python3 - "$d/tiles.json" "$t/whole.r16" <<'EOF' || bad=1
import json, struct, sys
plan = json.load(open(sys.argv[1]))
W, H = plan["grid"]["world_width"], plan["grid"]["world_height"]
whole = open(sys.argv[2], "rb").read()
if len(whole) != W * H * 2: print(f"FAIL: whole world has {len(whole)} bytes, want {W*H*2}"); sys.exit(1)
world = struct.unpack(f"<{W*H}H", whole)
bad = 0
last = plan["passes"]
for job in plan["jobs"]:
    if job["pass"] != last: continue
    r = job["rect"]
    data = open(job["output"], "rb").read()
    if len(data) != r["width"] * r["height"] * 2:
        print(f"FAIL: {job['output']}: {len(data)} bytes, want {r['width']}x{r['height']} samples"); bad = 1; continue
    tile = struct.unpack(f"<{r['width']*r['height']}H", data)
    differ = sum(1 for y in range(r["height"]) for x in range(r["width"])
                 if tile[y * r["width"] + x] != world[(r["y0"] + y) * W + r["x0"] + x])
    if differ: print(f"FAIL: {job['output']}: {differ} samples differ from the whole world's window {r}"); bad = 1
sys.exit(bad)
EOF
}

"$o" generate "$data/tiles_local.xml" --size 97 --normalise range --threads 1 -o "$t/whole.r16" >"$t/whole.txt" 2>&1 ||
  fail "whole world: $(cat "$t/whole.txt")"

# 1. The first run writes every tile.
JOBS=2 "$d/run-parallel.sh" >"$t/run1.txt" 2>&1 || fail "run-parallel.sh: exit $?: $(tail -5 "$t/run1.txt")"
while IFS= read -r f; do [ -f "$f" ] || fail "tile $f was not written"; done <"$outs"
same_as_world
[ "$(runs)" = "$(cat "$d"/jobs_pass*.txt | grep -c '')" ] || fail "the first run ran $(runs) jobs"

# 2. A second run runs nothing new; a job's own line says its tile is up to date.
before=$(stamps); log_before=$(joblines); runs_before=$(runs)
sleep 1
JOBS=2 "$d/run-parallel.sh" >"$t/run2.txt" 2>&1 || fail "second run: exit $?: $(tail -5 "$t/run2.txt")"
[ "$(stamps)" = "$before" ] || fail "the second run rewrote tiles: $(diff <(echo "$before") <(stamps))"
[ "$(joblines)" = "$log_before" ] || fail "the second run ran jobs (joblog $log_before -> $(joblines) lines)"
[ "$(runs)" = "$runs_before" ] || fail "the second run ran $(($(runs) - runs_before)) jobs"
line=$(sed -n 5p "$jobs")
out=$(bash -c "$line" 2>&1) || fail "job line 5 failed: $out"
[ "$out" = "up to date: $(sed -n 5p "$outs")" ] || fail "job line 5 did not report its tile up to date: $out"

# 3. A deleted tile, and only it, is written again.
victim=$(sed -n 5p "$outs")
rm "$victim"
before=$(stamps | grep -v "^$victim "); runs_before=$(runs)
JOBS=2 "$d/run-parallel.sh" >"$t/run3.txt" 2>&1 || fail "run after deleting a tile: exit $?: $(tail -5 "$t/run3.txt")"
[ -f "$victim" ] || fail "the deleted tile $victim was not written again"
[ "$(stamps | grep -v "^$victim ")" = "$before" ] || fail "other tiles were rewritten: $(diff <(echo "$before") <(stamps | grep -v "^$victim "))"
[ "$(runs)" = $((runs_before + 1)) ] || fail "after deleting one tile $(($(runs) - runs_before)) jobs ran, want 1"
same_as_world

# 4. A failing job (its output is a folder): non-zero exit; the next run runs it again.
victim=$(sed -n 9p "$outs")
rm "$victim" && mkdir "$victim"
JOBS=2 "$d/run-parallel.sh" >"$t/run4.txt" 2>&1 && fail "run-parallel.sh exited 0 with a failing job"
rmdir "$victim"
JOBS=2 "$d/run-parallel.sh" >"$t/run5.txt" 2>&1 || fail "run after the failure was fixed: exit $?: $(tail -5 "$t/run5.txt")"
[ -f "$victim" ] || fail "the failed tile $victim was not run again"
same_as_world

# 5. GeoTIFF tiles (the default format): run-parallel.sh stitches them into world.vrt, which GDAL reads back as
# exactly the whole world's float32 metres (both through gdal_translate to raw ENVI float32).
g=$t/geo
"$o" plan "$data/tiles_local.xml" --tiles 3,3 --tile-size 33 --out "$g" --runner parallel --name hills \
  --threads 1 >"$t/plan-geo.txt" 2>&1 || fail "orogen plan (GeoTIFF): $(cat "$t/plan-geo.txt")"
JOBS=2 "$g/run-parallel.sh" >"$t/run-geo.txt" 2>&1 || fail "run-parallel.sh (GeoTIFF): $(tail -5 "$t/run-geo.txt")"
[ -f "$g/world.vrt" ] || fail "run-parallel.sh wrote no world.vrt: $(ls "$g")"
"$o" generate "$data/tiles_local.xml" --size 97 --threads 1 --geotiff -o "$t/whole.tif" >"$t/whole-geo.txt" 2>&1 ||
  fail "whole world GeoTIFF: $(cat "$t/whole-geo.txt")"
gdal_translate -q -of ENVI -ot Float32 "$g/world.vrt" "$t/mosaic.bin" && gdal_translate -q -of ENVI -ot Float32 "$t/whole.tif" "$t/whole.bin" ||
  fail "gdal_translate failed"
cmp -s "$t/mosaic.bin" "$t/whole.bin" || fail "the stitched world.vrt differs from the whole world ($(stat -c %s "$t/mosaic.bin") vs $(stat -c %s "$t/whole.bin") bytes)"

# 6. A re-plan of the same folder with another --overlap (a seam plan) drops its joblogs: the next run runs
# every job again (the joblogs' lines would say "done" for jobs that never ran with this overlap), and the
# tiles come out with the new overlap. A re-plan with the same jobs keeps them: the next run runs nothing.
s=$t/seam
seam_plan() {
  "$o" plan "$data/tiles_seam.xml" --tiles 2,2 --tile-size 33 --out "$s" --runner parallel --format r16 --name eroded \
    --orogen "$exe" --threads 1 "$@" >"$t/plan-seam.txt" 2>&1 || fail "orogen plan (seam) $*: $(cat "$t/plan-seam.txt")"
}
overlaps() {
  python3 -c "import json,sys; print(*sorted({json.load(open(f + '.json'))['tile']['overlap'] for f in open(sys.argv[1]).read().split()}))" \
    "$s/outputs_pass2.txt"
}
seam_plan --overlap 20
JOBS=2 "$s/run-parallel.sh" >"$t/run-seam1.txt" 2>&1 || fail "run-parallel.sh (seam): $(tail -5 "$t/run-seam1.txt")"
[ "$(overlaps)" = 20 ] || fail "the seam plan's tiles have overlap $(overlaps), want 20"
seam_plan --overlap 20
grep -q 'joblogs are dropped' "$t/plan-seam.txt" && fail "a re-plan with the same jobs dropped the joblogs: $(cat "$t/plan-seam.txt")"
runs_before=$(runs)
JOBS=2 "$s/run-parallel.sh" >"$t/run-seam2.txt" 2>&1 || fail "run-parallel.sh (seam, same plan): $(tail -5 "$t/run-seam2.txt")"
[ "$(runs)" = "$runs_before" ] || fail "the unchanged seam plan ran $(($(runs) - runs_before)) jobs again"
seam_plan --overlap 12
runs_before=$(runs)
JOBS=2 "$s/run-parallel.sh" >"$t/run-seam3.txt" 2>&1 || fail "run-parallel.sh (seam, --overlap 12): $(tail -5 "$t/run-seam3.txt")"
[ "$(runs)" = $((runs_before + 8)) ] || fail "after a re-plan with --overlap 12, $(($(runs) - runs_before)) jobs ran, want all 8"
[ "$(overlaps)" = 12 ] || fail "after a re-plan with --overlap 12 the tiles have overlap $(overlaps)"

[ $bad = 0 ] || exit 1
echo ok
