"""Ctrl+C cancels an evaluation within 100 ms; the GIL is released while the core works."""

import _thread
import os
import tempfile
import threading
import time
import unittest

from common import orogen

LIMIT_S = 0.100
FBM_NODES = 40  # chained fBm nodes: ~0.1 s each at 4097^2 on 2 cores, every one checking the cancel per row block


def long_document():
    """A 4097^2 document of nodes that check the core's cancel token every block of rows."""
    nodes = []
    for i in range(FBM_NODES):
        link = f' input="f{i - 1}"' if i else ""
        nodes.append(f'  <node id="f{i}" type="fbm" name="f{i}" enabled="true"{link} x="0" y="0">\n'
                     f'    <param key="blend" value="add"/>\n    <param key="weight" value="0.05"/>\n  </node>')
    xml = ('<?xml version="1.0" encoding="UTF-8"?>\n<orogen-project version="3">\n'
           '  <terrain width="4097" height="4097" size-m="40000" max-height-m="2000" seed="1"/>\n'
           + "\n".join(nodes) + "\n</orogen-project>\n")
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "long.xml")
        with open(path, "w") as f:
            f.write(xml)
        return orogen.Document.load(path)


def interrupt_at(doc, fraction, **evaluate_args):
    """Ctrl+C (_thread.interrupt_main) sent from the progress callback once the evaluation is `fraction` done
    (not after a fixed sleep, which depends on the machine's speed); returns (latency s, fraction sent at)."""
    sent = {}

    def progress(f, node):
        if f >= fraction and "t" not in sent:
            sent["t"], sent["f"] = time.perf_counter(), f
            _thread.interrupt_main()

    try:
        doc.evaluate(progress=progress, **evaluate_args)
    except KeyboardInterrupt:
        latency = time.perf_counter() - sent["t"]
        return latency, sent["f"]
    raise AssertionError(f"the evaluation finished: no KeyboardInterrupt (sent: {sent})")


class Cancel(unittest.TestCase):
    def check(self, what, doc, **evaluate_args):
        for fraction in (0.3, 0.7):
            latency, f = interrupt_at(doc, fraction, **evaluate_args)
            print(f"\n{what}: cancel latency {latency * 1000:.1f} ms (sent at {f:.2f} of the evaluation)")
            self.assertLessEqual(latency, LIMIT_S)
        # The module still works afterwards.
        self.assertEqual(doc.evaluate(size=33).heights.shape, (33, 33))

    def test_keyboard_interrupt_cancels_a_4097_evaluation(self):
        self.check("4097^2 fBm chain", long_document())

    def test_keyboard_interrupt_cancels_eroded_alps_2049(self):
        # stream power checks its cancel within ~25 ms (commit ff0e36c, bench/cancel_latency.py)
        self.check("eroded-alps 2049^2", orogen.Document.preset("eroded-alps"), size=2049)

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
