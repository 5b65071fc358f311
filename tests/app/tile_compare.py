#!/usr/bin/env python3
"""tile_compare.py WHOLE.asc TILE.asc...: compares each tile (an .asc export of `orogen generate --tiles`, with
its .json sidecar giving where it sits in the world) with the same window of the whole world's .asc.
Prints one line per tile: "TILE max_abs_m rmse_m" and, with --edges, checks that neighbouring tiles'
shared columns and rows are identical (exit 1 if not). Exit 1 if any tile is not bit-identical unless
--rmse BOUND is given, then exit 1 if any tile's RMSE exceeds BOUND metres. --total: a last line
"total max_abs_m rmse_m" over every sample of every tile; with --total-rmse BOUND, exit 1 if that RMSE exceeds
BOUND metres (then tiles need not be bit-identical)."""
import json
import math
import sys


def read_asc(path):
    with open(path) as f:
        header = {}
        for _ in range(6):
            k, v = f.readline().split()
            header[k.lower()] = v
        rows = [line.split() for line in f if line.strip()]
    return header, rows


def main(argv):
    bound = None
    edges = False
    total = False
    total_bound = None
    args = []
    i = 0
    while i < len(argv):
        if argv[i] == "--rmse":
            bound = float(argv[i + 1])
            i += 2
        elif argv[i] == "--total":
            total = True
            i += 1
        elif argv[i] == "--total-rmse":
            total, total_bound = True, float(argv[i + 1])
            i += 2
        elif argv[i] == "--edges":
            edges = True
            i += 1
        else:
            args.append(argv[i])
            i += 1
    _, whole = read_asc(args[0])
    bad = False
    tiles = {}
    all_n, all_sq, all_worst = 0, 0.0, 0.0
    for path in args[1:]:
        _, t = read_asc(path)
        side = json.load(open(path + ".json"))
        x0, y0 = side["world"]["x0"], side["world"]["y0"]
        idx = tuple(side["tile"]["index"])
        tiles[idx] = (t, x0, y0)
        n, sq, worst = 0, 0.0, 0.0
        for y, row in enumerate(t):
            w = whole[y0 + y]
            for x, v in enumerate(row):
                if bound is None and total_bound is None and v != w[x0 + x]:
                    print(f"FAIL: {path}: sample {x},{y} (world {x0 + x},{y0 + y}) is {v}, the whole world has {w[x0 + x]}")
                    return 1
                d = float(v) - float(w[x0 + x])
                sq += d * d
                worst = max(worst, abs(d))
                n += 1
        rmse = math.sqrt(sq / n)
        all_n, all_sq, all_worst = all_n + n, all_sq + sq, max(all_worst, worst)
        print(f"{path} {worst:.6g} {rmse:.6g}")
        if bound is not None and rmse > bound:
            print(f"FAIL: {path}: RMSE {rmse:.6g} m exceeds {bound} m")
            bad = True
    if edges:
        for (i, j), (t, x0, y0) in tiles.items():
            if (i + 1, j) in tiles:
                u = tiles[(i + 1, j)][0]
                for y in range(len(t)):
                    if t[y][-1] != u[y][0]:
                        print(f"FAIL: tiles {i},{j} and {i + 1},{j} differ on their shared column at row {y}: {t[y][-1]} vs {u[y][0]}")
                        return 1
            if (i, j + 1) in tiles:
                u = tiles[(i, j + 1)][0]
                if t[-1] != u[0]:
                    print(f"FAIL: tiles {i},{j} and {i},{j + 1} differ on their shared row")
                    return 1
    if total:
        rmse = math.sqrt(all_sq / max(all_n, 1))
        print(f"total {all_worst:.6g} {rmse:.6g}")
        if total_bound is not None and rmse > total_bound:
            print(f"FAIL: RMSE over all tiles {rmse:.6g} m exceeds {total_bound} m")
            bad = True
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
