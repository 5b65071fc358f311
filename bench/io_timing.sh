#!/usr/bin/env bash
# io_timing.sh [OROGEN] [RUNS]: end-to-end export and import timings of fresh `orogen generate` processes
# (issue 16 item 2), medians of RUNS runs (default 3). A script, not a timed unit test: numbers depend on the
# machine and its load; quote them with the machine.
#   1. every heightmap format (png tif exr r16 raw asc, and the meshes obj glb) at 2049^2 and 4097^2: wall
#      seconds of the whole process (/usr/bin/time), and its export_ms (--stats);
#   2. the image node: the fbm preset's terrain at 2049^2 with and without an image node that adds a
#      2049^2 16-bit PNG; evaluate_ms (--stats) of both and their difference;
#      (FORMATS="png exr" io_timing.sh ... picks formats; the meshes take long: a 4097^2 OBJ is ~4.1 GB of
#      text)
#   3. a multi-file export (height + normal map + colour map + --export NODE=FILE) with its encoders in
#      parallel (--threads 0) and one after another (--threads 1: one thread for everything, so it also
#      shows what the parallel conversions gain).
set -u
o=${1:-$(dirname "$(readlink -f "$0")")/../build/orogen}
runs=${2:-3}
[ -x "$o" ] || { echo "io_timing.sh: no orogen binary at $o (build first, or pass its path)" >&2; exit 1; }
d=$(mktemp -d "${TMPDIR:-/tmp}/orogen-io-timing.XXXXXX")
trap 'rm -rf "$d"' EXIT

median() { sort -n | awk '{v[NR] = $1} END {if (NR) print v[int((NR + 1) / 2)]; else print "?"}'; }
# timed KEY ARGS...: runs `orogen ARGS --stats` RUNS times; prints "wall cpu stat", the medians of the
# process's wall seconds, its CPU seconds (user + system, all threads: less sensitive to other load on the
# machine than wall time) and the --stats field KEY.
timed() {
  local key=$1; shift
  local walls=() cpus=() stats=() i out
  for ((i = 0; i < runs; i++)); do
    out=$(/usr/bin/time -f '@time %e %U %S' -o "$d/time.txt" "$o" "$@" --stats 2>/dev/null) ||
      { echo "failed: orogen $*" >&2; echo "? ? ?"; return; }
    read -r _ e u s <"$d/time.txt"
    walls+=("$e")
    cpus+=("$(echo "$u + $s" | bc -l)")
    stats+=("$(printf '%s\n' "$out" | sed -n "s/.*\"$key\":\([0-9.]*\).*/\1/p")")
  done
  printf '%s %s %s\n' "$(printf '%s\n' "${walls[@]}" | median)" "$(printf '%s\n' "${cpus[@]}" | median)" \
    "$(printf '%s\n' "${stats[@]}" | median)"
}

echo "orogen: $o ($(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)), medians of $runs runs"
echo
echo "1. one heightmap file, orogen generate --preset fbm --size N -o x.EXT"
row() { printf '%-6s %8s %8s %10s   %8s %8s %10s\n' "$@"; }
row ext "2049 s" "cpu s" "export ms" "4097 s" "cpu s" "export ms"
for e in ${FORMATS:-png tif tif32 exr r16 raw asc obj glb}; do
  bits=(); [ "$e" = tif32 ] && bits=(--bits 32)
  file="$d/x.${e%32}"
  read -r w2 c2 x2 < <(timed export_ms generate --preset fbm --size 2049 "${bits[@]}" -o "$file")
  read -r w4 c4 x4 < <(timed export_ms generate --preset fbm --size 4097 "${bits[@]}" -o "$file")
  row "$e" "$w2" "$c2" "$x2" "$w4" "$c4" "$x4"
  rm -f "$d"/x.*
done
rm -f "$d"/x.*

echo
echo "2. the image node reading a 2049^2 16-bit PNG (evaluate_ms)"
"$o" generate --preset ridged --size 2049 -o "$d/dem.png" --no-sidecar >/dev/null 2>&1
fbm_nodes() {
  cat <<'XML'
  <node id="fbm" type="fbm" name="fBm">
    <param key="octaves" value="6"/>
    <param key="frequency" value="0.3"/>
  </node>
XML
}
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<orogen-project version="3">'
  echo '  <terrain width="2049" height="2049" size-m="10000" max-height-m="2000" seed="1"/>'
  fbm_nodes
  echo '</orogen-project>'
} >"$d/plain.xml"
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<orogen-project version="3">'
  echo '  <terrain width="2049" height="2049" size-m="10000" max-height-m="2000" seed="1"/>'
  fbm_nodes
  cat <<'XML'
  <node id="dem" type="image" name="DEM" input="fbm">
    <param key="path" value="dem.png"/>
    <param key="blend" value="add"/>
    <param key="weight" value="0.1"/>
  </node>
XML
  echo '</orogen-project>'
} >"$d/image.xml"
read -r wp cp ep < <(timed evaluate_ms generate "$d/plain.xml" -o "$d/p.r16" --no-sidecar)
read -r wi ci ei < <(timed evaluate_ms generate "$d/image.xml" -o "$d/i.r16" --no-sidecar)
printf 'fbm alone:           evaluate_ms %8s   (wall %s s, cpu %s s)\n' "$ep" "$wp" "$cp"
printf 'fbm + image node:    evaluate_ms %8s   (wall %s s, cpu %s s)\n' "$ei" "$wi" "$ci"
printf 'the image node adds: %s ms\n' "$(echo "$ei - $ep" | bc -l)"

echo
echo "3. multi-file export at 2049^2: -o h.png --normal-map n.png --color-map c.png --export fbm=e.tif"
multi=(generate --preset fbm --size 2049 -o "$d/h.png" --normal-map "$d/n.png" --color-map "$d/c.png" --export fbm="$d/e.tif")
read -r wa ca xa < <(timed export_ms "${multi[@]}" --threads 0)
read -r ws cs xs < <(timed export_ms "${multi[@]}" --threads 1)
printf 'encoders in parallel (--threads 0): export_ms %8s   (wall %s s, cpu %s s)\n' "$xa" "$wa" "$ca"
printf 'one thread           (--threads 1): export_ms %8s   (wall %s s, cpu %s s)\n' "$xs" "$ws" "$cs"
