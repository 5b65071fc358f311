#!/usr/bin/env bash
# bench/realism_table.sh [OROGEN] [SIZES]: one row of `orogen analyze`'s realism measures (issue 28 item 7) per
# erosion preset and size, and for the real 3" DEM (Jacksboro fault, python-matplotlib-data, converted to
# 80 m cells by tools/dem/npz_to_heightmap.py), for tuning the presets against real land.
#   bench/realism_table.sh build/orogen "513 1025"
set -eu
o=${1:-build/orogen}; sizes=${2:-513 1025}
here=$(cd "$(dirname "$0")/.." && pwd)
npz=/usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
row() {  # NAME then analyze's JSON on stdin
  python3 -c '
import json, sys
j = json.load(sys.stdin); r = j["realism"]
f = lambda v, p: "n/a" if v is None else p % v
print("%-22s %6.1f %7s %6s %6s %7s %6s %6s %6s %6s %5s" % (sys.argv[1], j["spacing_m"], f(r["slope_iqr_deg"], "%.1f"),
      f(r["slope_mode_deg"], "%.1f"), f(r["slope_mode_share"], "%.2f"), f(r["flat_share"] * 100 if r["flat_share"] is not None else None, "%.2f"),
      f(r["hilltop_curvature_per_km"], "%.2f"), f(r["bifurcation_ratio"], "%.2f"), f(r["spectral_slope"], "%.2f"),
      f(r["grid_alignment_share"], "%.3f"), "m/n" if r["theta_set_by_parameter"] else "-"))' "$1"
}
printf '%-22s %6s %7s %6s %6s %7s %6s %6s %6s %6s %5s\n' map dx_m iqr_deg mode mode_sh flats% ht/km Rb beta aligned theta
python3 "$here/tools/dem/npz_to_heightmap.py" "$npz" "$tmp/dem.asc" 2>/dev/null
"$o" analyze "$tmp/dem.asc" --json | row "real DEM (80 m)"
for p in eroded-alps river-valleys river-coast badlands alluvial-fans; do
  for s in $sizes; do
    "$o" analyze --preset "$p" --size "$s" --json | row "$p $s"
  done
done
