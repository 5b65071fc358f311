"""Shared by the Python tests: the built module, the orogen binary, the CLI's messages."""

import os
import subprocess
import sys

BUILD_PYTHON = os.environ.get("OROGEN_PYTHONPATH")
if BUILD_PYTHON and BUILD_PYTHON not in sys.path:
    sys.path.insert(0, BUILD_PYTHON)

import orogen  # noqa: E402  (after the path)

OROGEN_BIN = os.environ.get("OROGEN_BIN", "")


def cli(*args, check=True):
    """Runs the orogen binary; returns (returncode, stdout, stderr)."""
    if not OROGEN_BIN:
        raise unittest_skip("OROGEN_BIN is not set (ctest sets it)")
    p = subprocess.run([OROGEN_BIN, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"orogen {' '.join(args)} failed ({p.returncode}): {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_error(*args):
    """The one error line the CLI prints for bad input, without its "error: " prefix."""
    rc, _, err = cli(*args, check=False)
    assert rc != 0, f"orogen {' '.join(args)} succeeded"
    lines = [l for l in err.splitlines() if l.startswith("error: ")]
    assert lines, err
    return lines[-1][len("error: "):]


def unittest_skip(why):
    import unittest
    return unittest.SkipTest(why)


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
