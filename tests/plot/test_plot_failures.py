"""plot_results.py on run folders that lack what it needs, or hold it malformed: a non-zero
exit and a message naming the file, line, column or value and what was expected; figures that
can still be made are made."""

import glob
import os
import unittest

from plot_test_support import run_plot, scratch_copy


def rewrite(path, old, new):
    with open(path, encoding="utf-8") as stream:
        text = stream.read()
    assert old in text, f"{old!r} not in {path}"
    with open(path, "w", encoding="utf-8") as stream:
        stream.write(text.replace(old, new, 1))


class MissingData(unittest.TestCase):
    def assert_fails(self, args, *fragments):
        status, _, err = run_plot(*args)
        self.assertEqual(status, 1, err)
        self.assertNotIn("Traceback", err)
        for fragment in fragments:
            self.assertIn(fragment, err)
        return err

    def test_folder_that_does_not_exist(self):
        self.assert_fails(["/nonexistent/run"], "/nonexistent/run: not a directory; expected a "
                          "run folder written by `estbench run`")

    def test_no_runs_csv(self):
        folder = scratch_copy(self)
        os.remove(os.path.join(folder, "runs.csv"))
        self.assert_fails([folder], "runs.csv: missing; expected the runner's per-run table")
        self.assertFalse(os.path.exists(os.path.join(folder, "report.md")))

    def test_no_leaderboard_csv(self):
        folder = scratch_copy(self)
        os.remove(os.path.join(folder, "leaderboard.csv"))
        self.assert_fails([folder], "leaderboard.csv: missing; expected the runner's ranking")

    def test_runs_csv_without_a_metric_column(self):
        folder = scratch_copy(self)
        rewrite(os.path.join(folder, "runs.csv"), ",vel_delay_s,", ",velocity_delay,")
        self.assert_fails([folder], "runs.csv:1: header lacks column(s) vel_delay_s")

    def test_runs_csv_with_only_a_header(self):
        folder = scratch_copy(self)
        path = os.path.join(folder, "runs.csv")
        with open(path, encoding="utf-8") as stream:
            header = stream.readline()
        with open(path, "w", encoding="utf-8") as stream:
            stream.write(header)
        self.assert_fails([folder], "runs.csv: no runs after the header")

    def test_text_in_a_metric_cell(self):
        folder = scratch_copy(self)
        rewrite(os.path.join(folder, "runs.csv"), ",ok,,", ",ok,,fast")
        self.assert_fails([folder], "runs.csv:2: column 'vel_rmse': 'fast1.", "is not a number")

    def test_unknown_causal_flag(self):
        folder = scratch_copy(self)
        rewrite(os.path.join(folder, "leaderboard.csv"), ",true,", ",maybe,")
        self.assert_fails([folder], "leaderboard.csv:2: column 'causal': 'maybe' is not "
                          "true/false")

    def test_requested_scenario_not_kept(self):
        folder = scratch_copy(self)
        self.assert_fails([folder, "--scenario", "pick_and_place"],
                          "no kept estimates with scenario 'pick_and_place' (kept scenarios: "
                          "'toy_sine', 'reach')")
        self.assertEqual(glob.glob(os.path.join(folder, "figures", "*.png")), [])

    def test_requested_rate_not_kept_for_that_scenario(self):
        folder = scratch_copy(self)
        self.assert_fails([folder, "--scenario", "toy_sine", "--rate", "100"],
                          "no kept estimates with rate 100 Hz (kept rates for the other options "
                          "given: 50 Hz)")

    def test_joint_out_of_range(self):
        folder = scratch_copy(self)
        self.assert_fails([folder, "--joint", "7", "--time-plots-only"], "--joint 7:",
                          "has joints 1 to 3")

    def test_window_outside_the_kept_window(self):
        folder = scratch_copy(self)
        self.assert_fails([folder, "--window", "10", "12", "--time-plots-only"],
                          "no truth inside the window [10, 12] s (the file covers [0, 3] s)")

    def test_window_backwards(self):
        folder = scratch_copy(self)
        self.assert_fails([folder, "--window", "2", "1", "--time-plots-only"],
                          "--window 2 1: expected T0 < T1 (seconds)")

    def test_index_names_a_missing_estimates_file(self):
        folder = scratch_copy(self)
        name = "toy_sine_50hz_uniform_seed1_finite_difference.csv"
        os.remove(os.path.join(folder, "estimates", name))
        self.assert_fails([folder], f"kept estimates file '{name}' is missing")

    def test_malformed_estimates_file_costs_only_its_time_plot(self):
        folder = scratch_copy(self)
        path = os.path.join(folder, "estimates",
                            "toy_sine_50hz_uniform_seed1_finite_difference.csv")
        with open(path, encoding="utf-8") as stream:
            lines = stream.readlines()
        lines[4] = lines[4].replace(",", ",abc", 1)
        with open(path, "w", encoding="utf-8") as stream:
            stream.writelines(lines)
        self.assert_fails([folder], f"{path}:5: column 'q1': 'abc")
        figures = glob.glob(os.path.join(folder, "figures", "*.png"))
        self.assertEqual(len(figures), 12)
        with open(os.path.join(folder, "report.md"), encoding="utf-8") as stream:
            report = stream.read()
        self.assertIn("## Problems met while plotting", report)
        self.assertIn("estimates/toy_sine_50hz_uniform_seed1_finite_difference.csv:5: column "
                      "'q1'", report)

    def test_unknown_config(self):
        folder = scratch_copy(self)
        self.assert_fails([folder, "--config", "foaw_endfit"], "--config 'foaw_endfit': no kept "
                          "configuration matches in scenario 'toy_sine', 50 Hz")

    def test_truth_missing_for_the_time_plot(self):
        folder = scratch_copy(self)
        os.remove(os.path.join(folder, "truth", "toy_sine.csv"))
        self.assert_fails([folder, "--time-plots-only"], "truth/toy_sine.csv: missing; "
                          "expected the truth of "
                          "scenario 'toy_sine'")


class NothingKept(unittest.TestCase):
    def setUp(self):
        self.folder = scratch_copy(self)
        for path in glob.glob(os.path.join(self.folder, "estimates", "*")):
            os.remove(path)
        os.rmdir(os.path.join(self.folder, "estimates"))

    def test_other_figures_with_a_warning(self):
        status, out, err = run_plot(self.folder)
        self.assertEqual(status, 0, err)
        self.assertIn("warning:", err)
        self.assertIn("estimates/index.csv: missing, so no time plots", err)
        self.assertIn("wrote 12 figures", out)
        with open(os.path.join(self.folder, "report.md"), encoding="utf-8") as stream:
            self.assertIn("missing, so no time plots", stream.read())

    def test_asking_for_a_time_plot_is_an_error(self):  # fails before drawing anything
        status, _, err = run_plot(self.folder, "--scenario", "toy_sine")
        self.assertEqual(status, 1, err)
        self.assertIn("missing, but a time plot was requested", err)


if __name__ == "__main__":
    unittest.main()
