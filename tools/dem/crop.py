#!/usr/bin/env python3
"""crop.py IN.asc OUT.asc N [--at nw|relief]: an N x N window of an ESRI ASCII grid, written as an .asc of the
same cell size. Python standard library only (numpy is not installed here). Used by
docs/make_realism_pictures.sh to cut the real DEM to an erosion preset's world extent at 80 m cells.

--at nw (the default): the window at the grid's north-west corner (its first row and column).
--at relief: the most relief-rich window, i.e. the one whose heights have the largest standard deviation
  (every position is tried, by summed-area tables; the first maximum in row-major order, north first, wins).

Prints the window's position "x0 y0" (column and row of its north-west cell, 0-based from the north-west) on
stdout.
"""
import math
import sys


def read_asc(path):
    header, values = {}, []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if not values and parts[0][0].isalpha():
                header[parts[0].lower()] = parts[1]
            else:
                values.extend(float(v) for v in parts)
    w, h = int(header["ncols"]), int(header["nrows"])
    if len(values) != w * h:
        sys.exit("%s: %d values for %d x %d" % (path, len(values), w, h))
    return w, h, header, values


def most_relief(w, h, z, n):
    """(x0, y0) of the n x n window with the largest height variance."""
    s1 = [[0.0] * (w + 1) for _ in range(h + 1)]
    s2 = [[0.0] * (w + 1) for _ in range(h + 1)]
    for y in range(h):
        r1, r2 = 0.0, 0.0
        for x in range(w):
            v = z[y * w + x]
            r1 += v
            r2 += v * v
            s1[y + 1][x + 1] = s1[y][x + 1] + r1
            s2[y + 1][x + 1] = s2[y][x + 1] + r2
    best, at = -1.0, (0, 0)
    k = float(n * n)
    for y in range(h - n + 1):
        for x in range(w - n + 1):
            a = s1[y + n][x + n] - s1[y][x + n] - s1[y + n][x] + s1[y][x]
            b = s2[y + n][x + n] - s2[y][x + n] - s2[y + n][x] + s2[y][x]
            var = b / k - (a / k) ** 2
            if var > best + 1e-9:
                best, at = var, (x, y)
    return at


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    at = "nw"
    if "--at" in argv:
        at = argv[argv.index("--at") + 1]
        args.remove(at)
    if len(args) != 3 or at not in ("nw", "relief"):
        sys.stderr.write(__doc__)
        return 2
    w, h, header, z = read_asc(args[0])
    n = int(args[2])
    if not 2 <= n <= min(w, h):
        sys.exit("crop.py: N %d outside 2..%d (the grid is %d x %d)" % (n, min(w, h), w, h))
    x0, y0 = (0, 0) if at == "nw" else most_relief(w, h, z, n)
    cell = float(header["cellsize"])
    with open(args[1], "w") as f:
        f.write("ncols %d\nnrows %d\nxllcorner 0\nyllcorner 0\ncellsize %s\n" % (n, n, header["cellsize"]))
        if "nodata_value" in header:
            f.write("NODATA_value %s\n" % header["nodata_value"])
        for y in range(y0, y0 + n):
            f.write(" ".join("%.2f" % z[y * w + x] for x in range(x0, x0 + n)) + "\n")
    sys.stderr.write("%s: %d x %d window at column %d, row %d (%.1f km E, %.1f km S of the north-west corner)\n"
                     % (args[1], n, n, x0, y0, x0 * cell / 1000, y0 * cell / 1000))
    print(x0, y0)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
