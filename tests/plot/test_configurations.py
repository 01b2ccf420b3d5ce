"""Configuration labels, parameter sweeps and the Pareto front, on hand-made inputs."""

import math
import unittest

import plot_test_support  # noqa: F401  (puts scripts/ on the path)
from estbench_plot.configurations import (config_labels, find_sweeps, pareto_front,
                                          parse_params, sort_configs)
from estbench_plot.errors import RunFolderError


class ParseParams(unittest.TestCase):
    def test_names_texts_and_values_in_order(self):
        self.assertEqual(parse_params("q=0.01;continuous=0"),
                         [("q", "0.01", 0.01), ("continuous", "0", 0.0)])

    def test_empty_text_is_no_parameters(self):
        self.assertEqual(parse_params(""), [])

    def test_item_without_equals_names_the_place(self):
        with self.assertRaisesRegex(RunFolderError, r"runs\.csv:7: params 'q=1;oops'.*'oops'"):
            parse_params("q=1;oops", "runs.csv:7")


class Labels(unittest.TestCase):
    def test_only_the_parameters_that_differ_are_shown(self):
        configs = [("kalman", "q=0.01;continuous=0"), ("kalman", "q=0.1;continuous=0"),
                   ("finite_difference", "")]
        self.assertEqual(config_labels(configs), {
            ("kalman", "q=0.01;continuous=0"): "kalman q=0.01",
            ("kalman", "q=0.1;continuous=0"): "kalman q=0.1",
            ("finite_difference", ""): "finite_difference",
        })

    def test_a_single_configuration_is_named_by_its_id(self):
        self.assertEqual(config_labels([("foaw_endfit", "d=0.026;n_max=16")]),
                         {("foaw_endfit", "d=0.026;n_max=16"): "foaw_endfit"})

    def test_paper_estimators_come_first_then_by_id_then_by_value(self):
        configs = [("zeta", ""), ("kalman", "q=0.1"), ("alpha", ""), ("kalman", "q=0.01"),
                   ("finite_difference", "")]
        self.assertEqual(sort_configs(configs), [("finite_difference", ""), ("kalman", "q=0.01"),
                                                 ("kalman", "q=0.1"), ("alpha", ""), ("zeta", "")])


class Sweeps(unittest.TestCase):
    def test_one_parameter_sweep_is_ordered_by_value(self):
        configs = [("kalman", "q=0.1;model=0"), ("kalman", "q=0.001;model=0"),
                   ("kalman", "q=0.01;model=0")]
        sweeps = find_sweeps(configs)
        self.assertEqual(len(sweeps), 1)
        self.assertEqual(sweeps[0].param, "q")
        self.assertEqual(sweeps[0].value_texts, ["0.001", "0.01", "0.1"])

    def test_configurations_differing_in_two_parameters_are_not_a_sweep(self):
        self.assertEqual(find_sweeps([("kalman", "q=0.1;model=0"), ("kalman", "q=1;model=1")]), [])

    def test_a_grid_gives_one_sweep_per_row_and_column(self):
        configs = [("kalman", f"q={q};model={m}") for q in ("0.1", "1") for m in ("0", "1")]
        found = sorted((s.param, tuple(s.value_texts)) for s in find_sweeps(configs))
        self.assertEqual(found, [("model", ("0", "1")), ("model", ("0", "1")),
                                 ("q", ("0.1", "1")), ("q", ("0.1", "1"))])

    def test_different_estimators_never_form_a_sweep(self):
        self.assertEqual(find_sweeps([("a", "n=1"), ("b", "n=2")]), [])


class ParetoFront(unittest.TestCase):
    def test_dominated_points_are_left_out(self):
        points = [(1.0, 5.0), (2.0, 3.0), (3.0, 4.0), (4.0, 1.0), (2.0, 6.0)]
        self.assertEqual(pareto_front(points), [0, 1, 3])

    def test_equal_points_both_stay(self):
        self.assertEqual(pareto_front([(1.0, 1.0), (1.0, 1.0), (2.0, 2.0)]), [0, 1])

    def test_a_tie_in_one_coordinate_is_decided_by_the_other(self):
        self.assertEqual(pareto_front([(1.0, 2.0), (1.0, 1.0)]), [1])

    def test_non_finite_points_are_never_on_the_front(self):
        self.assertEqual(pareto_front([(math.nan, 0.0), (1.0, 1.0), (0.5, math.inf)]), [1])


if __name__ == "__main__":
    unittest.main()
