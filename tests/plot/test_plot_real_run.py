"""The real runner, then the plotting script: `estbench run` on the runner's small test
matrices (tests/fixtures/matrix/), then plot_results.py on its folders. Checks the contract
between the two (the runs.csv header, the kept files) and that failed runs reach the report.
ctest sets ESTBENCH_CLI (the estbench binary) and ESTBENCH_TEST_PLUGIN_DIR."""

import glob
import os
import shutil
import subprocess
import tempfile
import unittest

from plot_test_support import PNG_SIGNATURE, SOURCE_DIR, run_plot

MATRIX_DIR = os.path.join(SOURCE_DIR, "tests", "fixtures", "matrix")
RUNS_HEADER = ("estimator,params,scenario,rate_hz,sensor,seed,joint,status,message,vel_rmse,"
               "acc_rmse,vel_nrmse,acc_nrmse,vel_max_abs,acc_max_abs,vel_delay_s,acc_delay_s,"
               "vel_jitter,acc_jitter,vel_within_3sigma,acc_within_3sigma,ns_per_sample,ns_p99,"
               "ns_max,vel_nees,acc_nees,vel_rest_rmse,vel_rest_max_abs")


def environment_path(name):
    value = os.environ.get(name)
    if not value:
        raise AssertionError(f"{name} is not set: run this test through ctest, which sets it "
                             "(see tests/plot/CMakeLists.txt)")
    return value


def run_matrix(test, matrix, *extra):
    """Runs `estbench run` on a matrix of tests/fixtures/matrix/ into a scratch folder."""
    cli = environment_path("ESTBENCH_CLI")
    parent = tempfile.mkdtemp(prefix="estbench_plot_real_")
    test.addClassCleanup(shutil.rmtree, parent, ignore_errors=True)
    folder = os.path.join(parent, os.path.splitext(matrix)[0])
    result = subprocess.run([cli, "run", os.path.join(MATRIX_DIR, matrix), "-o", folder,
                             "--jobs", "2", *extra], capture_output=True, text=True, timeout=180)
    # 2: the run finished and some runs failed (the misbehaving matrix's point).
    if result.returncode not in (0, 2):
        raise AssertionError(f"estbench run {matrix} failed ({result.returncode}):\n"
                             f"{result.stderr[-3000:]}")
    return folder


class TinyMatrix(unittest.TestCase):
    """tiny_matrix.yaml: 1 scenario x 2 rates x 2 sensors x 2 seeds, 4 configurations, the
    50 Hz seed-1 cells kept over 0 to 0.6 s."""

    @classmethod
    def setUpClass(cls):
        cls.folder = run_matrix(cls, "tiny_matrix.yaml")
        cls.status, cls.out, cls.err = run_plot(cls.folder)

    def test_runs_csv_has_the_schema_header(self):
        with open(os.path.join(self.folder, "runs.csv"), encoding="utf-8") as stream:
            self.assertEqual(stream.readline().strip(), RUNS_HEADER)

    def test_every_figure_and_the_report(self):
        self.assertEqual(self.status, 0, self.err)
        self.assertEqual(self.err, "")
        names = sorted(os.path.basename(p)
                       for p in glob.glob(os.path.join(self.folder, "figures", "*.png")))
        self.assertEqual(len(names), 7, names)
        self.assertTrue(names[2].startswith("time_short_toy_50hz_uniform_seed1_joint"), names)
        self.assertEqual(names[:2], ["rates_short_toy_encoder.png", "rates_short_toy_uniform.png"])
        self.assertEqual(names[3:], ["tradeoff_short_toy_250hz_encoder.png",
                                     "tradeoff_short_toy_250hz_uniform.png",
                                     "tradeoff_short_toy_50hz_encoder.png",
                                     "tradeoff_short_toy_50hz_uniform.png"])
        for name in names:
            with open(os.path.join(self.folder, "figures", name), "rb") as stream:
                self.assertEqual(stream.read(8), PNG_SIGNATURE, name)
        with open(os.path.join(self.folder, "report.md"), encoding="utf-8") as stream:
            report = stream.read()
        self.assertNotIn("## Problems met while plotting", report)
        self.assertIn("t = 0 to 0.6 s", report)  # the kept window, not the default 2.5 s
        for estimator in ("finite_difference", "kalman", "foaw_endfit"):
            self.assertIn(f"| {estimator} |", report)


class MisbehavingMatrix(unittest.TestCase):
    """misbehaving_matrix.yaml: plugins that crash, hang, throw or return NaN beside good ones,
    and keep: none."""

    @classmethod
    def setUpClass(cls):
        plugins = environment_path("ESTBENCH_TEST_PLUGIN_DIR")
        cls.folder = run_matrix(cls, "misbehaving_matrix.yaml", "--plugin-dir", plugins)
        cls.status, cls.out, cls.err = run_plot(cls.folder)

    def test_failed_runs_are_in_the_report_and_good_ones_in_the_figures(self):
        self.assertEqual(self.status, 0, self.err)
        self.assertIn("estimates/index.csv: missing, so no time plots", self.err)
        with open(os.path.join(self.folder, "report.md"), encoding="utf-8") as stream:
            report = stream.read()
        for status in ("crashed", "timeout", "error", "invalid_output"):
            self.assertIn(f"| {status} |", report)
        self.assertIn("Not shown, no successful run: crashes abort=0, crashes abort=1, hangs, "
                      "nan_output, update_throws.", report)
        self.assertEqual(len(glob.glob(os.path.join(self.folder, "figures", "*.png"))), 2)


if __name__ == "__main__":
    unittest.main()
