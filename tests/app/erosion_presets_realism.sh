#!/usr/bin/env bash
# erosion_presets_realism.sh OROGEN OUTDIR: the erosion presets at 513², seeds 1-5, against the realism bounds
# of issue 28 (items 1-5 and 8), measured by `orogen analyze` (docs/erosion.md, Against real land):
#   every erosion preset: slope IQR >= 7 deg; share within 2.5 deg of the modal slope <= 0.35; hilltop
#     curvature -4..-0.3 /km; walls over 60 deg <= 0.01 %; grid alignment <= 0.30 (the real DEM: 0.225);
#   eroded-alps: its 2 km low-pass correlation with its input >= 0.9;
#   cells under 2 deg >= 2 % in eroded-alps, river-valleys and river-coast (>= 1.5 % in alluvial-fans, whose
#     fans are graded slopes of 2-6 deg).
# Prints "ok" when all passed.
set -u
o=$1; d=$2/erosion_presets_realism
mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
check() {  # PRESET INPUTNODE SEED PYTHON-CONDITION
  local p=$1 inp=$2 s=$3 cond=$4
  "$o" generate --preset "$p" --size 513 --seed "$s" --threads 2 --export "$inp=$d/in.exr" -o "$d/out.exr" >/dev/null 2>&1 ||
    { fail "$p seed $s: generate exited $?"; return; }
  local j
  j=$("$o" analyze "$d/out.exr" --json --reference "$d/in.exr") || { fail "$p seed $s: analyze exited $?"; return; }
  python3 -c "
import json, sys
r = json.loads(sys.argv[1])['realism']
iqr, mode, flats, ht = r['slope_iqr_deg'], r['slope_mode_share'], r['flat_share'], r['hilltop_curvature_per_km']
walls, corr, align = r['steep_share'], r['lowpass_correlation'], r['grid_alignment_share']
ok = $cond
if not ok: print('iqr %.1f mode %.2f flats %.4f hilltop %.2f walls %.5f corr %.3f align %.3f' % (iqr, mode, flats, ht, walls, corr, align))
sys.exit(0 if ok else 1)" "$j" >"$d/why.txt" || fail "$p seed $s: $(cat "$d/why.txt")"
}
common="iqr >= 7 and mode <= 0.35 and -4 <= ht <= -0.3 and walls <= 1e-4 and align <= 0.30"
for s in 1 2 3 4 5; do
  check eroded-alps foothills $s "$common and corr >= 0.9 and flats >= 0.02"
  check river-valleys fbm $s "$common and flats >= 0.02"
  check river-coast fbm $s "$common and flats >= 0.02"
  check badlands ridged $s "$common"
  check alluvial-fans basin $s "$common and flats >= 0.015"
done
[ $bad = 0 ] && echo ok
