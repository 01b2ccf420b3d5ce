"""The CSV reader's error messages name the file, line and column and what was expected."""

import math
import os
import tempfile
import unittest

import plot_test_support  # noqa: F401  (puts scripts/ on the path)
from estbench_plot.errors import RunFolderError
from estbench_plot.tables import read_table


class ReadTable(unittest.TestCase):
    def write(self, text):
        handle, path = tempfile.mkstemp(suffix=".csv")
        with os.fdopen(handle, "w") as stream:
            stream.write(text)
        self.addCleanup(os.remove, path)
        return path

    def test_numbers_and_empty_cells(self):
        table = read_table(self.write("a,b\nx,1.5\ny,\n"), ("a", "b"), numeric=("b",))
        self.assertEqual(table.columns["a"], ["x", "y"])
        self.assertEqual(table.columns["b"][0], 1.5)
        self.assertTrue(math.isnan(table.columns["b"][1]))
        self.assertEqual(table.lines, [2, 3])

    def test_missing_file_says_what_was_expected(self):
        with self.assertRaisesRegex(RunFolderError, r"nowhere\.csv: missing; expected the runs"):
            read_table("/nonexistent/nowhere.csv", ("a",), what="the runs")

    def test_missing_column_is_named(self):
        path = self.write("a,c\n1,2\n")
        with self.assertRaisesRegex(RunFolderError, r":1: header lacks column\(s\) b; expected "
                                                    r"at least: a,b"):
            read_table(path, ("a", "b"))

    def test_text_in_a_numeric_column_names_line_and_column(self):
        path = self.write("a,b\n1,2\n3,fast\n")
        with self.assertRaisesRegex(RunFolderError, r":3: column 'b': 'fast' is not a number"):
            read_table(path, ("a", "b"), numeric=("a", "b"))

    def test_fraction_in_an_integer_column(self):
        path = self.write("seed\n1.5\n")
        with self.assertRaisesRegex(RunFolderError, r":2: column 'seed': '1.5' is not a whole"):
            read_table(path, ("seed",), integer=("seed",))

    def test_row_with_too_few_cells(self):
        path = self.write("a,b\n1\n")
        with self.assertRaisesRegex(RunFolderError, r":2: 1 cells, but the header has 2"):
            read_table(path, ("a", "b"))

    def test_empty_file(self):
        with self.assertRaisesRegex(RunFolderError, r"empty file; expected a header line"):
            read_table(self.write(""), ("a",))


if __name__ == "__main__":
    unittest.main()
