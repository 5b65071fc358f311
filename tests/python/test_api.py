"""orogen's Python API: documents, parameters, evaluation, arrays without copies, bad input."""

import json
import os
import tempfile
import unittest

import numpy as np

from common import cli, cli_error, orogen


class Documents(unittest.TestCase):
    def test_presets_and_nodes(self):
        names = orogen.Document.presets()
        self.assertIn("alpine", names)
        doc = orogen.Document.preset("alpine")
        self.assertTrue({"ridges", "foothills"} <= {n.id for n in doc.nodes})
        ridges = doc.node("ridges")
        self.assertEqual(ridges.type, "ridged")
        octaves = ridges.params["octaves"]
        self.assertEqual(octaves.kind, "int")
        self.assertIsInstance(octaves.value, int)
        self.assertGreaterEqual(octaves.value, octaves.min)
        self.assertLessEqual(octaves.value, octaves.max)
        blend = ridges.params["blend"]
        self.assertEqual(blend.kind, "enum")
        self.assertIn(blend.value, blend.choices)
        self.assertEqual(ridges.ports[0], "height")
        self.assertIn("input", ridges.inputs)
        for link in doc.links:
            self.assertIn(link.target, [n.id for n in doc.nodes])
        self.assertIn(doc.output.split(":")[0], [n.id for n in doc.nodes])

    def test_unknown_preset_names_the_known_ones(self):
        with self.assertRaises(ValueError) as e:
            orogen.Document.preset("nope")
        self.assertIn("alpine", str(e.exception))

    def test_set_and_get(self):
        doc = orogen.Document.preset("alpine")
        doc.set("ridges.octaves", 5)
        self.assertEqual(doc.get("ridges.octaves"), 5)
        doc.set("ridges.blend", "add")
        self.assertEqual(doc.get("ridges.blend"), "add")
        doc.set("terrain.seed", 42)
        self.assertEqual(doc.seed, 42)
        doc.set("terrain.sea_level_m", 120.5)
        self.assertEqual(doc.sea_level, 120.5)
        doc.set("terrain.sea_level_m", None)
        self.assertIsNone(doc.sea_level)

    def test_bad_set_raises_the_clis_message(self):
        doc = orogen.Document.preset("alpine")
        for key, value, text in [("ridges.octaves", 99, "99"), ("ridges.nope", 1, "1"), ("nobody.octaves", 3, "3"),
                                 ("ridges.blend", "sideways", "sideways"), ("ridges.octaves", 2.5, "2.5")]:
            with self.assertRaises(ValueError) as e:
                doc.set(key, value)
            expected = cli_error("generate", "--preset", "alpine", "--size", "65", "--set", f"{key}={text}",
                                 "-o", os.path.join(tempfile.gettempdir(), "never.png"))
            self.assertEqual(expected, f"--set {key}={text}: {e.exception}")
        with self.assertRaises(ValueError) as e:
            doc.set("ridges.octaves", 99)
        for word in ("ridges", "octaves", "between"):
            self.assertIn(word, str(e.exception))

    def test_save_and_load(self):
        doc = orogen.Document.preset("alpine")
        doc.set("ridges.octaves", 4)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "a.xml")
            doc.save(path)
            back = orogen.Document.load(path)
            self.assertEqual(back.to_xml(), doc.to_xml())
            with open(path, "w") as f:
                f.write("<orogen-project")
            with self.assertRaises(ValueError) as e:
                orogen.Document.load(path)
            self.assertIn("a.xml", str(e.exception))
        # The text round trip, relative image paths against base_dir.
        again = orogen.Document.from_xml(doc.to_xml())
        self.assertEqual(again.to_xml(), doc.to_xml())
        self.assertEqual(again.get("ridges.octaves"), 4)
        with self.assertRaises(ValueError) as e:
            orogen.Document.from_xml("<orogen-project")
        self.assertIn("xml text", str(e.exception))


class Evaluation(unittest.TestCase):
    def test_heights_in_metres_without_a_copy(self):
        doc = orogen.Document.preset("alpine")
        r = doc.evaluate(size=129, seed=3)
        h = r.heights
        self.assertEqual(h.shape, (129, 129))
        self.assertEqual(h.dtype, np.float32)
        self.assertIsNotNone(h.base)
        self.assertFalse(h.flags.writeable)
        address = h.__array_interface__["data"][0]
        self.assertEqual(orogen._map_address(h), address)           # the core map's own samples
        self.assertEqual(r.heights.__array_interface__["data"][0], address)  # a second view: the same memory
        self.assertEqual(orogen._map_address(np.array(h)), 0)
        self.assertAlmostEqual(r.metres_per_pixel, doc.world_size / 128)
        self.assertEqual(r.world_size, (doc.world_size, doc.world_size))
        self.assertEqual(r.max_height, doc.max_height)
        self.assertGreater(float(h.max()), 1.0)  # metres, not 0..1
        self.assertLessEqual(float(h.max()), doc.max_height * 1.5)
        # Deterministic, for any thread count.
        again = doc.evaluate(size=129, seed=3, threads=1).heights
        self.assertTrue(np.array_equal(h, again))
        self.assertEqual(r.content_key, doc.evaluate(size=129, seed=3).content_key)
        self.assertFalse(np.array_equal(h, doc.evaluate(size=129, seed=4).heights))

    def test_outputs_and_colour(self):
        doc = orogen.Document.preset("river-valleys")
        r = doc.evaluate(size=65, outputs=["stream-power:flow", "fbm"])
        flow = r.outputs["stream-power:flow"]
        self.assertEqual(flow.shape, (65, 65))
        self.assertIsNotNone(flow.base)
        self.assertGreaterEqual(float(flow.min()), 0.0)
        self.assertLessEqual(float(flow.max()), 1.0)
        self.assertGreater(float(r.outputs["fbm"].max()), 1.0)  # a height port: metres
        colour = r.colour
        self.assertEqual(colour.shape, (65, 65, 3))
        self.assertEqual(colour.dtype, np.float32)
        self.assertIsNone(orogen.Document.preset("fbm").evaluate(size=33).colour)

    def test_window_is_the_worlds_part(self):
        doc = orogen.Document.preset("fbm")
        whole = doc.evaluate(size=129).heights
        part = doc.evaluate(size=129, window=(16, 40, 50, 30))
        self.assertEqual(part.window, (16, 40, 50, 30))
        self.assertTrue(np.array_equal(part.heights, whole[40:70, 16:66]))

    def test_progress(self):
        seen = []
        orogen.Document.preset("river-valleys").evaluate(size=257, progress=lambda f, node: seen.append((f, node)))
        self.assertGreater(len(seen), 1)
        self.assertEqual(seen[-1][0], 1.0)
        fractions = [f for f, _ in seen]
        self.assertEqual(fractions, sorted(fractions))
        self.assertIn("stream-power", [n for _, n in seen])

    def test_bad_arguments_raise_the_clis_message(self):
        doc = orogen.Document.preset("fbm")
        never = os.path.join(tempfile.gettempdir(), "never.png")
        for kwargs, flags in [({"size": 1}, ["--size", "1"]), ({"size": "huge"}, ["--size", "huge"]),
                              ({"seed": -1}, ["--seed", "-1"]), ({"threads": -1}, ["--threads", "-1"])]:
            with self.assertRaises(ValueError) as e:
                doc.evaluate(**kwargs)
            self.assertEqual(str(e.exception), cli_error("generate", "--preset", "fbm", *flags, "-o", never))
        with self.assertRaises(ValueError):
            doc.evaluate(outputs=["nobody:flow"])
        with self.assertRaises(ValueError):
            doc.evaluate(size=65, window=(60, 0, 10, 10))


class Images(unittest.TestCase):
    PROJECT = """<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="65" height="65" size-m="1000" max-height-m="500" seed="1"/>
  <node id="dem" type="image" name="DEM" enabled="true" x="0" y="0"/>
</orogen-project>
"""

    def test_set_image_feeds_an_array(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "dem.xml")
            with open(path, "w") as f:
                f.write(self.PROJECT)
            doc = orogen.Document.load(path)
        y, x = np.mgrid[0:65, 0:65]
        dem = (100.0 + 2.0 * x + y).astype(np.float64)
        doc.set_image("dem", dem, metres_per_pixel=30)
        self.assertEqual(doc.world_size, 64 * 30)
        r = doc.evaluate()
        np.testing.assert_allclose(r.heights, dem, rtol=1e-5)
        with self.assertRaises(ValueError):
            doc.set_image("dem", np.zeros((4, 4, 3)))
        with self.assertRaises(ValueError):
            doc.set_image("dem", np.full((4, 4), np.nan))
        with self.assertRaises(ValueError):
            orogen.Document.preset("fbm").set_image("fbm", dem)


class Tasks(unittest.TestCase):
    def test_export_writes_a_sidecar(self):
        r = orogen.Document.preset("alpine").evaluate(size=65)
        with tempfile.TemporaryDirectory() as d:
            out = orogen.export(r, os.path.join(d, "a.png"))
            self.assertTrue(os.path.exists(out["sidecar"]))
            with open(out["sidecar"]) as f:
                self.assertEqual(json.load(f)["width"], 65)
            orogen.export(np.zeros((8, 9), np.float32) + 3.0, os.path.join(d, "b.exr"), metres_per_pixel=2)
            with self.assertRaises(ValueError) as e:
                orogen.export(r, os.path.join(d, "c.png"), bits=12)
            self.assertEqual(str(e.exception), "--bits 12: png takes 8 or 16")
            with self.assertRaises(ValueError):
                orogen.export(r, os.path.join(d, "c.xyz"))
            with self.assertRaises(RuntimeError):
                orogen.export(r, os.path.join(d, "missing", "c.png"))

    def test_analyze_equals_the_cli(self):
        r = orogen.Document.preset("river-valleys").evaluate(size=129, seed=3)
        ours = orogen.analyze(r)
        _, out, _ = cli("analyze", "--preset", "river-valleys", "--size", "129", "--seed", "3", "--json")
        self.assertEqual(ours, json.loads(out))
        from_array = orogen.analyze(r.heights, metres_per_pixel=r.metres_per_pixel, reference=r)
        self.assertAlmostEqual(from_array["hypsometric_integral"]["value"], ours["hypsometric_integral"]["value"], 4)
        self.assertAlmostEqual(from_array["realism"]["lowpass_correlation"], 1.0, 6)
        with self.assertRaises(ValueError):
            orogen.analyze(r.heights)  # no metres_per_pixel

    def test_compare_equals_the_cli(self):
        doc = orogen.Document.preset("alpine")
        a = doc.evaluate(size=65, seed=3)
        b = doc.copy()
        b.set("ridges.octaves", 3)
        ours = orogen.compare(a, b.evaluate(size=65, seed=3))
        _, out, _ = cli("compare", "alpine", "alpine", "--size", "65", "--seed", "3", "--set-b", "ridges.octaves=3", "--stats")
        self.assertEqual(ours, json.loads(out))
        same = orogen.compare(a.heights, a)
        self.assertEqual(same["max_abs_m"], 0.0)

    def test_render(self):
        doc = orogen.Document.preset("alpine")
        try:
            image = orogen.render(doc, 64, 48, camera=(-45, 35, 0), size=65)
        except RuntimeError as e:
            # no device here only (render/context.hpp kNoDriverHint, "no suitable Vulkan device"): any other
            # Vulkan error is a failure
            if str(e).startswith(("this orogen module was built without the renderer", "no Vulkan driver found",
                                  "no suitable Vulkan device")):
                self.skipTest(str(e))
            raise
        self.assertEqual(image.shape, (48, 64, 3))
        self.assertEqual(image.dtype, np.uint8)
        self.assertGreater(int(image.std()), 0)
        with self.assertRaises(ValueError) as e:
            orogen.render(doc, 64, 48, camera=(0, 95, 0))
        self.assertIn("pitch must be between -89 and 89", str(e.exception))


if __name__ == "__main__":
    unittest.main()
