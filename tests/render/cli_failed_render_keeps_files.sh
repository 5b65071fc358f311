#!/usr/bin/env bash
# cli_failed_render_keeps_files.sh OROGEN OUTDIR: `orogen render --heightmap H -o P` that fails at the render
# (OROGEN_TEST_FAIL_AT=1: the first Vulkan object cannot be made) leaves the earlier H, its sidecar and P as
# they were (issue 26: the heightmap used to be replaced before the render was even tried).
set -u
o=$1; d=$2/failed-render; rm -rf "$d"; mkdir -p "$d"
r() { "$o" render --preset fbm --size 33 --width 64 --height 48 --heightmap "$d/h.png" -o "$d/p.png" "$@"; }
r >/dev/null 2>&1 || { echo "FAIL: the first render failed"; exit 1; }
before=$(cd "$d" && sha256sum h.png h.png.json p.png)
OROGEN_TEST_FAIL_AT=1 r --seed 2 >"$d/err.txt" 2>&1 && { echo "FAIL: the failing render exited 0"; exit 1; }
after=$(cd "$d" && sha256sum h.png h.png.json p.png)
[ "$after" = "$before" ] || { echo "FAIL: a failed render changed the earlier files: [$before] -> [$after]"; exit 1; }
[ "$(ls -A "$d" | LC_ALL=C sort | tr '\n' ' ')" = "err.txt h.png h.png.json p.png " ] || { echo "FAIL: left: $(ls -A "$d")"; exit 1; }
r --seed 2 >/dev/null 2>&1 || { echo "FAIL: the second render failed"; exit 1; }
[ "$(cd "$d" && sha256sum h.png | cut -c1-64)" != "$(echo "$before" | head -1 | cut -c1-64)" ] || { echo "FAIL: h.png not replaced"; exit 1; }
echo ok
