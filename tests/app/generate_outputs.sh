#!/usr/bin/env bash
# generate_outputs.sh OROGEN OUT DATA: --export outputs.NAME writes the named output (the same bytes as its
# NODE:PORT), and -o writes the document's output (not the last node). Prints "ok".
set -eu
O=$1; OUT=$2/outputs; DATA=$3
rm -rf "$OUT"; mkdir -p "$OUT"
P=$DATA/named_outputs.xml
"$O" generate "$P" -o "$OUT/terrain.png" --export outputs.rock-mask="$OUT/rock.png" --export thermal:talus="$OUT/talus.png" \
  --export thermal="$OUT/thermal.png" --export side="$OUT/side.png" --no-sidecar >/dev/null
cmp -s "$OUT/rock.png" "$OUT/talus.png" || { echo "FAIL: outputs.rock-mask differs from thermal:talus"; exit 1; }
cmp -s "$OUT/terrain.png" "$OUT/thermal.png" || { echo "FAIL: the terrain is not the output's node"; exit 1; }
if cmp -s "$OUT/terrain.png" "$OUT/side.png"; then echo "FAIL: the terrain is the last node"; exit 1; fi
echo ok
