#!/usr/bin/env bash
# docs/make_realism_pictures.sh [OROGEN]: docs/images/erosion/realism-hillshades.png, the real 3" DEM (Jacksboro
# fault, python-matplotlib-data, at 80 m cells: tools/dem/npz_to_heightmap.py) beside the five erosion presets
# as designed at 513², hillshaded alike (tools/dem/hillshade.py), and the realism table of each (seed 1).
set -eu
o=${1:-build/orogen}
here=$(cd "$(dirname "$0")/.." && pwd)
out="$here/docs/images/erosion"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
python3 "$here/tools/dem/npz_to_heightmap.py" /usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz "$tmp/dem.asc" >/dev/null
maps=("$tmp/dem.asc")
for p in eroded-alps river-valleys river-coast badlands alluvial-fans; do
  "$o" generate --preset "$p" --size 513 -o "$tmp/$p.asc" --no-sidecar >/dev/null
  maps+=("$tmp/$p.asc")
done
python3 "$here/tools/dem/hillshade.py" "$out/realism-hillshades.png" "${maps[@]}"
bash "$here/bench/realism_table.sh" "$o" 513
