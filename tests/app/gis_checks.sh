#!/usr/bin/env bash
# gis_checks.sh OROGEN CASE: GeoTIFF export, DEM import and `orogen stitch` (docs/gis.md), read back with
# gdal-bin's own tools (gdalinfo, gdal_translate). Prints "ok" when every check of CASE passed. Everything is
# written in a private mktemp -d folder, removed at the end.
#   geotiff_info      --crs EPSG:32633 --origin 500000,4600000 --nodata -9999: gdalinfo -json reports that CRS,
#                     the geotransform of pixels centred on the samples (origin - spacing/2, pixel = spacing),
#                     nodata -9999, Float32, AREA_OR_POINT=Area, the sidecar's height range; `orogen verify` ok
#   geotiff_cog       --cog: gdalinfo reports LAYOUT=COG; --geotiff alone: georeferenced, no CRS, not a COG
#   geotiff_bad_crs   --crs EPSG:999999: exit 2, one line naming it, nothing written (the folder stays empty);
#                     a geographic CRS and a flag without a .tif output: exit 2 too
#   geotiff_dem_import  a terrain exported in metres, rewritten by GDAL (gdal_translate: float GeoTIFF, Int16
#                     GeoTIFF, VTP .bt), read by an image node with the same size and max height: the same
#                     heights in metres (float: within 1 mm; Int16: within the 0.5 m rounding); an SRTM .hgt
#                     made from it: metres, and its pixel size in metres (`orogen analyze`)
#   stitch_vrt, stitch_tif  a 193^2 GeoTIFF cut into 3x3 tiles sharing their edge samples (gdal_translate
#                     -srcwin, one pixel of overlap): the stitched .vrt and .tif give back every sample and the
#                     geotransform of the whole
#   stitch_generated_tiles  the 3x3 tiles of `orogen generate --tiles 3,3 --tile I,J --crs ...` stitch into the
#                     whole-world GeoTIFF exactly (samples and geotransform)
#   stitch_refuses    mixed pixel sizes, mixed CRSs (one line naming both files, exit 1), an empty folder (exit 2),
#                     a mosaic bigger than the free disk (exit 1 naming the bytes, nothing written)
#   no_gdal_at_start  `orogen` does not link libgdal (ldd), and a PNG export never loads it (LD_DEBUG) while a
#                     GeoTIFF export does
set -u
o=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); case=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
bad=0
fail() { echo "FAIL: $*"; bad=1; }
gen() { "$o" generate --threads 1 "$@" >"$d/gen.txt" 2>&1 || { fail "orogen generate $*: $(cat "$d/gen.txt")"; return 1; }; }
# json FILE PYTHON-EXPRESSION: evaluates the expression with j = the JSON of FILE; fails the test when false
json() {
  python3 - "$1" "$2" <<'EOF' || fail "$1: $2"
import json, sys
j = json.load(open(sys.argv[1]))
ok = eval(sys.argv[2])
if not ok:
    print("  got:", json.dumps(j)[:2000])
sys.exit(0 if ok else 1)
EOF
}
# same_grid A B TOL: two rasters have the same size, geotransform and samples (within TOL), read by GDAL
same_grid() {
  gdal_translate -q -of AAIGrid "$1" "$d/a.asc" && gdal_translate -q -of AAIGrid "$2" "$d/b.asc" ||
    { fail "gdal_translate $1 $2"; return; }
  python3 - "$d/a.asc" "$d/b.asc" "$3" <<'EOF' || fail "$1 and $2 differ"
import sys
def read(p):
    head, vals = {}, []
    for line in open(p):
        parts = line.split()
        if parts and parts[0][0].isalpha():
            head[parts[0].lower()] = float(parts[1])
        else:
            vals += [float(v) for v in parts]
    return head, vals
(ha, a), (hb, b), tol = read(sys.argv[1]), read(sys.argv[2]), float(sys.argv[3])
if ha != hb or len(a) != len(b):
    print("  headers:", ha, hb, len(a), len(b)); sys.exit(1)
worst = max(abs(x - y) for x, y in zip(a, b))
if worst > tol:
    print("  samples differ by up to", worst); sys.exit(1)
EOF
}

case $case in
  geotiff_info)
    gen --preset alpine --size 65 --crs EPSG:32633 --origin 500000,4600000 --nodata -9999 -o "$d/a.tif" || exit 1
    gdalinfo -json -stats "$d/a.tif" >"$d/info.json" 2>&1 || fail "gdalinfo: $(cat "$d/info.json")"
    rm -f "$d/a.tif.aux.xml"
    s=187.5  # alpine: 12 km wide, 64 sample spacings
    json "$d/info.json" "'ID[\"EPSG\",32633]' in j['coordinateSystem']['wkt']"
    json "$d/info.json" "all(abs(a - b) < 1e-6 for a, b in zip(j['geoTransform'], [500000 - $s / 2, $s, 0, 4600000 + $s / 2, 0, -$s]))"
    json "$d/info.json" "j['size'] == [65, 65] and j['bands'][0]['type'] == 'Float32'"
    json "$d/info.json" "j['bands'][0]['noDataValue'] == -9999"
    json "$d/info.json" "j['metadata']['']['AREA_OR_POINT'] == 'Area'"
    json "$d/info.json" "j['cornerCoordinates']['upperLeft'] == [500000 - $s / 2, 4600000 + $s / 2]"
    # heights in metres: the band's range is the sidecar's
    python3 - "$d/info.json" "$d/a.tif.json" <<'EOF' || fail "GeoTIFF heights are not the sidecar's metres"
import json, sys
b = json.load(open(sys.argv[1]))['bands'][0]
s = json.load(open(sys.argv[2]))
ok = abs(b['minimum'] - s['min_height_m']) < 1e-3 and abs(b['maximum'] - s['max_height_m']) < 1e-3 and s['max_height_m'] > 100
ok = ok and s['geotiff']['crs'] == 'EPSG:32633' and s['geotiff']['nodata'] == -9999 and s['geotiff']['origin'] == {'x': 500000, 'y': 4600000}
sys.exit(0 if ok else 1)
EOF
    out=$("$o" verify "$d/a.tif" 2>&1) || fail "orogen verify: $out"
    ;;
  geotiff_cog)
    gen --preset fbm --size 129 --crs EPSG:3857 --cog -o "$d/c.tif" || exit 1
    gdalinfo -json "$d/c.tif" >"$d/c.json" 2>&1 || fail "gdalinfo: $(cat "$d/c.json")"
    json "$d/c.json" "j['metadata'].get('IMAGE_STRUCTURE', {}).get('LAYOUT') == 'COG'"
    json "$d/c.json" "'ID[\"EPSG\",3857]' in j['coordinateSystem']['wkt'] and j['bands'][0]['type'] == 'Float32'"
    json "$d/c.tif.json" "j['geotiff']['cog'] is True"
    gen --preset fbm --size 33 --geotiff -o "$d/g.tif" || exit 1
    gdalinfo -json "$d/g.tif" >"$d/g.json" 2>&1 || fail "gdalinfo: $(cat "$d/g.json")"
    json "$d/g.json" "j['metadata'].get('IMAGE_STRUCTURE', {}).get('LAYOUT') != 'COG' and 'coordinateSystem' not in j"
    json "$d/g.json" "j['geoTransform'][1] == 10000 / 32 and j['geoTransform'][0] == -10000 / 64"
    ;;
  geotiff_bad_crs)
    mkdir "$d/out"
    out=$("$o" generate --preset fbm --size 33 --crs EPSG:999999 -o "$d/out/x.tif" 2>&1); rc=$?
    [ $rc = 2 ] || fail "unknown CRS: exit $rc, want 2: $out"
    [ "$out" = "error: --crs EPSG:999999: GDAL does not know this CRS (e.g. EPSG:3857, EPSG:32633)" ] ||
      fail "unknown CRS: $out"
    [ -z "$(ls -A "$d/out")" ] || fail "unknown CRS: files were written: $(ls -A "$d/out")"
    out=$("$o" generate --preset fbm --size 33 --crs EPSG:4326 -o "$d/out/x.tif" 2>&1); rc=$?
    [ $rc = 2 ] && [ "$(printf '%s\n' "$out" | grep -c '')" = 1 ] && [[ $out == *"geographic"* ]] ||
      fail "geographic CRS: exit $rc: $out"
    out=$("$o" generate --preset fbm --size 33 --cog -o "$d/out/x.png" 2>&1); rc=$?
    [ $rc = 2 ] && [ "$out" = "error: --cog needs a .tif output (-o NAME.tif)" ] || fail "--cog with .png: exit $rc: $out"
    out=$("$o" generate --preset fbm --size 33 --origin abc -o "$d/out/x.tif" 2>&1); rc=$?
    [ $rc = 2 ] && [ "$out" = "error: --origin abc: expected X,Y in metres" ] || fail "--origin abc: exit $rc: $out"
    [ -z "$(ls -A "$d/out")" ] || fail "bad flags: files were written: $(ls -A "$d/out")"
    ;;
  geotiff_dem_import)
    gen --preset alpine --size 65 --crs EPSG:32633 --origin 500000,4600000 -o "$d/whole.tif" || exit 1
    gdal_translate -q -of GTiff -ot Float32 "$d/whole.tif" "$d/dem_f32.tif" || fail "gdal_translate float"
    gdal_translate -q -of GTiff -ot Int16 "$d/whole.tif" "$d/dem_i16.tif" || fail "gdal_translate Int16"
    gdal_translate -q -of BT -ot Float32 "$d/whole.tif" "$d/dem.bt" || fail "gdal_translate BT"
    mh=$(python3 -c "import json; print(json.load(open('$d/whole.tif.json'))['max_height_setting_m'])")
    for dem in dem_f32.tif dem_i16.tif dem.bt; do
      cat >"$d/p.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="65" height="65" size-m="12000" max-height-m="$mh" seed="1"/>
  <node id="dem" type="image" name="DEM" enabled="true">
    <param key="path" value="$dem"/>
  </node>
</orogen-project>
EOF
      gen "$d/p.xml" --crs EPSG:32633 --origin 500000,4600000 -o "$d/back.tif" || continue
      tol=0.001
      [ "$dem" = dem_i16.tif ] && tol=0.5
      same_grid "$d/whole.tif" "$d/back.tif" $tol
      # and the heights are metres, not 0..1 of the sample type's range
      json "$d/back.tif.json" "j['max_height_m'] > 100"
    done
    # SRTM .hgt (Int16 metres, 3 arc-seconds, geographic): heights in metres, the pixel size converted at the
    # tile's latitude (1/1200 degree at 45.5 N: 65.02 m)
    gdal_translate -q -ot Int16 -of SRTMHGT -a_srs EPSG:4326 -a_ullr 14.99958333 46.00041667 16.00041667 44.99958333 \
      -outsize 1201 1201 "$d/whole.tif" "$d/N45E015.hgt" 2>/dev/null || fail "gdal_translate SRTMHGT"
    "$o" analyze "$d/N45E015.hgt" --json >"$d/hgt.json" 2>&1 || fail "orogen analyze .hgt: $(cat "$d/hgt.json")"
    json "$d/hgt.json" "j['width'] == 1201 and abs(j['spacing_m'] - 65.02) < 0.01 and j['max_height_m'] == 1.0"
    python3 - "$d/hgt.json" "$d/whole.tif.json" <<'EOF2' || fail ".hgt heights are not the source's metres"
import json, sys
h = json.load(open(sys.argv[1]))['height_m']
s = json.load(open(sys.argv[2]))
sys.exit(0 if abs(h['min'] - s['min_height_m']) <= 1 and abs(h['max'] - s['max_height_m']) <= 1 else 1)
EOF2
    ;;
  stitch_vrt | stitch_tif)
    gen --preset alpine --size 193 --crs EPSG:32633 --origin 500000,4600000 --nodata -9999 -o "$d/whole.tif" || exit 1
    mkdir "$d/tiles"
    for j in 0 1 2; do
      for i in 0 1 2; do
        gdal_translate -q -srcwin $((i * 64)) $((j * 64)) 65 65 "$d/whole.tif" "$d/tiles/t_${j}_${i}.tif" ||
          fail "gdal_translate -srcwin"
      done
    done
    ext=${case#stitch_}
    out=$("$o" stitch "$d/tiles" -o "$d/world.$ext" 2>&1) || fail "orogen stitch: $out"
    [ -z "$out" ] || fail "orogen stitch printed: $out"
    same_grid "$d/whole.tif" "$d/world.$ext" 0
    gdalinfo -json "$d/world.$ext" >"$d/w.json" 2>&1 || fail "gdalinfo: $(cat "$d/w.json")"
    json "$d/w.json" "j['size'] == [193, 193] and j['bands'][0]['type'] == 'Float32' and 'ID[\"EPSG\",32633]' in j['coordinateSystem']['wkt']"
    # stitching again into the tiles' own folder leaves the earlier mosaic out
    out=$("$o" stitch "$d/tiles" -o "$d/tiles/world.tif" 2>&1) && out=$("$o" stitch "$d/tiles" -o "$d/tiles/world.tif" 2>&1) ||
      fail "orogen stitch into its own folder: $out"
    same_grid "$d/whole.tif" "$d/tiles/world.tif" 0
    ;;
  stitch_refuses)
    gen --preset fbm --size 65 --crs EPSG:32633 -o "$d/whole.tif" || exit 1
    mkdir "$d/px" "$d/crs" "$d/empty" "$d/out"
    gdal_translate -q -srcwin 0 0 33 65 "$d/whole.tif" "$d/px/a.tif" && gdal_translate -q -srcwin 32 0 33 65 -outsize 17 33 "$d/whole.tif" "$d/px/b.tif" ||
      fail "gdal_translate"
    out=$("$o" stitch "$d/px" -o "$d/out/w.vrt" 2>&1); rc=$?
    [ $rc = 1 ] && [ "$(printf '%s\n' "$out" | grep -c '')" = 1 ] && [[ $out == "error: tiles $d/px/a.tif and $d/px/b.tif have different pixel sizes ("* ]] ||
      fail "mixed pixel sizes: exit $rc: $out"
    gdal_translate -q -srcwin 0 0 33 65 "$d/whole.tif" "$d/crs/a.tif" && gdal_translate -q -srcwin 32 0 33 65 -a_srs EPSG:3857 "$d/whole.tif" "$d/crs/b.tif" ||
      fail "gdal_translate"
    out=$("$o" stitch "$d/crs" -o "$d/out/w.tif" 2>&1); rc=$?
    [ $rc = 1 ] && [ "$(printf '%s\n' "$out" | grep -c '')" = 1 ] && [[ $out == "error: tiles $d/crs/a.tif and $d/crs/b.tif have different CRSs (WGS 84 / UTM zone 33N and WGS 84 / Pseudo-Mercator)" ]] ||
      fail "mixed CRSs: exit $rc: $out"
    out=$("$o" stitch "$d/empty" -o "$d/out/w.vrt" 2>&1); rc=$?
    [ $rc = 2 ] && [ "$out" = "error: $d/empty: no .tif tiles in this folder" ] || fail "empty folder: exit $rc: $out"
    rm "$d/crs/b.tif"
    out=$(OROGEN_TEST_FREE_BYTES=1000 "$o" stitch "$d/crs" -o "$d/out/w.tif" 2>&1); rc=$?
    [ $rc = 1 ] && [[ $out == "error: -o $d/out/w.tif: the mosaic is 33x65 float32, 8580 bytes "*"1000 bytes free" ]] ||
      fail "no disk space: exit $rc: $out"
    [ -z "$(ls -A "$d/out")" ] || fail "refused stitches wrote files: $(ls -A "$d/out")"
    ;;
  stitch_generated_tiles)
    # the tiles of `orogen generate --tiles 3,3 --tile I,J` as GeoTIFFs: each lands where the whole world's samples
    # are, so their mosaic is the whole-world GeoTIFF, sample for sample and with its geotransform
    gen --preset fbm --size 97 --crs EPSG:32633 --origin 500000,4600000 -o "$d/whole.tif" || exit 1
    mkdir "$d/tiles"
    for j in 0 1 2; do
      for i in 0 1 2; do
        gen --preset fbm --size 97 --tiles 3,3 --tile $i,$j --crs EPSG:32633 --origin 500000,4600000 \
          -o "$d/tiles/t_${j}_${i}.tif" || exit 1
      done
    done
    json "$d/tiles/t_1_2.tif.json" "j['tile']['index'] == [2, 1] and j['geotiff']['world_origin_sample'] == {'column': 64, 'row': 32}"
    out=$("$o" stitch "$d/tiles" -o "$d/world.vrt" 2>&1) || fail "orogen stitch: $out"
    same_grid "$d/whole.tif" "$d/world.vrt" 0
    ;;
  no_gdal_at_start)
    n=$(ldd "$o" | grep -c gdal)
    [ "$n" = 0 ] || fail "orogen links GDAL: $(ldd "$o" | grep gdal)"
    LD_DEBUG=files "$o" generate --preset fbm --size 33 -o "$d/x.png" >/dev/null 2>"$d/ld.txt" || fail "generate png"
    ! grep -q "libgdal" "$d/ld.txt" || fail "a PNG export loaded libgdal"
    LD_DEBUG=files "$o" generate --preset fbm --size 33 --geotiff -o "$d/x.tif" >/dev/null 2>"$d/ld.txt" || fail "generate tif"
    grep -q "liborogen_gdal.so" "$d/ld.txt" && grep -q "libgdal.so" "$d/ld.txt" || fail "a GeoTIFF export did not load the GDAL module"
    ;;
  *)
    echo "unknown case $case"; exit 2 ;;
esac
[ $bad = 0 ] && echo ok
