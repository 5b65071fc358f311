"""Ctrl+C cancels an evaluation within 100 ms; the GIL is released while the core works."""

import _thread
import threading
import time
import unittest

from common import orogen

LIMIT_S = 0.100


class Cancel(unittest.TestCase):
    def test_keyboard_interrupt_cancels_a_4097_evaluation(self):
        doc = orogen.Document.preset("eroded-alps")
        sent = {}

        def interrupt():
            time.sleep(1.0)
            sent["t"] = time.perf_counter()
            _thread.interrupt_main()

        threading.Thread(target=interrupt, daemon=True).start()
        t0 = time.perf_counter()
        with self.assertRaises(KeyboardInterrupt):
            doc.evaluate(size=4097)
        latency = time.perf_counter() - sent["t"]
        print(f"\ncancel latency: {latency * 1000:.1f} ms (after {sent['t'] - t0:.2f} s of a 4097^2 evaluation)")
        self.assertLessEqual(latency, LIMIT_S)
        # The module still works afterwards.
        self.assertEqual(doc.evaluate(size=33).heights.shape, (33, 33))

    def test_other_threads_run_while_it_evaluates(self):
        ticks = []
        stop = threading.Event()

        def count():
            while not stop.is_set():
                ticks.append(1)
                time.sleep(0.001)

        t = threading.Thread(target=count)
        t.start()
        orogen.Document.preset("river-valleys").evaluate(size=513)
        stop.set()
        t.join()
        self.assertGreater(len(ticks), 20)


if __name__ == "__main__":
    unittest.main()
