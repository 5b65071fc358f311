#!/usr/bin/env python3
"""Convert a DEM stored as a NumPy .npz (as matplotlib's sample jacksboro_fault_dem.npz) to an ESRI ASCII grid
(.asc) with square cells, for `orogen analyze` (and the image node: io/image_import.cpp reads .asc, its
cellsize giving the extent in metres). Python standard library only (zipfile + struct): numpy is not needed.

    tools/dem/npz_to_heightmap.py IN.npz OUT.asc [--cell METRES]   (default 80 m)

The .npz holds .npy members: elevation (int16 metres, rows x cols), dx, dy (cell size in degrees), xmin, xmax,
ymin, ymax (degrees). The degrees become metres at the map's mean latitude (WGS84 series:
111132.92 - 559.82 cos 2phi + 1.175 cos 4phi m per degree of latitude, 111412.84 cos phi - 93.5 cos 3phi per
degree of longitude): at 36.6 N the sample's 0.000833 degree cells are 74.5 m E-W by 92.5 m N-S. The grid is
resampled bilinearly onto square cells of --cell metres covering the same ground (the last cell within it).

Which row is north: row 0 of `elevation` is the NORTH edge (matplotlib's own demos draw it with
imshow's default origin='upper', ymax at the top, and the Jacksboro fault then runs SW-NE as on the map).
An .asc's first data row is its north edge too, so row 0 is written first.
"""
import ast
import math
import struct
import sys
import zipfile


def load(z, name):
    """One .npy member (format 1.x or 2.x): (header dict, raw data bytes)."""
    b = z.read(name)
    if b[:6] != b'\x93NUMPY':
        raise ValueError('%s: not a .npy member' % name)
    major = b[6]
    if major == 1:
        n = struct.unpack('<H', b[8:10])[0]
        off = 10
    else:
        n = struct.unpack('<I', b[8:12])[0]
        off = 12
    return ast.literal_eval(b[off:off + n].decode('latin1')), b[off + n:]


def scalar(z, name):
    h, b = load(z, name)
    fmt = {'<f8': '<d', '<f4': '<f', '<i8': '<q', '<i4': '<i'}[h['descr']]
    return struct.unpack(fmt, b[:struct.calcsize(fmt)])[0]


def main(argv):
    args = [a for a in argv[1:] if not a.startswith('--')]
    cell = 80.0
    if '--cell' in argv:
        cell = float(argv[argv.index('--cell') + 1])
        args.remove(argv[argv.index('--cell') + 1])
    if len(args) != 2 or not cell > 0:
        sys.stderr.write(__doc__)
        return 2
    z = zipfile.ZipFile(args[0])
    h, b = load(z, 'elevation.npy')
    if h['fortran_order']:
        raise ValueError('elevation: Fortran order is not supported')
    codes = {'<i2': 'h', '<i4': 'i', '<f4': 'f', '<f8': 'd'}
    if h['descr'] not in codes:
        raise ValueError('elevation: unsupported type %s' % h['descr'])
    ny, nx = h['shape']
    v = struct.unpack('<%d%s' % (nx * ny, codes[h['descr']]), b[:nx * ny * struct.calcsize(codes[h['descr']])])
    dx, dy = scalar(z, 'dx.npy'), scalar(z, 'dy.npy')
    phi = math.radians(0.5 * (scalar(z, 'ymin.npy') + scalar(z, 'ymax.npy')))
    mx = dx * (111412.84 * math.cos(phi) - 93.5 * math.cos(3 * phi))  # metres per column (E-W)
    my = dy * (111132.92 - 559.82 * math.cos(2 * phi) + 1.175 * math.cos(4 * phi))  # per row (N-S)
    ox = int(math.floor((nx - 1) * mx / cell)) + 1
    oy = int(math.floor((ny - 1) * my / cell)) + 1
    with open(args[1], 'w') as f:
        f.write('ncols %d\nnrows %d\nxllcorner 0\nyllcorner 0\ncellsize %.6g\n' % (ox, oy, cell))
        for r in range(oy):  # north first, as the source
            fy = r * cell / my
            y0 = min(int(fy), ny - 1)
            y1 = min(y0 + 1, ny - 1)
            ty = fy - y0
            row = []
            for c in range(ox):
                fx = c * cell / mx
                x0 = min(int(fx), nx - 1)
                x1 = min(x0 + 1, nx - 1)
                tx = fx - x0
                top = v[y0 * nx + x0] * (1 - tx) + v[y0 * nx + x1] * tx
                bot = v[y1 * nx + x0] * (1 - tx) + v[y1 * nx + x1] * tx
                row.append('%.2f' % (top * (1 - ty) + bot * ty))
            f.write(' '.join(row) + '\n')
    sys.stderr.write('%s: %d x %d cells of %.1f x %.1f m -> %s: %d x %d cells of %g m\n'
                     % (args[0], nx, ny, mx, my, args[1], ox, oy, cell))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
