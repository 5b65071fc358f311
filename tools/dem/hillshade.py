#!/usr/bin/env python3
"""hillshade.py [--height H] [--columns K] [--pairs] [--labels A,B,...] OUT.png IN.asc [IN.asc ...]: hillshades
(sun from the north-west, 45 deg up; Horn's gradient on each grid's own cell size) of ESRI ASCII grids, side by
side at a common height of H pixels (default 320; nearest sample), with a 4-pixel gap. Python standard library
only (numpy is not installed here). Used by docs/make_realism_pictures.sh to show the erosion presets beside a
real DEM.

--columns K: K panels a row (default: all in one row), rows 4 pixels apart.
--pairs: panels go in pairs (1|2, 3|4, ...): 4 pixels within a pair, 16 between pairs.
--labels: one label a panel (lower-case letters, digits, space, '-', '.', '"'), drawn in a white strip above it.
"""
import math
import struct
import sys
import zlib

GAP, PAIR_GAP = 4, 16
# 5 x 7 glyphs, one string of 7 rows of 5 bits each (the lower-case letters drawn as small capitals)
FONT = {
    "a": "01110 10001 10001 11111 10001 10001 10001", "b": "11110 10001 10001 11110 10001 10001 11110",
    "c": "01110 10001 10000 10000 10000 10001 01110", "d": "11110 10001 10001 10001 10001 10001 11110",
    "e": "11111 10000 10000 11110 10000 10000 11111", "f": "11111 10000 10000 11110 10000 10000 10000",
    "g": "01110 10001 10000 10111 10001 10001 01111", "h": "10001 10001 10001 11111 10001 10001 10001",
    "i": "01110 00100 00100 00100 00100 00100 01110", "j": "00111 00010 00010 00010 00010 10010 01100",
    "k": "10001 10010 10100 11000 10100 10010 10001", "l": "10000 10000 10000 10000 10000 10000 11111",
    "m": "10001 11011 10101 10101 10001 10001 10001", "n": "10001 11001 10101 10011 10001 10001 10001",
    "o": "01110 10001 10001 10001 10001 10001 01110", "p": "11110 10001 10001 11110 10000 10000 10000",
    "q": "01110 10001 10001 10001 10101 10010 01101", "r": "11110 10001 10001 11110 10100 10010 10001",
    "s": "01111 10000 10000 01110 00001 00001 11110", "t": "11111 00100 00100 00100 00100 00100 00100",
    "u": "10001 10001 10001 10001 10001 10001 01110", "v": "10001 10001 10001 10001 10001 01010 00100",
    "w": "10001 10001 10001 10101 10101 10101 01010", "x": "10001 10001 01010 00100 01010 10001 10001",
    "y": "10001 10001 01010 00100 00100 00100 00100", "z": "11111 00001 00010 00100 01000 10000 11111",
    "0": "01110 10001 10011 10101 11001 10001 01110", "1": "00100 01100 00100 00100 00100 00100 01110",
    "2": "01110 10001 00001 00010 00100 01000 11111", "3": "11111 00010 00100 00010 00001 10001 01110",
    "4": "00010 00110 01010 10010 11111 00010 00010", "5": "11111 10000 11110 00001 00001 10001 01110",
    "6": "00110 01000 10000 11110 10001 10001 01110", "7": "11111 00001 00010 00100 01000 01000 01000",
    "8": "01110 10001 10001 01110 10001 10001 01110", "9": "01110 10001 10001 01111 00001 00010 01100",
    "-": "00000 00000 00000 11111 00000 00000 00000", ".": "00000 00000 00000 00000 00000 01100 01100",
    '"': "01010 01010 01010 00000 00000 00000 00000", " ": "00000 00000 00000 00000 00000 00000 00000",
}
LABEL_H = 11  # 7 rows of glyph, 2 of margin above and below


def read_asc(path):
    with open(path) as f:
        header = {}
        while True:
            pos = f.tell()
            parts = f.readline().split()
            if parts and parts[0].lower() in ("ncols", "nrows", "xllcorner", "yllcorner", "xllcenter", "yllcenter",
                                              "cellsize", "nodata_value"):
                header[parts[0].lower()] = float(parts[1])
            else:
                f.seek(pos)
                break
        values = [float(v) for v in f.read().split()]
    w, h = int(header["ncols"]), int(header["nrows"])
    if len(values) != w * h:
        sys.exit("%s: %d values for %d x %d" % (path, len(values), w, h))
    return w, h, header["cellsize"], values


def shade(w, h, dx, z):
    az, alt = math.radians(315.0), math.radians(45.0)
    out = bytearray(w * h)
    at = lambda x, y: z[min(max(y, 0), h - 1) * w + min(max(x, 0), w - 1)]
    for y in range(h):
        for x in range(w):
            gx = ((at(x + 1, y - 1) + 2 * at(x + 1, y) + at(x + 1, y + 1)) -
                  (at(x - 1, y - 1) + 2 * at(x - 1, y) + at(x - 1, y + 1))) / (8 * dx)
            gy = ((at(x - 1, y + 1) + 2 * at(x, y + 1) + at(x + 1, y + 1)) -
                  (at(x - 1, y - 1) + 2 * at(x, y - 1) + at(x + 1, y - 1))) / (8 * dx)  # south positive
            slope = math.atan(math.hypot(gx, gy))
            aspect = math.atan2(-gy, gx)  # direction of steepest ascent, east = 0, north = pi/2
            # light from azimuth 315 (north-west), measured clockwise from north -> angle from east: 135 deg
            sun = math.radians(90.0 - math.degrees(az))
            v = math.cos(alt) * math.sin(slope) * math.cos(aspect - sun) * -1.0 + math.sin(alt) * math.cos(slope)
            out[y * w + x] = max(0, min(255, int(round(255 * v))))
    return out


def label_rows(text, width):
    """LABEL_H rows of `width` grey bytes: `text` in black on white, from the left edge (cut at the width)."""
    rows = [bytearray(b"\xff" * width) for _ in range(LABEL_H)]
    for i, ch in enumerate(text.lower()):
        glyph = FONT.get(ch)
        if glyph is None:
            sys.exit("hillshade.py: no glyph for %r in label %r" % (ch, text))
        for gy, bits in enumerate(glyph.split()):
            for gx, bit in enumerate(bits):
                x = 1 + i * 6 + gx
                if bit == "1" and x < width:
                    rows[2 + gy][x] = 0
    return rows


def png(path, width, height, rows):
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)

    data = b"".join(b"\x00" + bytes(r) for r in rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(data, 9)) + chunk(b"IEND", b""))


def main(argv):
    height, columns, pairs, labels = 320, 0, False, None
    args = []
    i = 1
    while i < len(argv):
        a = argv[i]
        if a in ("--height", "--columns", "--labels"):
            if i + 1 >= len(argv):
                sys.exit(__doc__)
            v = argv[i + 1]
            if a == "--height":
                height = int(v)
            elif a == "--columns":
                columns = int(v)
            else:
                labels = v.split(",")
            i += 2
            continue
        if a == "--pairs":
            pairs = True
        else:
            args.append(a)
        i += 1
    if len(args) < 2 or height < 1 or columns < 0 or (labels is not None and len(labels) != len(args) - 1):
        sys.exit(__doc__)
    panels = []
    for path in args[1:]:
        w, h, dx, z = read_asc(path)
        s = shade(w, h, dx, z)
        pw = max(1, round(w * height / h))
        panels.append((pw, [bytes(s[min(h - 1, y * h // height) * w + min(w - 1, x * w // pw)] for x in range(pw))
                            for y in range(height)]))
    columns = columns or len(panels)
    lh = LABEL_H if labels else 0
    grid = [list(range(k, min(k + columns, len(panels)))) for k in range(0, len(panels), columns)]
    gap_before = lambda k: 0 if k % columns == 0 else (PAIR_GAP if pairs and k % 2 == 0 else GAP)
    width = max(sum(panels[k][0] + gap_before(k) for k in row) for row in grid)
    rows = []
    for r, row in enumerate(grid):
        if r:
            rows += [b"\xff" * width for _ in range(GAP)]
        block = [bytearray() for _ in range(lh + height)]
        for k in row:
            pw, px = panels[k]
            head = label_rows(labels[k], pw) if labels else []
            for y in range(lh + height):
                block[y] += b"\xff" * gap_before(k) + (head[y] if y < lh else px[y - lh])
        rows += [bytes(b) + b"\xff" * (width - len(b)) for b in block]
    png(args[0], width, len(rows), rows)


main(sys.argv)
