#!/usr/bin/env bash
# verify_checks.sh OROGEN OUTDIR CASE: `orogen verify FILE` (src/app/cmd_verify.cpp, docs/export.md
# "Verifying exports"). Prints "ok" when every check of CASE passed.
#   formats    a fresh export of every heightmap format and option (png 8/16, tif 16/32, exr, r16, raw
#              big-endian + flip-y, asc, --normalise range) and of --export outputs (a node's height, masks)
#              verifies: exit 0, one "ok: ... matches its document (samples xxh64 ...)" line; --json says ok
#   edit       one sample changed in the file (r16, big-endian flipped raw, asc): exit 1, "changed after
#              export", and exactly 1 sample differs from the document's heights
#   document   a parameter value changed in the sidecar's recorded document: exit 1, "its document was
#              changed", and the samples that differ are counted
#   input      the document is unchanged but the PNG its image node reads was rewritten: exit 1, "the heights
#              its document gives differ", with how many samples and by how much
#   usage      no sidecar, a sidecar without hashes (older Orogen) or without a document (editor exports), a
#              malformed sidecar (FILE:LINE), a mesh,
#              a normal map, no such file: exit 2 and one line each
set -u
o=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); d=$2/verify-$3; case=$3
rm -rf "$d" && mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
gen() { "$o" generate --size 33 --threads 1 "$@" >"$d/gen.txt" 2>&1 || { fail "orogen generate $*: $(cat "$d/gen.txt")"; return 1; }; }
# expect RC REGEX FILE [ARGS]: orogen verify FILE ARGS exits with RC and prints exactly one line matching REGEX
expect() {
  local rc=$1 re=$2; shift 2
  local out got
  out=$("$o" verify "$@" 2>&1); got=$?
  [ "$got" = "$rc" ] || { fail "verify $*: exit $got, want $rc: $out"; return; }
  [ "$(printf '%s\n' "$out" | grep -c '')" = 1 ] || fail "verify $*: want one line: $out"
  printf '%s\n' "$out" | grep -Eq -- "$re" || fail "verify $*: output does not match /$re/: $out"
}
# poke FILE OFFSET: adds 1 to the byte at OFFSET (a 16-bit sample's low byte) in place
poke() { python3 -c "import sys; p,o=sys.argv[1],int(sys.argv[2]); b=bytearray(open(p,'rb').read()); b[o]=(b[o]+1)%256; open(p,'wb').write(b)" "$1" "$2"; }
ok_re='^ok: .* matches its document \(samples xxh64 [0-9a-f]{16}, [0-9]+ samples\)$'

case $case in
  formats)
    gen --preset alpine -o "$d/a.png" || exit 1
    gen --preset alpine --bits 8 -o "$d/a8.png" || exit 1
    gen --preset alpine -o "$d/a.tif" || exit 1
    gen --preset alpine --bits 32 -o "$d/a32.tif" || exit 1
    gen --preset alpine -o "$d/a.exr" --flip-y || exit 1
    gen --preset alpine -o "$d/a.r16" || exit 1
    gen --preset alpine -o "$d/a.raw" --big-endian --flip-y || exit 1
    gen --preset alpine -o "$d/a.asc" || exit 1
    gen --preset fbm --set fbm.octaves=3 --seed 9 -o "$d/r.png" --normalise range || exit 1
    gen "$(dirname "$0")/data/erosion_small.xml" -o "$d/e.png" --export "stream-power:flow=$d/flow.png" \
      --export "stream-power:flow=$d/flow.exr" --export "stream-power=$d/sp.r16" || exit 1
    # taller than one block of 64 rows, not a multiple of it, flipped: every sample type
    for f in t8.png t16.tif t32.tif t.asc; do
      "$o" generate --preset alpine --size 37x133 --threads 2 --flip-y -o "$d/$f" $([ "$f" = t8.png ] && echo --bits 8) \
        $([ "$f" = t32.tif ] && echo --bits 32) >"$d/gen.txt" 2>&1 || fail "generate $f: $(cat "$d/gen.txt")"
    done
    for f in a.png a8.png a.tif a32.tif a.exr a.r16 a.raw a.asc r.png e.png flow.png flow.exr sp.r16 t8.png t16.tif t32.tif t.asc; do
      expect 0 "$ok_re" "$d/$f"
    done
    j=$("$o" verify --json "$d/a.r16" 2>&1) || fail "verify --json: exit $?: $j"
    printf '%s\n' "$j" | grep -q '"ok":true' || fail "--json: $j"
    printf '%s\n' "$j" | grep -q '"differing_samples":0' || fail "--json: $j"
    grep -q '"project": "<?xml' "$d/a.png.json" || fail "the sidecar has no project text"
    grep -q 'stream-power:flow' "$d/flow.png.json" || fail "the mask's sidecar does not name its source"
    grep -q 'seed=\\"9\\"' "$d/r.png.json" || fail "the recorded document lacks --seed 9"
    grep -q 'key=\\"octaves\\" value=\\"3\\"' "$d/r.png.json" || fail "the recorded document lacks --set fbm.octaves=3"
    ;;
  edit)
    gen --preset alpine -o "$d/a.r16" || exit 1
    poke "$d/a.r16" 1000
    expect 1 '^error: .*a\.r16: changed after export: its samples hash to [0-9a-f]{16}, its sidecar recorded [0-9a-f]{16} \(against its document: 1 of 1089 samples differ, by up to 1 file unit \([0-9.e-]+ m\)\)$' "$d/a.r16"
    gen --preset alpine -o "$d/b.raw" --big-endian --flip-y || exit 1
    poke "$d/b.raw" 2001  # the low byte of sample 1000, big-endian
    expect 1 '^error: .*b\.raw: changed after export: .*1 of 1089 samples differ, by up to 1 file unit' "$d/b.raw"
    gen --preset alpine -o "$d/c.asc" || exit 1
    # the first height of the third row, one metre higher
    python3 - "$d/c.asc" <<'EOF' || fail "cannot edit the .asc"
import sys
p = sys.argv[1]
lines = open(p).read().split('\n')
row = 6 + 2
v = lines[row].split(' ')
v[0] = repr(float(v[0]) + 1.0)
lines[row] = ' '.join(v)
open(p, 'w').write('\n'.join(lines))
EOF
    expect 1 '^error: .*c\.asc: changed after export: .*1 of 1089 samples differ, by up to 1(\.0+[0-9]*)? m\)$' "$d/c.asc"
    ;;
  document)
    gen --preset fbm -o "$d/a.r16" || exit 1
    python3 - "$d/a.r16.json" <<'EOF' || fail "cannot edit the sidecar"
import json, sys
p = sys.argv[1]
j = json.load(open(p))
old = '<param key="octaves" value="6"/>'
if old not in j['document']['project']: sys.exit("fbm's octaves are not 6 in the recorded document")
j['document']['project'] = j['document']['project'].replace(old, '<param key="octaves" value="2"/>')
json.dump(j, open(p, 'w'), indent=2)
EOF
    expect 1 '^error: .*a\.r16\.json: its document was changed after export \(text xxh64 [0-9a-f]{16}, recorded [0-9a-f]{16}\): [0-9]+ of 1089 samples differ, by up to [0-9]+ file units' "$d/a.r16"
    ;;
  input)
    gen --preset ridged -o "$d/dem.png" || exit 1
    cat >"$d/p.xml" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="33" height="33" size-m="1000" max-height-m="200" seed="7"/>
  <node id="dem" type="image" name="DEM" enabled="true">
    <param key="path" value="dem.png"/>
  </node>
</orogen-project>
EOF
    gen "$d/p.xml" -o "$d/h.r16" || exit 1
    expect 0 "$ok_re" "$d/h.r16"
    # the input rewritten with other heights: same document, other terrain (run from another folder, so the
    # recorded base_dir is the one that is used)
    gen --preset fbm -o "$d/dem.png" || exit 1
    (cd / && expect 1 '^error: .*h\.r16: the heights its document gives differ from the export: [0-9]+ of 1089 samples differ, by up to [0-9]+ file units \([0-9.e+-]+ m\) \(samples xxh64 [0-9a-f]{16}, recorded [0-9a-f]{16}\)$' "$d/h.r16")
    ;;
  usage)
    gen --preset fbm -o "$d/a.r16" --no-sidecar || exit 1
    expect 2 '^error: .*a\.r16: no sidecar a\.r16\.json beside it' "$d/a.r16"
    gen --preset fbm -o "$d/old.png" || exit 1
    python3 -c "import json,sys; p=sys.argv[1]; j=json.load(open(p)); [j.pop(k) for k in ('samples','document','export','sidecar_version')]; json.dump(j, open(p,'w'), indent=2)" "$d/old.png.json"
    expect 2 '^error: old\.png\.json has no sample hash: written by an Orogen from before `orogen verify`' "$d/old.png"
    gen --preset fbm -o "$d/nodoc.png" || exit 1
    python3 -c "import json,sys; p=sys.argv[1]; j=json.load(open(p)); j.pop('document'); json.dump(j, open(p,'w'), indent=2)" "$d/nodoc.png.json"
    expect 2 '^error: nodoc\.png\.json records no document \(written by the editor or orogen render --heightmap\)' "$d/nodoc.png"
    gen --preset fbm -o "$d/m.png" || exit 1
    head -c 200 "$d/m.png.json" >"$d/m.tmp" && mv "$d/m.tmp" "$d/m.png.json"
    expect 2 '^error: .*m\.png\.json:[0-9]+: malformed sidecar: ' "$d/m.png"
    gen --preset fbm -o "$d/t.png" || exit 1
    python3 -c "import json,sys; p=sys.argv[1]; j=json.load(open(p)); j['samples']['hash']='xyz'; json.dump(j, open(p,'w'), indent=2)" "$d/t.png.json"
    expect 2 "^error: .*t\\.png\\.json:[0-9]+: malformed sidecar: 'samples\\.hash' must be 16 hex digits$" "$d/t.png"
    gen --preset fbm -o "$d/mesh.glb" || exit 1
    expect 2 '^error: .*mesh\.glb: a mesh: orogen verify checks heightmaps and node masks' "$d/mesh.glb"
    gen --preset fbm -o "$d/h.png" --normal-map "$d/n.png" || exit 1
    expect 2 '^error: .*n\.png: a normal-map export: orogen verify checks heightmaps and node masks' "$d/n.png"
    expect 2 '^error: .*absent\.png: no such file$' "$d/absent.png"
    expect 2 '^error: .*x\.bmp: unknown output extension' "$d/x.bmp"
    ;;
  *) fail "unknown case $case" ;;
esac
[ "$bad" = 0 ] && echo ok
exit "$bad"
