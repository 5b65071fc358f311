#!/usr/bin/env python3
"""hillshade.py OUT.png IN.asc [IN.asc ...]: hillshades (sun from the north-west, 45 deg up; Horn's gradient on
each grid's own cell size) of ESRI ASCII grids, side by side at a common height of 320 pixels (nearest sample),
with a 4-pixel gap. Python standard library only (numpy is not installed here). Used by
docs/make_realism_pictures.sh to show the erosion presets beside a real DEM."""
import math
import struct
import sys
import zlib

HEIGHT = 320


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


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    panels = []
    for path in sys.argv[2:]:
        w, h, dx, z = read_asc(path)
        s = shade(w, h, dx, z)
        pw = max(1, round(w * HEIGHT / h))
        panels.append((pw, [s[min(h - 1, y * h // HEIGHT) * w + min(w - 1, x * w // pw)] for y in range(HEIGHT)
                            for x in range(pw)]))
    gap = 4
    width = sum(p[0] for p in panels) + gap * (len(panels) - 1)
    rows = []
    for y in range(HEIGHT):
        r = bytearray()
        for k, (pw, px) in enumerate(panels):
            if k:
                r += b"\xff" * gap
            r += bytes(px[y * pw:(y + 1) * pw])
        rows.append(b"\x00" + bytes(r))

    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)

    with open(sys.argv[1], "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, HEIGHT, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b""))


main()
