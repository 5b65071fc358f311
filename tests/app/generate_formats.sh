#!/usr/bin/env bash
# generate_formats.sh OROGEN OUTDIR: every output format, with normal and colour maps; each gets a sidecar.
set -u
o=$1; d=$2
for e in png tif exr r16 raw asc obj glb; do
  "$o" generate --preset ridged --size 33 -o "$d/all.$e" --normal-map "$d/alln.png" --color-map "$d/allc.png" || exit 1
  for f in "$d/all.$e" "$d/all.$e.json" "$d/alln.png.json" "$d/allc.png.json"; do
    [ -s "$f" ] || { echo "missing $f"; exit 1; }
  done
done
leftover=$(ls -A "$d" | grep -c '\.tmp-' || true)
[ "$leftover" = 0 ] || { echo "temporary files left: $leftover"; exit 1; }
echo ok
