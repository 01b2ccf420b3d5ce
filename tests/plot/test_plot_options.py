"""plot_results.py options choose the time plot's cell, joint and window, or every kept cell."""

import glob
import os
import unittest

from plot_test_support import run_plot, scratch_copy

DEFAULT_TIME_FIGURE = "time_toy_sine_50hz_uniform_seed1_joint3.png"


class Options(unittest.TestCase):
    def test_chosen_cell_joint_and_window(self):
        folder = scratch_copy(self)
        status, _, err = run_plot(folder, "--scenario", "reach", "--rate", "100", "--sensor",
                                  "quantized", "--seed", "1", "--joint", "1",
                                  "--window", "0.5", "2.0")
        self.assertEqual(status, 0, err)
        path = os.path.join(folder, "figures", "time_reach_100hz_quantized_seed1_joint1.png")
        self.assertTrue(os.path.isfile(path))
        with open(os.path.join(folder, "report.md"), encoding="utf-8") as stream:
            report = stream.read()
        self.assertIn("Joint 1 (chosen with --joint) of scenario 'reach', 100 Hz, sensor "
                      "'quantized', seed 1, t = 0.5 to 2 s.", report)

    def test_time_plots_only(self):
        folder = scratch_copy(self)
        status, out, err = run_plot(folder, "--time-plots-only", "--joint", "2")
        self.assertEqual(status, 0, err)
        figures = sorted(os.listdir(os.path.join(folder, "figures")))
        self.assertEqual(figures, ["time_toy_sine_50hz_uniform_seed1_joint2.png"])
        self.assertIn("wrote 1 time plots", out)
        self.assertFalse(os.path.exists(os.path.join(folder, "report.md")))

    def test_all_kept_cells(self):
        folder = scratch_copy(self)
        status, _, err = run_plot(folder, "--all-kept", "--time-plots-only")
        self.assertEqual(status, 0, err)
        times = sorted(os.path.basename(p)
                       for p in glob.glob(os.path.join(folder, "figures", "time_*.png")))
        self.assertEqual(len(times), 2, times)
        self.assertTrue(times[0].startswith("time_reach_100hz_quantized_seed1_joint"), times)
        self.assertEqual(times[1], DEFAULT_TIME_FIGURE)


if __name__ == "__main__":
    unittest.main()
