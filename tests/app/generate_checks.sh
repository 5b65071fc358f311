#!/usr/bin/env bash
# generate_checks.sh OROGEN OUTDIR DATADIR CASE: `orogen generate` runs whose output is checked, not just
# their exit code. Prints what it checked and "ok" when all passed.
#   set_by_id          --set fbm.octaves=8 changes the heights (files and --stats differ from the same command
#                      without it, which is itself deterministic) and the saved project holds octaves 8;
#   set_by_name        --set Ridges.octaves=3 (a node name) the same, on alpine's "Ridges" node, to .exr
#                      (heights compared through --stats: EXR headers carry a date);
#   engine_preset_size --size unity-33 to .r16 --big-endian: 33 x 33 x 2 bytes, the sidecar says 33 x 33 and
#                      big-endian, the bytes are the little-endian file's swapped, and a known value (a flat
#                      0.25 of the range: 16384 = 0x4000) reads as 40 00 (00 40 little-endian);
#   project_file       the project's settings and nodes are used: 33 x 33, base 0.2 of max height 200 m gives
#                      exactly 40 m with the hills at weight 0, the hills change it, the file's seed 7 is used;
#   sea_level          --sea-level M reaches the sidecar (sea_level_m) and the saved project; none and a bad value.
set -u
o=$1; d=$2/checks; data=$3; case=$4
mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
# gen ARGS: orogen generate ARGS; a failure is reported on stderr (callers add || bad=1: $(gen) is a subshell)
gen() {
  "$o" generate "$@"
  local rc=$?
  [ "$rc" = 0 ] || echo "FAIL: orogen generate $* exited with $rc" >&2
  return "$rc"
}
# stat KEY: the value of KEY in the last --stats line ($stats)
stat() { printf '%s\n' "$stats" | sed -n "s/.*\"$1\":\([^,}]*\).*/\1/p"; }
# heights: min/max/mean of a --stats line (timings left out)
heights() { printf '%s\n' "$1" | sed -n 's/.*\("min":.*\)}$/\1/p'; }
same() { cmp -s "$1" "$2"; }
# param FILE NODE_ATTR KEY: a parameter's value in a saved project, for the node with NODE_ATTR (id="x")
param() {
  awk -v n="$2" -v k="key=\"$3\"" 'index($0, "<node ") && index($0, n) { inside = 1 }
    inside && index($0, k) { sub(/.*value="/, ""); sub(/".*/, ""); print; exit }
    index($0, "</node>") { inside = 0 }' "$1"
}
sidecar_int() { sed -n "s/^  \"$2\": \([0-9]*\),*$/\1/p" "$1"; }

case $case in
set_by_id | set_by_name)
  if [ "$case" = set_by_id ]; then
    base=(--preset fbm --size 33); set=fbm.octaves=8; ext=png; node='id="fbm"'; key=octaves; want=8
  else
    base=(--preset alpine --size 33); set=Ridges.octaves=3; ext=exr; node='name="Ridges"'; key=octaves; want=3
  fi
  s0=$(gen "${base[@]}" --stats -o "$d/$case-0.$ext" --save-project "$d/$case-0.xml") || bad=1
  s0b=$(gen "${base[@]}" --stats -o "$d/$case-0b.$ext") || bad=1
  s1=$(gen "${base[@]}" --set "$set" --stats -o "$d/$case-1.$ext" --save-project "$d/$case-1.xml") || bad=1
  echo "without --set: $(heights "$s0")"
  echo "with --set $set: $(heights "$s1")"
  [ "$(heights "$s0")" = "$(heights "$s0b")" ] || fail "the same command twice gave different heights"
  if [ "$ext" = png ]; then  # (EXR headers carry the capture date: only the heights compare)
    same "$d/$case-0.$ext" "$d/$case-0b.$ext" || fail "the same command twice wrote different files"
    ! same "$d/$case-0.$ext" "$d/$case-1.$ext" || fail "--set $set did not change the file"
  fi
  [ "$(heights "$s0")" != "$(heights "$s1")" ] || fail "--set $set did not change the heights (--stats)"
  p0=$(param "$d/$case-0.xml" "$node" $key) p1=$(param "$d/$case-1.xml" "$node" $key)
  echo "saved project: node $node $key $p0 without, $p1 with --set"
  [ "$p1" = "$want" ] || fail "the saved project has $key '$p1' for $node, expected $want"
  [ "$p0" != "$want" ] || fail "the preset already had $key $want: the test proves nothing"
  ;;
engine_preset_size)
  gen --preset fbm --size unity-33 -o "$d/u.r16" --big-endian || bad=1
  gen --preset fbm --size unity-33 -o "$d/u-le.r16" || bad=1
  bytes=$(wc -c <"$d/u.r16")
  w=$(sidecar_int "$d/u.r16.json" width) h=$(sidecar_int "$d/u.r16.json" height)
  order=$(sed -n 's/^  "byte_order": "\(.*\)",*$/\1/p' "$d/u.r16.json")
  echo "u.r16: $bytes bytes, sidecar ${w}x${h} $order"
  [ "$bytes" = $((33 * 33 * 2)) ] || fail "u.r16 is $bytes bytes, expected 33*33*2 = 2178"
  [ "$w" = 33 ] && [ "$h" = 33 ] || fail "the sidecar says ${w}x${h}, expected 33x33"
  [ "$order" = big-endian ] || fail "the sidecar says byte order '$order', expected big-endian"
  dd if="$d/u-le.r16" of="$d/u-swapped.r16" conv=swab status=none
  same "$d/u.r16" "$d/u-swapped.r16" || fail "the big-endian file is not the little-endian one byte-swapped"
  ! same "$d/u.r16" "$d/u-le.r16" || fail "--big-endian changed nothing"
  # A known value: flat at 0.25 of the 0..max height range -> 0.25 * 65535 rounds to 16384 = 0x4000.
  flat=("$data/two_nodes.xml" --set hills.weight=0 --set base.height=0.25 --normalise range --size unity-33)
  gen "${flat[@]}" -o "$d/flat.r16" --big-endian || bad=1
  gen "${flat[@]}" -o "$d/flat-le.r16" || bad=1
  be=$(od -An -tx1 -N2 "$d/flat.r16" | tr -d ' ') le=$(od -An -tx1 -N2 "$d/flat-le.r16" | tr -d ' ')
  echo "flat 0.25: first sample bytes $be big-endian, $le little-endian"
  [ "$be" = 4000 ] || fail "big-endian 16384 reads as $be, expected 4000"
  [ "$le" = 0040 ] || fail "little-endian 16384 reads as $le, expected 0040"
  [ "$(wc -c <"$d/flat.r16")" = 2178 ] || fail "flat.r16 is not 2178 bytes"
  [ "$(od -An -tx2 -v --endian=big "$d/flat.r16" | tr -s ' \n' '\n\n' | grep . | sort -u)" = 4000 ] ||
    fail "flat.r16 is not 16384 everywhere"
  ;;
project_file)
  p=$data/two_nodes.xml
  stats=$(gen "$p" --stats -o "$d/p.png") || bad=1
  echo "project: $stats"
  [ "$(stat width)x$(stat height)" = 33x33 ] || fail "not the project's 33x33"
  [ "$(sidecar_int "$d/p.png.json" width)" = 33 ] || fail "the sidecar's width is not the project's 33"
  grep -q '"max_height_setting_m": 200.0' "$d/p.png.json" || fail "the sidecar's max height is not the project's 200 m"
  grep -q '"x": 1000.0' "$d/p.png.json" || fail "the sidecar's size is not the project's 1000 m"
  flat=$(gen "$p" --set hills.weight=0 --stats -o "$d/p-flat.png") || bad=1
  echo "hills at weight 0: $(heights "$flat")"
  awk -v a="$(stats=$flat; stat min)" -v b="$(stats=$flat; stat max)" 'BEGIN { exit !(a > 39.999 && a < 40.001 && b > 39.999 && b < 40.001) }' ||
    fail "base 0.2 of 200 m should give 40 m everywhere"
  [ "$(heights "$stats")" != "$(heights "$flat")" ] || fail "the project's hills node had no effect"
  gen "$p" --seed 7 -o "$d/p-seed7.png" || bad=1
  gen "$p" --seed 8 -o "$d/p-seed8.png" || bad=1
  same "$d/p.png" "$d/p-seed7.png" || fail "--seed 7 (the project's seed) changed the result: the file's seed was not used"
  ! same "$d/p.png" "$d/p-seed8.png" || fail "--seed 8 changed nothing"
  ;;
sea_level)
  # --sea-level writes the sea to the sidecar and the saved project; without it the sidecar says null.
  gen --preset fbm --size 33 --sea-level 412.5 -o "$d/sea.png" --save-project "$d/sea.xml" || bad=1
  grep -q '"sea_level_m": 412.5' "$d/sea.png.json" || fail "sidecar lacks sea_level_m 412.5: $(grep sea "$d/sea.png.json")"
  grep -q 'sea-level-m="412.5"' "$d/sea.xml" || fail "saved project lacks sea-level-m=412.5"
  gen "$d/sea.xml" --sea-level none -o "$d/dry.png" || bad=1
  grep -q '"sea_level_m": null' "$d/dry.png.json" || fail "--sea-level none: sidecar should say null"
  "$o" generate --preset fbm --size 33 --sea-level 2e5 -o "$d/x.png" 2> "$d/err.txt"
  rc=$?
  [ "$rc" = 2 ] || fail "--sea-level 2e5 exited $rc, want 2"
  grep -q "^error: --sea-level 2e5: must be a number of metres between -100000 and 100000, or none" "$d/err.txt" ||
    fail "--sea-level 2e5 message: $(cat "$d/err.txt")"
  ;;
*) fail "unknown case $case" ;;
esac
[ "$bad" = 0 ] && echo ok
