#!/usr/bin/env python3
"""Figures and report of an estbench run folder:  python3 scripts/plot_results.py DIR

Writes DIR/figures/*.png and DIR/report.md from DIR's runs.csv, leaderboard.csv,
provenance.json, estimates/ and truth/. Needs Debian's python3-matplotlib and python3-numpy.
Options: --help; docs/figures.md explains each figure.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from estbench_plot.cli import main  # noqa: E402

if __name__ == "__main__":
    main()
