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


class ArgumentTypes(unittest.TestCase):
    def test_outputs_takes_one_text(self):
        doc = orogen.Document.preset("alpine")
        r = doc.evaluate(size=65, outputs="ridges")
        self.assertEqual(list(r.outputs), ["ridges"])
        with self.assertRaisesRegex(TypeError, r"^outputs: expected .* not int$"):
            doc.evaluate(size=65, outputs=[3])

    def test_wrong_types_name_the_argument(self):
        doc = orogen.Document.preset("alpine")
        a = np.zeros((9, 9))
        with tempfile.TemporaryDirectory() as d:
            png = os.path.join(d, "a.png")
            cases = [
                ("size", lambda: doc.evaluate(size=(1.5, 2))),
                ("size", lambda: doc.evaluate(size=65.0)),
                ("window", lambda: doc.evaluate(size=65, window="abc")),
                ("window", lambda: doc.evaluate(size=65, window=(0, 0, 8.5, 8))),
                ("bits", lambda: orogen.export(a, png, bits="16", metres_per_pixel=1)),
                ("metres_per_pixel", lambda: orogen.export(a, png, metres_per_pixel="x")),
                ("max_height", lambda: orogen.export(a, png, metres_per_pixel=1, max_height="x")),
                ("metres_per_pixel", lambda: orogen.analyze(a, metres_per_pixel="x")),
                ("metres_per_pixel", lambda: orogen.Document.from_xml(IMAGE_DOC).set_image("dem", a, metres_per_pixel="x")),
            ]
            for name, call in cases:
                with self.subTest(name), self.assertRaisesRegex(TypeError, "^" + name + ": expected "):
                    call()

    def test_huge_ints_are_out_of_range(self):
        doc = orogen.Document.preset("alpine")
        with self.assertRaisesRegex(ValueError, r"^window: expected \(x0, y0, width, height\)"):
            doc.evaluate(size=65, window=(0, 0, 2**70, 8))
        with self.assertRaisesRegex(ValueError, r"^--size "):
            doc.evaluate(size=2**70)
        with self.assertRaisesRegex(ValueError, r"^--seed "):
            doc.evaluate(size=65, seed=2**70)
        with self.assertRaisesRegex(ValueError, r"^--bits "):
            orogen.export(np.zeros((9, 9)), "never.png", bits=2**70, metres_per_pixel=1)

    def test_numpy_numbers_are_taken(self):
        doc = orogen.Document.from_xml(IMAGE_DOC)
        doc.set_image("dem", np.ones((65, 65)), metres_per_pixel=np.float32(30))
        r = doc.evaluate(size=np.int64(65), seed=np.uint32(3), window=[np.int64(0), 0, 9, 9])
        self.assertEqual(r.heights.shape, (9, 9))


class MetresPerPixel(unittest.TestCase):
    def test_arrays_need_it(self):
        a = np.zeros((9, 9))
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaisesRegex(ValueError, "metres_per_pixel"):
                orogen.export(a, os.path.join(d, "a.png"))
            self.assertFalse(os.listdir(d))
        doc = orogen.Document.from_xml(IMAGE_DOC)
        with self.assertRaisesRegex(ValueError, "metres_per_pixel"):
            doc.set_image("dem", a)
        doc.set_image("dem", a, metres_per_pixel=None)  # None: keep the world size
        self.assertEqual(doc.world_size, 1000)

    def test_a_windowed_result_is_not_exported_as_the_world(self):
        r = orogen.Document.preset("alpine").evaluate(size=65, window=(8, 8, 17, 17))
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaisesRegex(ValueError, "window="):
                orogen.export(r, os.path.join(d, "w.png"))
            self.assertFalse(os.listdir(d))
            orogen.export(np.asarray(r.heights), os.path.join(d, "w.png"), metres_per_pixel=r.metres_per_pixel)

    def test_a_windows_colour_is_the_worlds_there(self):
        doc = orogen.Document.preset("alpine")
        whole = doc.evaluate(size=129).colour
        part = doc.evaluate(size=129, window=(40, 24, 33, 41)).colour
        self.assertEqual(part.shape, (41, 33, 3))
        # The interior: slopes at the window's edge see one side only.
        np.testing.assert_allclose(part[1:-1, 1:-1], whole[25:64, 41:72], atol=1e-6)

    def test_a_result_carries_it(self):
        r = orogen.Document.preset("alpine").evaluate(size=65)
        with tempfile.TemporaryDirectory() as d:
            self.assertTrue(os.path.exists(orogen.export(r, os.path.join(d, "a.png"))["sidecar"]))


class Threads(unittest.TestCase):
    def test_colour_read_from_threads_at_once(self):
        import threading
        doc = orogen.Document.preset("alpine")
        for _ in range(5):
            r = doc.evaluate(size=257)
            got = [None] * 8
            start = threading.Barrier(len(got))

            def read(i):
                start.wait()
                got[i] = r.colour

            threads = [threading.Thread(target=read, args=(i,)) for i in range(len(got))]
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            # one computed colour is kept: every reader sees the same buffer
            addresses = {g.__array_interface__["data"][0] for g in got}
            self.assertEqual(len(addresses), 1)
            self.assertEqual(r.colour.__array_interface__["data"][0], addresses.pop())


if __name__ == "__main__":
    unittest.main()
