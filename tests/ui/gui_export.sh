#!/usr/bin/env bash
# File > Export on a 4097^2 terrain keeps the editor drawing (regression, issue 11: the export ran on the UI
# thread, so no frame came for the seconds it took). `--export` starts the export as the dialog does, once
# the terrain is shown; the run prints how many frames were drawn while it ran.
#   gui_export.sh OROGEN OUT_DIR
set -u
BIN=$1 OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT"
. "$(dirname "$0")/gui_common.sh"
gui_env "$OUT"
fail() { echo "gui_export: FAIL: $*"; exit 1; }
cat >"$OUT/big.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="1">
  <terrain width="4097" height="4097" size-m="10000" max-height-m="2000" seed="1"/>
  <node id="fbm" type="fbm" name="fBm" enabled="true">
    <param key="octaves" value="4"/>
  </node>
</orogen-project>
XML
timeout 240 xvfb-run -a -s "-screen 0 1024x640x24" "$BIN" "$OUT/big.xml" --frames 3 --export "$OUT/big.tif" \
  --window-width 1024 --window-height 640 >"$OUT/log.txt" 2>&1
rc=$?
cat "$OUT/log.txt"
[ "$rc" -eq 0 ] || fail "orogen exited with $rc"
! grep -q '^vulkan:' "$OUT/log.txt" || fail "validation messages"
[ -s "$OUT/big.tif" ] && [ -s "$OUT/big.tif.json" ] || fail "the export or its sidecar is missing"
frames=$(sed -n 's/^orogen: export of .*: \([0-9]*\) frames drawn while it ran.*/\1/p' "$OUT/log.txt")
[ -n "$frames" ] || fail "no export report"
[ "$frames" -ge 5 ] || fail "only $frames frames were drawn while the export ran: the UI thread was blocked"
grep -q 'Exported .*big.tif (+ big.tif.json)' "$OUT/log.txt" || fail "the status line does not say it was exported"
echo "gui_export: ok ($frames frames during the export)"
