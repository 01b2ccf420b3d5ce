"""Estimator configurations: parameter text, labels, parameter sweeps and the Pareto front.

A configuration is (estimator id, params text); params text is "name=value;name=value" in the
plugin's declared order, as runs.csv and leaderboard.csv write it.
"""

import math
from collections import OrderedDict

from .errors import RunFolderError

# The seed paper's estimators come first, in this order, in every table, legend and figure.
KNOWN_ESTIMATOR_ORDER = ("finite_difference", "kalman", "foaw_endfit", "foaw_bestfit")


def parse_params(text, where=""):
    """'q=0.01;model=0' -> [('q', '0.01', 0.01), ('model', '0', 0.0)]. Non-numeric values keep
    their text and get NaN. `where` names the file and line for the error message."""
    text = text.strip()
    if not text:
        return []
    settings = []
    for item in text.split(";"):
        name, equals, value_text = item.partition("=")
        name, value_text = name.strip(), value_text.strip()
        if not equals or not name:
            raise RunFolderError(
                f"{where + ': ' if where else ''}params '{text}': '{item}' is not of the form "
                "name=value (expected name=value;name=value)"
            )
        try:
            value = float(value_text)
        except ValueError:
            value = math.nan
        settings.append((name, value_text, value))
    return settings


def estimator_sort_key(estimator):
    if estimator in KNOWN_ESTIMATOR_ORDER:
        return (0, KNOWN_ESTIMATOR_ORDER.index(estimator), "")
    return (1, 0, estimator)


def config_sort_key(config):
    estimator, params = config
    values = tuple(
        (0, value, "") if math.isfinite(value) else (1, 0.0, value_text)
        for _, value_text, value in parse_params(params)
    )
    return (estimator_sort_key(estimator), values, params)


def sort_configs(configs):
    return sorted(set(configs), key=config_sort_key)


def varying_params(configs):
    """For each estimator, the parameter names whose values differ among its configurations."""
    by_estimator = OrderedDict()
    for estimator, params in configs:
        by_estimator.setdefault(estimator, []).append(parse_params(params))
    varying = {}
    for estimator, settings_list in by_estimator.items():
        names = []
        for settings in settings_list:
            for name, _, _ in settings:
                if name not in names:
                    names.append(name)
        varying[estimator] = [
            name
            for name in names
            if len({dict((n, t) for n, t, _ in s).get(name) for s in settings_list}) > 1
        ]
    return varying


def config_labels(configs):
    """Short labels: the estimator id, followed by the parameters that differ among that
    estimator's configurations ('kalman q=0.1'); just the id when it has one configuration."""
    varying = varying_params(configs)
    labels = {}
    for config in configs:
        estimator, params = config
        shown = [
            f"{name}={value_text}"
            for name, value_text, _ in parse_params(params)
            if name in varying[estimator]
        ]
        labels[config] = estimator + (" " + ", ".join(shown) if shown else "")
    return labels


class Sweep:
    """Configurations of one estimator whose parameters are equal except `param`, ordered by
    that parameter's value."""

    def __init__(self, estimator, param, members, value_texts):
        self.estimator = estimator
        self.param = param
        self.members = members          # configurations, by increasing value of `param`
        self.value_texts = value_texts  # the swept values as written in params

    def __repr__(self):
        return f"Sweep({self.estimator}, {self.param}, {self.value_texts})"


def find_sweeps(configs):
    """Every parameter sweep among `configs`: for each estimator and parameter, the groups of
    two or more configurations that agree on every other parameter."""
    sweeps = []
    by_estimator = OrderedDict()
    for config in sort_configs(configs):
        by_estimator.setdefault(config[0], []).append(config)
    for estimator, members in by_estimator.items():
        parsed = {config: parse_params(config[1]) for config in members}
        names = []
        for settings in parsed.values():
            for name, _, _ in settings:
                if name not in names:
                    names.append(name)
        for param in names:
            groups = OrderedDict()
            for config, settings in parsed.items():
                as_dict = {name: value_text for name, value_text, _ in settings}
                if param not in as_dict:
                    continue
                others = tuple(sorted((n, t) for n, t in as_dict.items() if n != param))
                groups.setdefault(others, []).append(config)
            for group in groups.values():
                values = {}
                for config in group:
                    for name, value_text, value in parsed[config]:
                        if name == param:
                            values[config] = (value, value_text)
                if len({text for _, text in values.values()}) < 2:
                    continue
                ordered = sorted(
                    group,
                    key=lambda c: (not math.isfinite(values[c][0]), values[c][0], values[c][1]),
                )
                sweeps.append(
                    Sweep(estimator, param, ordered, [values[c][1] for c in ordered])
                )
    return sweeps


def pareto_front(points):
    """Indices of the points (x, y) that no other point dominates, where lower is better in
    both: j dominates i when x_j <= x_i and y_j <= y_i, one of them strictly. Points with a
    non-finite coordinate are never on the front. Returned in order of increasing x."""
    finite = [i for i, (x, y) in enumerate(points) if math.isfinite(x) and math.isfinite(y)]
    front = []
    for i in finite:
        xi, yi = points[i]
        dominated = any(
            points[j][0] <= xi and points[j][1] <= yi and (points[j][0] < xi or points[j][1] < yi)
            for j in finite
            if j != i
        )
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: (points[i][0], points[i][1], i))
