"""Shared helpers of the plotting tests: paths, a scratch copy of the fixture run folder, and
running scripts/plot_results.py as a user would."""

import os
import shutil
import subprocess
import sys
import tempfile

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
PLOT_SCRIPT = os.path.join(SOURCE_DIR, "scripts", "plot_results.py")
FIXTURE_RUN = os.path.join(SOURCE_DIR, "tests", "fixtures", "plot_run")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

sys.path.insert(0, os.path.join(SOURCE_DIR, "scripts"))


def scratch_copy(test, source=FIXTURE_RUN):
    """A copy of `source` in a temporary folder removed after the test (or, given a test
    class, after the class); returns its path."""
    parent = tempfile.mkdtemp(prefix="estbench_plot_test_")
    if isinstance(test, type):
        test.addClassCleanup(shutil.rmtree, parent, ignore_errors=True)
    else:
        test.addCleanup(shutil.rmtree, parent, ignore_errors=True)
    target = os.path.join(parent, "run")
    shutil.copytree(source, target)
    return target


def run_plot(*args):
    """Runs the script; returns (exit status, stdout, stderr)."""
    environment = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
    result = subprocess.run([sys.executable, PLOT_SCRIPT, *args], capture_output=True,
                            text=True, env=environment, timeout=300)
    return result.returncode, result.stdout, result.stderr
