"""leaderboard_page.py DIR: writes DIR/index.html. Exit status: 0 written; 1 the folder lacks
leaderboard.csv or holds it malformed (the message names the file and line); 2 bad command
line."""

import argparse
import os
import sys

from .errors import PageError
from .html_page import page_html
from .run_files import (LEADERBOARD, TUNED_LEADERBOARD, csv_files, figure_files,
                        read_csv_table, read_provenance)

PROGRAM = "leaderboard_page"


def write_page(directory, output=None):
    """Writes the page of run folder `directory` (to DIR/index.html unless `output`); returns
    (path, warnings). Raises PageError when leaderboard.csv is missing or malformed."""
    warnings = []
    if not os.path.isdir(directory):
        raise PageError(f"{directory}: not a directory; expected a run folder written by "
                        "`estbench run`")
    leaderboard = read_csv_table(directory, LEADERBOARD)
    tuned = None
    if os.path.isfile(os.path.join(directory, TUNED_LEADERBOARD)):
        try:
            tuned = read_csv_table(directory, TUNED_LEADERBOARD)
        except PageError as error:  # the main board is still worth a page
            warnings.append(f"{error}; the page leaves the tuned leaderboard out")
    provenance = read_provenance(directory, warnings)
    name = os.path.basename(os.path.normpath(os.path.abspath(directory)))
    text = page_html(name, leaderboard, tuned, provenance, figure_files(directory),
                     csv_files(directory), os.path.isfile(os.path.join(directory, "report.md")))
    path = output or os.path.join(directory, "index.html")
    temporary = f"{path}.tmp-{os.getpid()}"
    with open(temporary, "w", encoding="utf-8") as stream:
        stream.write(text)
    os.replace(temporary, path)  # never a half-written page
    return path, warnings


def main():
    parser = argparse.ArgumentParser(
        prog="leaderboard_page.py",
        description="Writes DIR/index.html, the sortable leaderboard page of an estbench run "
                    "folder (leaderboard.csv, optional tuned_leaderboard.csv, provenance.json, "
                    "figures/). See docs/figures.md.")
    parser.add_argument("directory", metavar="DIR", help="run folder written by `estbench run`")
    parser.add_argument("-o", "--output", metavar="FILE", help="write here instead of "
                        "DIR/index.html (figure links stay relative: put it in DIR)")
    args = parser.parse_args()
    try:
        path, warnings = write_page(args.directory, args.output)
    except (PageError, OSError) as error:
        print(f"{PROGRAM}: error: {error}", file=sys.stderr)
        sys.exit(1)
    for warning in warnings:
        print(f"{PROGRAM}: warning: {warning}", file=sys.stderr)
    print(f"{PROGRAM}: wrote {path}")
