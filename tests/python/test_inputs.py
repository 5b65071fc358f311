"""Inputs the review found mishandled: set_image() keeping every array, argument types, missing metres per
pixel."""

import os
import tempfile
import unittest

import numpy as np

import common
import orogen


IMAGE_DOC = """<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="65" height="65" size-m="1000" max-height-m="500" seed="1"/>
  <node id="dem" type="image" name="DEM" enabled="true" x="0" y="0"/>
</orogen-project>
"""


class SetImage(unittest.TestCase):
    def test_one_array_per_image_node(self):
        doc = orogen.Document.from_xml(IMAGE_DOC)
        dem = np.random.default_rng(1).random((1025, 1025)) * 500.0
        for _ in range(5):  # warm up: allocator pools
            doc.set_image("dem", dem, metres_per_pixel=30)
        before = common.rss_bytes()
        for _ in range(50):
            doc.set_image("dem", dem, metres_per_pixel=30)
        grown = (common.rss_bytes() - before) / 2**20
        # each kept array is a 4 MiB map: 50 of them ~200 MiB; one replaced key keeps it flat
        self.assertLess(grown, 40, f"RSS grew {grown:.0f} MiB over 50 set_image() calls")
        r = doc.evaluate(size=65)
        self.assertEqual(r.heights.shape, (65, 65))


if __name__ == "__main__":
    unittest.main()
