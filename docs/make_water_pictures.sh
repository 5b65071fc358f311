#!/usr/bin/env bash
# Makes the pictures of docs/water-and-paths.md (docs/images/water/) with the orogen binary given (default
# build/orogen), on lavapipe when no GPU driver is set. Each picture's command is the one the page quotes.
#   docs/make_water_pictures.sh [build/orogen]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
orogen="${1:-$root/build/orogen}"
out="$root/docs/images/water"
mkdir -p "$out"
lvp=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
if [[ -z "${VK_ICD_FILENAMES:-}" && -f "$lvp" ]] && ! command -v nvidia-smi > /dev/null; then export VK_ICD_FILENAMES="$lvp"; fi
if [[ -z "${XDG_RUNTIME_DIR:-}" ]]; then XDG_RUNTIME_DIR="$(mktemp -d)"; export XDG_RUNTIME_DIR; fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
r() { echo "+ orogen $*" >&2; "$orogen" "$@"; }
# The sea: from above and at a low angle (Fresnel sky, shoreline band).
r render --preset volcanic-island --width 640 --height 360 -o "$out/island.png"
r render --preset alpine --sea-level 1450 --width 640 --height 360 --camera=-30,12,9000 -o "$out/alps-sea-low.png"
r render --preset alpine --sea-level 1450 --width 640 --height 360 --camera=0,89,0 -o "$out/alps-sea-top.png"
# The water presets.
r render --preset lake-district --width 640 --height 360 -o "$out/lake-district.png"
r render --preset river-coast --width 640 --height 360 -o "$out/river-coast.png"
r render --preset river-coast --width 640 --height 360 --camera=-100,25,3500 -o "$out/river-coast-low.png"
# The ski runs: the terrain, and the three runs' bed masks side by side (white = bed).
r render --preset ski-resort --width 640 --height 360 --camera=-20,55,0 --view shading.smooth-normals=true -o "$out/ski-resort.png"
r generate --preset ski-resort --size 513 --export black-run:path="$tmp/a.png" --export red-run:path="$tmp/b.png" \
  --export blue-run:path="$tmp/c.png" --export-paths "$tmp/runs.geojson" --colour-map "$tmp/colour.png" --color-map-lit
python3 - "$tmp" "$out/ski-resort-runs.png" <<'PY'
import sys, zlib, struct
# Overlays the three 8/16-bit grayscale masks on the lit colour map (pure Python: PNG read/write of the
# simple files orogen writes).
def read(p):
    d = open(p, 'rb').read(); i = 8; chunks = {}; idat = b''
    while i < len(d):
        n, t = struct.unpack('>I4s', d[i:i+8]); body = d[i+8:i+8+n]; i += 12 + n
        if t == b'IHDR': w, h, bd, ct = struct.unpack('>IIBB', body[:10])
        elif t == b'IDAT': idat += body
    raw = zlib.decompress(idat); ch = {0: 1, 2: 3}[ct]; bpp = ch * bd // 8; stride = w * bpp
    rows = []; prev = bytearray(stride); k = 0
    for y in range(h):
        f = raw[k]; line = bytearray(raw[k+1:k+1+stride]); k += 1 + stride
        for x in range(stride):
            a = line[x-bpp] if x >= bpp else 0; b = prev[x]; c = prev[x-bpp] if x >= bpp else 0
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line); prev = line
    return w, h, bd, ch, rows
t = sys.argv[1]
w, h, _, _, col = read(t + '/colour.png')
masks = [read(t + '/' + n + '.png') for n in 'abc']
tint = [(20, 20, 20), (220, 40, 40), (40, 90, 230)]
out = bytearray()
for y in range(h):
    out.append(0)
    for x in range(w):
        px = list(col[y][x*3:x*3+3])
        for (mw, mh, bd, ch, rows), c in zip(masks, tint):
            v = rows[y][x*2] / 255.0 if bd == 16 else rows[y][x] / 255.0
            px = [int(p + (q - p) * v) for p, q in zip(px, c)]
        out += bytes(px)
def chunk(t, b): return struct.pack('>I', len(b)) + t + b + struct.pack('>I', zlib.crc32(t + b) & 0xffffffff)
png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(bytes(out), 9)) + chunk(b'IEND', b'')
open(sys.argv[2], 'wb').write(png)
PY
rm -f "$out"/*.json
echo "wrote $(ls "$out" | wc -l) files in $out" >&2
