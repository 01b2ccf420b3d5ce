"""scripts/leaderboard_page.py on the plotting fixture's run folder and variations of it: the
page's structure (one table per cell and causality, every row once, labels, parameters, links,
figures in their cells), tolerance of added columns and of a tuned leaderboard, the same bytes
from the same folder, and clear failures. The page in a browser: check_page_in_chromium.py."""

import csv
import html.parser
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.abspath(os.path.join(HERE, "..", ".."))
PAGE_SCRIPT = os.path.join(SOURCE_DIR, "scripts", "leaderboard_page.py")
FIXTURE_RUN = os.path.join(SOURCE_DIR, "tests", "fixtures", "plot_run")
PNG_1x1 = bytes.fromhex("89504e470d0a1a0a0000000d4948445200000001000000010806000000"
                        "1f15c4890000000d49444154789c6360f8cfc0f01f0005000201a1d3cf0e"
                        "0000000049454e44ae426082")


class PageStructure(html.parser.HTMLParser):
    """Tables (id -> header data-col list, rows of cells' data-v), section ids, links, image
    sources, and every src/href, from the page text."""

    def __init__(self, text):
        super().__init__()
        self.tables, self.sections, self.links, self.images = {}, [], [], []
        self.extra_headers, self.config_titles = set(), []
        self._table = None
        self.feed(text)

    def handle_starttag(self, tag, attributes):
        a = dict(attributes)
        if tag == "table" and "board" in a.get("class", ""):
            self._table = a["id"]
            self.tables[self._table] = {"columns": [], "rows": []}
        elif tag == "th" and self._table and "data-col" in a:
            self.tables[self._table]["columns"].append(a["data-col"])
            if "extra" in a.get("class", ""):
                self.extra_headers.add(a["data-col"])
        elif tag == "tr" and self._table:
            self.tables[self._table]["rows"].append([])
        elif tag == "td" and self._table:
            self.tables[self._table]["rows"][-1].append(a.get("data-v"))
            if "config" in a.get("class", ""):
                self.config_titles.append(a.get("title"))
        elif tag == "section" and "id" in a:
            self.sections.append(a["id"])
        elif tag == "a" and "href" in a:
            self.links.append(a["href"])
        elif tag == "img":
            self.images.append(a["src"])

    def handle_endtag(self, tag):
        if tag == "table":
            if self._table:  # the header row was counted as a row
                self.tables[self._table]["rows"] = [r for r in self.tables[self._table]["rows"] if r]
            self._table = None


def run_page(*args):
    result = subprocess.run([sys.executable, PAGE_SCRIPT, *args], capture_output=True,
                            text=True, timeout=120)
    return result.returncode, result.stdout, result.stderr


def read_rows(path):
    with open(path, newline="", encoding="utf-8") as stream:
        return list(csv.DictReader(stream))


def write_rows(path, header, rows):
    with open(path, "w", newline="", encoding="utf-8") as stream:
        writer = csv.DictWriter(stream, fieldnames=header, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)


class LeaderboardPage(unittest.TestCase):
    def setUp(self):
        scratch = tempfile.mkdtemp(prefix="estbench_page_test_")
        self.addCleanup(shutil.rmtree, scratch, ignore_errors=True)
        self.folder = os.path.join(scratch, "run")
        shutil.copytree(FIXTURE_RUN, self.folder,
                        ignore=shutil.ignore_patterns("estimates", "truth", "figures"))
        self.page = os.path.join(self.folder, "index.html")

    def make_page(self):
        status, out, err = run_page(self.folder)
        self.assertEqual(status, 0, err)
        self.assertIn(f"wrote {self.page}", out)
        with open(self.page, encoding="utf-8") as stream:
            return stream.read()

    def test_one_table_per_cell_and_causality_with_every_row_once(self):
        structure = PageStructure(self.make_page())
        expected = {}
        for row in read_rows(os.path.join(self.folder, "leaderboard.csv")):
            kind = "causal" if row["causal"] == "true" else "non-causal"
            table = f"cell-{row['scenario']}-{row['rate_hz']}hz-{row['sensor']}-{kind}"
            expected.setdefault(table, []).append(row)
        self.assertEqual(sorted(structure.tables), sorted(expected))
        self.assertEqual(len(expected), 16)  # 2 scenarios x 2 rates x 2 sensors x 2
        for table, rows in expected.items():
            shown = structure.tables[table]
            self.assertEqual(len(shown["rows"]), len(rows), table)
            rank = shown["columns"].index("rank")
            vel = shown["columns"].index("vel_rmse_mean")
            # In file (rank) order, each number exactly as the CSV wrote it.
            self.assertEqual([r[rank] for r in shown["rows"]], [r["rank"] or None for r in rows])
            self.assertEqual([r[vel] for r in shown["rows"]],
                             [r["vel_rmse_mean"] or None for r in rows])

    def test_configurations_have_labels_and_full_parameters(self):
        text = self.make_page()
        structure = PageStructure(text)
        self.assertIn("kalman q=0.1;continuous=0", structure.config_titles)
        self.assertIn("central_difference", structure.config_titles)
        self.assertIn("<summary>kalman q=0.1</summary>", text)
        self.assertIn("<li><code>continuous = 0</code></li>", text)

    def test_links_to_the_csv_files_report_and_provenance_and_nothing_remote(self):
        with open(os.path.join(self.folder, "report.md"), "w", encoding="utf-8") as stream:
            stream.write("# report\n")
        text = self.make_page()
        structure = PageStructure(text)
        for name in ("leaderboard.csv", "runs.csv", "report.md", "provenance.json"):
            self.assertIn(name, structure.links)
        self.assertNotIn("://", " ".join(structure.links + structure.images))
        self.assertNotIn("<link", text)
        self.assertNotIn("<script src", text)
        self.assertIn("tests/plot/make_fixture_run.py", text)  # the provenance's command line

    def test_figures_go_to_their_cells_and_the_rest_apart(self):
        figures = os.path.join(self.folder, "figures")
        os.makedirs(figures)
        names = ["tradeoff_toy_sine_50hz_uniform.png", "rates_reach_quantized.png",
                 "time_reach_100hz_quantized_seed1_joint2.png", "something_else.png"]
        for name in names:
            with open(os.path.join(figures, name), "wb") as stream:
                stream.write(PNG_1x1)
        text = self.make_page()
        self.assertEqual(sorted(PageStructure(text).images), sorted("figures/" + n for n in names))
        cell = text.index('id="cell-toy_sine-50hz-uniform"')
        self.assertLess(cell, text.index("figures/tradeoff_toy_sine_50hz_uniform.png"))
        self.assertLess(text.index("figures/tradeoff_toy_sine_50hz_uniform.png"),
                        text.index('id="cell-toy_sine-50hz-quantized"'))
        self.assertGreater(text.index("figures/something_else.png"),
                           text.index('<section id="figures">'))

    def test_added_columns_are_shown_behind_the_switch(self):
        path = os.path.join(self.folder, "leaderboard.csv")
        rows = read_rows(path)
        header = list(rows[0]) + ["new_metric_mean", "note"]
        for k, row in enumerate(rows):
            row.update(new_metric_mean=str(k * 0.5), note=f"row {k}")
        write_rows(path, header, rows)
        structure = PageStructure(self.make_page())
        table = structure.tables["cell-toy_sine-50hz-uniform-causal"]
        self.assertIn("new_metric_mean", table["columns"])
        self.assertIn("note", structure.extra_headers)
        column = table["columns"].index("new_metric_mean")
        self.assertEqual([r[column] for r in table["rows"]], ["0.0", "0.5", "1.0", "1.5", "2.0"])

    def test_a_tuned_leaderboard_gets_its_own_tables(self):
        header = ["scenario", "rate_hz", "sensor", "causal", "protocol", "rank", "estimator",
                  "params", "objective", "vel_rmse_mean", "vel_rmse_ci95", "note"]
        rows = [dict(zip(header, values)) for values in (
            ["toy_sine", "50", "uniform", "1", "held_out", "1", "kalman", "q=0.05;continuous=0",
             "vel_rmse", "0.01", "0.001", ""],
            ["toy_sine", "50", "uniform", "1", "held_out", "2", "finite_difference", "",
             "vel_rmse", "0.2", "0.01", "no parameters"],
            ["toy_sine", "50", "uniform", "0", "held_out", "1", "central_difference", "",
             "vel_rmse", "0.05", "0.004", ""])]
        write_rows(os.path.join(self.folder, "tuned_leaderboard.csv"), header, rows)
        text = self.make_page()
        structure = PageStructure(text)
        self.assertIn("tuned", structure.sections)
        self.assertIn("tuned_leaderboard.csv", structure.links)
        causal = structure.tables["tuned-cell-toy_sine-50hz-uniform-causal"]
        self.assertEqual(len(causal["rows"]), 2)
        self.assertIn("protocol", causal["columns"])
        self.assertEqual(len(structure.tables["tuned-cell-toy_sine-50hz-uniform-non-causal"]["rows"]), 1)
        self.assertIn("kalman q=0.05;continuous=0", structure.config_titles)

    def test_the_same_folder_gives_the_same_bytes(self):
        first = self.make_page()
        self.assertEqual(self.make_page(), first)

    def test_a_folder_without_a_leaderboard_is_an_error_and_writes_nothing(self):
        os.remove(os.path.join(self.folder, "leaderboard.csv"))
        status, _, err = run_page(self.folder)
        self.assertEqual(status, 1)
        self.assertIn("leaderboard.csv: missing", err)
        self.assertNotIn("Traceback", err)
        self.assertFalse(os.path.exists(self.page))

    def test_a_short_line_names_its_line(self):
        path = os.path.join(self.folder, "leaderboard.csv")
        with open(path, "a", encoding="utf-8") as stream:
            stream.write("toy_sine,50\n")
        with open(path, encoding="utf-8") as stream:
            lines = sum(1 for _ in stream)
        status, _, err = run_page(self.folder)
        self.assertEqual(status, 1)
        self.assertIn(f"leaderboard.csv:{lines}: 2 cells, but the header has", err)

    def test_a_folder_that_does_not_exist(self):
        status, _, err = run_page("/nonexistent/run")
        self.assertEqual(status, 1)
        self.assertIn("/nonexistent/run: not a directory", err)

    def test_bad_provenance_is_a_warning_and_the_page_is_still_written(self):
        with open(os.path.join(self.folder, "provenance.json"), "w", encoding="utf-8") as stream:
            stream.write("{not json")
        status, _, err = run_page(self.folder)
        self.assertEqual(status, 0, err)
        self.assertIn("provenance.json: not readable as JSON", err)
        self.assertTrue(os.path.isfile(self.page))


if __name__ == "__main__":
    unittest.main()
