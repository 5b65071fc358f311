"""Work that does not fit is refused before it starts, with the CLI's message (src/tasks/memory_check.hpp),
instead of a MemoryError midway or the OOM killer. Run in a subprocess under ulimit -v (RLIMIT_AS)."""

import os
import subprocess
import sys
import unittest

import common

LIMIT = 2 << 30  # 2 GiB of address space: the module loads, a 16385^2 world does not fit

CHILD = r"""
import resource, sys
resource.setrlimit(resource.RLIMIT_AS, ({limit}, {limit}))
sys.path.insert(0, {path!r})
import orogen
doc = orogen.Document.preset("alpine")
try:
    {call}
except RuntimeError as e:
    print("RuntimeError:", e)
except MemoryError as e:
    print("MemoryError:", e)
else:
    print("no error")
"""

MESSAGE = (r"^RuntimeError: 16385x16385 needs about [0-9.]+ GiB \(.*\), but only [0-9.]+ (GiB|MiB) is available "
           r"\(ulimit -v\): try a smaller --size$")


class MemoryCheck(unittest.TestCase):
    def run_child(self, call):
        code = CHILD.format(limit=LIMIT, path=common.BUILD_PYTHON or "", call=call)
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        return p.stdout.strip()

    def test_evaluate_is_refused(self):
        self.assertRegex(self.run_child("doc.evaluate(size=16385, threads=1)"), MESSAGE)

    def test_render_is_refused(self):
        if not hasattr(__import__("orogen"), "render"):
            self.skipTest("no render")
        out = self.run_child("orogen.render(doc, 64, 64, size=16385, threads=1)")
        if "built without the renderer" in out:
            self.skipTest(out)
        self.assertRegex(out, MESSAGE)

    def test_small_work_still_runs(self):
        self.assertEqual(self.run_child("doc.evaluate(size=257, threads=1)"), "no error")


if __name__ == "__main__":
    unittest.main()
