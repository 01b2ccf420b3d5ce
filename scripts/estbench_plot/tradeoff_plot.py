"""Precision against delay at one sampling rate: each estimator configuration a point (means
over seeds x joints from runs.csv), each parameter sweep a curve labelled with the swept
values, and the Pareto front of the causal configurations marked."""

import math
import os

import matplotlib.pyplot as plt
from matplotlib.lines import Line2D

from .configurations import find_sweeps, pareto_front, parse_params, varying_params
from .naming import figure_name
from .run_folder import format_rate
from .annotations import place_labels
from .style import FIGURE_WIDTH_IN, legend_columns, save_figure
from .ticks import readable_log_axis

PANELS = (  # (delay column, RMSE column, quantity, RMSE unit)
    ("vel_delay_s", "vel_rmse", "velocity", "rad/s"),
    ("acc_delay_s", "acc_rmse", "acceleration", "rad/s²"),
)
MS_PER_S = 1e3
HOW_TO_READ = (
    "Velocity (left) and acceleration (right) RMSE against delay, one figure per scenario, "
    "sampling rate and sensor. Each point is an estimator configuration: the mean over seeds × "
    "joints of its successful runs (runs.csv). Lines join parameter sweeps (one estimator, "
    "parameters equal but one), labelled with the swept values. The dashed staircase and the "
    "rings mark the Pareto front of the causal configurations: those that no other causal "
    "configuration beats on both delay and precision. Hollow points are non-causal (offline) "
    "and are left off the front. Lower left is better.")


def _points(run, configs, cell, delay_metric, rmse_metric):
    points = {}
    for config in configs:
        delay_s = run.mean(config, cell, delay_metric)
        rmse = run.mean(config, cell, rmse_metric)
        if math.isfinite(delay_s) and math.isfinite(rmse) and rmse > 0:
            points[config] = (delay_s * MS_PER_S, rmse)
    return points


def _annotation_texts(configs, sweeps):
    """Which text goes beside each point: the swept value for sweep members (the parameter
    name on the first point of each sweep), the differing parameters for other configurations
    of an estimator that has several, nothing for an estimator's only configuration."""
    texts = {}
    for sweep in sweeps:
        for n, (config, value_text) in enumerate(zip(sweep.members, sweep.value_texts)):
            text = f"{sweep.param}={value_text}" if n == 0 else value_text
            texts.setdefault(config, [])
            if text not in texts[config]:
                texts[config].append(text)
    varying = varying_params(configs)
    for config in configs:
        if config not in texts and varying[config[0]]:
            texts[config] = [f"{name}={value_text}" for name, value_text, _ in
                             parse_params(config[1]) if name in varying[config[0]]]
    return {config: ", ".join(t) for config, t in texts.items()}


def _draw_panel(axis, run, configs, cell, panel, styles, sweeps, annotations):
    delay_metric, rmse_metric, quantity, unit = panel
    points = _points(run, configs, cell, delay_metric, rmse_metric)
    labels = []  # placed once the layout is final: (x, y, text, colour)
    if not points:
        axis.text(0.5, 0.5, "no successful runs", transform=axis.transAxes, ha="center")
        return None
    for sweep in sweeps:
        members = [c for c in sweep.members if c in points]
        if len(members) >= 2:
            axis.plot([points[c][0] for c in members], [points[c][1] for c in members],
                      color=styles.color(members[0]), linewidth=1.0, alpha=0.7, zorder=2)
    for config, (x, y) in points.items():
        causal = run.is_causal(config)
        color = styles.color(config)
        axis.plot([x], [y], linestyle="none", marker="o", markersize=6.5, zorder=3,
                  markeredgecolor=color, markerfacecolor=color if causal else "white",
                  markeredgewidth=1.4)
        if annotations.get(config):
            labels.append((x, y, annotations[config], color))
    causal_configs = [c for c in points if run.is_causal(c)]
    front_pool = causal_configs or list(points)
    front = [front_pool[i] for i in pareto_front([points[c] for c in front_pool])]
    if front:
        xs, ys = [points[c][0] for c in front], [points[c][1] for c in front]
        axis.step(xs, ys, where="post", color="black", linestyle="--", linewidth=0.9, zorder=1)
        axis.plot(xs, ys, linestyle="none", marker="o", markersize=11, markerfacecolor="none",
                  markeredgecolor="black", markeredgewidth=0.9, zorder=2)
    values = [y for _, y in points.values()]
    if max(values) / min(values) > 30:
        axis.set_yscale("log")
        readable_log_axis(axis, "y")
    axis.set_xlabel(f"{quantity} delay (ms)")
    axis.set_ylabel(f"{quantity} RMSE ({unit})")
    axis.set_title(quantity.capitalize(), loc="left", fontsize=10, fontweight="bold")
    return {"labels": labels, "points": list(points.values())}


def make_tradeoff_figure(run, scenario, rate_hz, sensor, styles, labels, figures_dir):
    """Writes the two-panel (velocity, acceleration) figure of one scenario, rate and sensor;
    returns its file name, title and caption, or None when no run there succeeded."""
    cell = (scenario, rate_hz, sensor)
    present = [c for c in run.configs() if (c, cell) in run.groups]
    configs = [c for c in present if run.run_counts(c, cell)[0] > 0]  # with a successful run
    unscored = [c for c in present if c not in configs]
    if not configs:
        return None
    sweeps = find_sweeps(configs)
    annotations = _annotation_texts(configs, sweeps)
    estimators = list(dict.fromkeys(c[0] for c in configs))
    legend_labels = estimators + ["Pareto front", "non-causal (hollow)"]
    ncol = legend_columns(legend_labels)
    legend_rows = math.ceil(len(legend_labels) / ncol)
    height_in = 3.9 + 0.22 * legend_rows
    figure, axes = plt.subplots(1, 2, figsize=(FIGURE_WIDTH_IN, height_in))
    drawn = [_draw_panel(axis, run, configs, cell, panel, styles, sweeps, annotations)
             for axis, panel in zip(axes, PANELS)]
    if all(panel is None for panel in drawn):
        plt.close(figure)
        return None
    handles = [Line2D([], [], linestyle="none", marker="o", markersize=6.5,
                      color=styles.colors[e], label=e) for e in estimators]
    handles.append(Line2D([], [], color="black", linestyle="--", linewidth=0.9, marker="o",
                          markersize=11, markerfacecolor="none", label="Pareto front"))
    any_noncausal = any(not run.is_causal(c) for c in configs)
    if any_noncausal:
        handles.append(Line2D([], [], linestyle="none", marker="o", markersize=6.5,
                              markerfacecolor="white", markeredgecolor="#555555",
                              label="non-causal (hollow)"))
    title = f"Precision against delay · {scenario} · {format_rate(rate_hz)} Hz · sensor {sensor}"
    figure.suptitle(title, y=0.99)
    figure.legend(handles=handles, loc="upper center", ncol=ncol, frameon=False,
                  bbox_to_anchor=(0.5, 1 - 0.36 / height_in))
    top_in = 0.6 + 0.25 * legend_rows
    figure.subplots_adjust(left=0.1, right=0.98, bottom=0.13, wspace=0.3,
                           top=1 - top_in / height_in)
    for axis, panel in zip(axes, drawn):
        if panel:
            place_labels(figure, axis, panel["labels"], panel["points"])
    name = figure_name("tradeoff", scenario, sensor, rate_hz)
    save_figure(figure, os.path.join(figures_dir, name))

    caption = f"'{scenario}' at {format_rate(rate_hz)} Hz, sensor '{sensor}'."
    if sweeps:
        caption += " Sweeps: " + "; ".join(
            f"{s.estimator} {s.param} = {', '.join(s.value_texts)}" for s in sweeps) + "."
    if unscored:
        caption += " Not shown, no successful run: " + ", ".join(
            labels.get(c, c[0]) for c in unscored) + "."
    return {"file": name, "title": title, "caption": caption}
