#!/usr/bin/env bash
# analyze_realism.sh OROGEN OUTDIR NPZ SRCDIR: the realism report (issue 28 item 7) pinned against real land
# and the --reference correlation.
#  - the real 3" DEM (jacksboro_fault_dem.npz, python-matplotlib-data) converted by tools/dem/npz_to_heightmap.py
#    to 80 m square cells: the figures the issue's filer measured (slope IQR 12 deg, 21 % within 2.5 deg of the
#    mode, flats 4.4 %, hilltop curvature about -1 per km) within wide bands, Rb in Horton's 3-5 and a
#    steep spectrum (beta 4.5-6.5: this definition reads 5.7 at 80 m; see docs/erosion.md);
#  - a map against itself: r = 1; against another seed of the same preset: low; stream-power's theta flagged.
# Prints "ok" when all passed.
set -u
o=$1; d=$2/analyze_realism; npz=$3; src=$4
mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
[ -f "$npz" ] || { echo "FAIL: $npz missing (build.sh installs python-matplotlib-data)"; exit 1; }
python3 "$src/tools/dem/npz_to_heightmap.py" "$npz" "$d/jacksboro80.asc" 2>/dev/null || { echo "FAIL: cannot convert $npz"; exit 1; }
j=$("$o" analyze "$d/jacksboro80.asc" --json) || { echo "FAIL: analyze exited $?"; exit 1; }
py() { python3 -c "import json, sys; j = json.loads(sys.argv[1]); r = j.get('realism', {}); sys.exit(0 if ($1) else 1)" "$j"; }
show() { python3 -c "import json, sys; print(json.loads(sys.argv[1])['realism']$1)" "$j"; }
py "j['width'] == 375 and j['height'] == 397 and j['spacing_m'] == 80" || fail "grid $(echo "$j" | head -5)"
py "9 <= r['slope_iqr_deg'] <= 15" || fail "slope IQR $(show "['slope_iqr_deg']")"
py "0.12 <= r['slope_mode_share'] <= 0.3" || fail "mode share $(show "['slope_mode_share']")"
py "0.02 <= r['flat_share'] <= 0.08" || fail "flats $(show "['flat_share']")"
py "-3 <= r['hilltop_curvature_per_km'] <= -0.5 and r['hilltop_cells'] > 1000" || fail "hilltops $(show "['hilltop_curvature_per_km']")"
py "3 <= r['bifurcation_ratio'] <= 5" || fail "Rb $(show "['bifurcation_ratio']")"
py "4.5 <= r['spectral_slope'] <= 6.5 and r['spectral_wavelength_m'] == [160, 1000]" || fail "spectrum $(show "")"
py "0.12 <= r['grid_alignment_share'] <= 0.35" || fail "alignment $(show "['grid_alignment_share']")"
py "r['theta_set_by_parameter'] is False and r['lowpass_correlation'] is None" || fail "flags $(show "")"
# --reference: itself (a file, and a preset), another seed, a missing file.
"$o" generate --preset river-valleys --size 129 -o "$d/rv.exr" >/dev/null 2>&1 || fail "generate rv.exr"
"$o" generate --preset river-valleys --size 129 --seed 9 -o "$d/rv9.exr" >/dev/null 2>&1 || fail "generate rv9.exr"
corr() { "$o" analyze "$@" --json | python3 -c "import json, sys; print(json.load(sys.stdin)['realism']['lowpass_correlation'])"; }
c=$(corr "$d/rv.exr" --reference "$d/rv.exr"); python3 -c "import sys; sys.exit(0 if abs($c - 1) < 1e-9 else 1)" || fail "self $c"
c=$(corr --preset river-valleys --size 129 --reference "$d/rv.exr"); python3 -c "import sys; sys.exit(0 if $c > 0.999 else 1)" || fail "preset vs its file $c"
# Two seeds of one eroded preset share the dome of a landscape raised against base-level edges (about 0.5 at
# 2 km), so "unrelated" is below 0.7 here.
c=$(corr "$d/rv.exr" --reference "$d/rv9.exr"); python3 -c "import sys; sys.exit(0 if abs($c) < 0.7 else 1)" || fail "other seed $c"
c=$(corr --preset river-valleys --size 129 --reference-preset river-valleys --reference-seed 9)
python3 -c "import sys; sys.exit(0 if abs($c) < 0.7 else 1)" || fail "--reference-seed $c"
msg=$("$o" analyze "$d/rv.exr" --reference "$d/absent.exr" 2>&1); rc=$?
[ "$rc" = 1 ] && printf '%s\n' "$msg" | grep -q 'absent\.exr' || fail "missing reference: $rc $msg"
# theta echoes stream-power's m / n: said in text and JSON.
t=$("$o" analyze --preset river-valleys --size 65) || fail "analyze river-valleys"
printf '%s\n' "$t" | grep -Eq '^  theta 0\.45 = stream-power m/n .*: set by a parameter, not evidence$' || fail "text: $t"
"$o" analyze --preset river-valleys --size 65 --json | python3 -c "
import json, sys; r = json.load(sys.stdin)['realism']
sys.exit(0 if r['theta_set_by_parameter'] and r['theta_parameter']['m_over_n'] == 0.45 else 1)" || fail "json theta"
[ "$bad" = 0 ] && echo ok
exit "$bad"
