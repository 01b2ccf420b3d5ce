"""plot_results.py DIR: figures (DIR/figures/*.png) and the report page (DIR/report.md) of a
run folder. Exit status: 0 done; 1 the folder lacks or holds bad data (the message names the
file, line or column and what was expected); 2 bad command line."""

import argparse
import os
import sys

from .errors import RunFolderError
from .run_folder import RunFolder, format_rate
from .time_cells import select_time_cells
from .time_configs import MAX_SHOWN, choose_configs

PROGRAM = "plot_results"


def parse_arguments(argv):
    parser = argparse.ArgumentParser(
        prog="plot_results.py",
        description="Writes DIR/figures/*.png and DIR/report.md for an estbench run folder DIR "
                    "(runs.csv, leaderboard.csv, provenance.json, estimates/, truth/). "
                    "See docs/figures.md.")
    parser.add_argument("directory", metavar="DIR", help="run folder written by `estbench run`")
    time = parser.add_argument_group(
        "time plots", "which kept cell to plot (default: the first kept scenario at the lowest "
        "kept rate, its first sensor and lowest seed; the joint that moves most; the first 2.5 s)")
    time.add_argument("--scenario", help="scenario name")
    time.add_argument("--rate", type=float, metavar="HZ", help="sampling rate (Hz)")
    time.add_argument("--sensor", help="sensor model name")
    time.add_argument("--seed", type=int, help="sensor seed")
    time.add_argument("--joint", type=int, metavar="N", help="joint number, 1-based")
    time.add_argument("--window", type=float, nargs=2, metavar=("T0", "T1"),
                      help="time window (s)")
    time.add_argument("--config", action="append", metavar="ESTIMATOR[:NAME=VALUE;...]",
                      help="show this kept configuration (repeatable), e.g. kalman:q=0.01; "
                           "default: all kept, or each estimator's most precise when a cell "
                           f"keeps more than {MAX_SHOWN}")
    time.add_argument("--all-kept", action="store_true",
                      help="one time plot per kept scenario x rate x sensor (its lowest seed, "
                           "or --seed) instead of one")
    time.add_argument("--time-plots-only", action="store_true",
                      help="write only the time plots (quick looks at kept cells); leaves the "
                           "other figures and report.md as they are")
    return parser.parse_args(argv)


def _note(kind, text):
    print(f"{PROGRAM}: {kind}: {text}", file=sys.stderr)


def run(argv):
    args = parse_arguments(argv)
    try:
        folder = RunFolder(args.directory)
        # Options are checked before anything is drawn, so a typo costs no time.
        cells = select_time_cells(folder, args.scenario, args.rate, args.sensor, args.seed,
                                  args.all_kept)
        for cell in cells:
            choose_configs(folder, cell, args.config)
    except RunFolderError as error:
        _note("error", error)
        return 1
    # matplotlib loads only now, so checking the folder and the options stays quick; files
    # only, never a window.
    import matplotlib
    matplotlib.use("Agg")
    from . import rate_plot, robustness_plot, time_plot, tradeoff_plot
    from .report import write_report
    from .style import ConfigStyles, apply_style

    for warning in folder.warnings:
        _note("warning", warning)
    problems = list(folder.warnings)
    errors = []

    apply_style()
    figures_dir = folder.path("figures")
    os.makedirs(figures_dir, exist_ok=True)
    configs = folder.configs()
    styles = ConfigStyles(configs)
    labels = folder.labels

    # Each figure is drawn on its own: a bad estimates file costs its time plot, not the rest.
    time_figures = []
    for cell in cells:
        try:
            time_figures.append(time_plot.make_time_figure(
                folder, cell, styles, labels, figures_dir, args.joint, args.window))
        except RunFolderError as error:
            errors.append(f"time plot of {cell.describe()}: {error}")
    if args.time_plots_only:
        for error in errors:
            _note("error", error)
        for figure in time_figures:
            print(os.path.join(figures_dir, figure["file"]))
        print(f"{PROGRAM}: wrote {len(time_figures)} time plots to {figures_dir}")
        return 1 if errors else 0

    tradeoff_figures, rate_figures = [], []
    for scenario, sensor in folder.scenario_sensor_pairs():
        rates = folder.rates(scenario, sensor)
        for rate in rates:
            figure = tradeoff_plot.make_tradeoff_figure(folder, scenario, rate, sensor, styles,
                                                        labels, figures_dir)
            if figure and rate != rates[0]:
                figure["fold"] = (f"{scenario} · sensor {sensor} at "
                                  f"{', '.join(format_rate(r) for r in rates[1:])} Hz")
            if figure:
                tradeoff_figures.append(figure)
        figure = rate_plot.make_rate_figure(folder, scenario, sensor, styles, labels, figures_dir)
        if figure:
            rate_figures.append(figure)

    robustness_figures, tuning_lines = [], []
    try:
        figure = robustness_plot.make_robustness_figure(folder.directory, figures_dir)
        if figure:
            robustness_figures.append(figure)
        tuning_lines = robustness_plot.robustness_table_lines(folder.directory)
    except RunFolderError as error:
        errors.append(f"robustness figure: {error}")

    for error in errors:
        _note("error", error)
    sections = [
        {"heading": "Estimates over time (as the paper's Figures 5 to 7)",
         "intro": time_plot.HOW_TO_READ, "entries": time_figures},
        {"heading": "Precision against delay", "intro": tradeoff_plot.HOW_TO_READ,
         "entries": tradeoff_figures},
        {"heading": "Error and cost against sampling rate", "intro": rate_plot.HOW_TO_READ,
         "entries": rate_figures},
        {"heading": "Tuning: robustness to the motion", "intro": robustness_plot.HOW_TO_READ,
         "entries": robustness_figures},
    ]
    report_path = folder.path("report.md")
    write_report(folder, sections, problems + errors, report_path, tuning_lines)
    written = {entry["file"] for section in sections for entry in section["entries"]}
    removed = remove_stale_figures(figures_dir, written)
    print(f"{PROGRAM}: wrote {len(written)} figures to {figures_dir} and {report_path}"
          + (f"; removed {removed} stale figures of earlier calls" if removed else ""))
    return 1 if errors else 0


FIGURE_PREFIXES = ("time_", "tradeoff_", "rates_", "robustness_")


def remove_stale_figures(figures_dir, written):
    """figures/ belongs to this script: after a full call it holds what report.md shows, and
    no figure of an earlier call on other data. Other files there are left alone."""
    removed = 0
    for name in sorted(os.listdir(figures_dir)):
        if name.endswith(".png") and name.startswith(FIGURE_PREFIXES) and name not in written:
            os.remove(os.path.join(figures_dir, name))
            removed += 1
    return removed


def main():
    sys.exit(run(sys.argv[1:]))
