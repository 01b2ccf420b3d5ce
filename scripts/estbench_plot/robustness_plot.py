"""What tuning elsewhere costs (`estbench tune`, docs/tuning.md): per estimator, the held-out
velocity RMSE with parameters from somewhere else divided by the one tuned here, one point per
(scenario, rate, sensor) cell, from the run folder's robustness.csv, in three panels: other
motions (leave-one-scenario-out against tuned on the scored motion), other sensors at the same
rate and the neighbouring rates with the same sensor (each the worst source's tuned_all
parameters against the cell's own tuned_all). A figure and a report table; nothing when the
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
    "Each point is one scenario × rate × sensor cell, log axis, held-out velocity RMSE ratios. "
    "Top: parameters tuned on the other scenarios (leave-one-scenario-out) over parameters tuned "
    "on the scored scenario itself. Middle: the tuned_all parameters of another sensor at the "
    "same rate (the worst of the other sensors) over the cell's own tuned_all. Bottom: the "
    "tuned_all parameters of the next lower or higher rate with the same sensor (the worse of "
    "the two) over the cell's own. 1 means nothing is lost; the bar marks the median over cells. "
    "Every tuning used the same budget and training seeds; scores are on held-out seeds "
    "(robustness.csv, tuned_leaderboard.csv).")

# (column of the numerator, column of the denominator, panel label); the transfer columns are
# present from issue 25 on, and a panel is drawn only when its column has values.
PANELS = (("loso_vel_rmse", "self_vel_rmse", "other motions:\nLOSO / self"),
          ("lo_sensor_worst_vel_rmse", "all_vel_rmse", "other sensors:\nworst / own"),
          ("lo_rate_worst_vel_rmse", "all_vel_rmse", "next rates:\nworst / own"))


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
            for key in ("rate_hz", "self_vel_rmse", "loso_vel_rmse", "all_vel_rmse",
                        "lo_sensor_worst_vel_rmse", "lo_sensor_median_loss", "lo_rate_worst_vel_rmse",
                        "lo_rate_median_loss"):
                row[key] = _number(row.get(key))
            rows.append(row)
    return rows


def _ratios(rows, estimator, column, reference="self_vel_rmse"):
    out = []
    for r in rows:
        if r["estimator"] != estimator:
            continue
        ratio = r[column] / r[reference] if r[reference] > 0 else math.nan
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
    sensors = []
    for r in rows:
        if r["sensor"] not in sensors:
            sensors.append(r["sensor"])
    markers = "o^sDvP*X"
    panels = [p for p in PANELS if any(_ratios(rows, e, p[0], p[1]) for e in estimators)]
    colours = plt.get_cmap("viridis")
    plain = FuncFormatter(lambda value, _: f"{value:g}")
    figure, axes = plt.subplots(len(panels), 1, sharex=True, squeeze=False,
                                figsize=(FIGURE_WIDTH_IN, 0.3 * FIGURE_WIDTH_IN * len(panels) + 1.6))
    for axis, (column, reference, label) in zip(axes[:, 0], panels):
        for x, estimator in enumerate(estimators):
            ratios = _ratios(rows, estimator, column, reference)
            for i, (row, ratio) in enumerate(ratios):
                shade = rates.index(row["rate_hz"]) / max(1, len(rates) - 1)
                offset = 0.25 * ((i % 7) / 6.0 - 0.5)
                axis.scatter([x + offset], [ratio], s=10, color=colours(shade),
                             marker=markers[sensors.index(row["sensor"]) % len(markers)], zorder=3)
            median = _median([ratio for _, ratio in ratios])
            if math.isfinite(median):
                axis.plot([x - 0.3, x + 0.3], [median, median], color="black", linewidth=1.5, zorder=4)
        axis.axhline(1.0, color="grey", linewidth=0.8, linestyle="--")
        axis.set_yscale("log")
        axis.yaxis.set_major_formatter(plain)
        # Minor ticks labelled at 2 and 5 times a power of ten: a panel may span less than a decade.
        axis.yaxis.set_minor_formatter(FuncFormatter(
            lambda value, _: f"{value:g}" if round(value / 10 ** math.floor(math.log10(value)), 6) in (2.0, 5.0)
            else ""))
        axis.set_ylabel(label, fontsize="small")
    bottom = axes[len(panels) - 1, 0]
    bottom.set_xticks(range(len(estimators)))
    bottom.set_xticklabels(estimators, rotation=30, ha="right")
    for i, rate in enumerate(rates):
        bottom.scatter([], [], color=colours(i / max(1, len(rates) - 1)), s=14, label=f"{rate:g} Hz")
    for i, sensor in enumerate(sensors):
        bottom.scatter([], [], color="white", edgecolors="black", s=14, label=sensor,
                       marker=markers[i % len(markers)])
    figure.legend(*bottom.get_legend_handles_labels(), fontsize="x-small", ncol=6, loc="lower center",
                  bbox_to_anchor=(0.5, 0.0))
    axes[0, 0].set_title("Precision lost when parameters come from other motions, sensors or rates")
    figure.tight_layout(rect=(0, 0.07, 1, 1))
    save_figure(figure, os.path.join(figures_dir, FIGURE_FILE))
    plt.close(figure)
    return {"title": "robustness to the tuning motion, sensor and rate", "file": FIGURE_FILE,
            "caption": "Leave-one-scenario-out against tuned-on-self; other sensors' and "
                       "neighbouring rates' tuned_all against the cell's own, per estimator and "
                       "cell (robustness.csv)."}


def robustness_table_lines(directory):
    """Markdown lines: per estimator, the median and worst LOSO/self and all/self ratios."""
    rows = read_robustness(directory)
    if not rows:
        return []
    lines = ["## Tuning: robustness to the motion", "",
             "From [robustness.csv](robustness.csv) (`estbench tune`, docs/tuning.md): the held-out "
             "velocity RMSE with parameters tuned on other motions (leave-one-scenario-out) or on "
             "all motions, divided by the one tuned on the scored motion itself; then with the "
             "tuned_all parameters of another sensor at the same rate, and of the next lower or "
             "higher rate, divided by the cell's own tuned_all (per cell the median over those "
             "sources, and the worst source); over every scenario × rate × sensor cell. Per cell "
             "and protocol: [tuned_leaderboard.csv](tuned_leaderboard.csv).", "",
             "| estimator | cells | LOSO / self, median | LOSO / self, worst | all / self, median |"
             " other sensor / own, median | worst | next rate / own, median | worst |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for estimator in _estimators(rows):
        loso = [ratio for _, ratio in _ratios(rows, estimator, "loso_vel_rmse")]
        every = [ratio for _, ratio in _ratios(rows, estimator, "all_vel_rmse")]
        worst = max(loso) if loso else math.nan
        transfer = []
        for prefix in ("lo_sensor", "lo_rate"):
            medians = [1.0 + r[prefix + "_median_loss"] for r in rows
                       if r["estimator"] == estimator and math.isfinite(r[prefix + "_median_loss"])]
            worsts = [ratio for _, ratio in _ratios(rows, estimator, prefix + "_worst_vel_rmse", "all_vel_rmse")]
            transfer.append(f"{_median(medians):.3g} | {max(worsts) if worsts else math.nan:.3g}")
        lines.append(f"| {estimator} | {len(loso)} | {_median(loso):.3g} | {worst:.3g} | "
                     f"{_median(every):.3g} | {transfer[0]} | {transfer[1]} |")
    return lines
