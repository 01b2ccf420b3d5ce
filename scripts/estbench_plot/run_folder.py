"""Loading a run folder (docs/figures.md lists what each file must hold) and aggregating
runs.csv over seeds x joints."""

import json
import math
import os
import re
from collections import OrderedDict

import numpy as np

from .configurations import config_labels, parse_params, sort_configs
from .errors import RunFolderError
from .tables import read_header, read_table

RUNS_REQUIRED = (
    "estimator", "params", "scenario", "rate_hz", "sensor", "seed", "joint", "status", "message",
    "vel_rmse", "acc_rmse", "vel_delay_s", "acc_delay_s", "ns_per_sample",
)
RUNS_NUMERIC = (
    "rate_hz", "vel_rmse", "acc_rmse", "vel_nrmse", "acc_nrmse", "vel_max_abs", "acc_max_abs",
    "vel_delay_s", "acc_delay_s", "vel_jitter", "acc_jitter", "vel_within_3sigma",
    "acc_within_3sigma", "ns_per_sample", "ns_p99", "ns_max", "vel_nees", "acc_nees",
)
LEADERBOARD_REQUIRED = (
    "scenario", "rate_hz", "sensor", "causal", "rank", "estimator", "params", "runs", "failed",
    "vel_rmse_mean", "vel_rmse_ci95", "acc_rmse_mean", "acc_rmse_ci95", "vel_delay_s_mean",
    "acc_delay_s_mean", "ns_per_sample_median",
)
LEADERBOARD_NUMERIC = (
    "rate_hz", "vel_rmse_mean", "vel_rmse_ci95", "acc_rmse_mean", "acc_rmse_ci95",
    "vel_nrmse_mean", "acc_nrmse_mean", "vel_delay_s_mean", "acc_delay_s_mean",
    "vel_jitter_mean", "acc_jitter_mean", "vel_within_3sigma_mean", "acc_within_3sigma_mean",
    "ns_per_sample_median",
)
INDEX_REQUIRED = ("estimator", "params", "scenario", "rate_hz", "sensor", "seed", "file")

_TRUE = {"true", "1", "yes", "causal"}
_FALSE = {"false", "0", "no", "non-causal", "noncausal", "non_causal"}


def format_rate(rate_hz):
    """50.0 -> '50', 12.5 -> '12.5'."""
    return str(int(rate_hz)) if float(rate_hz).is_integer() else f"{rate_hz:g}"


def _first_appearance(values):
    return list(OrderedDict.fromkeys(values))


class KinematicFile:
    """A truth or kept-estimates file: times (s) and per-joint position, velocity and
    acceleration, plus their variances where the file has them (else None)."""

    def __init__(self, path, t, q, qd, qdd, q_var, qd_var, qdd_var):
        self.path = path
        self.t = t
        self.values = {"q": q, "qd": qd, "qdd": qdd}          # arrays (samples, joints)
        self.variances = {"q": q_var, "qd": qd_var, "qdd": qdd_var}

    @property
    def joint_count(self):
        return self.values["q"].shape[1]


def read_kinematic_file(path, what, allow_variances):
    """Reads a file with the header t,q1..qN,qd1..qdN,qdd1..qddN (and, if allowed, the
    optional q1_var..qN_var, qd1_var.., qdd1_var.. columns)."""
    header = read_header(path, what)
    joint_count = len([name for name in header if re.fullmatch(r"q[0-9]+", name)])
    if joint_count == 0:
        raise RunFolderError(f"{path}:1: no q1..qN columns; expected t,q1..qN,qd1..qdN,qdd1..qddN")
    expected = ["t"] + [f"{p}{j}" for p in ("q", "qd", "qdd") for j in range(1, joint_count + 1)]
    missing = [name for name in expected if name not in header]
    if missing:
        raise RunFolderError(
            f"{path}:1: header lacks column(s) {', '.join(missing)}; expected "
            f"t,q1..q{joint_count},qd1..qd{joint_count},qdd1..qdd{joint_count}"
        )
    variance_names = [f"{p}{j}_var" for p in ("q", "qd", "qdd") for j in range(1, joint_count + 1)]
    unknown = [name for name in header if name not in expected and name not in variance_names]
    if unknown or (not allow_variances and any(n in header for n in variance_names)):
        extra = unknown or [n for n in header if n in variance_names]
        raise RunFolderError(f"{path}:1: unexpected column(s) {', '.join(extra)}")
    table = read_table(path, required=expected, numeric=header, what=what)
    if len(table) == 0:
        raise RunFolderError(f"{path}: no data rows after the header")
    t = np.array(table.columns["t"])
    if not np.all(np.isfinite(t)):
        bad = int(np.argmax(~np.isfinite(t)))
        raise RunFolderError(f"{path}:{table.lines[bad]}: column 't' is empty or not finite")
    decreasing = np.nonzero(np.diff(t) < 0)[0]
    if decreasing.size:
        line = table.lines[decreasing[0] + 1]
        raise RunFolderError(f"{path}:{line}: time goes backwards (expected increasing t)")

    def block(prefix, suffix=""):
        names = [f"{prefix}{j}{suffix}" for j in range(1, joint_count + 1)]
        if not all(name in table.columns for name in names):
            if any(name in table.columns for name in names):
                raise RunFolderError(f"{path}:1: only some of {names[0]}..{names[-1]} present")
            return None
        return np.column_stack([np.array(table.columns[name]) for name in names])

    return KinematicFile(
        path, t, block("q"), block("qd"), block("qdd"),
        block("q", "_var"), block("qd", "_var"), block("qdd", "_var"),
    )


class RunFolder:
    """Everything the figures read from one run folder."""

    def __init__(self, directory):
        if not os.path.isdir(directory):
            raise RunFolderError(f"{directory}: not a directory; expected a run folder written "
                                 "by `estbench run` (runs.csv, leaderboard.csv, ...)")
        self.directory = directory
        self.warnings = []
        self._read_runs()
        self._read_leaderboard()
        self._read_index()
        self.provenance = self._read_json("provenance.json", required=False)
        # Short names ('kalman q=0.01') used by every table and figure.
        self.labels = config_labels(self.configs())
        self.benchmarks = self._read_json("benchmarks.json", required=False, warn=False)

    # ---- files -------------------------------------------------------------------------

    def path(self, *parts):
        return os.path.join(self.directory, *parts)

    def _read_runs(self):
        self.runs = read_table(
            self.path("runs.csv"), RUNS_REQUIRED, numeric=RUNS_NUMERIC, integer=("seed", "joint"),
            what="the runner's per-run table runs.csv (one row per configuration x scenario x "
                 "rate x sensor x seed x joint; written by `estbench run`)",
        )
        if len(self.runs) == 0:
            raise RunFolderError(f"{self.runs.path}: no runs after the header; expected one row "
                                 "per configuration x scenario x rate x sensor x seed x joint")
        for i, params in enumerate(self.runs.columns["params"]):
            parse_params(params, f"{self.runs.path}:{self.runs.lines[i]}")
        for i, rate in enumerate(self.runs.columns["rate_hz"]):
            if not (math.isfinite(rate) and rate > 0):
                raise RunFolderError(f"{self.runs.path}:{self.runs.lines[i]}: column 'rate_hz': "
                                     "expected a positive sampling rate in Hz")
        # (config, cell) -> {"ok": [row indices], "failed": count}
        self.groups = OrderedDict()
        cols = self.runs.columns
        for i in range(len(self.runs)):
            key = ((cols["estimator"][i], cols["params"][i]),
                   (cols["scenario"][i], cols["rate_hz"][i], cols["sensor"][i]))
            group = self.groups.setdefault(key, {"ok": [], "failed": 0})
            if cols["status"][i].strip() == "ok":
                group["ok"].append(i)
            else:
                group["failed"] += 1

    def _read_leaderboard(self):
        self.leaderboard = read_table(
            self.path("leaderboard.csv"), LEADERBOARD_REQUIRED, numeric=LEADERBOARD_NUMERIC,
            what="the runner's ranking leaderboard.csv (written by `estbench run` or "
                 "`estbench leaderboard`)",
        )
        self.causal = {}
        self.leaderboard_rows = {}
        for row, line in zip(self.leaderboard.rows(), self.leaderboard.lines):
            text = row["causal"].strip().lower()
            if text in _TRUE:
                causal = True
            elif text in _FALSE:
                causal = False
            else:
                raise RunFolderError(f"{self.leaderboard.path}:{line}: column 'causal': "
                                     f"'{row['causal']}' is not true/false")
            config = (row["estimator"], row["params"])
            self.causal[config] = causal
            cell = (row["scenario"], row["rate_hz"], row["sensor"])
            self.leaderboard_rows[(config, cell)] = row

    def _read_index(self):
        index_path = self.path("estimates", "index.csv")
        self.index = None
        if not os.path.isfile(index_path):
            self.warnings.append(
                f"{index_path}: missing, so no time plots: the run kept no raw estimates "
                "(the matrix file's keep: section names the cells to keep)"
            )
            return
        self.index = read_table(index_path, INDEX_REQUIRED, numeric=("rate_hz",),
                                integer=("seed",), what="the index of kept estimates")
        for i, name in enumerate(self.index.columns["file"]):
            file_path = self.path("estimates", name)
            if not os.path.isfile(file_path):
                raise RunFolderError(f"{index_path}:{self.index.lines[i]}: kept estimates file "
                                     f"'{name}' is missing (expected {file_path})")

    def _read_json(self, name, required, warn=True):
        path = self.path(name)
        if not os.path.isfile(path):
            if required:
                raise RunFolderError(f"{path}: missing")
            if warn:
                self.warnings.append(f"{path}: missing; the report has no provenance summary")
            return None
        try:
            with open(path, encoding="utf-8") as stream:
                return json.load(stream)
        except json.JSONDecodeError as error:
            raise RunFolderError(f"{path}:{error.lineno}: not valid JSON ({error.msg})") from None

    # ---- what the run holds ----------------------------------------------------------

    def scenarios(self):
        return _first_appearance(list(self.leaderboard.columns["scenario"]) +
                                 list(self.runs.columns["scenario"]))

    def sensors(self):
        return _first_appearance(list(self.leaderboard.columns["sensor"]) +
                                 list(self.runs.columns["sensor"]))

    def rates(self, scenario=None, sensor=None):
        cols = self.runs.columns
        return sorted({
            cols["rate_hz"][i] for i in range(len(self.runs))
            if (scenario is None or cols["scenario"][i] == scenario)
            and (sensor is None or cols["sensor"][i] == sensor)
        })

    def configs(self):
        return sort_configs(config for config, _ in self.groups)

    def scenario_sensor_pairs(self):
        present = {(cell[0], cell[2]) for _, cell in self.groups}
        return [(sc, se) for sc in self.scenarios() for se in self.sensors() if (sc, se) in present]

    def is_causal(self, config):
        """From leaderboard.csv; a configuration missing there counts as causal."""
        return self.causal.get(config, True)

    # ---- aggregates over seeds x joints ----------------------------------------------

    def values(self, config, cell, metric):
        """The metric's values over the successful runs (seeds x joints) of a configuration in
        a cell, NaNs (metric not applicable) dropped."""
        group = self.groups.get((config, cell))
        if group is None:
            return np.array([])
        column = self.runs.columns[metric] if metric in self.runs.columns else None
        if column is None:
            return np.array([])
        values = np.array([column[i] for i in group["ok"]], dtype=float)
        return values[np.isfinite(values)]

    def mean(self, config, cell, metric):
        values = self.values(config, cell, metric)
        return float(np.mean(values)) if values.size else math.nan

    def run_counts(self, config, cell):
        group = self.groups.get((config, cell), {"ok": [], "failed": 0})
        return len(group["ok"]), group["failed"]

    def failures(self):
        """(config, cell, seed, joint, status, message) of every run that did not succeed."""
        cols = self.runs.columns
        return [
            ((cols["estimator"][i], cols["params"][i]),
             (cols["scenario"][i], cols["rate_hz"][i], cols["sensor"][i]),
             int(cols["seed"][i]), int(cols["joint"][i]), cols["status"][i], cols["message"][i])
            for i in range(len(self.runs)) if cols["status"][i].strip() != "ok"
        ]
