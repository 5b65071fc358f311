#!/usr/bin/env bash
# cli_sizes.sh OROGEN OUTDIR: `orogen render` writes exactly --width x --height pixels, evaluates at --size
# (checked through --heightmap and the --stats line), draws a wireframe that differs from the solid picture,
# and passes validation (--validate fails the run on any message); sizes beyond 8192 are usage errors.
set -euo pipefail
orogen=$1; out=$2
mkdir -p "$out"
png_size() {  # prints WxH from the PNG header (IHDR)
  local w h
  w=$(od -An -tu1 -j16 -N4 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4}')
  h=$(od -An -tu1 -j20 -N4 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4}')
  echo "${w}x${h}"
}
fail() { echo "FAIL: $*" >&2; exit 1; }

stats=$("$orogen" render --validate --size 65 --width 123 --height 45 -o "$out/solid.png" --stats --heightmap "$out/h.png")
echo "$stats"
[ "$(png_size "$out/solid.png")" = "123x45" ] || fail "solid.png is $(png_size "$out/solid.png"), want 123x45"
[ "$(png_size "$out/h.png")" = "65x65" ] || fail "h.png is $(png_size "$out/h.png"), want 65x65"
echo "$stats" | grep -Eq '^\{"evaluate_ms":[0-9.]+,"mesh_ms":[0-9.]+,.*"render_ms":[0-9.]+,.*"device":"[^"]+"\}$' ||
  fail "--stats line malformed"
echo "$stats" | grep -q '"heightmap":"65x65"' || fail "--size 65 not honoured"

"$orogen" render --validate --size 65 --width 123 --height 45 --wireframe -o "$out/wire.png" >/dev/null
[ "$(png_size "$out/wire.png")" = "123x45" ] || fail "wire.png has the wrong size"
cmp -s "$out/solid.png" "$out/wire.png" && fail "wireframe render equals the solid render"

"$orogen" render --validate --size 33x17 --width 64 --height 200 --camera 30,60,0 --shading height -o "$out/tall.png" >/dev/null
[ "$(png_size "$out/tall.png")" = "64x200" ] || fail "tall.png is $(png_size "$out/tall.png"), want 64x200"
# Wider than the automatic tile (2048): drawn in two tiles, still exactly the requested size.
stats=$("$orogen" render --validate --size 33 --width 2100 --height 24 -o "$out/wide.png" --stats --frames 1)
[ "$(png_size "$out/wide.png")" = "2100x24" ] || fail "wide.png is $(png_size "$out/wide.png"), want 2100x24"
echo "$stats" | grep -q '"tiles":2,' || fail "2100 wide: not drawn in 2 tiles: $stats"

# The largest picture is 8192 a side: beyond it a usage error (exit 2) naming the limit, before any work.
for flag in --width --height; do
  set +e
  msg=$("$orogen" render --size 33 $flag 8193 -o "$out/big.png" 2>&1 >/dev/null)
  rc=$?
  set -e
  [ "$rc" = 2 ] || fail "$flag 8193 exited $rc, want 2"
  echo "$msg" | grep -q "between 1 and 8192" || fail "$flag 8193: message '$msg' does not name the limit"
  [ -e "$out/big.png" ] && fail "$flag 8193 wrote a picture"
done
echo "ok"
