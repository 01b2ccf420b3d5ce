"""How the page names, orders and shows a leaderboard's columns. Known columns get a header
with units and a description on hover; unknown ones (added later, or another tool's) are shown
under their own name, among the columns behind "every column"."""

# Shown by default, in this order; every other column comes after them, hidden until the
# reader ticks "every column".
PRIMARY = (
    "protocol", "rank", "configuration", "at_bound", "objective", "tuning_metric", "training_value",
    "vel_rmse_mean", "vel_rmse_ci95", "acc_rmse_mean", "acc_rmse_ci95",
    "vel_delay_s_mean", "acc_delay_s_mean", "vel_within_3sigma_mean", "ns_per_sample_median",
    "runs", "failed",
)

# Columns that are the same on every row of a cell's table (they title the table instead), or
# folded into the configuration column.
FOLDED = ("scenario", "rate_hz", "sensor", "causal", "estimator", "params")

# name: (header text, description on hover)
KNOWN = {
    "rank": ("rank", "rank by velocity RMSE mean within the cell, causal and non-causal apart"),
    "configuration": ("configuration",
                      "estimator and the parameters that differ among its configurations; "
                      "hover or expand for every parameter"),
    "runs": ("runs", "runs of this configuration in the cell (seeds)"),
    "at_bound": ("at bound", "the end of its search range a tuned value sits at, and why "
                             "(docs/tuning.md: a pinned end widens up to the declared limit)"),
    "failed": ("failed", "runs that did not succeed (their status is in runs.csv)"),
    "samples": ("samples", "seed x joint values behind each mean"),
    "ns_per_sample_median": ("ns / sample", "median CPU time per joint-sample (ns), host dependent"),
    "ns_p99_median": ("ns p99", "median over runs of the 99th percentile CPU time per update (ns)"),
    "ns_max_max": ("ns max", "largest CPU time of one update over all runs (ns)"),
}
_QUANTITY = {"vel": ("vel", "velocity", "rad/s"), "acc": ("acc", "acceleration", "rad/s²")}
_METRIC = {
    "rmse": ("RMSE", "root mean square error", True),
    "nrmse": ("NRMSE", "RMSE over the truth's RMS", False),
    "delay_s": ("delay (s)", "delay that minimizes the RMSE against the shifted truth (s)", False),
    "jitter": ("jitter", "spread of the error after the delay shift", True),
    "within_3sigma": ("within 3σ", "share of errors inside the estimator's own 3σ bound", False),
    "max_abs": ("max |e|", "largest absolute error", True),
    "nees": ("NEES", "normalized estimation error squared", False),
}
_STATISTIC = {"mean": ("", "mean over seeds x joints"),
              "ci95": (" ± 95 %", "half-width of the 95 % confidence interval of the mean")}


def describe(name):
    """(header text, description) of a column."""
    if name in KNOWN:
        return KNOWN[name]
    quantity, _, rest = name.partition("_")
    for statistic, (suffix, statistic_text) in _STATISTIC.items():
        metric = rest[: -len(statistic) - 1] if rest.endswith("_" + statistic) else None
        if quantity in _QUANTITY and metric in _METRIC:
            short, long_name, unit = _QUANTITY[quantity]
            metric_short, metric_text, has_unit = _METRIC[metric]
            unit_text = f" ({unit})" if has_unit else ""
            return (f"{short} {metric_short}{suffix}",
                    f"{long_name} {metric_text}{unit_text}: {statistic_text} [{name}]")
    return (name, name)


def shown_columns(header, grouped):
    """The table's columns: (name, primary?) in display order. 'configuration' stands for the
    estimator and params columns when the table has them; `grouped`: the table is one cell's,
    so its cell columns are left out (they title it)."""
    folded = FOLDED if grouped else ("estimator", "params")
    if "estimator" not in header:
        folded = tuple(c for c in folded if c != "params")
    names = [c for c in header if c not in folded]
    if "estimator" in header:
        names.insert(0, "configuration")
    primary = [c for c in PRIMARY if c in names]
    extra = [c for c in names if c not in PRIMARY]
    if not primary:  # a table of unknown columns: show them all
        return [(c, True) for c in extra]
    return [(c, True) for c in primary] + [(c, False) for c in extra]
