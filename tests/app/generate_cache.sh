#!/usr/bin/env bash
# generate_cache.sh OROGEN OUTDIR CASE: `orogen generate --cache DIR` (io/result_cache.hpp). Prints "ok" when
# every check of CASE passed.
#   hit      a second run of an unchanged document is a hit ("cache":"hit") and writes byte-identical files;
#            a changed --set misses and gets a file of its own; --export NODE (a port) bypasses the cache;
#   corrupt  a damaged cache file gives one warning, is evaluated again (same heights) and rewritten, so the
#            next run hits;
#   image    a project whose image node reads dem.png: unchanged it hits; dem.png rewritten with other heights
#            (the document unchanged, the file's size or time not) misses and gives the new heights;
#   evict    --cache-max-mb 1 keeps the folder within 1 MiB: the least recently used results go first.
set -u
o=$1; d=$2/cache-$3; case=$3
rm -rf "$d" && mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
# gen OUTDIR ARGS: a run writing OUTDIR/h.png (same name each time: the sidecar names the file); prints --stats
gen() {
  local out=$1; shift
  mkdir -p "$d/$out"
  "$o" generate --preset fbm --size 129 --threads 1 --cache "$d/c" --stats -o "$d/$out/h.png" "$@" 2>"$d/$out/err.txt"
  local rc=$?
  [ "$rc" = 0 ] || { echo "FAIL: orogen generate $* exited with $rc" >&2; cat "$d/$out/err.txt" >&2; }
  return "$rc"
}
state() { printf '%s\n' "$1" | sed -n 's/.*"cache":"\([a-z]*\)".*/\1/p'; }
orcs() { ls "$d/c"/*.orc 2>/dev/null | wc -l; }
case $case in
  hit)
    s1=$(gen a) || bad=1
    [ "$(state "$s1")" = miss ] || fail "first run: want cache miss: $s1"
    [ "$(orcs)" = 1 ] || fail "first run: want one cache file, have $(orcs)"
    s2=$(gen b) || bad=1
    [ "$(state "$s2")" = hit ] || fail "second run: want cache hit: $s2"
    cmp -s "$d/a/h.png" "$d/b/h.png" || fail "the hit's PNG differs from the evaluated one"
    cmp -s "$d/a/h.png.json" "$d/b/h.png.json" || fail "the hit's sidecar differs"
    [ "${s1#*\"min\"}" = "${s2#*\"min\"}" ] || fail "the hit's stats differ: $s1 / $s2"
    s3=$(gen c --set fbm.octaves=3) || bad=1
    [ "$(state "$s3")" = miss ] || fail "--set fbm.octaves=3: want a miss: $s3"
    [ "$(orcs)" = 2 ] || fail "--set: want a second cache file, have $(orcs)"
    cmp -s "$d/a/h.png" "$d/c/h.png" && fail "--set fbm.octaves=3 wrote the unchanged heights"
    s4=$(gen e --export "fbm=$d/e/fbm.png") || bad=1
    [ "$(state "$s4")" = bypass ] || fail "--export: want bypass: $s4"
    ;;
  corrupt)
    gen a >/dev/null || bad=1
    f=$(ls "$d/c"/*.orc)
    printf 'xxxx' | dd of="$f" bs=1 seek=4000 conv=notrunc 2>/dev/null
    s=$(gen b) || bad=1
    [ "$(state "$s")" = miss ] || fail "damaged file: want a miss: $s"
    n=$(grep -c '^warning: --cache: .*\.orc: damaged cache file (checksum mismatch); evaluating again$' "$d/b/err.txt")
    [ "$n" = 1 ] || { cat "$d/b/err.txt"; fail "damaged file: want one warning, have $n"; }
    [ "$(wc -l <"$d/b/err.txt")" = 1 ] || { cat "$d/b/err.txt"; fail "damaged file: more than the warning on stderr"; }
    cmp -s "$d/a/h.png" "$d/b/h.png" || fail "damaged file: the evaluated heights differ"
    s=$(gen c) || bad=1
    [ "$(state "$s")" = hit ] || fail "after the rewrite: want a hit: $s"
    cmp -s "$d/a/h.png" "$d/c/h.png" || fail "after the rewrite: the heights differ"
    ;;
  image)
    mkdir -p "$d/p"
    "$o" generate --preset fbm --size 65 -o "$d/p/dem.png" >/dev/null || fail "could not write dem.png"
    printf '%s\n' '<?xml version="1.0" encoding="UTF-8"?>' '<orogen-project version="1">' \
      '  <terrain width="65" height="65" size-m="2000" max-height-m="500" seed="1"/>' \
      '  <node id="dem" type="image" name="DEM">' '    <param key="path" value="dem.png"/>' '  </node>' \
      '</orogen-project>' >"$d/p/image.xml"
    img() { mkdir -p "$d/$1"; "$o" generate "$d/p/image.xml" --cache "$d/c" --stats -o "$d/$1/h.r16" 2>"$d/$1/err.txt"; }
    s1=$(img a) || fail "image project: $(cat "$d/a/err.txt")"
    s2=$(img b) || bad=1
    [ "$(state "$s1")" = miss ] && [ "$(state "$s2")" = hit ] || fail "image project: want miss then hit: $s1 / $s2"
    sleep 1.1  # a new modification time whatever the file system's resolution
    "$o" generate --preset fbm --size 65 --seed 9 -o "$d/p/dem.png" >/dev/null || fail "could not rewrite dem.png"
    s3=$(img c) || bad=1
    [ "$(state "$s3")" = miss ] || fail "image rewritten: want a miss: $s3"
    cmp -s "$d/a/h.r16" "$d/c/h.r16" && fail "image rewritten: the old heights were written"
    ;;
  evict)
    # 129^2 floats = 66 KiB per file: 1 MiB holds 15 of them; 20 different seeds leave at most 15.
    for s in $(seq 1 20); do gen "s$s" --seed "$s" --cache-max-mb 1 >/dev/null || bad=1; done
    n=$(orcs)
    [ "$n" -le 15 ] && [ "$n" -ge 10 ] || fail "--cache-max-mb 1: want 10..15 files, have $n"
    total=$(du -cb "$d/c"/*.orc | tail -1 | cut -f1)
    [ "$total" -le 1048576 ] || fail "--cache-max-mb 1: the folder holds $total bytes"
    st=$(gen s20b --seed 20 --cache-max-mb 1) || bad=1
    [ "$(state "$st")" = hit ] || fail "the newest result was evicted: $st"
    st=$(gen s1b --seed 1 --cache-max-mb 1) || bad=1
    [ "$(state "$st")" = miss ] || fail "the oldest result was kept: $st"
    ;;
  *) fail "unknown case $case" ;;
esac
[ "$bad" = 0 ] && echo ok
exit 0
