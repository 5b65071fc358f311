"""orogen in processes forked after the parent used it (multiprocessing's default 'fork' start method on
Linux), and under 'spawn'. Each pool has a timeout so a hang fails the test instead of stalling ctest."""

import multiprocessing
import unittest

import numpy as np

import common  # noqa: F401  (the module's path)
import orogen

TIMEOUT_S = 30


def child_heights(seed):
    import orogen
    return np.asarray(orogen.Document.preset("alpine").evaluate(size=129, seed=seed, threads=0).heights).copy()


class Fork(unittest.TestCase):
    def check_pool(self, method):
        doc = orogen.Document.preset("alpine")
        want = [np.asarray(doc.evaluate(size=129, seed=s, threads=2).heights).copy() for s in (1, 2)]
        ctx = multiprocessing.get_context(method)
        with ctx.Pool(2) as pool:
            got = pool.map_async(child_heights, [1, 2]).get(TIMEOUT_S)  # multiprocessing.TimeoutError on a hang
        for w, g in zip(want, got):
            np.testing.assert_array_equal(w, g)  # the same bits as the parent's

    def test_fork_after_the_parent_evaluated(self):
        self.check_pool("fork")

    def test_spawn(self):
        self.check_pool("spawn")


if __name__ == "__main__":
    unittest.main()
