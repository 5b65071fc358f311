#!/usr/bin/env bash
# memory_checks.sh ORIGEN OUTDIR: a world too big for the process's memory limit (ulimit -v) is refused up
# front with one line (exit 1) and nothing written, quickly (no evaluation), by generate, render, analyze and
# compare; one that fits still works under the same limit.
set -u
O=$1; OUT=$2
mkdir -p "$OUT"; rm -f "$OUT"/big.r16 "$OUT"/fits.r16
fail() { echo "FAIL: $*"; exit 1; }
start=$(date +%s%N)
msg=$( (ulimit -v 1500000; exec "$O" generate --preset alpine --size 16385 -o "$OUT/big.r16") 2>&1); rc=$?
ms=$(( ($(date +%s%N) - start) / 1000000 ))
[ "$rc" = 1 ] || fail "exit $rc, expected 1: $msg"
[ "$(printf '%s\n' "$msg" | grep -c '')" = 1 ] || fail "more than one line: $msg"
printf '%s\n' "$msg" | grep -Eq "^error: 16385x16385 needs about 2\.0 GiB \(2 maps of 1\.0 GiB at node 'foothills'\), but only [0-9.]+ (GiB|MiB) is available \(ulimit -v\): try a smaller --size$" \
  || fail "unexpected message: $msg"
[ ! -e "$OUT/big.r16" ] || fail "a file was written"
[ "$ms" -lt 5000 ] || fail "took $ms ms: it evaluated before refusing"
# render, analyze and compare check the evaluation the same way (compare names its side).
for c in "render --preset alpine --size 16385 -o $OUT/big.png" "analyze --preset alpine --size 16385" \
         "compare alpine alpine --size 16385 --set-b foothills.weight=0.5 --stats"; do
  # shellcheck disable=SC2086
  msg=$( (ulimit -v 1500000; exec "$O" $c) 2>&1); rc=$?
  [ "$rc" = 1 ] || fail "$c: exit $rc, expected 1: $msg"
  # analyze adds its own 125 bytes a sample (kAnalysisBytesPerSample) to the evaluation's 2.0 GiB: 32.3 GiB
  need='2\.0'; [ "${c%% *}" = analyze ] && need='32\.3'
  printf '%s\n' "$msg" | grep -Eq "^error: (A: )?16385x16385 needs about $need GiB .*\(ulimit -v\): try a smaller --size$" \
    || fail "$c: unexpected output: $msg"
done
[ ! -e "$OUT/big.png" ] || fail "render wrote a file"
# A tile job counts its window, and says so: a 16385² tile of a 32769² world.
msg=$( (ulimit -v 1500000; exec "$O" generate --preset fbm --tiles 2,2 --tile 1,0 --tile-size 16385 -o "$OUT/tile.r16") 2>&1); rc=$?
[ "$rc" = 1 ] || fail "tile: exit $rc, expected 1: $msg"
printf '%s\n' "$msg" | grep -Eq "^error: 16385x16385 needs about 2\.0 GiB .*\(ulimit -v\): try more tiles or a smaller --tile-size$" \
  || fail "tile: unexpected output: $msg"
[ ! -e "$OUT/tile.r16" ] || fail "a refused tile wrote its file"
msg=$( (ulimit -v 1500000; exec "$O" generate --preset alpine --size 2049 -o "$OUT/fits.r16") 2>&1) || fail "2049² under the same limit: $msg"
[ -s "$OUT/fits.r16" ] || fail "2049² wrote nothing"
echo ok
