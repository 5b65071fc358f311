#!/usr/bin/env bash
# generate_parallel_exports.sh OROGEN OUTDIR CASE: the encoders of one `orogen generate` run at once (issue 16
# item 2). Prints "ok" when every check of CASE passed.
#   same        height + normal map + colour map + splat maps + --export NODE=FILE in one run are byte for
#               byte the files each flag writes alone (the serial way), with the same sidecars;
#   fail_one    one encoder failing (its sidecar's name is taken by a folder) fails the run with one line
#               naming it and exit 1, and no file of the run is left, not even those written beside it;
#   fail_first  two encoders failing report the first in the serial order (the height map before the
#               colour map), whatever finished first.
set -u
o=$1; d=$2/parallel-$3; case=$3
rm -rf "$d" && mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
common=(generate --preset alpine --size 257 --threads 2)
all() {  # all DIR: every export of the run into DIR
  "$o" "${common[@]}" -o "$1/h.tif" --normal-map "$1/n.png" --color-map "$1/c.png" --splat-maps "$1/s" \
    --export ridges="$1/e.exr"
}
leftovers() { find "$d/$1" -type f | sort; }
case $case in
  same)
    mkdir -p "$d/together" "$d/alone"
    all "$d/together" 2>"$d/err.txt" || fail "the run with every export failed: $(cat "$d/err.txt")"
    "$o" "${common[@]}" -o "$d/alone/h.tif" || fail "-o alone"
    "$o" "${common[@]}" --normal-map "$d/alone/n.png" || fail "--normal-map alone"
    "$o" "${common[@]}" --color-map "$d/alone/c.png" || fail "--color-map alone"
    "$o" "${common[@]}" --splat-maps "$d/alone/s" || fail "--splat-maps alone"
    "$o" "${common[@]}" --export ridges="$d/alone/e.exr" || fail "--export alone"
    n=0
    for f in "$d"/alone/*; do
      g="$d/together/$(basename "$f")"
      cmp -s "$f" "$g" || fail "$(basename "$f") differs when written with the others"
      n=$((n + 1))
    done
    [ "$n" -ge 10 ] || fail "only $n files written alone"
    [ "$(ls "$d/together" | wc -l)" = "$n" ] || fail "the run with every export wrote $(ls "$d/together" | wc -l) files, alone $n"
    ;;
  fail_one)
    mkdir -p "$d/run/c.png.json"  # the colour map's sidecar cannot be written
    all "$d/run" >"$d/out.txt" 2>"$d/err.txt"
    rc=$?
    [ "$rc" = 1 ] || fail "exit code $rc, expected 1"
    [ "$(wc -l <"$d/err.txt")" = 1 ] || fail "want one line on stderr: $(cat "$d/err.txt")"
    grep -q "^error: .*c\.png\.json" "$d/err.txt" || fail "the error does not name c.png.json: $(cat "$d/err.txt")"
    rmdir "$d/run/c.png.json"
    left=$(leftovers run)
    [ -z "$left" ] || fail "files left behind: $left"
    ;;
  fail_first)
    mkdir -p "$d/run/h.tif.json" "$d/run/c.png.json"
    all "$d/run" >"$d/out.txt" 2>"$d/err.txt"
    rc=$?
    [ "$rc" = 1 ] || fail "exit code $rc, expected 1"
    [ "$(wc -l <"$d/err.txt")" = 1 ] || fail "want one line on stderr: $(cat "$d/err.txt")"
    grep -q "^error: .*h\.tif\.json" "$d/err.txt" || fail "the error does not name h.tif.json: $(cat "$d/err.txt")"
    rmdir "$d/run/h.tif.json" "$d/run/c.png.json"
    left=$(leftovers run)
    [ -z "$left" ] || fail "files left behind: $left"
    ;;
  *) fail "unknown case $case" ;;
esac
[ "$bad" = 0 ] && echo ok
exit "$bad"
