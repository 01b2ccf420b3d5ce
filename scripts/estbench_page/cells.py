"""Grouping a leaderboard's rows into scenario x rate x sensor cells, causal apart from
non-causal, and matching the figures of DIR/figures to the cells they show."""

import math
from collections import OrderedDict

from estbench_plot.configurations import config_labels

CELL_COLUMNS = ("scenario", "rate_hz", "sensor")
_TRUE = {"true", "1", "yes", "causal"}


def rate_text(text):
    """'50' or '50.0' -> '50', '12.5' -> '12.5'; other text unchanged (as plot_results.py
    writes rates into figure names)."""
    try:
        value = float(text)
    except ValueError:
        return text
    if not math.isfinite(value):
        return text
    return str(int(value)) if value.is_integer() else f"{value:g}"


def slug(text):
    """A name made safe for a file name, as estbench_plot.naming.slug makes it (that module
    imports numpy through run_folder; the page needs the standard library only)."""
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in text) or "_"


def _rate_order(text):
    try:
        return (0, float(text), text)
    except ValueError:
        return (1, 0.0, text)


class Cell:
    """One scenario x rate x sensor cell: its rows split into causal and non-causal (the row
    indices into the table, in file order, which is rank order), and its figures."""

    def __init__(self, scenario, rate, sensor):
        self.scenario, self.rate, self.sensor = scenario, rate, sensor
        self.causal, self.non_causal = [], []
        self.figures = []

    @property
    def title(self):
        return f"{self.scenario} · {rate_text(self.rate)} Hz · {self.sensor}"

    @property
    def anchor(self):
        return "cell-" + slug(f"{self.scenario}-{rate_text(self.rate)}hz-{self.sensor}")


class CellGroup:
    """The cells of one scenario and sensor, by increasing rate, and the figures of the pair
    (the error-against-rate figure)."""

    def __init__(self, scenario, sensor):
        self.scenario, self.sensor = scenario, sensor
        self.cells = []
        self.figures = []

    @property
    def title(self):
        return f"{self.scenario} · {self.sensor}"


def is_causal(text):
    return text.strip().lower() in _TRUE


def group_cells(table):
    """CellGroups of a CsvTable with scenario, rate_hz and sensor columns: scenarios and sensors
    in order of first appearance, rates increasing. A table without a causal column has every
    row causal (shown in one table)."""
    scenario_i, rate_i, sensor_i = (table.header.index(c) for c in CELL_COLUMNS)
    causal_i = table.header.index("causal") if "causal" in table.header else None
    cells = OrderedDict()
    for index, row in enumerate(table.rows):
        key = (row[scenario_i], row[rate_i], row[sensor_i])
        cell = cells.setdefault(key, Cell(*key))
        causal = causal_i is None or is_causal(row[causal_i])
        (cell.causal if causal else cell.non_causal).append(index)
    groups = OrderedDict()
    for (scenario, _, sensor), cell in cells.items():
        groups.setdefault((scenario, sensor), CellGroup(scenario, sensor)).cells.append(cell)
    for group in groups.values():
        group.cells.sort(key=lambda c: _rate_order(c.rate))
    return list(groups.values())


def attach_figures(groups, figure_names):
    """Moves each figure whose name plot_results.py gives to a cell (tradeoff_*, time_*) or to
    a scenario x sensor pair (rates_*) into that cell or group; returns the others."""
    unmatched = list(figure_names)
    for group in groups:
        name = f"rates_{slug(group.scenario)}_{slug(group.sensor)}.png"
        if name in unmatched:
            group.figures.append(name)
            unmatched.remove(name)
        for cell in group.cells:
            stem = f"{slug(cell.scenario)}_{rate_text(cell.rate)}hz_{slug(cell.sensor)}"
            for name in list(unmatched):
                if name == f"tradeoff_{stem}.png" or name.startswith(f"time_{stem}_seed"):
                    cell.figures.append(name)
                    unmatched.remove(name)
    return unmatched


def configuration_labels(table):
    """Short label of every (estimator, params) row, as the report and figures name it
    ('kalman q=0.1'); {} when the table lacks those columns."""
    if not table.has("estimator", "params"):
        return {}
    configs = list(OrderedDict.fromkeys(zip(table.column("estimator"), table.column("params"))))
    return config_labels(configs)


def figure_caption(name):
    """What a figure shows, from its file name (the report holds the full captions)."""
    if name.startswith("tradeoff_"):
        return "Precision against delay: velocity and acceleration RMSE against delay"
    if name.startswith("rates_"):
        return "Error and cost against sampling rate"
    if name.startswith("time_"):
        return "Estimates over time (as the paper's Figures 5 to 7)"
    return name
