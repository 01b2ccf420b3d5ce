"""Time plots like the seed paper's Figures 5 to 7: the truth and each kept estimator's
position, velocity and acceleration for one joint over a time window, with +-3 sigma bands
for estimators that report variances."""

import math
import os

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from .configurations import sort_configs
from .errors import RunFolderError
from .naming import figure_name
from .run_folder import format_rate, read_kinematic_file
from .style import FIGURE_WIDTH_IN, LINESTYLES, TRUTH_COLOR, legend_columns, save_figure

DEFAULT_WINDOW_S = 2.5
HOW_TO_READ = (
    "The truth (black) and each kept estimator's position, velocity and acceleration for one "
    "joint, as in the seed paper's Figures 5 to 7. Shaded bands are ±3σ of the estimators that "
    "report variances. Each axis is scaled to the truth and the bulk of the estimates (at most "
    "four times the truth's span), so one noisy estimator cannot flatten the others; faded "
    "lines run partly off scale, and the legend says where.")
QUANTITIES = (  # (column prefix, row title, y label, short name for the legend)
    ("q", "Position", "position (rad)", "pos."),
    ("qd", "Velocity", "velocity (rad/s)", "vel."),
    ("qdd", "Acceleration", "acceleration (rad/s²)", "acc."),
)


def _window(truth, window):
    if window is not None:
        t0, t1 = window
        if not t1 > t0:
            raise RunFolderError(f"--window {t0:g} {t1:g}: expected T0 < T1 (seconds)")
        return t0, t1
    # The first 2.5 s, or the whole kept window when it is shorter.
    return float(truth.t[0]), min(float(truth.t[0]) + DEFAULT_WINDOW_S, float(truth.t[-1]))


def _most_moving_joint(truth, mask):
    velocity = truth.values["qd"][mask]
    rms = np.sqrt(np.mean(velocity ** 2, axis=0))
    return int(np.argmax(rms)) + 1


def _y_limits(truth_values, series):
    """Room for the truth and for the bulk (0.5th to 99.5th percentile) of every estimate, but at
    most 4 times the truth's span, so a noisy estimator cannot flatten the others."""
    lo_truth, hi_truth = float(np.nanmin(truth_values)), float(np.nanmax(truth_values))
    lo, hi = lo_truth, hi_truth
    for values in series:
        finite = values[np.isfinite(values)]
        if finite.size:
            lo = min(lo, float(np.percentile(finite, 0.5)))
            hi = max(hi, float(np.percentile(finite, 99.5)))
    span = hi_truth - lo_truth
    if span > 0:
        lo, hi = max(lo, lo_truth - 1.5 * span), min(hi, hi_truth + 1.5 * span)
    if hi <= lo:
        hi, lo = hi + 1e-3 + abs(hi) * 0.1, lo - 1e-3 - abs(lo) * 0.1
    pad = 0.06 * (hi - lo)
    return lo - pad, hi + pad


def _median_abs_error(truth, t, values, prefix, joint):
    """Median |estimate - truth| (truth interpolated at the estimate times; NaNs ignored): a
    typical error that a warm-up transient does not inflate."""
    reference = np.interp(t, truth.t, truth.values[prefix][:, joint])
    difference = np.abs(values - reference)
    difference = difference[np.isfinite(difference)]
    return float(np.median(difference)) if difference.size else math.inf


def _row_layout(truth, truth_mask, estimates, prefix, joint):
    """One row's y limits; its drawing order (largest typical error first, so the noisiest
    estimate cannot hide the rest); the estimates that run partly off scale (over 1.5 % of
    their samples outside: more than the percentiles the limits leave out, so only estimates
    the cap cut off); and, of those, the ones drawn faded: those whose typical error is over a
    tenth of the axis range (noise, not a short transient)."""
    truth_values = truth.values[prefix][truth_mask, joint]
    series = [data.values[prefix][mask, joint] for _, data, mask in estimates]
    low, high = _y_limits(truth_values, series)
    errors = [_median_abs_error(truth, data.t[mask], values, prefix, joint)
              for (_, data, mask), values in zip(estimates, series)]
    beyond, faded = set(), set()
    for n, values in enumerate(series):
        finite = values[np.isfinite(values)]
        if finite.size and np.mean((finite < low) | (finite > high)) > 0.015:
            beyond.add(n)
            if errors[n] > 0.1 * (high - low):
                faded.add(n)
    order = sorted(range(len(estimates)), key=lambda n: (-errors[n], n))
    return {"limits": (low, high), "order": order, "beyond": beyond, "faded": faded}


def _linestyles(configs):
    """Solid for the first configuration shown of each estimator, then dashed, dotted...:
    colours stay those of the whole run, line styles count only what this figure shows."""
    seen, styles = {}, {}
    for config in configs:
        rank = seen.get(config[0], 0)
        styles[config] = LINESTYLES[rank % len(LINESTYLES)]
        seen[config[0]] = rank + 1
    return styles


def make_time_figure(run, cell, styles, labels, figures_dir, joint=None, window=None):
    """Writes one figure (three rows: position, velocity, acceleration) and returns a dict
    with its file name, title and caption."""
    truth_path = run.path("truth", f"{cell.scenario}.csv")
    truth = read_kinematic_file(truth_path, f"the truth of scenario '{cell.scenario}' over the "
                                "keep window (t,q1..qN,qd1..qdN,qdd1..qddN)", allow_variances=False)
    joint_count = truth.joint_count
    t0, t1 = _window(truth, window)
    truth_mask = (truth.t >= t0) & (truth.t <= t1)
    if not truth_mask.any():
        raise RunFolderError(f"{truth_path}: no truth inside the window [{t0:g}, {t1:g}] s "
                             f"(the file covers [{truth.t[0]:g}, {truth.t[-1]:g}] s)")
    if joint is not None and not 1 <= joint <= joint_count:
        raise RunFolderError(f"--joint {joint}: {truth_path} has joints 1 to {joint_count}")
    chosen_joint = joint if joint is not None else _most_moving_joint(truth, truth_mask)
    j = chosen_joint - 1

    estimates = []
    for config in sort_configs(cell.files):
        path = cell.files[config]
        data = read_kinematic_file(path, "kept estimates", allow_variances=True)
        if data.joint_count != joint_count:
            raise RunFolderError(f"{path}: {data.joint_count} joints, but {truth_path} has "
                                 f"{joint_count}")
        mask = (data.t >= t0) & (data.t <= t1)
        if not mask.any():
            raise RunFolderError(f"{path}: no estimates inside the window [{t0:g}, {t1:g}] s "
                                 f"(the file covers [{data.t[0]:g}, {data.t[-1]:g}] s)")
        estimates.append((config, data, mask))

    rows = [_row_layout(truth, truth_mask, estimates, prefix, j) for prefix, _, _, _ in QUANTITIES]
    linestyle = _linestyles([config for config, _, _ in estimates])
    off_scale = {}  # config -> the rows where it runs partly off scale
    for (_, _, _, short), row in zip(QUANTITIES, rows):
        for n in row["beyond"]:
            off_scale.setdefault(estimates[n][0], []).append(short)
    has_band = any(data.variances[prefix] is not None
                   for _, data, _ in estimates for prefix, _, _, _ in QUANTITIES)

    handles = [Line2D([], [], color=TRUTH_COLOR, linewidth=1.6, label="truth")]
    for config, _, _ in estimates:
        label = labels.get(config, f"{config[0]} {config[1]}")
        if config in off_scale:
            label += f" (off scale: {', '.join(off_scale[config])})"
        handles.append(Line2D([], [], color=styles.color(config),
                              linestyle=linestyle[config], linewidth=1.4, label=label))
    if has_band:
        handles.append(Patch(facecolor="#999999", alpha=0.35, label="±3σ band"))
    ncol = legend_columns([h.get_label() for h in handles])
    legend_rows = math.ceil(len(handles) / ncol)
    height_in = 8.4 + 0.22 * legend_rows
    figure, axes = plt.subplots(3, 1, sharex=True, figsize=(FIGURE_WIDTH_IN, height_in))
    for axis, (prefix, row_title, y_label, _), row in zip(axes, QUANTITIES, rows):
        for layer, n in enumerate(row["order"]):
            config, data, mask = estimates[n]
            t, values = data.t[mask], data.values[prefix][mask, j]
            color = styles.color(config)
            variance = data.variances[prefix]
            if variance is not None:
                sigma3 = 3.0 * np.sqrt(np.clip(variance[mask, j], 0.0, None))
                axis.fill_between(t, values - sigma3, values + sigma3, color=color, alpha=0.18,
                                  linewidth=0, zorder=1)
            faded = n in row["faded"]
            axis.plot(t, values, color=color, linestyle=linestyle[config],
                      linewidth=0.6 if faded else 1.2, alpha=0.4 if faded else 1.0,
                      zorder=2 + 0.01 * layer)
        axis.plot(truth.t[truth_mask], truth.values[prefix][truth_mask, j], color=TRUTH_COLOR,
                  linewidth=1.6, zorder=3)
        axis.set_ylim(*row["limits"])
        axis.set_ylabel(y_label)
        axis.set_title(row_title, loc="left", fontsize=10, fontweight="bold")
    axes[-1].set_xlabel("time (s)")
    axes[-1].set_xlim(t0, t1)

    title = (f"{cell.scenario} · {format_rate(cell.rate_hz)} Hz · sensor {cell.sensor} · "
             f"seed {cell.seed} · joint {chosen_joint}")
    figure.suptitle(title, y=0.995)
    top_in = 0.55 + 0.25 * legend_rows
    figure.legend(handles=handles, loc="upper center", ncol=ncol, frameon=False,
                  bbox_to_anchor=(0.5, 1 - 0.32 / height_in))
    figure.subplots_adjust(left=0.11, right=0.98, bottom=0.06, hspace=0.28,
                           top=1 - top_in / height_in)
    name = figure_name("time", cell.scenario, cell.sensor, cell.rate_hz,
                       f"_seed{cell.seed}_joint{chosen_joint}")
    save_figure(figure, os.path.join(figures_dir, name))

    why_joint = "chosen with --joint" if joint is not None else "the joint that moves most here"
    banded = [labels.get(c, c[0]) for c, d, _ in estimates if d.variances["qd"] is not None]
    caption = (f"Joint {chosen_joint} ({why_joint}) of {cell.describe()}, "
               f"t = {t0:g} to {t1:g} s. ") + cell.selection_note
    caption += (f"±3σ bands: {', '.join(banded)}. " if banded
                else "No estimator here reports variances. ")
    if off_scale:
        caption += "Partly off scale: " + ", ".join(
            f"{labels.get(c, c[0])} ({', '.join(off_scale[c])})"
            for c in sort_configs(off_scale)) + ". "
    caption += "Configurations: " + "; ".join(
        f"{config[0]} ({config[1] or 'no parameters'})" for config, _, _ in estimates) + "."
    return {"file": name, "title": title, "caption": caption}
