"""plot_results.py on the fixture run folder: the figures and report.md are written, non-empty,
linked from the report, chosen by the options, and the same bytes every time."""

import glob
import os
import re
import unittest

from plot_test_support import PNG_SIGNATURE, run_plot, scratch_copy

DEFAULT_TIME_FIGURE = "time_toy_sine_50hz_uniform_seed1_joint3.png"


def png_size(path):
    """(width, height) in pixels from the PNG header."""
    with open(path, "rb") as stream:
        header = stream.read(24)
    return int.from_bytes(header[16:20], "big"), int.from_bytes(header[20:24], "big")


class DefaultRun(unittest.TestCase):
    """One run of the script, shared by the checks below (each run takes seconds)."""

    @classmethod
    def setUpClass(cls):
        cls.folder = scratch_copy(cls)
        # A figure of an earlier call on other data, and a file that is not a figure.
        os.makedirs(os.path.join(cls.folder, "figures"))
        for name in ("tradeoff_gone_50hz_old.png", "notes.txt"):
            with open(os.path.join(cls.folder, "figures", name), "w") as stream:
                stream.write("earlier")
        cls.status, cls.out, cls.err = run_plot(cls.folder)

    def test_writes_every_figure_and_the_report(self):
        self.assertEqual(self.status, 0, self.err)
        figures = sorted(os.path.basename(p)
                         for p in glob.glob(os.path.join(self.folder, "figures", "*.png")))
        expected = [DEFAULT_TIME_FIGURE]
        for scenario in ("toy_sine", "reach"):
            for sensor in ("uniform", "quantized"):
                expected.append(f"rates_{scenario}_{sensor}.png")
                expected += [f"tradeoff_{scenario}_{rate}hz_{sensor}.png" for rate in (50, 100)]
        self.assertEqual(figures, sorted(expected))
        for name in figures:
            path = os.path.join(self.folder, "figures", name)
            with open(path, "rb") as stream:
                self.assertEqual(stream.read(8), PNG_SIGNATURE, name)
            self.assertGreater(os.path.getsize(path), 20000, name)
            width, height = png_size(path)
            self.assertEqual(width, 1200, name)  # 8 in at 150 dpi: shown at ~800 px
            self.assertGreater(height, 400, name)
        self.assertIn("wrote 13 figures", self.out)

    def test_stale_figures_go_and_other_files_stay(self):
        self.assertIn("removed 1 stale figures of earlier calls", self.out)
        self.assertFalse(os.path.exists(os.path.join(self.folder, "figures",
                                                     "tradeoff_gone_50hz_old.png")))
        self.assertTrue(os.path.exists(os.path.join(self.folder, "figures", "notes.txt")))

    def test_report_links_every_figure_and_holds_the_tables(self):
        with open(os.path.join(self.folder, "report.md"), encoding="utf-8") as stream:
            report = stream.read()
        links = re.findall(r"!\[[^\]]*\]\((figures/[^)]+)\)", report)
        self.assertEqual(len(links), 13)
        for link in links:
            self.assertTrue(os.path.isfile(os.path.join(self.folder, link)), link)
        for heading in ("## Runs", "## Most precise causal configuration per cell", "## Figures",
                        "## Leaderboard", "## Google Benchmark", "## Provenance"):
            self.assertIn(heading, report)
        # The failed runs are reported with their status and message.
        self.assertIn("96 runs (configuration × scenario × rate × sensor × seed; one row per "
                      "joint in [runs.csv](runs.csv), 288 rows): 92 ok, 4 crashed.", report)
        self.assertIn("| sometimes_crashes | toy_sine | 100 | uniform | crashed | 2 | "
                      "worker exited on signal 11 (SIGSEGV) |", report)
        # Short names in the tables, the full parameters in the Configurations table.
        self.assertIn("| kalman q=0.1 | kalman | q=0.1;continuous=0 | yes |", report)
        self.assertIn("| central_difference | central_difference | – | no |", report)
        # The leaderboard's first row at 50 Hz, as leaderboard.csv has it.
        self.assertRegex(report, r"\| 1 \| kalman q=0\.1 \| yes \| 0\.275 ± ")
        self.assertIn("- host.cpu: `fixture host (costs are made-up constants)`", report)

    def test_same_bytes_when_run_again(self):
        first = {}
        for path in sorted(glob.glob(os.path.join(self.folder, "figures", "*.png"))) + \
                [os.path.join(self.folder, "report.md")]:
            with open(path, "rb") as stream:
                first[path] = stream.read()
        status, _, err = run_plot(self.folder)
        self.assertEqual(status, 0, err)
        for path, data in first.items():
            with open(path, "rb") as stream:
                self.assertEqual(stream.read(), data, f"{path} changed between two runs")


if __name__ == "__main__":
    unittest.main()
