"""Which kept configurations a time plot shows: --config specs, and each estimator's most
precise configuration when a cell keeps too many. On the fixture run folder (read only)."""

import unittest
from unittest import mock

from plot_test_support import FIXTURE_RUN
from estbench_plot import time_configs
from estbench_plot.errors import RunFolderError
from estbench_plot.run_folder import RunFolder
from estbench_plot.time_cells import select_time_cells

KALMAN = ("kalman", "q={};continuous=0")


class ChooseConfigs(unittest.TestCase):
    def setUp(self):
        self.run = RunFolder(FIXTURE_RUN)
        (self.cell,) = select_time_cells(self.run)  # toy_sine, 50 Hz, uniform, seed 1

    def test_all_kept_when_few(self):
        time_configs.choose_configs(self.run, self.cell, None)
        self.assertEqual(len(self.cell.files), 6)
        self.assertEqual(self.cell.selection_note, "")

    def test_specs_choose_by_estimator_and_parameter_value(self):
        time_configs.choose_configs(self.run, self.cell,
                                    ["kalman:q=1e-2", "finite_difference"])
        self.assertEqual(list(self.cell.files), [("finite_difference", ""),
                                                 (KALMAN[0], KALMAN[1].format("0.01"))])

    def test_a_spec_without_settings_takes_every_configuration_of_the_estimator(self):
        time_configs.choose_configs(self.run, self.cell, ["kalman"])
        self.assertEqual([c[1] for c in self.cell.files],
                         [KALMAN[1].format(q) for q in ("0.001", "0.01", "0.1")])

    def test_a_spec_that_matches_nothing_lists_the_kept_ones(self):
        with self.assertRaisesRegex(RunFolderError, r"--config 'kalman:q=5': no kept "
                                    r"configuration matches in scenario 'toy_sine', 50 Hz.*"
                                    r"\(kept: finite_difference; kalman:q=0.001;continuous=0"):
            time_configs.choose_configs(self.run, self.cell, ["kalman:q=5"])

    def test_a_malformed_spec(self):
        with self.assertRaisesRegex(RunFolderError, r"--config ':q=1': expected ESTIMATOR"):
            time_configs.choose_configs(self.run, self.cell, [":q=1"])

    def test_too_many_kept_gives_each_estimator_at_its_most_precise(self):
        with mock.patch.object(time_configs, "MAX_SHOWN", 3):
            time_configs.choose_configs(self.run, self.cell, None)
        # leaderboard.csv, toy_sine 50 Hz uniform: kalman q=0.1 has the lowest velocity RMSE.
        self.assertEqual(list(self.cell.files), [
            ("finite_difference", ""), (KALMAN[0], KALMAN[1].format("0.1")),
            ("central_difference", ""), ("sometimes_crashes", "")])
        self.assertIn("Of the 6 kept configurations, each estimator at its most precise",
                      self.cell.selection_note)


if __name__ == "__main__":
    unittest.main()
