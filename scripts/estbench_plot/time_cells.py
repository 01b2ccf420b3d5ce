"""Which kept cells the time plots show: the options narrow the kept estimates of
estimates/index.csv, and the defaults pick the first kept scenario at the lowest kept rate.
No plotting here, so a bad option is reported before matplotlib is even loaded."""

import math

from .errors import RunFolderError
from .run_folder import format_rate


class TimeCell:
    """One kept cell: a scenario sampled at a rate by a sensor with a seed, and the kept
    estimate files of its configurations (config -> file path)."""

    def __init__(self, scenario, rate_hz, sensor, seed, files):
        self.scenario = scenario
        self.rate_hz = rate_hz
        self.sensor = sensor
        self.seed = seed
        self.files = files
        self.selection_note = ""  # set by time_configs.choose_configs

    def describe(self):
        return (f"scenario '{self.scenario}', {format_rate(self.rate_hz)} Hz, sensor "
                f"'{self.sensor}', seed {self.seed}")


def _listing(values, formatter=str):
    return ", ".join(formatter(v) for v in values) or "none"


def select_time_cells(run, scenario=None, rate_hz=None, sensor=None, seed=None, all_cells=False):
    """The kept cells to plot. Without options: the first kept scenario (leaderboard order)
    at the lowest kept rate, its first sensor and lowest seed. Options narrow the choice; a
    value the kept estimates do not hold is an error that lists the values they do hold."""
    index = run.index
    index_path = run.path("estimates", "index.csv")
    requested = any(v is not None for v in (scenario, rate_hz, sensor, seed))
    if index is None or len(index) == 0:
        if requested:
            raise RunFolderError(
                f"{index_path}: {'missing' if index is None else 'no rows'}, but a time plot was "
                "requested (--scenario/--rate/--sensor/--seed); expected kept estimates "
                "(add a keep: section to the matrix file)")
        return []
    cols = index.columns
    rows = list(range(len(index)))

    def narrow(rows, column, wanted, name, formatter=str, equal=lambda a, b: a == b):
        if wanted is None:
            return rows
        kept = [i for i in rows if equal(cols[column][i], wanted)]
        if not kept:
            available = sorted({cols[column][i] for i in rows}, key=_order_key(run, column))
            narrowed = " for the other options given" if len(rows) < len(index) else ""
            raise RunFolderError(
                f"{index_path}: no kept estimates with {name} {formatter(wanted)} "
                f"(kept {name}s{narrowed}: {_listing(available, formatter)})")
        return kept

    rows = narrow(rows, "scenario", scenario, "scenario", lambda s: f"'{s}'")
    rows = narrow(rows, "rate_hz", rate_hz, "rate", lambda r: f"{format_rate(r)} Hz",
                  lambda a, b: math.isclose(a, b, rel_tol=1e-9))
    rows = narrow(rows, "sensor", sensor, "sensor", lambda s: f"'{s}'")
    rows = narrow(rows, "seed", seed, "seed", lambda s: str(int(s)))

    cells = {}
    for i in rows:
        key = (cols["scenario"][i], cols["rate_hz"][i], cols["sensor"][i], int(cols["seed"][i]))
        cells.setdefault(key, {})[(cols["estimator"][i], cols["params"][i])] = \
            run.path("estimates", cols["file"][i])
    scenario_order = {s: n for n, s in enumerate(run.scenarios())}
    sensor_order = {s: n for n, s in enumerate(run.sensors())}
    keys = sorted(cells, key=lambda k: (k[1], scenario_order.get(k[0], len(scenario_order)), k[0],
                                        sensor_order.get(k[2], len(sensor_order)), k[2], k[3]))
    if all_cells:
        first_seed = {}
        for k in keys:
            first_seed.setdefault(k[:3], k)
        keys = list(first_seed.values()) if seed is None else keys
    else:
        keys = keys[:1]
    return [TimeCell(k[0], k[1], k[2], k[3], cells[k]) for k in keys]


def _order_key(run, column):
    if column == "scenario":
        order = {s: n for n, s in enumerate(run.scenarios())}
        return lambda v: (order.get(v, len(order)), v)
    if column == "sensor":
        order = {s: n for n, s in enumerate(run.sensors())}
        return lambda v: (order.get(v, len(order)), v)
    return lambda v: v
