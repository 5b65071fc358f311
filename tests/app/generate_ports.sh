#!/usr/bin/env bash
# generate_ports.sh OROGEN OUTDIR DATADIR: `orogen generate --export NODE[:PORT]=FILE` for every erosion node
# and port of data/erosion_small.xml, in every heightmap image format: each file and its sidecar exist, the
# sidecar names the source and (for a mask) says "mask" with values in 0..1, not all 0 (ports are in world units
# over fixed scales, docs/erosion.md: on this small world some stay well under 1); a height port
# exports in metres; bad exports are usage errors (exit 2) that name the allowed ports. Prints "ok".
set -u
o=$1; d=$2/ports; data=$3
rm -rf "$d"; mkdir -p "$d"
bad=0
fail() { echo "FAIL: $*"; bad=1; }
side() { sed -n "s/^  \"$2\": \"*\([^\",]*\)\"*,*$/\1/p" "$1"; }
args=()
for port in stream-power:flow stream-power:erosion hydraulic:flow hydraulic:erosion hydraulic:deposition thermal:talus; do
  for ext in png tif exr r16 asc; do
    args+=(--export "$port=$d/${port/:/-}.$ext")
  done
done
args+=(--export "Scree=$d/thermal-height.exr")  # by display name; the height port
"$o" generate "$data/erosion_small.xml" -o "$d/final.png" "${args[@]}" || fail "generate exited with $?"
for port in stream-power:flow stream-power:erosion hydraulic:flow hydraulic:erosion hydraulic:deposition thermal:talus; do
  for ext in png tif exr r16 asc; do
    f=$d/${port/:/-}.$ext
    [ -s "$f" ] || { fail "$f missing"; continue; }
    [ -s "$f.json" ] || { fail "$f.json missing"; continue; }
    [ "$(side "$f.json" kind)" = mask ] || fail "$f.json: kind is not mask"
    [ "$(side "$f.json" source)" = "$port" ] || fail "$f.json: source is not $port"
    lo=$(side "$f.json" min_height_m); hi=$(side "$f.json" max_height_m)
    awk -v lo="$lo" -v hi="$hi" 'BEGIN { exit !(lo >= 0 && hi > 0 && hi <= 1) }' || fail "$f.json: values $lo..$hi, not a 0..1 mask"
  done
done
[ "$(side "$d/thermal-height.exr.json" kind)" = heightmap ] || fail "the height port is not written as heights"
[ "$(side "$d/thermal-height.exr.json" source)" = thermal ] || fail "the height port's source is not 'thermal'"
hi=$(side "$d/thermal-height.exr.json" max_height_m)
awk -v hi="$hi" 'BEGIN { exit !(hi > 1 && hi <= 500) }' || fail "the height port's maximum $hi m is not in metres"
# Usage errors name what is allowed, and write nothing.
msg=$("$o" generate "$data/erosion_small.xml" --export "thermal:flow=$d/x.png" 2>&1); rc=$?
[ "$rc" = 2 ] || fail "a missing port exited with $rc"
case $msg in *"a thermal node has no port 'flow' (ports: height, talus)"*) ;; *) fail "missing port: $msg" ;; esac
msg=$("$o" generate "$data/erosion_small.xml" --export "hydraulic:flow=$d/x.obj" 2>&1); rc=$?
[ "$rc" = 2 ] || fail "a mask as a mesh exited with $rc"
case $msg in *"0..1 mask, not heights"*) ;; *) fail "mask as mesh: $msg" ;; esac
msg=$("$o" generate "$data/erosion_small.xml" --export "hydraulic:flow" 2>&1); rc=$?
[ "$rc" = 2 ] || fail "an export without a file exited with $rc"
case $msg in *"expected NODE[:PORT]=FILE"*) ;; *) fail "no file: $msg" ;; esac
[ -e "$d/x.png" ] || [ -e "$d/x.obj" ] && fail "a refused export wrote a file"
[ "$bad" = 0 ] && echo ok
