#!/usr/bin/env bash
# plan_slurm.sh OROGEN DATA: the slurm runner for real. Starts a single-node Slurm cluster on localhost
# (slurm_cluster.sh, every file in this test's mktemp -d folder, stopped by PID on every exit), plans a 3x2
# world with a seam pass (droplet erosion) for it, submits the plan's submit-slurm.sh and waits (at most
# 180 s) for both job arrays. Prints "ok" when:
#   - every array task of both passes COMPLETED, with the plan's --mem;
#   - the seam array depends on the tile array (afterok) and none of its tasks started before the last
#     task of pass 1 ended;
#   - every task ran its own line of the jobs file (through a recorder of orogen's runs), and every tile
#     file was written (33x33 r16 samples, after every overlap file; a resubmitted job is "up to date");
#   - every task's peak RSS (/usr/bin/time -f %M in the recorder) is within the --mem it was given.
# A cluster that does not start fails the test.
set -u
o=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); data=$(cd "$2" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
t=$(mktemp -d)
trap '"$here/slurm_cluster.sh" stop "$t/slurm"; rm -rf "$t"' EXIT
bad=0
fail() { echo "FAIL: $*"; bad=1; }

"$here/slurm_cluster.sh" start "$t/slurm" || { echo "FAIL: the Slurm cluster did not start"; exit 1; }
. "$t/slurm/env"

# The jobs run orogen through a recorder: "START_NS END_NS ARGS" of every run in runs.log. The last tile's
# overlap is held back 3 s, so a seam job not held back by afterok would start while it runs.
exe=$t/bin/orogen-recorder
mkdir -p "$t/bin"
cat >"$exe" <<EOF
#!/bin/bash
start=\$(date +%s%N)
case " \$* " in *" --tile 2,1 "*"--pass overlap"*) sleep 3 ;; esac
/usr/bin/time -f %M -o "$t/rss.\$\$" "$o" "\$@"; rc=\$?
echo "\$start \$(date +%s%N) \$*" >>"$t/runs.log"
echo "\$(tail -1 "$t/rss.\$\$") \$*" >>"$t/rss.log"
exit \$rc
EOF
chmod +x "$exe"

d=$t/plan
"$o" plan "$data/tiles_seam.xml" --tiles 3,2 --tile-size 33 --out "$d" --runner slurm --format r16 --name eroded \
  --orogen "$exe" --threads 1 >"$t/plan.txt" 2>&1 || { echo "FAIL: orogen plan: $(cat "$t/plan.txt")"; exit 1; }
grep -q '"needs_seam_pass": true' "$d/tiles.json" || { echo "FAIL: the plan of an erosion project has no seam pass"; exit 1; }

ids=$(cd "$t" && "$d/submit-slurm.sh" 2>"$t/submit.txt") || { echo "FAIL: submit-slurm.sh: $(cat "$t/submit.txt")"; exit 1; }
read -r -d '' pass1 pass2 <<<"$ids"
[ -n "${pass1:-}" ] && [ -n "${pass2:-}" ] || { echo "FAIL: submit-slurm.sh printed '$ids', want two job ids"; exit 1; }
dep=$(squeue -h -j "$pass2" -o %E 2>/dev/null)  # while pass 1 runs: afterok:PASS1_*(unfulfilled)
echo "the seam array's dependency while pass 1 ran: ${dep:-(already met)}"
deadline=$(($(date +%s) + 180))
while [ -n "$(squeue -h -j "$pass1,$pass2" 2>/dev/null)" ]; do
  [ "$(date +%s)" -lt "$deadline" ] || { fail "the jobs are still queued after 180 s: $(squeue)"; break; }
  [ "$(squeue -h -j "$pass2" -o %r 2>/dev/null | head -1)" = DependencyNeverSatisfied ] &&
    { fail "the seam array waits for a pass 1 that failed (DependencyNeverSatisfied)"; scancel "$pass2"; break; }
  sleep 0.5
done

# Every task's record: state, memory, dependency, start and end (scontrol keeps them for MinJobAge).
{ scontrol show job -o "$pass1"; scontrol show job -o "$pass2"; } >"$t/jobs.txt" 2>&1
python3 - "$t/jobs.txt" "$pass1" "$pass2" "$d/tiles.json" <<'EOF' || bad=1
import datetime, json, sys
records = [dict(f.split("=", 1) for f in line.split() if "=" in f) for line in open(sys.argv[1]) if line.startswith("JobId=")]
pass1, pass2 = sys.argv[2], sys.argv[3]
plan = json.load(open(sys.argv[4]))
tasks = plan["jobs_per_pass"]
bad = []
when = lambda r, k: datetime.datetime.fromisoformat(r[k])
by = {p: [r for r in records if r.get("ArrayJobId") == p] for p in (pass1, pass2)}
for p, name in ((pass1, "pass 1"), (pass2, "the seam pass")):
    rs = by[p]
    if sorted(int(r["ArrayTaskId"]) for r in rs) != list(range(tasks)):
        bad.append(f"{name}: tasks {sorted(r.get('ArrayTaskId') for r in rs)}, want 0..{tasks-1}")
    for r in rs:
        if r.get("JobState") != "COMPLETED" or r.get("ExitCode") != "0:0":
            bad.append(f"{name} task {r.get('ArrayTaskId')}: {r.get('JobState')} exit {r.get('ExitCode')}")
        if r.get("MinMemoryNode") != f"{plan['memory']['request_mib']}M":
            bad.append(f"{name} task {r.get('ArrayTaskId')}: --mem {r.get('MinMemoryNode')}, plan says {plan['memory']['request_mib']}M")
if not bad:
    end1 = max(when(r, "EndTime") for r in by[pass1])
    start2 = min(when(r, "StartTime") for r in by[pass2])
    print(f"pass 1 ended {end1}, the seam pass started {start2}")
    if start2 < end1: bad.append(f"the seam pass started at {start2}, before pass 1 ended at {end1}")
for b in bad: print("FAIL:", b)
sys.exit(1 if bad else 0)
EOF
# The dependency as submitted (scontrol clears it once met): in the submit script's sbatch line.
grep -q -- "--dependency=afterok:\"\${PASS1%%;\*}\" .*jobs_pass2.txt" "$d/submit-slurm.sh" ||
  fail "submit-slurm.sh does not submit the seam pass with --dependency=afterok on pass 1"
case $dep in "" | *afterok:${pass1}*) ;; *) fail "the seam array's dependency is '$dep', not afterok:$pass1" ;; esac

while IFS= read -r f; do [ -n "$f" ] && { [ -f "$f" ] || fail "tile $f was not written"; }; done <"$d/outputs_pass2.txt"
# Each task ran its own line, once; every seam job started after the last overlap job ended.
python3 - "$t/runs.log" "$d" <<'EOF' || bad=1
import sys
runs = [l.rstrip("\n").split(" ", 2) for l in open(sys.argv[1])]
bad = []
for p in (1, 2):
    want = sorted(l.split(" ", 1)[1] for l in open(f"{sys.argv[2]}/jobs_pass{p}.txt").read().splitlines())
    got = sorted(r[2] for r in runs if ("--pass overlap" in r[2]) == (p == 1))
    if got != want: bad.append(f"pass {p} ran {got}, its jobs file has {want}")
ends1 = [int(r[1]) for r in runs if "--pass overlap" in r[2]]
starts2 = [int(r[0]) for r in runs if "--pass seam" in r[2]]
if ends1 and starts2 and min(starts2) < max(ends1): bad.append("a seam job started before the last overlap job ended")
for b in bad: print("FAIL:", b)
sys.exit(1 if bad else 0)
EOF
python3 - "$d/outputs_pass2.txt" "$d" <<'EOF' || bad=1
import os, sys
tiles = [l for l in open(sys.argv[1]).read().splitlines() if l]
overlaps = [os.path.join(r, f) for r, _, fs in os.walk(f"{sys.argv[2]}/overlaps") for f in fs]
bad = []
if not overlaps: bad.append("pass 1 wrote no overlap files")
for t in tiles:
    if os.path.getsize(t) != 33 * 33 * 2: bad.append(f"{t}: {os.path.getsize(t)} bytes, want 33x33 r16")
if overlaps and tiles and min(os.path.getmtime(t) for t in tiles) < max(os.path.getmtime(o) for o in overlaps):
    bad.append("a tile was written before the last overlap")
for b in bad: print("FAIL:", b)
sys.exit(1 if bad else 0)
EOF
# Every task's peak RSS (/usr/bin/time -f %M, KiB) within the --mem Slurm gave it (this cluster does not
# enforce it: no cgroups).
python3 - "$t/rss.log" "$d/tiles.json" <<'EOF' || bad=1
import json, sys
plan = json.load(open(sys.argv[2]))
mib = plan["memory"]["request_mib"]
rss = [(int(l.split(" ", 1)[0]), l.split(" ", 1)[1].strip()) for l in open(sys.argv[1])]
bad = [f"{args}: peak RSS {k / 1024:.1f} MiB, over --mem={mib}M" for k, args in rss if k * 1024 > mib * 2**20]
print(f"tasks peaked at {max(k for k, _ in rss) / 1024:.1f} MiB, --mem={mib}M")
if len(rss) != 2 * plan["jobs_per_pass"]: bad.append(f"{len(rss)} runs measured, want {2 * plan['jobs_per_pass']}")
for b in bad: print("FAIL:", b)
sys.exit(1 if bad else 0)
EOF
line=$(sed -n 1p "$d/jobs_pass2.txt")
out=$(bash -c "$line" 2>&1)
[ "$out" = "up to date: $(sed -n 1p "$d/outputs_pass2.txt")" ] || fail "a finished seam job run again says: $out"
[ $bad = 0 ] || { tail -5 "$t/slurm/log/slurmctld.log"; ls "$d/logs" && tail -3 "$d"/logs/* | tail -20; exit 1; }
echo ok
