#!/usr/bin/env bash
# docs/make_realism_pictures.sh [OROGEN]: the realism pictures of docs/erosion.md and their tables (seed 1), from
# the real 3" DEM (Jacksboro fault, python-matplotlib-data, at 80 m cells: tools/dem/npz_to_heightmap.py) and the
# five erosion presets, all hillshaded alike (tools/dem/hillshade.py), one row of realism measures a map
# (tools/dem/realism_row.py; corr = the 2 km low-pass correlation with the preset's input node).
# 1. docs/images/erosion/realism-hillshades.png: the whole DEM beside the presets as designed at 513².
# 2. docs/images/erosion/realism-hillshades-80m.png: per preset, the DEM cut to the preset's world extent
#    (tools/dem/crop.py; CROP=nw, the default: from its north-west corner; CROP=relief: the window of largest
#    height variance) | the preset at 80 m cells (--size round(size_m / 80) + 1), 200 px high (nearest).
#    The table gives both crops' figures.
set -euo pipefail
o=${1:-build/orogen}; crop=${CROP:-nw}
here=$(cd "$(dirname "$0")/.." && pwd)
out="$here/docs/images/erosion"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
presets="eroded-alps river-valleys river-coast badlands alluvial-fans"
declare -A input=([eroded-alps]=foothills [river-valleys]=fbm [river-coast]=fbm [badlands]=ridged [alluvial-fans]=basin)
row() { python3 "$here/tools/dem/realism_row.py" "$@"; }
gen() {  # PRESET SIZE: $tmp/PRESET-SIZE.asc and its input node's heights, then its realism row
  "$o" generate --preset "$1" --size "$2" --seed 1 --export "${input[$1]}=$tmp/in.exr" -o "$tmp/$1-$2.asc" \
    --no-sidecar >/dev/null 2>"$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
  "$o" analyze "$tmp/$1-$2.asc" --json --reference "$tmp/in.exr" | row "$1 $2²"
}
python3 "$here/tools/dem/npz_to_heightmap.py" /usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz \
  "$tmp/dem.asc" 2>/dev/null

echo "== as designed at 513², seed 1 (realism-hillshades.png)"
row --header
"$o" analyze "$tmp/dem.asc" --json | row "real DEM (80 m, 30 x 32 km)"
maps=("$tmp/dem.asc")
for p in $presets; do
  gen "$p" 513
  maps+=("$tmp/$p-513.asc")
done
python3 "$here/tools/dem/hillshade.py" "$out/realism-hillshades.png" "${maps[@]}"

echo "== at 80 m cells, seed 1, beside the DEM cut to the same extent (realism-hillshades-80m.png: $crop crops)"
row --header
maps=(); labels=()
for p in $presets; do
  size_m=$(sed -n 's/.*<terrain [^>]*size-m="\([0-9.]*\)".*/\1/p' "$here/assets/presets/$p.xml")
  n=$(python3 -c "import sys; print(int(float(sys.argv[1]) / 80 + 0.5) + 1)" "$size_m")
  km=$(python3 -c "import sys; print('%g' % (float(sys.argv[1]) / 1000))" "$size_m")
  for at in nw relief; do
    xy=$(python3 "$here/tools/dem/crop.py" "$tmp/dem.asc" "$tmp/dem-$p-$at.asc" "$n" --at "$at" 2>/dev/null)
    "$o" analyze "$tmp/dem-$p-$at.asc" --json | row "real DEM $at $km km ($xy)"
  done
  gen "$p" "$n"
  maps+=("$tmp/dem-$p-$crop.asc" "$tmp/$p-$n.asc")
  labels+=("real dem $km km" "$p")
done
python3 "$here/tools/dem/hillshade.py" --height 200 --columns 4 --pairs --labels "$(IFS=,; echo "${labels[*]}")" \
  "$out/realism-hillshades-80m.png" "${maps[@]}"
ls -l "$out/realism-hillshades.png" "$out/realism-hillshades-80m.png" | awk '{print $5, $NF}'
