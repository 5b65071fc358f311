#!/usr/bin/env bash
# generate_progress.sh OROGEN DATADIR OUTDIR: on a terminal (a pseudo-terminal from `script`), the progress
# line of `orogen generate` names the node being worked on and rises through a long erosion run in many
# steps (not 0 % then 100 %). OROGEN_PROGRESS_AFTER_MS=0 shows it from the start. Prints "ok".
set -u
o=$1; data=$2; d=$3/progress
mkdir -p "$d"
fail() { echo "FAIL: $*"; exit 1; }
command -v script > /dev/null || { echo "ok (no script(1): skipped)"; exit 0; }
OROGEN_PROGRESS_AFTER_MS=0 script -qec "$o generate $data/erosion_small.xml --size 129 --threads 1 -o $d/p.png" \
  /dev/null > "$d/tty.txt" 2>&1 || fail "generate failed: $(cat "$d/tty.txt")"
lines=$(tr '\r' '\n' < "$d/tty.txt" | sed 's/\x1b\[K//g')
for node in stream-power hydraulic thermal; do
  printf '%s\n' "$lines" | grep -q "^generating .*% ($node)$" || fail "no progress line names $node: $lines"
done
steps=$(printf '%s\n' "$lines" | grep -c '^generating .*% (')
[ "$steps" -ge 10 ] || fail "only $steps progress updates"
[ -s "$d/p.png" ] || fail "no output"
echo ok
