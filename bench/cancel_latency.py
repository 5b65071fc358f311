#!/usr/bin/env python3
"""How soon Ctrl+C stops an evaluation from Python: `doc.evaluate` interrupted (``_thread.interrupt_main``) at
fractions of a full run's time, the milliseconds from the interrupt to KeyboardInterrupt printed for each.

    PYTHONPATH=build/python /usr/bin/python3 bench/cancel_latency.py [PRESET] [SIZE] [FRACTIONS]
    e.g. bench/cancel_latency.py eroded-alps 4097 0.05,0.1,0.2,0.4
"""
import sys
import threading
import time
import _thread

import orogen

preset = sys.argv[1] if len(sys.argv) > 1 else "eroded-alps"
size = int(sys.argv[2]) if len(sys.argv) > 2 else 4097
fractions = [float(f) for f in (sys.argv[3] if len(sys.argv) > 3 else "0.05,0.1,0.15,0.2,0.3,0.4").split(",")]
doc = orogen.Document.preset(preset)
t0 = time.perf_counter()
doc.evaluate(size=size, seed=1)
full = time.perf_counter() - t0
print(f"{preset} {size}: full evaluate {full * 1000:.0f} ms")
for frac in fractions:
    fired = {}
    done = threading.Event()

    def fire(delay=frac * full):
        if not done.wait(delay):  # not finished yet: interrupt it
            fired["t"] = time.perf_counter()
            _thread.interrupt_main()

    th = threading.Thread(target=fire)
    t0 = time.perf_counter()
    th.start()
    try:
        try:
            doc.evaluate(size=size, seed=1)
        finally:
            done.set()
        th.join()
        print(f"  at {frac:.2f}: finished first ({(time.perf_counter() - t0) * 1000:.0f} ms)")
    except KeyboardInterrupt:
        th.join()
        print(f"  at {frac:.2f} ({frac * full * 1000:.0f} ms): cancelled after {(time.perf_counter() - fired['t']) * 1000:.0f} ms")
