"""1,000 evaluations of a 257^2 preset in one process: resident memory flat after the first 10."""

import unittest

from common import orogen, rss_bytes

ALLOWED_GROWTH = 8 << 20  # bytes, after the first 10 (measured: +4.8 MiB by 1,000, then flat to 3,000)


class NoLeak(unittest.TestCase):
    def test_rss_is_flat_over_1000_evaluations(self):
        doc = orogen.Document.preset("alpine")
        for _ in range(10):
            r = doc.evaluate(size=257)
            _ = r.heights, r.colour
        before = rss_bytes()
        for i in range(990):
            r = doc.evaluate(size=257, seed=i)
            _ = r.heights, r.colour
        growth = rss_bytes() - before
        print(f"\nRSS after 10 evaluations {before / 2**20:.1f} MiB, after 1000: {(before + growth) / 2**20:.1f} MiB "
              f"(growth {growth / 2**20:+.2f} MiB)")
        self.assertLessEqual(growth, ALLOWED_GROWTH)


if __name__ == "__main__":
    unittest.main()
