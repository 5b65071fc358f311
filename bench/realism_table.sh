#!/usr/bin/env bash
# bench/realism_table.sh [OROGEN] [SIZES]: one row of `orogen analyze`'s realism measures (issue 28 item 7) per
# erosion preset and size, and for the real 3" DEM (Jacksboro fault, python-matplotlib-data, converted to
# 80 m cells by tools/dem/npz_to_heightmap.py), for tuning the presets against real land.
#   bench/realism_table.sh build/orogen "513 1025"
set -euo pipefail
o=${1:-build/orogen}; sizes=${2:-513 1025}
here=$(cd "$(dirname "$0")/.." && pwd)
npz=/usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
row() { python3 "$here/tools/dem/realism_row.py" "$1"; }  # NAME then analyze's JSON on stdin
python3 "$here/tools/dem/realism_row.py" --header
python3 "$here/tools/dem/npz_to_heightmap.py" "$npz" "$tmp/dem.asc" 2>/dev/null
"$o" analyze "$tmp/dem.asc" --json | row "real DEM (80 m)"
for p in eroded-alps river-valleys river-coast badlands alluvial-fans; do
  for s in $sizes; do
    "$o" analyze --preset "$p" --size "$s" --json | row "$p $s"
  done
done
