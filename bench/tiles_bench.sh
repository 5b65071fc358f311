#!/usr/bin/env bash
# Tiled worlds under GNU parallel (issue 17, docs/tiles.md): per-job peak RSS for a 4x4 and a 16x16 plan of the
# same tile size, then a world of N x N tiles of S samples (default 4 x 4 of 4097: 16385²) of the alpine
# preset plus one hydraulic erosion node, evaluated as tiles (pass 1 and the seam pass, `parallel -j JOBS`
# with --threads 1 per job) and, where memory allows, whole.
#   bench/tiles_bench.sh [BUILD=build] [S=4097] [N=4] [JOBS=2] [DROPLETS=2000]
# Prints wall times, the per-tile times from parallel's joblog and every job's peak RSS (/usr/bin/time).
set -euo pipefail
B=${1:-build} S=${2:-4097} N=${3:-4} JOBS=${4:-2} DROPLETS=${5:-2000}
O=$(cd "$(dirname "$B/orogen")" && pwd)/orogen
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
command -v parallel >/dev/null || { echo "needs GNU parallel (Debian package parallel)"; exit 1; }

# The project: the alpine preset and one hydraulic node on its terrain.
"$O" generate --preset alpine --save-project "$W/alpine.xml"
python3 - "$W/alpine.xml" "$W/p.xml" "$DROPLETS" <<'PY'
import sys
s = open(sys.argv[1]).read()
node = f'  <node id="rain" type="hydraulic" name="Rain" input="foothills"><param key="droplets" value="{sys.argv[3]}"/></node>\n'
open(sys.argv[2], "w").write(s.replace("  <materials>", node + "  <materials>", 1))
PY

rss() { /usr/bin/time -f %M "$@" 2>&1 >/dev/null | tail -1; }
echo "== peak RSS of one tile job, tiles of 1025, alpine (local) and alpine + hydraulic (pass 1 / seam pass)"
for n in 4 16; do
  mkdir -p "$W/ov$n"
  a=$(rss "$O" generate --preset alpine --tiles $n,$n --tile 1,1 --tile-size 1025 --threads 1 -o "$W/a.r16")
  for j in 0 1 2; do for i in 0 1 2; do
    "$O" generate "$W/p.xml" --tiles $n,$n --tile $i,$j --tile-size 1025 --threads 1 --pass overlap --overlap-dir "$W/ov$n"
  done; done
  p1=$(rss "$O" generate "$W/p.xml" --tiles $n,$n --tile 1,1 --tile-size 1025 --threads 1 --pass overlap --overlap-dir "$W/ov$n")
  p2=$(rss "$O" generate "$W/p.xml" --tiles $n,$n --tile 1,1 --tile-size 1025 --threads 1 --pass seam --overlap-dir "$W/ov$n" -o "$W/s.tif")
  echo "${n}x${n}: alpine ${a} KiB, pass 1 ${p1} KiB, seam pass ${p2} KiB"
done

echo "== ${N}x${N} tiles of ${S} ($(( N * (S - 1) + 1 ))²), alpine + hydraulic (${DROPLETS}/km²), parallel -j ${JOBS}"
mkdir -p "$W/ov" "$W/tiles"
: >"$W/pass1.txt"; : >"$W/pass2.txt"
for ((j = 0; j < N; j++)); do for ((i = 0; i < N; i++)); do
  echo "/usr/bin/time -f '$i,$j %M KiB %e s' -o $W/rss1_${i}_${j}.txt $O generate $W/p.xml --tiles $N,$N --tile $i,$j --tile-size $S --threads 1 --pass overlap --overlap-dir $W/ov" >>"$W/pass1.txt"
  echo "/usr/bin/time -f '$i,$j %M KiB %e s' -o $W/rss2_${i}_${j}.txt $O generate $W/p.xml --tiles $N,$N --tile $i,$j --tile-size $S --threads 1 --pass seam --overlap-dir $W/ov -o $W/tiles/t_${i}_${j}.tif" >>"$W/pass2.txt"
done; done
t0=$(date +%s.%N)
parallel -j "$JOBS" --joblog "$W/joblog1" <"$W/pass1.txt"
t1=$(date +%s.%N)
parallel -j "$JOBS" --joblog "$W/joblog2" <"$W/pass2.txt"
t2=$(date +%s.%N)
python3 - "$W" "$t0" "$t1" "$t2" <<'PY'
import glob, statistics, sys
w, t0, t1, t2 = sys.argv[1], *map(float, sys.argv[2:])
for p, name in (("1", "pass 1 (overlap windows)"), ("2", "seam pass")):
    rows = [l.split("\t") for l in open(f"{w}/joblog{p}").read().splitlines()[1:]]
    times = sorted(float(r[3]) for r in rows)
    rss = sorted(int(open(f).read().split()[1]) for f in glob.glob(f"{w}/rss{p}_*.txt"))
    print(f"{name}: {len(rows)} jobs, per job median {statistics.median(times):.1f} s (min {times[0]:.1f}, max {times[-1]:.1f}), "
          f"peak RSS median {statistics.median(rss)} KiB (min {rss[0]}, max {rss[-1]})")
print(f"wall: pass 1 {t1 - t0:.1f} s, seam pass {t2 - t1:.1f} s, total {t2 - t0:.1f} s")
PY
if [ "${WHOLE:-1}" = 1 ]; then
  echo "== the same world whole"
  /usr/bin/time -f "whole: %M KiB peak RSS, %e s wall" "$O" generate "$W/p.xml" --size $(( N * (S - 1) + 1 )) -o "$W/whole.tif" --stats ||
    echo "whole: does not fit this machine"
fi
