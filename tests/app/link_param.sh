#!/usr/bin/env bash
# link_param.sh OROGEN OUT: --link drives a per-sample parameter by a map (the terrain changes), the driver is
# saved in the project (<param ... link= min= max=>) and the saved project gives the same heights; unlinking
# gives the plain terrain back; --link links an input too. Prints "ok".
set -eu
O=$1; OUT=$2/link; rm -rf "$OUT"; mkdir -p "$OUT"
G=("$O" generate --preset volcanic-island --size 129 --no-sidecar)
"${G[@]}" -o "$OUT/plain.asc" >/dev/null
"${G[@]}" --link flanks.amplitude=island,0,0.6 -o "$OUT/driven.asc" --save-project "$OUT/driven.xml" >/dev/null
if cmp -s "$OUT/plain.asc" "$OUT/driven.asc"; then echo "FAIL: the driven amplitude changed nothing"; exit 1; fi
grep -q 'key="amplitude" value="[^"]*" link="island" min="0" max="0.6"' "$OUT/driven.xml" ||
  { echo "FAIL: the saved project lacks the driver"; grep amplitude "$OUT/driven.xml"; exit 1; }
"$O" generate "$OUT/driven.xml" --no-sidecar -o "$OUT/saved.asc" >/dev/null
cmp -s "$OUT/driven.asc" "$OUT/saved.asc" || { echo "FAIL: the saved project evaluates differently"; exit 1; }
"$O" generate "$OUT/driven.xml" --no-sidecar --link flanks.amplitude= -o "$OUT/unlinked.asc" >/dev/null
cmp -s "$OUT/plain.asc" "$OUT/unlinked.asc" || { echo "FAIL: unlinking does not give the plain terrain"; exit 1; }
# --link also (un)links an input by key: the flanks without their mask change the terrain.
"${G[@]}" --link flanks.mask= -o "$OUT/masked.asc" >/dev/null
if cmp -s "$OUT/plain.asc" "$OUT/masked.asc"; then echo "FAIL: --link of an input changed nothing"; exit 1; fi
echo ok
