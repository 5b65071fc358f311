"""The same bits from Python as from `orogen generate`: the heights, and the exported files."""

import json
import os
import tempfile
import unittest

import numpy as np

from common import cli, orogen

PRESET = "river-valleys"  # fbm + stream power: a global node, material layers


def asc_samples(path):
    """An .asc export's heights (shortest round-trip decimals: exact float32 values)."""
    with open(path) as f:
        lines = f.read().split("\n")
    header = 0
    while lines[header].split()[0].lower() in ("ncols", "nrows", "xllcorner", "yllcorner", "xllcenter", "yllcenter",
                                               "cellsize", "nodata_value"):
        header += 1
    return np.array([[np.float32(v) for v in l.split()] for l in lines[header:] if l.strip()], dtype=np.float32)


def without_paths(sidecar):
    with open(sidecar) as f:
        j = json.load(f)
    j.pop("file", None)
    j.pop("generated", None)
    return j


class SameBits(unittest.TestCase):
    def test_heights_and_exports_equal_generates(self):
        r = orogen.Document.preset(PRESET).evaluate(size=257, seed=3)
        with tempfile.TemporaryDirectory() as d:
            cli_dir, py_dir = os.path.join(d, "cli"), os.path.join(d, "py")
            os.mkdir(cli_dir)
            os.mkdir(py_dir)
            cli("generate", "--preset", PRESET, "--size", "257", "--seed", "3", "-o", os.path.join(cli_dir, "h.asc"))
            self.assertTrue(np.array_equal(r.heights, asc_samples(os.path.join(cli_dir, "h.asc"))))
            for name, bits in [("h.exr", None), ("h.tif", 32), ("h.png", 16), ("h.r16", None)]:
                flags = ["--bits", str(bits)] if bits else []
                cli("generate", "--preset", PRESET, "--size", "257", "--seed", "3", *flags, "-o", os.path.join(cli_dir, name))
                orogen.export(r, os.path.join(py_dir, name), bits=bits)
                with open(os.path.join(cli_dir, name), "rb") as a, open(os.path.join(py_dir, name), "rb") as b:
                    self.assertEqual(a.read(), b.read(), name)
                self.assertEqual(without_paths(os.path.join(cli_dir, name + ".json")),
                                 without_paths(os.path.join(py_dir, name + ".json")), name)
            # The sidecar records the document: `orogen verify` recomputes the Python export from it.
            cli("verify", os.path.join(py_dir, "h.png"))


if __name__ == "__main__":
    unittest.main()
