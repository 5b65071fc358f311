#!/usr/bin/env bash
# splat_checks.sh OROGEN OUTDIR: `orogen generate --splat-maps` on the alpine preset, checked file by file:
# four or more layers; the sidecar names them in order with their RGBA file, channel and grayscale file; every
# file is the heightmap's size; at every pixel the 8-bit weights sum to exactly 255 across the RGBA files and
# across the grayscale files, and each layer's RGBA channel equals its grayscale file; the colour map uses the
# layers (sidecar shading "materials"); the errors (no layers, a missing folder) exit 2 before evaluating.
set -u
o=$1; d=$2/splat; mkdir -p "$d"; rm -f "$d"/*
bad=0
fail() { echo "FAIL: $*"; bad=1; }
"$o" generate --preset alpine --size 129 --splat-maps "$d/alps" -o "$d/alps.png" --color-map "$d/colour.png" ||
  fail "orogen generate --splat-maps exited with $?"
python3 - "$d" <<'PY' || fail "splat-map checks"
import json, struct, sys, zlib, os
d = sys.argv[1]

def png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8, (path, depth)
            ch = {0: 1, 2: 3, 6: 4}[colour]
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, rows, stride, prev = zlib.decompress(idat), [], w * ch, bytearray(w * ch)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - ch] if i >= ch else 0
            b, c = prev[i], prev[i - ch] if i >= ch else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line); prev = line
    return w, h, ch, rows

j = json.load(open(os.path.join(d, "alps.json")))
layers = j["layers"]
names = [l["name"] for l in layers]
print("layers:", ", ".join(names))
assert len(layers) >= 4, names
assert j["width"] == 129 and j["height"] == 129, (j["width"], j["height"])
assert j["splat_files"] == ["alps_splat%d.png" % k for k in range((len(layers) + 3) // 4)], j["splat_files"]
for i, l in enumerate(layers):
    assert l["index"] == i and l["splat_file"] == "alps_splat%d.png" % (i // 4) and l["channel"] == "rgba"[i % 4], l
    assert l["weight_file"] == "alps_%s.png" % l["name"], l
splat = [png(os.path.join(d, f)) for f in j["splat_files"]]
grey = [png(os.path.join(d, l["weight_file"])) for l in layers]
for w, h, ch, _ in splat: assert (w, h, ch) == (129, 129, 4)
for w, h, ch, _ in grey: assert (w, h, ch) == (129, 129, 1)
used = [0] * len(layers)
for y in range(129):
    for x in range(129):
        rgba = [splat[k][3][y][x * 4 + c] for k in range(len(splat)) for c in range(4)]
        g = [grey[l][3][y][x] for l in range(len(layers))]
        assert sum(rgba) == 255, (x, y, rgba)
        assert sum(g) == 255, (x, y, g)
        assert rgba[:len(layers)] == g, (x, y, rgba, g)
        assert all(v == 0 for v in rgba[len(layers):]), (x, y, rgba)
        for l, v in enumerate(g): used[l] += v > 0
print("pixels with each layer:", dict(zip(names, used)))
assert all(u > 0 for u in used), "every layer of alpine shows somewhere"
c = json.load(open(os.path.join(d, "colour.png.json")))
assert c["shading"] == "materials", c["shading"]
print("129 x 129 pixels: RGBA and grayscale weights sum to 255 at every pixel")
PY
# Errors exit 2 before evaluating: no layers (the fbm preset has none), a missing folder, a bad layer name.
out=$("$o" generate --preset fbm --size 33 --splat-maps "$d/none" 2>&1); rc=$?
[ $rc = 2 ] || fail "no layers: exit $rc, expected 2"
case $out in *"has no material layers"*) ;; *) fail "no layers: '$out'";; esac
out=$("$o" generate --preset alpine --size 33 --splat-maps "$d/missing/alps" 2>&1); rc=$?
[ $rc = 2 ] || fail "missing folder: exit $rc, expected 2"
case $out in *"does not exist"*) ;; *) fail "missing folder: '$out'";; esac
"$o" generate --preset alpine --size 33 --save-project "$d/a.xml" || fail "save alpine"
sed 's/<layer name="snow"/<layer name="snow cap"/' "$d/a.xml" > "$d/bad.xml"
out=$("$o" generate "$d/bad.xml" --splat-maps "$d/bad" 2>&1); rc=$?
[ $rc != 0 ] || fail "a bad layer name was accepted"
case $out in *"bad.xml:"*"snow cap"*"not valid"* | *"bad.xml:"*"snow cap"*"letters"*) ;; *) fail "bad name: '$out'";; esac
ls "$d"/none* "$d"/bad_* > /dev/null 2>&1 && fail "a failed run left files"
[ $bad = 0 ] && echo ok
