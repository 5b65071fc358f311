#!/usr/bin/env bash
# analyze_checks.sh OROGEN OUTDIR: `orogen analyze --json` on a preset and on an exported heightmap file;
# checks the JSON keys, plausible values and that the thread count changes nothing. Prints "ok" when all passed.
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

j1=$("$o" analyze --preset alpine --size 129 --threads 1 --json) || fail "analyze --preset alpine exited $?"
for k in source width height spacing_m size_m max_height_m height_m slope_deg hypsometric_integral pits channels \
         drainage_density_km_per_km2 concavity theta hack exponent histogram published depressions_resolved; do
  printf '%s' "$j1" | grep -q "\"$k\":" || fail "key $k missing"
done
[ "$(val "$j1" width)" = 129 ] || fail "width $(val "$j1" width)"
between "$(val "$j1" hypsometric_integral.value)" 0.2 0.8 || fail "hypsometric integral $(val "$j1" hypsometric_integral.value)"
between "$(val "$j1" slope_deg.mean)" 1 60 || fail "mean slope $(val "$j1" slope_deg.mean)"
between "$(val "$j1" pits.fraction)" -0.000001 0.2 || fail "pit fraction $(val "$j1" pits.fraction)"
between "$(val "$j1" drainage_density_km_per_km2.value)" 0.1 100 || fail "drainage density $(val "$j1" drainage_density_km_per_km2.value)"
between "$(val "$j1" concavity.theta)" -1 2 || fail "theta $(val "$j1" concavity.theta)"
between "$(val "$j1" hack.exponent)" 0.2 1.2 || fail "Hack exponent $(val "$j1" hack.exponent)"
j2=$("$o" analyze --preset alpine --size 129 --threads 2 --json)
[ "$j1" = "$j2" ] || fail "--threads 2 differs from --threads 1"

# A heightmap file (16-bit PNG, no unit: --max-height gives it).
"$o" generate --preset fbm --size 65 --no-sidecar -o "$d/fbm.png" || fail "generate fbm.png"
jf=$("$o" analyze "$d/fbm.png" --max-height 500 --size-metres 3000 --json) || fail "analyze fbm.png exited $?"
[ "$(val "$jf" width)" = 65 ] || fail "file width $(val "$jf" width)"
[ "$(val "$jf" max_height_m)" = 500.0 ] || fail "file max height $(val "$jf" max_height_m)"
[ "$(val "$jf" size_m)" = 3000.0 ] || fail "file size $(val "$jf" size_m)"
[ "$bad" = 0 ] && echo ok
exit "$bad"
