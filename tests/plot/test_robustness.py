"""The robustness figure and table of a tuned run folder (robustness.csv from `estbench tune`):
medians and worst ratios computed from known values; nothing without the file."""

import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")

from estbench_plot import robustness_plot  # noqa: E402
from estbench_plot.errors import RunFolderError  # noqa: E402

HEADER = "rate_hz,sensor,estimator,scenario,self_vel_rmse,loso_vel_rmse,all_vel_rmse,loso_loss,all_loss\n"


class RobustnessTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="estbench-robustness-")
        self.figures = os.path.join(self.dir, "figures")
        os.makedirs(self.figures)

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, text):
        with open(os.path.join(self.dir, "robustness.csv"), "w", encoding="utf-8") as stream:
            stream.write(text)

    def test_table_has_median_and_worst_ratio_per_estimator(self):
        self.write(HEADER +
                   "50,u,kalman,a,0.1,0.2,0.15,1,0.5\n"
                   "50,u,kalman,b,0.1,0.1,0.1,0,0\n"
                   "1000,u,kalman,a,0.1,0.4,0.1,3,0\n"
                   "50,u,finite_difference,a,1,1,1,0,0\n")
        lines = robustness_plot.robustness_table_lines(self.dir)
        kalman = [line for line in lines if line.startswith("| kalman")]
        self.assertEqual(kalman, ["| kalman | 3 | 2 | 4 | 1 | nan | nan | nan | nan |"])
        self.assertIn("| finite_difference | 1 | 1 | 1 | 1 | nan | nan | nan | nan |", lines)
        entry = robustness_plot.make_robustness_figure(self.dir, self.figures)
        self.assertEqual(entry["file"], "robustness_loso.png")
        self.assertTrue(os.path.getsize(os.path.join(self.figures, "robustness_loso.png")) > 1000)

    def test_transfer_columns_give_median_and_worst_against_the_cells_own_tuning(self):
        header = HEADER.strip() + (",lo_sensor_sources,lo_sensor_worst_vel_rmse,lo_sensor_median_loss,"
                                   "lo_sensor_worst_loss,lo_sensor_worst_source,lo_rate_sources,"
                                   "lo_rate_worst_vel_rmse,lo_rate_median_loss,lo_rate_worst_loss,"
                                   "lo_rate_worst_source\n")
        # all_vel_rmse 0.1 and 0.2; other sensors: worst 0.3 (3x) and 0.2 (1x), medians 1.5x and 1x;
        # next rates: worst 0.15 (1.5x) and 0.4 (2x), medians 1.25x and 1.5x.
        self.write(header +
                   "50,u,kalman,a,0.1,0.1,0.1,0,0,2,0.3,0.5,2,e,2,0.15,0.25,0.5,100\n"
                   "100,u,kalman,a,0.2,0.2,0.2,0,0,1,0.2,0,0,e,2,0.4,0.5,1,50\n")
        lines = robustness_plot.robustness_table_lines(self.dir)
        kalman = [line for line in lines if line.startswith("| kalman")]
        self.assertEqual(kalman, ["| kalman | 2 | 1 | 1 | 1 | 1.25 | 3 | 1.38 | 2 |"])
        entry = robustness_plot.make_robustness_figure(self.dir, self.figures)
        self.assertTrue(os.path.getsize(os.path.join(self.figures, entry["file"])) > 1000)

    def test_nothing_without_the_file(self):
        self.assertIsNone(robustness_plot.make_robustness_figure(self.dir, self.figures))
        self.assertEqual(robustness_plot.robustness_table_lines(self.dir), [])

    def test_missing_columns_name_the_file(self):
        self.write("rate_hz,sensor\n50,u\n")
        with self.assertRaises(RunFolderError) as caught:
            robustness_plot.read_robustness(self.dir)
        self.assertIn("robustness.csv: line 1: missing columns", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
