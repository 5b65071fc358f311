#!/usr/bin/env bash
# analyze_checks.sh OROGEN OUTDIR: `orogen analyze --json` on a preset and on exported heightmap files;
# checks the JSON keys, plausible values, that the thread count changes nothing, and that a file exported
# with its sidecar (16-bit PNG, EXR, PNG --flip-y) measures as the preset it came from (issue 26 item 11:
# the alpine PNG read 32.3 deg mean slope against the preset's 25.5). Prints "ok" when all passed.
set -u
o=$1; d=$2/analyze; mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
# val JSON PATH: the number after "KEY": (PATH = "key" or "key.sub"), from the compacted JSON
val() {
  local j; j=$(printf '%s' "$1" | tr -d ' \n')
  local k1=${2%%.*} k2=${2#*.}
  if [ "$k1" = "$2" ]; then printf '%s\n' "$j" | sed -n "s/.*\"$k1\":\([-0-9.eE+]*\|null\)[,}].*/\1/p"
  else printf '%s\n' "$j" | sed -n "s/.*\"$k1\":{[^}]*\"$k2\":\([-0-9.eE+]*\|null\)[,}].*/\1/p"; fi
}
# between V LO HI: LO < V < HI (numbers)
between() { awk -v v="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(v != "" && v != "null" && v + 0 > lo && v + 0 < hi) }'; }
# near A B TOL: |A - B| <= TOL (numbers)
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { exit !(a != "" && b != "" && a != "null" && b != "null" && (a - b <= t && b - a <= t)) }'; }

j1=$("$o" analyze --preset alpine --size 129 --threads 1 --json) || fail "analyze --preset alpine exited $?"
for k in source units_from width height spacing_m size_m max_height_m height_m slope_deg hypsometric_integral depressions \
         area_fraction deepest_m channels drainage_density_km_per_km2 concavity theta steepness concavity_slope_area reach_m \
         hack exponent histogram published flats_resolved; do
  printf '%s' "$j1" | grep -q "\"$k\":" || fail "key $k missing"
done
[ "$(val "$j1" width)" = 129 ] || fail "width $(val "$j1" width)"
between "$(val "$j1" hypsometric_integral.value)" 0.2 0.8 || fail "hypsometric integral $(val "$j1" hypsometric_integral.value)"
between "$(val "$j1" slope_deg.mean)" 1 60 || fail "mean slope $(val "$j1" slope_deg.mean)"
between "$(val "$j1" depressions.area_fraction)" 0.01 0.5 || fail "depression area $(val "$j1" depressions.area_fraction)"
between "$(val "$j1" drainage_density_km_per_km2.value)" 0.1 100 || fail "drainage density $(val "$j1" drainage_density_km_per_km2.value)"
between "$(val "$j1" concavity.theta)" 0 1.5 || fail "theta $(val "$j1" concavity.theta)"
between "$(val "$j1" concavity_slope_area.theta)" -1 2 || fail "slope-area theta $(val "$j1" concavity_slope_area.theta)"
between "$(val "$j1" hack.exponent)" 0.2 1.2 || fail "Hack exponent $(val "$j1" hack.exponent)"
j2=$("$o" analyze --preset alpine --size 129 --threads 2 --json)
[ "$j1" = "$j2" ] || fail "--threads 2 differs from --threads 1"

# A heightmap file (16-bit PNG, no unit: --max-height gives it).
"$o" generate --preset fbm --size 65 --no-sidecar -o "$d/fbm.png" || fail "generate fbm.png"
jf=$("$o" analyze "$d/fbm.png" --max-height 500 --size-metres 3000 --json) || fail "analyze fbm.png exited $?"
[ "$(val "$jf" width)" = 65 ] || fail "file width $(val "$jf" width)"
[ "$(val "$jf" max_height_m)" = 500.0 ] || fail "file max height $(val "$jf" max_height_m)"
[ "$(val "$jf" size_m)" = 3000.0 ] || fail "file size $(val "$jf" size_m)"

# Files with their sidecars measure as the preset (16-bit steps of 1757 m / 65535: 0.03 m).
for f in a.png a.exr flip.png; do
  extra=; [ "$f" = flip.png ] && extra=--flip-y
  "$o" generate --preset alpine --size 129 --threads 1 $extra -o "$d/$f" || fail "generate $f"
  je=$("$o" analyze "$d/$f" --threads 1 --json) || fail "analyze $f exited $?"
  printf '%s' "$je" | grep -q "\"units_from\": \".*$f.json\"" || fail "$f: units not from its sidecar"
  for k in spacing_m size_m; do
    near "$(val "$je" $k)" "$(val "$j1" $k)" 1e-9 || fail "$f: $k $(val "$je" $k), preset $(val "$j1" $k)"
  done
  near "$(val "$je" height_m.mean)" "$(val "$j1" height_m.mean)" 0.05 || fail "$f: mean height $(val "$je" height_m.mean), preset $(val "$j1" height_m.mean)"
  near "$(val "$je" slope_deg.mean)" "$(val "$j1" slope_deg.mean)" 0.02 || fail "$f: mean slope $(val "$je" slope_deg.mean), preset $(val "$j1" slope_deg.mean)"
  near "$(val "$je" hypsometric_integral.value)" "$(val "$j1" hypsometric_integral.value)" 0.001 || fail "$f: HI"
  near "$(val "$je" drainage_density_km_per_km2.value)" "$(val "$j1" drainage_density_km_per_km2.value)" 0.02 || fail "$f: drainage density $(val "$je" drainage_density_km_per_km2.value), preset $(val "$j1" drainage_density_km_per_km2.value)"
  near "$(val "$je" concavity.theta)" "$(val "$j1" concavity.theta)" 0.01 || fail "$f: theta $(val "$je" concavity.theta), preset $(val "$j1" concavity.theta)"
  near "$(val "$je" hack.exponent)" "$(val "$j1" hack.exponent)" 0.01 || fail "$f: Hack $(val "$je" hack.exponent), preset $(val "$j1" hack.exponent)"
done
# The sidecar's units are not overridden silently; --no-sidecar falls back to the flags.
msg=$("$o" analyze "$d/a.png" --max-height 500 2>&1); rc=$?
[ "$rc" = 2 ] && printf '%s' "$msg" | grep -q "a.png.json gives its units; --max-height and --size-metres need --no-sidecar" \
  || fail "--max-height with a sidecar: rc $rc: $msg"
jn=$("$o" analyze "$d/a.png" --no-sidecar --max-height 500 --json) || fail "--no-sidecar exited $?"
[ "$(val "$jn" max_height_m)" = 500.0 ] || fail "--no-sidecar max height $(val "$jn" max_height_m)"
cp "$d/a.png" "$d/bad.png" && printf '{"generator": "orogen",\n "kind": 3}\n' > "$d/bad.png.json"
msg=$("$o" analyze "$d/bad.png" 2>&1); rc=$?
[ "$rc" = 2 ] && printf '%s' "$msg" | grep -q "^error: .*bad.png.json:2: malformed sidecar: 'kind' must be a string" || fail "bad sidecar: rc $rc: $msg"
[ "$bad" = 0 ] && echo ok
exit "$bad"
