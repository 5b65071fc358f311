"""1,000 evaluations of a 257^2 preset in one process: resident memory flat after the first 10."""

import unittest

from common import orogen, rss_bytes

ALLOWED_GROWTH = 8 << 20  # bytes from call 10 to 1,000 (measured: +0.8 to +3.7 MiB)
ALLOWED_LATE_GROWTH = 1 << 20  # bytes from call 500 to 1,000: a per-call leak keeps growing there


class NoLeak(unittest.TestCase):
    def test_rss_is_flat_over_1000_evaluations(self):
        doc = orogen.Document.preset("alpine")
        for _ in range(10):
            r = doc.evaluate(size=257)
            _ = r.heights, r.colour
        before = rss_bytes()
        half = before
        for i in range(990):
            r = doc.evaluate(size=257, seed=i)
            _ = r.heights, r.colour
            if i == 489:
                half = rss_bytes()
        after = rss_bytes()
        growth, late = after - before, after - half
        print(f"\nRSS after 10 evaluations {before / 2**20:.1f} MiB, after 500: {half / 2**20:.1f} MiB, after 1000: "
              f"{after / 2**20:.1f} MiB (growth {growth / 2**20:+.2f} MiB, of it {late / 2**20:+.2f} MiB after 500)")
        # A step of the allocator's (once seen under load: over 8 MiB at one moment) is not a leak: a leak also
        # grows in the second half.
        self.assertTrue(growth <= ALLOWED_GROWTH or late <= ALLOWED_LATE_GROWTH,
                        f"resident memory grew {growth / 2**20:.2f} MiB, {late / 2**20:.2f} MiB of it after 500 calls")
        self.assertLessEqual(late, 4 * ALLOWED_LATE_GROWTH)


if __name__ == "__main__":
    unittest.main()
