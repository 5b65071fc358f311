"""Evaluating from Python costs little beyond the core's own time (the figure: docs/python.md). A loose bound
only: timings on a shared machine vary."""

import json
import os
import tempfile
import time
import unittest

from common import cli, orogen


class Overhead(unittest.TestCase):
    def test_python_adds_little_to_the_clis_evaluate_ms(self):
        doc = orogen.Document.preset("river-valleys")
        doc.evaluate(size=1025)  # warm the map pool, as the CLI's one evaluation is not
        best_py = min(self._timed(doc) for _ in range(3))
        with tempfile.TemporaryDirectory() as d:
            runs = []
            for _ in range(3):
                _, out, _ = cli("generate", "--preset", "river-valleys", "--size", "1025", "--stats", "-o", os.path.join(d, "x.png"))
                runs.append(json.loads(out.splitlines()[-1])["evaluate_ms"])
        best_cli = min(runs)
        print(f"\npython evaluate() {best_py:.1f} ms, CLI evaluate_ms {best_cli:.1f} ms "
              f"({(best_py / best_cli - 1) * 100:+.1f} %)")
        self.assertLess(best_py, best_cli * 1.5 + 20)

    @staticmethod
    def _timed(doc):
        t0 = time.perf_counter()
        doc.evaluate(size=1025)
        return (time.perf_counter() - t0) * 1000


if __name__ == "__main__":
    unittest.main()
