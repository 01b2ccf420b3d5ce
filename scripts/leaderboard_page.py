#!/usr/bin/env python3
"""The leaderboard page of an estbench run folder:  python3 scripts/leaderboard_page.py DIR

Writes DIR/index.html, one static file (inline CSS and JavaScript, no server, no network) that
shows DIR's leaderboard.csv (and tuned_leaderboard.csv when present) as tables sortable by a
click, one pair (causal, non-causal) per scenario x rate x sensor cell, with the figures of
DIR/figures/, the provenance and links to the CSV files. Needs Debian's python3 only.
docs/figures.md describes the page.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from estbench_page.cli import main  # noqa: E402

if __name__ == "__main__":
    main()
