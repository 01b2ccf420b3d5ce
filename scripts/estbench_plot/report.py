"""The run folder's report page, report.md: run summary, leaderboard tables, the figures with
captions, benchmark figures and provenance. Everything comes from the folder's own files."""

import math
import os
from collections import Counter, OrderedDict

from .configurations import sort_configs
from .provenance import flatten
from .run_folder import format_rate


def _number(value, digits=3):
    if value is None or not isinstance(value, (int, float)) or not math.isfinite(value):
        return "–"
    return f"{value:.{digits}g}"


def _mean_ci(mean, ci):
    if not math.isfinite(mean):
        return "–"
    return _number(mean) + (f" ± {_number(ci, 2)}" if math.isfinite(ci) else "")


def _ms(seconds):
    return _number(seconds * 1e3) if math.isfinite(seconds) else "–"


def _percent(share):
    return f"{100 * share:.1f} %" if math.isfinite(share) else "–"


def _cell_text(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def _table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(_cell_text(c) for c in row) + " |" for row in rows]
    return lines


def _leaderboard_rows(run, cell):
    rows = [row for (config, c), row in run.leaderboard_rows.items() if c == cell]
    rows.sort(key=lambda r: (not run.is_causal((r["estimator"], r["params"])),
                             _as_int(r["rank"]), r["estimator"], r["params"]))
    return rows


def _as_int(text):
    try:
        return int(float(text))
    except ValueError:
        return 1 << 30


def _leaderboard_table(run, cell):
    header = ["rank", "configuration", "causal", "velocity RMSE (rad/s)",
              "acceleration RMSE (rad/s²)", "velocity delay (ms)", "acceleration delay (ms)",
              "velocity within 3σ", "ns / joint-sample", "runs (failed)"]
    rows = []
    for row in _leaderboard_rows(run, cell):
        config = (row["estimator"], row["params"])
        rows.append([
            row["rank"], _label(run, config),
            "yes" if run.is_causal(config) else "no",
            _mean_ci(row["vel_rmse_mean"], row["vel_rmse_ci95"]),
            _mean_ci(row["acc_rmse_mean"], row["acc_rmse_ci95"]),
            _ms(row["vel_delay_s_mean"]), _ms(row["acc_delay_s_mean"]),
            _percent(row.get("vel_within_3sigma_mean", math.nan)),
            _number(row["ns_per_sample_median"]),
            f"{row['runs']} ({row['failed']})",
        ])
    return _table(header, rows)


def _best(rows, metric, run, causal):
    pool = [r for r in rows if run.is_causal((r["estimator"], r["params"])) == causal
            and math.isfinite(r[metric])]
    if not pool:
        return None
    return min(pool, key=lambda r: (r[metric], r["estimator"], r["params"]))


def _label(run, config):
    """The short name the figures use ('kalman q=0.01'); the Configurations table maps it to
    the full parameters."""
    return run.labels.get(config, config[0] + (f" ({config[1]})" if config[1] else ""))


def _config_text(run, row):
    return _label(run, (row["estimator"], row["params"]))


def _winners_table(run):
    header = ["scenario", "sensor", "rate (Hz)", "most precise velocity (causal)",
              "velocity RMSE (rad/s)", "most precise acceleration (causal)",
              "acceleration RMSE (rad/s²)"]
    rows = []
    for scenario, sensor in run.scenario_sensor_pairs():
        for rate in run.rates(scenario, sensor):
            board = _leaderboard_rows(run, (scenario, rate, sensor))
            vel = _best(board, "vel_rmse_mean", run, True)
            acc = _best(board, "acc_rmse_mean", run, True)
            if vel is None and acc is None:
                continue
            rows.append([
                scenario, sensor, format_rate(rate),
                _config_text(run, vel) if vel else "–",
                _mean_ci(vel["vel_rmse_mean"], vel["vel_rmse_ci95"]) if vel else "–",
                _config_text(run, acc) if acc else "–",
                _mean_ci(acc["acc_rmse_mean"], acc["acc_rmse_ci95"]) if acc else "–",
            ])
    return _table(header, rows)


def _configurations_section(run):
    lines = ["## Configurations", "",
             "The names used in the tables and figures, and the full parameters of each.", ""]
    rows = [[_label(run, config), config[0], config[1] or "–",
             "yes" if run.is_causal(config) else "no"] for config in sort_configs(run.configs())]
    return lines + _table(["name", "plugin", "parameters", "causal"], rows)


def _runs_section(run):
    """A run is one configuration on one scenario, rate, sensor and seed; runs.csv has a row
    per joint of it, all with the run's status."""
    cols = run.runs.columns
    status_of = OrderedDict()
    for i in range(len(run.runs)):
        key = (cols["estimator"][i], cols["params"][i], cols["scenario"][i], cols["rate_hz"][i],
               cols["sensor"][i], int(cols["seed"][i]))
        status = cols["status"][i].strip()
        if status_of.get(key, "ok") == "ok":  # a failed joint row marks the run failed
            status_of[key] = status
    statuses = Counter(status_of.values())
    others = ", ".join(f"{count} {status}" for status, count in sorted(statuses.items())
                       if status != "ok")
    lines = ["## Runs", "",
             f"{len(status_of)} runs (configuration × scenario × rate × sensor × seed; one row "
             f"per joint in [runs.csv](runs.csv), {len(run.runs)} rows): "
             f"{statuses.get('ok', 0)} ok" + (f", {others}." if others else ".")]
    failures = run.failures()
    if failures:
        grouped = OrderedDict()
        for config, cell, seed, joint, status, message in failures:
            entry = grouped.setdefault((config, cell, status), {"seeds": set(), "message": message})
            entry["seeds"].add(seed)
        lines += ["", "Runs that did not succeed (their metrics are left out of every mean and "
                  "figure):", ""]
        rows = [[_label(run, config), cell[0], format_rate(cell[1]), cell[2], status,
                 ", ".join(str(seed) for seed in sorted(entry["seeds"])),
                 entry["message"] or "–"]
                for (config, cell, status), entry in grouped.items()]
        lines += _table(["configuration", "scenario", "rate (Hz)", "sensor", "status", "seeds",
                         "first message"], rows)
    return lines


def _winners_section(run):
    lines = ["## Most precise causal configuration per cell", "",
             "Means over seeds × joints ± the half width of the 95 % confidence interval, from "
             "[leaderboard.csv](leaderboard.csv).", ""]
    return lines + _winners_table(run)


def _leaderboard_section(run):
    lines = ["## Leaderboard", "",
             "Per scenario × sampling rate × sensor, configurations ranked by velocity RMSE, "
             "causal and non-causal apart; means over seeds × joints ± the half width of the "
             "95 % confidence interval. The lowest rate of each scenario and sensor is shown; "
             "the other rates are folded below it. The full table, with every metric, is "
             "[leaderboard.csv](leaderboard.csv)."]
    for scenario, sensor in run.scenario_sensor_pairs():
        rates = run.rates(scenario, sensor)
        if not rates:
            continue
        lines += ["", f"### {scenario} · sensor {sensor} · {format_rate(rates[0])} Hz", ""]
        lines += _leaderboard_table(run, (scenario, rates[0], sensor))
        if len(rates) > 1:
            lines += ["", f"<details><summary>{scenario} · sensor {sensor} at "
                      f"{', '.join(format_rate(r) for r in rates[1:])} Hz</summary>"]
            for rate in rates[1:]:
                lines += ["", f"**{scenario} · sensor {sensor} · {format_rate(rate)} Hz**", ""]
                lines += _leaderboard_table(run, (scenario, rate, sensor))
            lines += ["", "</details>"]
    return lines


def _figures_section(sections):
    """`sections`: [{"heading", "intro", "entries"}]; an entry with a "fold" text is put in a
    folded block with the entries after it that have the same text."""
    lines = ["## Figures"]
    number = 0
    for section in sections:
        if not section["entries"]:
            continue
        lines += ["", f"### {section['heading']}", "", section["intro"]]
        open_fold = None
        for entry in section["entries"]:
            fold = entry.get("fold")
            if fold != open_fold:
                if open_fold is not None:
                    lines += ["", "</details>"]
                if fold is not None:
                    lines += ["", f"<details><summary>{fold}</summary>"]
                open_fold = fold
            number += 1
            lines += ["", f"![{entry['title']}](figures/{entry['file']})", "",
                      f"*Figure {number}. {entry['caption']}*"]
        if open_fold is not None:
            lines += ["", "</details>"]
    return lines


def _benchmarks_section(run):
    data = run.benchmarks
    if not data or not isinstance(data, dict) or not isinstance(data.get("benchmarks"), list):
        return []
    standard = {"name", "family_index", "per_family_instance_index", "run_name", "run_type",
                "repetitions", "repetition_index", "threads", "iterations", "real_time",
                "cpu_time", "time_unit", "aggregate_name", "aggregate_unit", "error_occurred",
                "error_message", "label"}
    counters = []
    for bench in data["benchmarks"]:
        for key, value in bench.items():
            if key not in standard and isinstance(value, (int, float)) and key not in counters:
                counters.append(key)
    rows = [[b.get("name", "?"), _number(b.get("real_time")), _number(b.get("cpu_time")),
             b.get("time_unit", "")] + [_number(b.get(k)) for k in counters]
            for b in data["benchmarks"]]
    lines = ["## Google Benchmark", "",
             "From [benchmarks.json](benchmarks.json): each plugin's update timed by Google "
             "Benchmark on this run's host.", ""]
    lines += _table(["benchmark", "real time", "CPU time", "unit"] + counters, rows)
    return lines


def _provenance_section(run):
    lines = ["## Provenance", ""]
    if not run.provenance:
        return lines + ["provenance.json is missing from this run folder."]
    if not isinstance(run.provenance, dict):
        return lines + ["provenance.json does not hold a JSON object."]
    scalars, tables = flatten(run.provenance)
    lines += ["From [provenance.json](provenance.json):", ""]
    lines += [f"- {key}: `{value}`" if value else f"- {key}: –" for key, value in scalars]
    for key, records in tables:
        columns = []
        for record in records:
            columns += [k for k in record if k not in columns]
        rows = [[_plain(record.get(c, "")) for c in columns] for record in records]
        lines += ["", f"{key}:", ""] + _table(columns, rows)
    return lines


def _plain(value):
    if isinstance(value, (dict, list)):
        return str(value)
    return "" if value is None else str(value)


def write_report(run, figure_sections, problems, path, tuning_lines=()):
    """`figure_sections`: see _figures_section; `problems`: warning and error texts;
    `tuning_lines`: the robustness table of a tuned folder (robustness_plot), or none."""
    name = os.path.basename(os.path.normpath(run.directory))
    lines = [f"# estbench results: {name}", "",
             "Written by `scripts/plot_results.py` from the files of this run folder; "
             "docs/figures.md explains each figure.", ""]
    lines += _configurations_section(run) + [""]
    lines += _runs_section(run) + [""]
    lines += _winners_section(run) + [""]
    lines += _figures_section(figure_sections) + [""]
    lines += _leaderboard_section(run) + [""]
    if tuning_lines:
        lines += list(tuning_lines) + [""]
    benchmarks = _benchmarks_section(run)
    if benchmarks:
        lines += benchmarks + [""]
    lines += _provenance_section(run)
    if problems:
        # Paths relative to the run folder, so the page does not depend on where it was made.
        prefix = os.path.join(run.directory, "")
        lines += ["", "## Problems met while plotting", ""]
        lines += [f"- {p.replace(prefix, '')}" for p in problems]
    with open(path, "w", encoding="utf-8") as stream:
        stream.write("\n".join(lines) + "\n")
