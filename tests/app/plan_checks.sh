#!/usr/bin/env bash
# plan_checks.sh OROGEN DATA CASE: the files `orogen plan` writes (src/app/cmd_plan.cpp, docs/tiles.md
# "Running a plan"). Works in its own mktemp -d folder; prints "ok" when every check of CASE passed.
#   files_local  a project of local and radius nodes (fbm + blur): no seam pass, jobs.txt has N*M lines, line
#                k is tile (k % N, k / N) writing DIR/tiles/NAME_I_J.EXT with --if-changed; project.xml is the
#                document as evaluated (--set applied); tiles.json agrees; a re-plan keeps finished tiles
#                (fails if this build's node types claim no reach)
#   files_seam   a project with droplet erosion: 2*N*M lines, pass 1 the overlaps, pass 2 the seam jobs;
#                a 65,536^2 plan (16x16 tiles of 4097) is written in under a second of CPU
#   pack         --tile-naming unreal: the jobs leave naming to generate; the pack's files, names, sizes and
#                NAME.pack.json after run-parallel.sh; a size Unity refuses exits 2 and writes nothing
#   bad          zero tiles, more tiles than samples, a tile outside the plan, an unknown runner or format, a
#                non-empty folder that is not a plan, a plan of another document: exit 2, one line naming
#                what is allowed, nothing written (nor changed)
#   k8s          job.yaml (and job-seam.yaml) parse as YAML; the container's command, run with each
#                JOB_COMPLETION_INDEX by the real orogen (found on PATH, as in the image) in a plan folder
#                without its tiles/ and overlaps/ folders, runs exactly that line of the jobs file, both passes
#                of a hydraulic-erosion plan, and writes every tile (the jobs file's lines then say "up to
#                date"); each pod's peak RSS (/usr/bin/time -f %M) is within the memory it requests, and
#                requests and limits are tiles.json's request in MiB. submit-k8s.sh, with a stand-in kubectl,
#                exits 0 after both Jobs complete, and exits 1 within 30 s when the first Job failed (without
#                applying the seam Job); a seam job without the overlap folder names that folder and flag only
#   memory       real jobs of a GeoTIFF fbm plan, a terrace plan (a range node: the coarse range pass) and a
#                hydraulic plan (both passes) peak (/usr/bin/time -f %M) within the plan's request, as each
#                runner states it: tiles.json, submit-slurm.sh's --mem, job.yaml's requests and limits
#   ranges       a plan with a Range node (mesas: terrace) runs the coarse range pass once (DIR/ranges.json,
#                also in tiles.json); its jobs read it (--ranges) and do not run the pass ("note: range pass"
#                is absent), and their tiles are bit-identical, with the same content key, to standalone tiles
#                that computed the ranges; changed ranges make a tile stale; a foreign or malformed file, or
#                --ranges for a document without Range nodes or without --tiles: exit 2
#   if_changed   generate --if-changed skips a current -o OUT ("up to date: OUT") and writes it again for
#                another document, a changed sample, a missing sidecar or a truncated file
set -u
o=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); data=$(cd "$2" && pwd); case=$3
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
bad=0
fail() { echo "FAIL: $*"; bad=1; }
plan() { "$o" plan "$@" >"$t/plan.txt" 2>&1 || { fail "orogen plan $*: $(cat "$t/plan.txt")"; return 1; }; }
# py FILE.py ARGS: a python3 check that prints FAIL lines
py() { python3 - "$@"; }

# check_lines DIR N M PASSES: the jobs files of a plan (python: exact words of each line)
check_lines() {
  py "$1" "$2" "$3" "$4" "$o" <<'EOF' || bad=1
import json, shlex, sys
d, n, m, passes, orogen = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
plan = json.load(open(f"{d}/tiles.json"))
lines = open(f"{d}/jobs.txt").read().splitlines()
bad = []
if len(lines) != passes * n * m: bad.append(f"jobs.txt has {len(lines)} lines, want {passes}*{n}*{m}")
if plan["passes"] != passes or plan["tiling"]["needs_seam_pass"] != (passes == 2):
    bad.append(f"tiles.json passes {plan['passes']}, seam pass {plan['tiling']['needs_seam_pass']}")
if len(plan["jobs"]) != len(lines): bad.append(f"tiles.json has {len(plan['jobs'])} jobs, jobs.txt {len(lines)}")
for p in range(1, passes + 1):
    own = open(f"{d}/jobs_pass{p}.txt").read().splitlines()
    outs = open(f"{d}/outputs_pass{p}.txt").read().splitlines()
    if own != lines[(p - 1) * n * m: p * n * m]: bad.append(f"jobs_pass{p}.txt is not its part of jobs.txt")
    for k, line in enumerate(own):
        i, j = k % n, k // n
        w = shlex.split(line)
        job = plan["jobs"][(p - 1) * n * m + k]
        if job["command"] != line or job["tile"] != [i, j] or job["pass"] != p:
            bad.append(f"tiles.json job {(p - 1) * n * m + k} does not match line {k} of pass {p}")
        want = [orogen, "generate", f"{d}/project.xml", "--tiles", f"{n},{m}", "--tile", f"{i},{j}"]
        if w[:7] != want: bad.append(f"pass {p} line {k}: {line!r} does not start with {want}")
        seam = passes == 2
        if seam and w[w.index("--pass") + 1] != ("overlap" if p == 1 else "seam"):
            bad.append(f"pass {p} line {k}: wrong --pass: {line!r}")
        writes = not seam or p == 2
        out = f"{d}/tiles/{plan['name']}_{i}_{j}.{plan['format']}"
        if writes:
            if w[-2:] != ["-o", out] or "--if-changed" not in w: bad.append(f"pass {p} line {k}: {line!r} does not write {out} --if-changed")
            if outs[k] != out or job["output"] != out: bad.append(f"outputs_pass{p}.txt line {k} is {outs[k]!r}, want {out}")
        elif "-o" in w or outs[k] != "": bad.append(f"pass 1 line {k} of a seam plan writes a tile: {line!r}")
        r, win = job["rect"], job["window"]
        if not (win["x0"] <= r["x0"] and win["y0"] <= r["y0"] and win["x0"] + win["width"] >= r["x0"] + r["width"]
                and win["y0"] + win["height"] >= r["y0"] + r["height"]):
            bad.append(f"job {k}: window {win} does not hold its tile {r}")
mem = plan["memory"]
est = mem["per_job_max_bytes"] + mem["base_rss_bytes"] + mem["range_pass_bytes"]
if mem["per_job_max_bytes"] != max(j["memory_bytes"] for j in plan["jobs"]) or mem["request_bytes"] != est + est * mem["margin_percent"] // 100:
    bad.append(f"memory: {mem} is not the largest job's estimate plus the base and the range pass, plus the margin")
# shared edges: tile i+1 starts on tile i's last column
rects = {(job["pass"], *job["tile"]): job["rect"] for job in plan["jobs"]}
for (p, i, j), r in rects.items():
    east, south = rects.get((p, i + 1, j)), rects.get((p, i, j + 1))
    if i + 1 < n and (not east or east["x0"] != r["x0"] + r["width"] - 1): bad.append(f"tile {i},{j}: no shared edge with {i+1},{j}")
    if j + 1 < m and (not south or south["y0"] != r["y0"] + r["height"] - 1): bad.append(f"tile {i},{j}: no shared edge with {i},{j+1}")
    if i + 1 == n and r["x0"] + r["width"] != plan["grid"]["world_width"]: bad.append(f"tile {i},{j} does not end on the world's east edge")
    if j + 1 == m and r["y0"] + r["height"] != plan["grid"]["world_height"]: bad.append(f"tile {i},{j} does not end on the world's south edge")
for b in bad: print("FAIL:", b)
sys.exit(1 if bad else 0)
EOF
}

# one_line_error RC ARGS...: orogen plan exits RC with one "error: " line; the line is left in $t/err.txt
one_line_error() {
  local rc=$1; shift
  "$o" plan "$@" >"$t/err.txt" 2>&1; local got=$?
  [ "$got" = "$rc" ] || fail "plan $*: exit $got, want $rc: $(cat "$t/err.txt")"
  [ "$(grep -c '' "$t/err.txt")" = 1 ] && grep -q '^error: ' "$t/err.txt" || fail "plan $*: want one error line: $(cat "$t/err.txt")"
}

case $case in
  files_local)
    d=$t/local
    plan "$data/tiles_local.xml" --tiles 3,2 --tile-size 33 --out "$d" --runner parallel --set fbm.octaves=3 --name hills --format r16 || exit 1
    if grep -q '"needs_seam_pass": true' "$d/tiles.json" && grep -A3 '"global_nodes"' "$d/tiles.json" | grep -q '"fbm"'; then
      echo "FAIL: this build's fbm and blur do not declare their reach (NodeType::reach() is Global by default), so every plan has a seam pass; the core's reach declarations make this test run"
      exit 1
    fi
    check_lines "$d" 3 2 1
    grep -q '<param key="octaves" value="3"' "$d/project.xml" || fail "project.xml lacks the --set value: $(cat "$d/project.xml")"
    grep -q '"world_width": 97' "$d/tiles.json" || fail "3 tiles of 33 are not a 97-sample world"
    [ -x "$d/run-parallel.sh" ] || fail "no executable run-parallel.sh"
    # A re-plan of the same document rewrites the scripts and keeps the tiles.
    echo done >"$d/tiles/hills_0_0.r16"
    rm "$d/run-parallel.sh"
    plan "$data/tiles_local.xml" --tiles 3,2 --tile-size 33 --out "$d" --runner slurm --set fbm.octaves=3 --name hills --format r16 || exit 1
    [ "$(cat "$d/tiles/hills_0_0.r16")" = done ] || fail "a re-plan of the same document removed a finished tile"
    [ -x "$d/submit-slurm.sh" ] && [ -x "$d/run-slurm.sbatch" ] || fail "the re-plan wrote no Slurm scripts"
    ;;
  files_seam)
    d=$t/seam
    plan "$data/tiles_seam.xml" --tiles 3,2 --out "$d" --runner parallel || exit 1
    check_lines "$d" 3 2 2
    grep -q '"hydraulic"' "$d/tiles.json" || fail "tiles.json does not name hydraulic as a global node"
    grep -q 'run_pass joblog-seam jobs_pass2.txt' "$d/run-parallel.sh" || fail "run-parallel.sh has no seam pass"
    # 65,536^2: 16x16 tiles of 4097 samples (a 65537^2 world), 512 jobs.
    start=$(date +%s%N)
    plan "$data/tiles_seam.xml" --tiles 16,16 --tile-size 4097 --out "$t/big" --runner slurm || exit 1
    ms=$(( ($(date +%s%N) - start) / 1000000 ))
    check_lines "$t/big" 16 16 2
    grep -q '"world_width": 65537' "$t/big/tiles.json" || fail "16 tiles of 4097 are not a 65537-sample world"
    [ "$ms" -lt 1000 ] || fail "the 65536^2 plan took $ms ms (wanted under 1000)"
    ;;
  pack)
    # --tile-naming: the jobs let generate name and encode each tile for the engine; run-parallel.sh writes
    # the Unreal pack (names, 127-sample tiles, NAME.pack.json) and resumes it.
    d=$t/pack
    plan --preset alpine --tiles 2,2 --tile-size 127 --out "$d" --runner parallel --name alps --tile-naming unreal || exit 1
    grep -q -- "--tile-naming unreal --if-changed -o $d/tiles/alps\$" "$d/jobs_pass1.txt" || fail "jobs: $(head -1 "$d/jobs_pass1.txt")"
    [ "$(sed -n 4p "$d/outputs_pass1.txt")" = "$d/tiles/alps_x1_y1.png" ] || fail "outputs: $(cat "$d/outputs_pass1.txt")"
    JOBS=2 "$d/run-parallel.sh" >"$t/run.txt" 2>&1 || fail "run-parallel.sh: $(tail -3 "$t/run.txt")"
    for f in alps_x0_y0.png alps_x1_y0.png alps_x0_y1.png alps_x1_y1.png alps.pack.json; do
      [ -f "$d/tiles/$f" ] || fail "the pack has no $f: $(ls "$d/tiles")"
    done
    grep -q '"width": 127' "$d/tiles/alps_x1_y1.png.json" || fail "an Unreal tile of 127 is not 127 wide"
    JOBS=2 "$d/run-parallel.sh" >"$t/run2.txt" 2>&1 || fail "second run: $(tail -3 "$t/run2.txt")"
    one_line_error 2 --preset alpine --tiles 2,2 --tile-size 100 --out "$t/pack2" --runner parallel --tile-naming unity
    grep -q -- '--tile-size 100: Unity tiles must be one of 33, 65' "$t/err.txt" || fail "bad Unity size: $(cat "$t/err.txt")"
    [ -e "$t/pack2" ] && fail "a refused pack plan wrote $t/pack2"
    ;;
  bad)
    d=$t/out
    one_line_error 2 --preset fbm --size 65 --tiles 0,2 --out "$d" --runner parallel
    grep -q 'must be at least 1,1 tiles' "$t/err.txt" || fail "zero tiles: $(cat "$t/err.txt")"
    one_line_error 2 --preset fbm --size 65 --tiles 65,2 --out "$d" --runner parallel
    grep -q 'has room for at most 64,64 tiles' "$t/err.txt" || fail "more tiles than samples: $(cat "$t/err.txt")"
    one_line_error 2 --preset fbm --size 65 --tiles 2,2 --tile 2,0 --out "$d" --runner parallel
    grep -q -- '--tile 2,0: must be within 0,0 and 1,1' "$t/err.txt" || fail "tile outside: $(cat "$t/err.txt")"
    one_line_error 2 --preset fbm --size 65 --tiles 2,2 --out "$d" --runner pbs
    grep -q -- '--runner pbs: must be parallel, slurm or k8s' "$t/err.txt" || fail "unknown runner: $(cat "$t/err.txt")"
    one_line_error 2 --preset fbm --size 65 --tiles 2,2 --out "$d" --runner parallel --format bmp
    grep -q -- '--format bmp: must be tif, png, r16 or exr' "$t/err.txt" || fail "unknown format: $(cat "$t/err.txt")"
    one_line_error 2 --preset fbm --size 65 --tiles two --out "$d" --runner parallel
    grep -q -- '--tiles two: expected N,M' "$t/err.txt" || fail "bad --tiles: $(cat "$t/err.txt")"
    one_line_error 2 --preset fbm --size 65 --tiles 2,2 --tile-size 1 --out "$d" --runner parallel
    grep -q -- '--tile-size 1: must be between 2 and' "$t/err.txt" || fail "bad --tile-size: $(cat "$t/err.txt")"
    [ -e "$d" ] && fail "a refused plan wrote $d: $(ls -R "$d")"
    # A folder with other files, and a plan of another document: refused, left as they were.
    mkdir -p "$t/other" && echo mine >"$t/other/notes.txt"
    one_line_error 2 --preset fbm --size 65 --tiles 2,2 --out "$t/other" --runner parallel
    grep -q 'is not empty and holds no plan' "$t/err.txt" || fail "foreign folder: $(cat "$t/err.txt")"
    [ "$(ls "$t/other")" = notes.txt ] || fail "a refused plan wrote into a foreign folder: $(ls "$t/other")"
    plan --preset fbm --size 65 --tiles 2,2 --out "$t/earlier" --runner parallel || exit 1
    before=$(cd "$t/earlier" && find . -type f -exec sha256sum {} + | sort)
    one_line_error 2 --preset fbm --size 65 --seed 9 --tiles 2,2 --out "$t/earlier" --runner parallel
    grep -q 'holds a plan of another document' "$t/err.txt" || fail "another document: $(cat "$t/err.txt")"
    one_line_error 2 --preset fbm --size 65 --tiles 4,2 --out "$t/earlier" --runner parallel
    grep -q 'holds a plan of another tile grid' "$t/err.txt" || fail "another grid: $(cat "$t/err.txt")"
    [ "$(cd "$t/earlier" && find . -type f -exec sha256sum {} + | sort)" = "$before" ] || fail "a refused plan changed the earlier plan"
    ;;
  k8s)
    # The image's orogen: the real one, through a stand-in that records its arguments and peak RSS.
    mkdir -p "$t/bin"
    cat >"$t/bin/orogen" <<EOF
#!/bin/bash
python3 -c 'import json, sys; print(json.dumps(sys.argv[1:]))' "\$@" >"\$ARGS_OUT"
exec /usr/bin/time -f %M -o "\$RSS_OUT" "$o" "\$@"
EOF
    chmod +x "$t/bin/orogen"
    for project in tiles_local tiles_seam; do
      d=$t/$project
      plan "$data/$project.xml" --tiles 3,2 --tile-size 33 --out "$d" --runner k8s --name "$project" --threads 1 || exit 1
      rm -rf "$d/tiles" "$d/overlaps"  # a volume that holds the plan's files only: the pods make the folders
      PATH=$t/bin:$PATH py "$d" "$t" <<'EOF' || bad=1
import json, shlex, subprocess, sys, os
import yaml
d, t = sys.argv[1], sys.argv[2]
plan = json.load(open(f"{d}/tiles.json"))
n, m = plan["grid"]["tiles_x"], plan["grid"]["tiles_y"]
bad = []
seam = plan["tiling"]["needs_seam_pass"]
files = ["job.yaml"] + (["job-seam.yaml"] if seam else [])
if not seam and os.path.exists(f"{d}/job-seam.yaml"): bad.append("job-seam.yaml without a seam pass")
want_mem = f"{plan['memory']['request_mib']}Mi"
if plan["memory"]["request_mib"] * 2**20 < plan["memory"]["request_bytes"] or (plan["memory"]["request_mib"] - 1) * 2**20 >= plan["memory"]["request_bytes"]:
    bad.append(f"request_mib {plan['memory']['request_mib']} is not request_bytes {plan['memory']['request_bytes']} in MiB")
peak = 0
for p, name in enumerate(files, start=1):
    docs = [x for x in yaml.safe_load_all(open(f"{d}/{name}")) if x]
    if len(docs) != 1: bad.append(f"{name}: {len(docs)} documents"); continue
    job = docs[0]
    spec = job["spec"]
    if job["kind"] != "Job" or job["apiVersion"] != "batch/v1": bad.append(f"{name}: not a batch/v1 Job")
    if spec.get("completionMode") != "Indexed" or spec.get("completions") != n * m: bad.append(f"{name}: not an Indexed Job of {n*m}")
    c = spec["template"]["spec"]["containers"][0]
    res = c["resources"]
    if res["requests"]["memory"] != want_mem or res["limits"]["memory"] != want_mem:
        bad.append(f"{name}: memory {res} is not the plan's {want_mem}")
    limit = int(res["limits"]["memory"].removesuffix("Mi")) * 2**20
    if c["volumeMounts"][0]["mountPath"] != d: bad.append(f"{name}: the plan folder is not mounted at {d}")
    lines = open(f"{d}/jobs_pass{p}.txt").read().splitlines()
    for k in range(n * m):
        # Kubernetes turns $$ into $ in args, then the container runs command + args.
        args = [a.replace("$$", "$") for a in c["args"]]
        env = dict(os.environ, JOB_COMPLETION_INDEX=str(k), ARGS_OUT=f"{t}/args.json", RSS_OUT=f"{t}/rss.txt")
        for f in env["ARGS_OUT"], env["RSS_OUT"]:
            if os.path.exists(f): os.remove(f)
        out = subprocess.run(c["command"] + args, env=env, capture_output=True, text=True)
        got = json.load(open(env["ARGS_OUT"])) if os.path.exists(env["ARGS_OUT"]) else None
        want = shlex.split(lines[k])[1:]
        if got != want: bad.append(f"{name} index {k}: runs {got}, line {k} is {want}")
        if out.returncode != 0: bad.append(f"{name} index {k}: exit {out.returncode}: {out.stderr.strip()}"); continue
        rss = int(open(env["RSS_OUT"]).read().split()[-1]) * 1024
        peak = max(peak, rss)
        if rss > limit: bad.append(f"{name} index {k}: peak RSS {rss / 2**20:.1f} MiB, over its limit {res['limits']['memory']}")
last = len(files)
outs = open(f"{d}/outputs_pass{last}.txt").read().splitlines()
lines = open(f"{d}/jobs_pass{last}.txt").read().splitlines()
for k, (line, out) in enumerate(zip(lines, outs)):
    if not os.path.isfile(out): bad.append(f"the pods wrote no tile {out}"); continue
    side = json.load(open(out + ".json"))
    if (side.get("width"), side.get("height")) != (33, 33): bad.append(f"{out}: {side.get('width')}x{side.get('height')}, want 33x33")
    r = subprocess.run(["bash", "-c", line], capture_output=True, text=True)
    if r.stdout.strip() != f"up to date: {out}": bad.append(f"line {k} of jobs_pass{last}.txt after the pods: {r.stdout.strip()} {r.stderr.strip()}")
print(f"{d}: pods peaked at {peak / 2**20:.1f} MiB, the Job requests {want_mem}")
for b in bad: print("FAIL:", b)
sys.exit(1 if bad else 0)
EOF
    done
    # submit-k8s.sh with a stand-in kubectl: `get` reports the Job's true conditions ($KSTATE); `wait` blocks
    # until Complete, as kubectl wait --for=condition=complete does for a Job that failed.
    mkdir -p "$t/kbin"
    cat >"$t/kbin/kubectl" <<'EOF'
#!/bin/bash
echo "$*" >>"$KLOG"
case $1 in
  apply) echo "job.batch created" ;;
  get) printf '%s' "$KSTATE" ;;
  wait) while :; do case " $KSTATE " in *" Complete "*) exit 0 ;; esac; sleep 1; done ;;
  *) exit 1 ;;
esac
EOF
    chmod +x "$t/kbin/kubectl"
    d=$t/tiles_seam
    # A seam job without the overlap folder: the error names the folder and flag, not the project.
    rm -rf "$d/overlaps" "$d/tiles"/tiles_seam_0_0.*
    bash -c "$(sed -n 1p "$d/jobs_pass2.txt")" >"$t/err.txt" 2>&1
    # (--if-changed first says why the missing tile is written; then the one error line)
    [ $? = 1 ] && [ "$(grep -v '^--if-changed: .* is out of date (no file); writing it again$' "$t/err.txt")" = "error: $d/overlaps: --overlap-dir: no such folder (pass 1, --pass overlap, writes it)" ] ||
      fail "a seam job without its overlap folder: $(cat "$t/err.txt")"
    KLOG=$t/klog KSTATE="SuccessCriteriaMet Complete" PATH=$t/kbin:$PATH timeout 30 "$d/submit-k8s.sh" >"$t/k.txt" 2>&1
    rc=$?
    [ $rc = 0 ] || fail "submit-k8s.sh with Jobs that complete: exit $rc: $(cat "$t/k.txt")"
    [ "$(grep -c '^apply' "$t/klog")" = 2 ] && grep -q "^apply -f $d/job-seam.yaml" "$t/klog" ||
      fail "submit-k8s.sh did not apply both Jobs: $(cat "$t/klog")"
    rm -f "$t/klog"
    KLOG=$t/klog KSTATE="FailureTarget Failed" PATH=$t/kbin:$PATH timeout 30 "$d/submit-k8s.sh" >"$t/k.txt" 2>&1
    rc=$?
    [ $rc = 1 ] || fail "submit-k8s.sh with a failed Job: exit $rc (124: still waiting after 30 s), want 1: $(cat "$t/k.txt")"
    grep -q 'job-seam.yaml' "$t/klog" && fail "submit-k8s.sh applied the seam Job after the first failed: $(cat "$t/klog")"
    grep -q 'failed' "$t/k.txt" || fail "submit-k8s.sh did not say the Job failed: $(cat "$t/k.txt")"
    ;;
  memory)
    # Each plan for the three runners (the same request), its jobs run for real in order, every peak RSS within it.
    check_memory() {  # NAME PLAN-ARGS...
      local name=$1; shift
      for r in parallel slurm k8s; do plan "$@" --out "$t/$name-$r" --runner $r --threads 1 || return 1; done
      py "$t/$name" <<'EOF' || bad=1
import json, re, subprocess, sys
import yaml
base = sys.argv[1]
plan = json.load(open(f"{base}-parallel/tiles.json"))
mib = plan["memory"]["request_mib"]
bad = []
slurm = re.findall(r"--mem=(\d+)M", open(f"{base}-slurm/submit-slurm.sh").read())
if not slurm or any(int(x) != mib for x in slurm): bad.append(f"submit-slurm.sh asks --mem={slurm}, tiles.json {mib} MiB")
for f in ["job.yaml"] + (["job-seam.yaml"] if plan["passes"] == 2 else []):
    res = yaml.safe_load(open(f"{base}-k8s/{f}"))["spec"]["template"]["spec"]["containers"][0]["resources"]
    if res["requests"]["memory"] != f"{mib}Mi" or res["limits"]["memory"] != f"{mib}Mi": bad.append(f"{f}: {res}, tiles.json {mib} MiB")
peak = 0
for job in plan["jobs"]:  # pass 1, then pass 2
    r = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", f"{base}.rss", "bash", "-c", job["command"]], capture_output=True, text=True)
    if r.returncode != 0: bad.append(f"job {job['index']}: exit {r.returncode}: {r.stderr.strip()}"); continue
    rss = int(open(f"{base}.rss").read().split()[-1]) * 1024
    peak = max(peak, rss)
    if rss > mib * 2**20:
        bad.append(f"job {job['index']} ({job['command'].split(' ', 1)[1]}): peak RSS {rss / 2**20:.1f} MiB, over the plan's request of {mib} MiB")
print(f"{base}: jobs peaked at {peak / 2**20:.1f} MiB, request {mib} MiB ({plan['memory']})")
for b in bad: print("FAIL:", b)
sys.exit(1 if bad else 0)
EOF
    }
    check_memory fbm --preset fbm --tiles 2,2 --size 65
    check_memory terrace --preset mesas --tiles 2,2 --size 513 --format r16
    check_memory eroded "$data/tiles_seam.xml" --tiles 2,2 --tile-size 65
    ;;
  ranges)
    # A plan with a Range node (mesas: terrace) runs the coarse range pass once and records it; its jobs read it.
    d=$t/mesas
    plan --preset mesas --size 129 --tiles 2,2 --out "$d" --runner parallel --format r16 --threads 1 || exit 1
    grep -q 'the range pass' "$t/plan.txt" || fail "orogen plan did not say it ran the range pass: $(cat "$t/plan.txt")"
    [ -f "$d/ranges.json" ] || { fail "the plan wrote no ranges.json: $(ls "$d")"; exit 1; }
    python3 - "$d" <<'EOF' || bad=1
import json, sys
d = sys.argv[1]
plan, ranges = json.load(open(f"{d}/tiles.json")), json.load(open(f"{d}/ranges.json"))
bad = []
if plan.get("ranges", {}).get("ranges") != ranges["ranges"] or set(ranges["ranges"]) != set(plan["tiling"]["range_nodes"]):
    bad.append(f"tiles.json's ranges {plan.get('ranges')} are not ranges.json's {ranges['ranges']} for {plan['tiling']['range_nodes']}")
for job in plan["jobs"]:
    if f"--ranges {d}/ranges.json" not in job["command"]: bad.append(f"job {job['index']} does not read the ranges: {job['command']}")
for b in bad: print("FAIL:", b)
sys.exit(1 if bad else 0)
EOF
    for k in 1 2 3 4; do
      line=$(sed -n ${k}p "$d/jobs_pass1.txt"); out=$(sed -n ${k}p "$d/outputs_pass1.txt")
      i=$(((k - 1) % 2)); j=$(((k - 1) / 2))
      bash -c "$line" >"$t/job.txt" 2>&1 || fail "job $k: $(cat "$t/job.txt")"
      grep -q 'note: range pass' "$t/job.txt" && fail "job $k ran the range pass itself: $(cat "$t/job.txt")"
      # The same tile by a standalone generate, which runs the pass itself (and says so): the same bytes, the same key.
      "$o" generate --preset mesas --size 129 --tiles 2,2 --tile $i,$j --normalise range --threads 1 -o "$t/own_$k.r16" >"$t/own.txt" 2>&1 ||
        fail "standalone tile $i,$j: $(cat "$t/own.txt")"
      grep -q "note: range pass: .*node 'steps'" "$t/own.txt" || fail "a standalone tile did not say it ran the range pass: $(cat "$t/own.txt")"
      cmp -s "$out" "$t/own_$k.r16" || fail "tile $i,$j from the recorded ranges differs from the one that computed them"
      key() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['document']['content_key'])" "$1.json"; }
      [ "$(key "$out")" = "$(key "$t/own_$k.r16")" ] || fail "tile $i,$j: content key $(key "$out") from the recorded ranges, $(key "$t/own_$k.r16") computed"
    done
    line=$(sed -n 1p "$d/jobs_pass1.txt"); out=$(sed -n 1p "$d/outputs_pass1.txt")
    [ "$(bash -c "$line" 2>&1)" = "up to date: $out" ] || fail "a finished job run again is not up to date: $(bash -c "$line" 2>&1)"
    # Other ranges make the tile stale: it is written again, from them.
    cp "$d/ranges.json" "$t/ranges.orig"
    python3 - "$d/ranges.json" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
for r in j["ranges"].values(): r[1] = r[1] * 1.25
json.dump(j, open(sys.argv[1], "w"), indent=2)
EOF
    got=$(bash -c "$line" 2>&1)
    [ "$got" != "up to date: $out" ] || fail "changed ranges left the tile up to date"
    cmp -s "$out" "$t/own_1.r16" && fail "the tile from changed ranges has the old samples"
    cp "$t/ranges.orig" "$d/ranges.json"
    # A ranges file of another document, a malformed one, and --ranges for a document without Range nodes: exit 2.
    plan --preset mesas --size 129 --seed 5 --tiles 2,2 --out "$t/other" --runner parallel --format r16 || exit 1
    "$o" generate --preset mesas --size 129 --tiles 2,2 --tile 0,0 --ranges "$t/other/ranges.json" -o "$t/x.r16" >"$t/err.txt" 2>&1
    [ $? = 2 ] && grep -q -- "--ranges $t/other/ranges.json: the ranges of another document" "$t/err.txt" || fail "foreign ranges: $(cat "$t/err.txt")"
    echo '{"kind": "nothing"}' >"$t/bad.json"
    "$o" generate --preset mesas --size 129 --tiles 2,2 --tile 0,0 --ranges "$t/bad.json" -o "$t/x.r16" >"$t/err.txt" 2>&1
    [ $? = 2 ] && grep -q 'not an Orogen ranges file' "$t/err.txt" || fail "malformed ranges: $(cat "$t/err.txt")"
    "$o" generate --preset fbm --size 129 --tiles 2,2 --tile 0,0 --ranges "$d/ranges.json" -o "$t/x.r16" >"$t/err.txt" 2>&1
    [ $? = 2 ] && grep -q 'this document has no Range node' "$t/err.txt" || fail "ranges without a Range node: $(cat "$t/err.txt")"
    "$o" generate --preset fbm --size 129 --ranges "$d/ranges.json" -o "$t/x.r16" >"$t/err.txt" 2>&1
    [ $? = 2 ] && grep -q -- '--ranges needs --tiles' "$t/err.txt" || fail "--ranges without --tiles: $(cat "$t/err.txt")"
    ;;
  if_changed)
    # generate --if-changed (app/tile_resume.hpp): what each job of a plan runs with. A stale file says why
    # on stderr and is written again; a current one prints "up to date: OUT" and nothing else.
    f=$t/w.r16
    gen_ic() { "$o" generate --preset fbm --size 33 --threads 1 "$@" --if-changed -o "$f" 2>&1; }
    stale() { echo "--if-changed: $f is out of date ($1); writing it again"; }
    [ "$(gen_ic)" = "$(stale "no file")" ] && [ -f "$f" ] || fail "the first run: $(gen_ic)"
    [ "$(gen_ic)" = "up to date: $f" ] || fail "an unchanged document and file: $(gen_ic)"
    [ "$(gen_ic --seed 5)" = "$(stale "made from another document")" ] || fail "another document: $(gen_ic --seed 5)"
    [ "$(gen_ic --seed 5)" = "up to date: $f" ] || fail "the rewritten file is not up to date"
    python3 -c "import sys; p=sys.argv[1]; b=bytearray(open(p,'rb').read()); b[100]^=1; open(p,'wb').write(b)" "$f"
    [ "$(gen_ic --seed 5)" = "$(stale "its samples do not match its sidecar")" ] || fail "a file whose samples changed: $(gen_ic --seed 5)"
    [ "$(gen_ic --seed 5)" = "up to date: $f" ] || fail "the repaired file is not up to date"
    rm "$f.json"
    [ "$(gen_ic --seed 5)" = "$(stale "no sidecar")" ] && [ -f "$f.json" ] || fail "a file without its sidecar was not written again"
    truncate -s 100 "$f"
    [ "$(gen_ic --seed 5)" = "$(stale "its samples do not match its sidecar")" ] || fail "a truncated file was reported up to date"
    "$o" generate --preset fbm --size 33 --if-changed --normal-map "$t/n.png" >"$t/err.txt" 2>&1
    [ $? = 2 ] && grep -q -- '^error: --if-changed: give -o OUT' "$t/err.txt" || fail "--if-changed without -o: $(cat "$t/err.txt")"

    # Export options shape the bytes (issue 26 item 4): --bits 8 --normalise range --flip-y was "up to date"
    # with a 16-bit, unflipped file.
    f=$t/b.png
    gen_ic >/dev/null
    [ "$(gen_ic)" = "up to date: $f" ] || fail "b.png: an unchanged run: $(gen_ic)"
    [ "$(gen_ic --bits 8 --normalise range --flip-y)" = "$(stale "written with other export options")" ] ||
      fail "other export options: $(gen_ic --bits 8 --normalise range --flip-y)"
    py "$f" <<'PY' || fail "b.png was not rewritten as 8-bit and flipped"
import json, sys
j = json.load(open(sys.argv[1] + ".json"))
assert j["export"]["bits"] == 8 and j["export"]["flip_y"] is True and j["export"]["normalise"] == "range", j["export"]
assert open(sys.argv[1], "rb").read(25)[24] == 8, "the PNG's bit depth"
PY
    [ "$(gen_ic --bits 8 --normalise range --flip-y)" = "up to date: $f" ] || fail "the 8-bit file is not up to date"
    [ "$(gen_ic --bits 8 --normalise range --flip-y --png-compression 9)" = "$(stale "written with other export options")" ] ||
      fail "another PNG compression level is other bytes"
    # Every --export file counts too: a missing one is written again.
    gen_ic --export "fbm=$t/e.png" >/dev/null
    [ "$(gen_ic --export "fbm=$t/e.png")" = "up to date: $f" ] || fail "-o and --export current: $(gen_ic --export "fbm=$t/e.png")"
    rm "$t/e.png"
    [ "$(gen_ic --export "fbm=$t/e.png")" = "--if-changed: $t/e.png is out of date (no file); writing it again" ] && [ -f "$t/e.png" ] ||
      fail "a missing --export file was not written again"

    # An input file's content (issue 26 items 4, 5): an image node's file replaced is stale; the project's
    # path spelled three ways is one key (it was three).
    d=$t/img; mkdir -p "$d/sub"
    "$o" generate --preset fbm --size 33 --no-sidecar -o "$d/in.png" >/dev/null 2>&1 || fail "the image input"
    cat >"$d/img.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="1">
  <terrain width="33" height="33" size-m="1000" max-height-m="200" seed="7"/>
  <node id="dem" type="image" name="DEM" enabled="true">
    <param key="path" value="sub/../in.png"/>
  </node>
</orogen-project>
XML
    f=$d/out.png
    img_ic() { "$o" generate "$1" --threads 1 --if-changed -o "$f" 2>&1; }
    img_ic "$d/img.xml" >/dev/null
    for spelling in "$d/img.xml" "img.xml" "./img.xml" "sub/../img.xml"; do
      [ "$(cd "$d" && img_ic "$spelling")" = "up to date: $f" ] || fail "project spelled $spelling: $(cd "$d" && img_ic "$spelling")"
    done
    # --cache keys on the same canonical paths: the second spelling is a hit.
    "$o" generate "$d/img.xml" --cache "$t/cache" --stats -o "$t/c1.png" 2>/dev/null | grep -q '"cache":"miss"' || fail "--cache: the first run is not a miss"
    (cd "$d/sub" && "$o" generate ../img.xml --cache "$t/cache" --stats -o "$t/c2.png" 2>/dev/null) | grep -q '"cache":"hit"' ||
      fail "--cache: the project spelled ../img.xml from another folder is not a hit"
    (cd "$d" && "$o" verify out.png --json >"$t/v.json" 2>&1) || fail "verify of a matching file: $(cat "$t/v.json")"
    py "$t/v.json" <<'PY' || fail "verify: the content key does not match for a matching file"
import json, sys
j = json.loads(open(sys.argv[1]).readline())
assert j["ok"] and j["content_key_matches"] and j["changed_input"] is None, j
PY
    "$o" generate --preset fbm --size 33 --seed 9 --no-sidecar -o "$d/in.png" >/dev/null 2>&1
    "$o" verify "$f" >"$t/v.txt" 2>&1 && fail "verify passed after its input file changed"
    grep -q "input file $d/in.png (node 'dem', parameter 'path') changed since the export" "$t/v.txt" ||
      fail "verify does not name the changed input: $(cat "$t/v.txt")"
    grep -q "reads it differently" "$t/v.txt" && fail "verify blames Orogen for a changed input: $(cat "$t/v.txt")"
    case $(img_ic "$d/img.xml") in
      "--if-changed: $f is out of date (input file $d/in.png (node 'dem', parameter 'path') changed since the export: "*) ;;
      *) fail "a replaced input file: $(img_ic "$d/img.xml")" ;;
    esac
    [ "$(img_ic "$d/img.xml")" = "up to date: $f" ] || fail "the file made from the new input is not up to date"
    ;;
  *) echo "unknown case $case"; exit 2 ;;
esac
[ $bad = 0 ] && echo ok
exit $bad
