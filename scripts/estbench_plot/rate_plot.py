"""Velocity error, acceleration error and CPU cost against sampling rate, one line per
estimator configuration, log-log axes. RMSE: leaderboard.csv means with their 95 % confidence
intervals; cost: the median ns per joint-sample over runs, bars from quartile to quartile."""

import math
import os

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from matplotlib.ticker import NullLocator

from .naming import figure_name
from .provenance import host_description
from .style import FIGURE_WIDTH_IN, save_figure
from .ticks import readable_log_axis

HOW_TO_READ = (
    "Velocity and acceleration RMSE (leaderboard means over seeds × joints; bars: the 95 % "
    "confidence interval) and CPU cost (median ns per joint-sample over the runs; bars: first "
    "to third quartile) against sampling rate, one line per estimator configuration, log-log "
    "axes. CPU cost depends on the host: compare it only within one run.")


def _rmse_series(run, config, scenario, sensor, rates, metric):
    """(rates, means, lower error, upper error) from leaderboard.csv, falling back to the mean
    of runs.csv (without an interval) where the leaderboard has no row."""
    xs, ys, lows, highs = [], [], [], []
    for rate in rates:
        cell = (scenario, rate, sensor)
        row = run.leaderboard_rows.get((config, cell))
        if row is not None:
            mean, ci = row[f"{metric}_mean"], row[f"{metric}_ci95"]
        else:
            mean, ci = run.mean(config, cell, metric), math.nan
        if not (math.isfinite(mean) and mean > 0):
            continue
        ci = ci if math.isfinite(ci) else 0.0
        xs.append(rate)
        ys.append(mean)
        lows.append(min(ci, 0.95 * mean))  # a log axis cannot show a bar that reaches zero
        highs.append(ci)
    return xs, ys, lows, highs


def _cost_series(run, config, scenario, sensor, rates):
    xs, ys, lows, highs = [], [], [], []
    for rate in rates:
        values = run.values(config, (scenario, rate, sensor), "ns_per_sample")
        values = values[values > 0]
        if not values.size:
            continue
        q1, median, q3 = np.percentile(values, [25, 50, 75])
        xs.append(rate)
        ys.append(median)
        lows.append(median - q1)
        highs.append(q3 - median)
    return xs, ys, lows, highs


def make_rate_figure(run, scenario, sensor, styles, labels, figures_dir):
    """Writes the 2 x 2 figure (velocity RMSE, acceleration RMSE, cost, legend) of one
    scenario and sensor; returns its file name, title and caption, or None if empty."""
    rates = run.rates(scenario, sensor)
    configs = [c for c in run.configs()
               if any((c, (scenario, r, sensor)) in run.groups for r in rates)]
    figure, axes = plt.subplots(2, 2, figsize=(FIGURE_WIDTH_IN, 7.2))
    panels = (
        (axes[0][0], "Velocity error", "velocity RMSE (rad/s)",
         lambda c: _rmse_series(run, c, scenario, sensor, rates, "vel_rmse")),
        (axes[0][1], "Acceleration error", "acceleration RMSE (rad/s²)",
         lambda c: _rmse_series(run, c, scenario, sensor, rates, "acc_rmse")),
        (axes[1][0], "CPU cost", "ns per joint-sample",
         lambda c: _cost_series(run, c, scenario, sensor, rates)),
    )
    drawn = []  # configurations with at least one point, for the legend
    for axis, title, y_label, series in panels:
        for config in configs:
            xs, ys, lows, highs = series(config)
            if not xs:
                continue
            if config not in drawn:
                drawn.append(config)
            axis.errorbar(xs, ys, yerr=[lows, highs], color=styles.color(config),
                          linestyle=styles.linestyle(config), marker=styles.marker(config),
                          markersize=5, capsize=2.5, linewidth=1.2, elinewidth=0.9)
        axis.set_xscale("log")
        axis.set_yscale("log")
        readable_log_axis(axis, "y")
        axis.set_xticks(rates)
        axis.set_xticklabels([f"{r:g}" for r in rates])
        axis.xaxis.set_minor_locator(NullLocator())  # the rates themselves are the ticks
        axis.set_xlabel("sampling rate (Hz)")
        axis.set_ylabel(y_label)
        axis.set_title(title, loc="left", fontsize=10, fontweight="bold")
    if not drawn:
        plt.close(figure)
        return None
    legend_axis = axes[1][1]
    legend_axis.axis("off")
    handles = [Line2D([], [], color=styles.color(c), linestyle=styles.linestyle(c),
                      marker=styles.marker(c), markersize=5, label=labels.get(c, c[0]))
               for c in configs if c in drawn]
    legend_axis.legend(handles=handles, loc="center", frameon=False,
                       fontsize=9 if len(handles) <= 12 else 7.5,
                       ncol=1 if len(handles) <= 12 else 2)
    host = host_description(run.provenance)
    if host:
        axes[1][0].annotate(f"host: {host}", (0, -0.32), xycoords="axes fraction", fontsize=7.5,
                            color="#444444")
    title = f"Error and cost against sampling rate · {scenario} · sensor {sensor}"
    figure.suptitle(title)
    figure.subplots_adjust(left=0.1, right=0.98, top=0.91, bottom=0.12, hspace=0.42, wspace=0.32)
    name = figure_name("rates", scenario, sensor)
    save_figure(figure, os.path.join(figures_dir, name))
    caption = f"'{scenario}', sensor '{sensor}'" + (f"; costs measured on {host}." if host else ".")
    unscored = [c for c in configs if c not in drawn]
    if unscored:
        caption += " Not shown, no successful run: " + ", ".join(
            labels.get(c, c[0]) for c in unscored) + "."
    return {"file": name, "title": title, "caption": caption}
