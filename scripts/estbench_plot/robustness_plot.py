"""What tuning on other motions costs (`estbench tune`, docs/tuning.md): per estimator, the
held-out velocity RMSE with parameters from leave-one-scenario-out tuning divided by the one
with parameters tuned on the scored scenario itself, one point per (scenario, rate, sensor)
cell, from the run folder's robustness.csv. A figure and a report table; nothing when the
folder has not been tuned."""

import csv
import math
import os

import matplotlib.pyplot as plt
from matplotlib.ticker import FuncFormatter

from .errors import RunFolderError
from .style import FIGURE_WIDTH_IN, save_figure

FILE = "robustness.csv"
FIGURE_FILE = "robustness_loso.png"
HOW_TO_READ = (
    "Each point is one scenario × rate × sensor cell: the held-out velocity RMSE of the "
    "estimator with parameters tuned on the other scenarios (leave-one-scenario-out) divided by "
    "its held-out RMSE with parameters tuned on the scored scenario itself, log axis. 1 means "
    "the estimator needs no per-motion tuning; the bar marks the median over cells. Both tunings "
    "used the same budget of evaluations and the same training seeds; scores are on held-out "
    "seeds (robustness.csv, tuned_leaderboard.csv).")


def _number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def read_robustness(directory):
    """Rows of DIR/robustness.csv as dicts (numbers as floats), or None when absent."""
    path = os.path.join(directory, FILE)
    if not os.path.exists(path):
        return None
    with open(path, newline="", encoding="utf-8") as stream:
        reader = csv.DictReader(stream)
        needed = {"rate_hz", "sensor", "estimator", "scenario", "self_vel_rmse", "loso_vel_rmse",
                  "all_vel_rmse"}
        missing = needed - set(reader.fieldnames or [])
        if missing:
            raise RunFolderError(f"{path}: line 1: missing columns {', '.join(sorted(missing))}")
        rows = []
        for row in reader:
            for key in ("rate_hz", "self_vel_rmse", "loso_vel_rmse", "all_vel_rmse"):
                row[key] = _number(row[key])
            rows.append(row)
    return rows


def _ratios(rows, estimator, column):
    out = []
    for r in rows:
        if r["estimator"] != estimator:
            continue
        ratio = r[column] / r["self_vel_rmse"] if r["self_vel_rmse"] > 0 else math.nan
        if math.isfinite(ratio) and ratio > 0:
            out.append((r, ratio))
    return out


def _estimators(rows):
    names = []
    for r in rows:
        if r["estimator"] not in names:
            names.append(r["estimator"])
    return names


def _median(values):
    values = sorted(values)
    if not values:
        return math.nan
    mid = len(values) // 2
    return values[mid] if len(values) % 2 else 0.5 * (values[mid - 1] + values[mid])


def make_robustness_figure(directory, figures_dir):
    """The figure entry {title, file, caption} for report.md, or None without robustness.csv."""
    rows = read_robustness(directory)
    if not rows:
        return None
    estimators = _estimators(rows)
    rates = sorted({r["rate_hz"] for r in rows})
    colours = plt.get_cmap("viridis")
    figure, axis = plt.subplots(figsize=(FIGURE_WIDTH_IN, 0.45 * FIGURE_WIDTH_IN + 1.0))
    for x, estimator in enumerate(estimators):
        ratios = _ratios(rows, estimator, "loso_vel_rmse")
        for i, (row, ratio) in enumerate(ratios):
            shade = rates.index(row["rate_hz"]) / max(1, len(rates) - 1)
            offset = 0.25 * ((i % 7) / 6.0 - 0.5)
            axis.scatter([x + offset], [ratio], s=14, color=colours(shade),
                         marker="o" if row["sensor"] == rows[0]["sensor"] else "^", zorder=3)
        median = _median([ratio for _, ratio in ratios])
        if math.isfinite(median):
            axis.plot([x - 0.3, x + 0.3], [median, median], color="black", linewidth=1.5, zorder=4)
    axis.axhline(1.0, color="grey", linewidth=0.8, linestyle="--")
    axis.set_yscale("log")
    plain = FuncFormatter(lambda value, _: f"{value:g}")
    axis.yaxis.set_major_formatter(plain)
    axis.yaxis.set_minor_formatter(plain)
    axis.set_xticks(range(len(estimators)))
    axis.set_xticklabels(estimators, rotation=30, ha="right")
    axis.set_ylabel("held-out vel RMSE: LOSO / tuned on self")
    for i, rate in enumerate(rates):
        axis.scatter([], [], color=colours(i / max(1, len(rates) - 1)), s=14, label=f"{rate:g} Hz")
    sensors = sorted({r["sensor"] for r in rows}, key=lambda s: s != rows[0]["sensor"])
    for sensor in sensors:
        axis.scatter([], [], color="white", edgecolors="black", s=14, label=sensor,
                     marker="o" if sensor == rows[0]["sensor"] else "^")
    axis.legend(fontsize="small", ncol=2, loc="upper left")
    axis.set_title("Precision lost when parameters come from other motions")
    figure.tight_layout()
    save_figure(figure, os.path.join(figures_dir, FIGURE_FILE))
    plt.close(figure)
    return {"title": "robustness to the tuning motion", "file": FIGURE_FILE,
            "caption": "Leave-one-scenario-out against tuned-on-self, per estimator and cell "
                       "(robustness.csv)."}


def robustness_table_lines(directory):
    """Markdown lines: per estimator, the median and worst LOSO/self and all/self ratios."""
    rows = read_robustness(directory)
    if not rows:
        return []
    lines = ["## Tuning: robustness to the motion", "",
             "From [robustness.csv](robustness.csv) (`estbench tune`, docs/tuning.md): the held-out "
             "velocity RMSE with parameters tuned on other motions (leave-one-scenario-out) or on "
             "all motions, divided by the one tuned on the scored motion itself; over every "
             "scenario × rate × sensor cell. Per cell and protocol: "
             "[tuned_leaderboard.csv](tuned_leaderboard.csv).", "",
             "| estimator | cells | LOSO / self, median | LOSO / self, worst | all / self, median |",
             "|---|---:|---:|---:|---:|"]
    for estimator in _estimators(rows):
        loso = [ratio for _, ratio in _ratios(rows, estimator, "loso_vel_rmse")]
        every = [ratio for _, ratio in _ratios(rows, estimator, "all_vel_rmse")]
        worst = max(loso) if loso else math.nan
        lines.append(f"| {estimator} | {len(loso)} | {_median(loso):.3g} | {worst:.3g} | "
                     f"{_median(every):.3g} |")
    return lines
