#!/usr/bin/env python3
"""Prints the README's result tables from a run folder that `scripts/main.sh` wrote.

    python3 scripts/readme_figures.py results/default

Every figure the README quotes from the default run comes from here (or from the CSV files it
reads), so the README can be checked against the committed results: the class winners per
rate and sensor, the headline cell, the Kalman family by order, robustness, the smoothers'
ratios, the still-period (false motion at rest) table, and how far each (rate, sensor)'s pick
lands from the best when the motion, the sensor or the rate is one it was not picked on.
"""
import csv
import math
import statistics
import sys
from pathlib import Path

CAUSAL_FAMILY = ["kalman_cv", "kalman", "kalman_cj", "kalman_adaptive"]


def read(path):
    with open(path, newline="") as f:
        return [row for row in csv.DictReader(line for line in f if not line.startswith("#"))]


def num(text):
    return float(text) if text not in ("", None) else math.nan


def g(value, digits=3):
    return f"{value:.{digits}g}" if math.isfinite(value) else "—"


def params_text(row):
    """The tuned knobs only: the parameters named in the row's search space, 3 digits."""
    searched = [part.split("=")[0].strip() for part in row.get("search_space", "").split(";")
                if "=" in part and "[" in part]
    values = dict(part.split("=", 1) for part in row["params"].split(";") if "=" in part)
    shown = []
    for name in searched:
        if name in values:
            try:
                shown.append(f"{name} = {float(values[name]):.3g}")
            except ValueError:
                shown.append(f"{name} = {values[name]}")
    return ", ".join(shown) or "—"


def sensor_order(rows):
    """The two sensors published at every rate first, then the others in order of appearance."""
    sensors = []
    for r in rows:
        if r["sensor"] not in sensors:
            sensors.append(r["sensor"])
    first = [s for s in ("paper_uniform", "jaco2_encoder") if s in sensors]
    return first + [s for s in sensors if s not in first]


def tuned_rows(folder):
    return read(folder / "tuned_leaderboard.csv")


def cell_rows(rows, scenario, rate, sensor, protocol, causal):
    return sorted((r for r in rows if r["scenario"] == scenario and r["rate_hz"] == rate
                   and r["sensor"] == sensor and r["protocol"] == protocol
                   and r["causal"] == causal), key=lambda r: num(r["vel_rmse_mean"]))


def winner_text(rows):
    if not rows:
        return "—"
    best = rows[0]
    text = f"{best['estimator']} {g(num(best['vel_rmse_mean']))} ± {g(num(best['vel_rmse_ci95']), 2)}"
    if len(rows) > 1:
        second = rows[1]
        low_best = num(best["vel_rmse_mean"]) + num(best["vel_rmse_ci95"])
        high_second = num(second["vel_rmse_mean"]) - num(second["vel_rmse_ci95"])
        if high_second <= low_best:
            text += f" (CI overlaps {second['estimator']} {g(num(second['vel_rmse_mean']))})"
    return text


def winners(rows, scenarios, rates, sensors):
    print("### Winners (tuned_all, held-out velocity RMSE, rad/s)\n")
    print("| sensor | rate (Hz) | " + " | ".join(scenarios) + " | best smoother (pick_and_place) |")
    print("|---|---:|" + "---|" * (len(scenarios) + 1))
    for sensor in sensors:
        for rate in rates:
            cells = [winner_text(cell_rows(rows, s, rate, sensor, "tuned_all", "1")) for s in scenarios]
            if all(c == "—" for c in cells):
                continue  # the sensor does not apply at this rate
            smoother = cell_rows(rows, "pick_and_place", rate, sensor, "tuned_all", "0")
            smoother_text = (f"{smoother[0]['estimator']} {g(num(smoother[0]['vel_rmse_mean']))} ± "
                             f"{g(num(smoother[0]['vel_rmse_ci95']), 2)}") if smoother else "—"
            print(f"| {sensor} | {rate} | " + " | ".join(cells) + f" | {smoother_text} |")
    print()


def smoother_ratios(rows, scenarios, rates, sensors):
    print("### Best smoother against the best causal estimator (ratio of held-out RMSE)\n")
    for sensor in sensors:
        ratios = []
        for s in scenarios:
            for rate in rates:
                causal = cell_rows(rows, s, rate, sensor, "tuned_all", "1")
                smooth = cell_rows(rows, s, rate, sensor, "tuned_all", "0")
                if causal and smooth:
                    ratios.append(num(causal[0]["vel_rmse_mean"]) / num(smooth[0]["vel_rmse_mean"]))
        if ratios:
            print(f"- {sensor}: {min(ratios):.2g}–{max(ratios):.2g}× over {len(ratios)} cells")
    print()


def headline(rows, scenario, rate, sensor):
    print(f"### Headline cell: {scenario}, {rate} Hz, {sensor} (tuned_all)\n")
    loso = {r["estimator"]: r for r in rows if r["scenario"] == scenario and r["rate_hz"] == rate
            and r["sensor"] == sensor and r["protocol"] == "loso"}
    print("| estimator | class | tuned setting | vel RMSE (rad/s) | acc RMSE (rad/s²) | vel delay (s) "
          "| vel RMSE, params from the other motions | ns |")
    print("|---|---|---|---:|---:|---:|---:|---:|")
    for causal, label in (("1", "causal"), ("0", "non-causal")):
        for r in cell_rows(rows, scenario, rate, sensor, "tuned_all", causal):
            other = loso.get(r["estimator"])
            loso_text = f"{num(other['vel_rmse_mean']):.4f}" if other else "—"
            print(f"| {r['estimator']} | {label} | {params_text(r)} | {num(r['vel_rmse_mean']):.4f} ± "
                  f"{num(r['vel_rmse_ci95']):.4f} | {g(num(r['acc_rmse_mean']))} | "
                  f"{num(r['vel_delay_s_mean']):.3f} | {loso_text} | "
                  f"{num(r['ns_per_sample_median']):.0f} |")
    print()


def kalman_orders(rows, folder):
    print("### The Kalman family by order (tuned_all, held-out velocity RMSE, rad/s)\n")
    sweep = read(folder / "leaderboard.csv")
    print("| sensor | rate | scenario | " + " | ".join(CAUSAL_FAMILY) + " | kalman q=0.01 (sweep) |")
    print("|---|---:|---|" + "---:|" * (len(CAUSAL_FAMILY) + 1))
    for sensor in ("jaco2_encoder", "paper_uniform"):
        for rate in ("50", "1000"):
            for scenario in ("pick_and_place", "periodic_toy"):
                values = {}
                for r in cell_rows(rows, scenario, rate, sensor, "tuned_all", "1"):
                    values[r["estimator"]] = num(r["vel_rmse_mean"])
                fixed = [e for e in CAUSAL_FAMILY[:3] if e in values]
                best = min(fixed, key=lambda e: values[e]) if fixed else None
                cells = [(f"**{g(values[e])}**" if e == best else g(values[e])) if e in values else "—"
                         for e in CAUSAL_FAMILY]
                paper = [r for r in sweep if r["scenario"] == scenario and r["rate_hz"] == rate
                         and r["sensor"] == sensor and r["estimator"] == "kalman"
                         and r["params"].startswith("q=0.01;")]
                paper_text = g(num(paper[0]["vel_rmse_mean"])) if paper else "—"
                print(f"| {sensor} | {rate} | {scenario} | " + " | ".join(cells) + f" | {paper_text} |")
    print()


def robustness(folder):
    print("### Robustness: loss of leave-one-scenario-out against self-tuning, per estimator\n")
    rows = read(folder / "robustness.csv")
    by_estimator = {}
    for r in rows:
        by_estimator.setdefault(r["estimator"], []).append(num(r["loso_loss"]))
    for estimator, losses in sorted(by_estimator.items(), key=lambda kv: statistics.median(kv[1])):
        losses = [x for x in losses if math.isfinite(x)]
        if losses:
            print(f"- {estimator}: median {100 * statistics.median(losses):.1f} %, "
                  f"worst {100 * max(losses):.1f} % ({len(losses)} cells)")
    print()


def geomean(values):
    values = [v for v in values if math.isfinite(v) and v > 0]
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else math.nan


def spearman(a, b):
    """Spearman's rank correlation of two equally long lists (average ranks for ties)."""
    def ranks(x):
        order = sorted(range(len(x)), key=lambda i: x[i])
        r = [0.0] * len(x)
        i = 0
        while i < len(order):
            j = i
            while j + 1 < len(order) and x[order[j + 1]] == x[order[i]]:
                j += 1
            for k in range(i, j + 1):
                r[order[k]] = (i + j) / 2.0
            i = j + 1
        return r
    if len(a) < 3:
        return math.nan
    ra, rb = ranks(a), ranks(b)
    ma, mb = statistics.fmean(ra), statistics.fmean(rb)
    cov = sum((x - ma) * (y - mb) for x, y in zip(ra, rb))
    var = math.sqrt(sum((x - ma) ** 2 for x in ra) * sum((y - mb) ** 2 for y in rb))
    return cov / var if var > 0 else math.nan


def causal_values(rows, rate, sensor, protocol, metric, scenario=None, objective=None):
    """{estimator: value} of causal rows of one cell (and scenario, and transfer source)."""
    out = {}
    for r in rows:
        if (r["rate_hz"] == rate and r["sensor"] == sensor and r["protocol"] == protocol
                and r["causal"] in ("1", "true") and (scenario is None or r["scenario"] == scenario)
                and (objective is None or r["objective"] == objective)):
            out.setdefault(r["estimator"], []).append(num(r[metric + "_mean"]))
    return out


def pick(rows, rate, sensor, metric, scenarios):
    """The causal estimator with the lowest geometric mean of tuned_all values over `scenarios`,
    and the geometric means of every estimator."""
    means = {}
    for s in scenarios:
        for estimator, values in causal_values(rows, rate, sensor, "tuned_all", metric, s).items():
            means.setdefault(estimator, []).extend(values)
    means = {e: geomean(v) for e, v in means.items() if len(v) == len(scenarios)}
    means = {e: v for e, v in means.items() if math.isfinite(v)}
    return (min(means, key=means.get) if means else None), means


def regret_cases(rows, metric):
    """(kind, regret, rho, picking cell) per left-out case: the pick made without the left-out
    motion, sensor or rate, scored there with parameters from elsewhere, against the best causal
    estimator there (tuned on the scored motion itself for LOSO; the cell's own tuned_all
    otherwise). The picking cell is the (rate, sensor) whose tables made the pick."""
    cells = sorted({(r["rate_hz"], r["sensor"]) for r in rows}, key=lambda c: (float(c[0]), c[1]))
    scenarios = sorted({r["scenario"] for r in rows})
    cases = []
    for rate, sensor in cells:
        for s in scenarios:
            others = [t for t in scenarios if t != s]
            chosen, means = pick(rows, rate, sensor, metric, others)
            scored = {e: v[0] for e, v in causal_values(rows, rate, sensor, "loso", metric, s).items()}
            best = {e: v[0] for e, v in causal_values(rows, rate, sensor, "tuned_self", metric, s).items()}
            if chosen in scored and best:
                common = [e for e in means if e in scored]
                cases.append(("scenario", scored[chosen] / min(best.values()),
                              spearman([means[e] for e in common], [scored[e] for e in common]),
                              (rate, sensor)))
        for protocol, kind in (("lo_sensor", "sensor"), ("lo_rate", "rate")):
            sources = sorted({r["objective"] for r in rows if r["protocol"] == protocol
                              and r["rate_hz"] == rate and r["sensor"] == sensor})
            for objective in sources:
                source = objective.split(":", 1)[1]
                src_rate, src_sensor = (rate, source) if kind == "sensor" else (source, sensor)
                chosen, means = pick(rows, src_rate, src_sensor, metric, scenarios)
                for s in scenarios:
                    scored = {e: v[0] for e, v in
                              causal_values(rows, rate, sensor, protocol, metric, s, objective).items()}
                    best = {e: v[0] for e, v in causal_values(rows, rate, sensor, "tuned_all", metric, s).items()}
                    if chosen in scored and best:
                        common = [e for e in means if e in scored]
                        cases.append((kind, scored[chosen] / min(best.values()),
                                      spearman([means[e] for e in common], [scored[e] for e in common]),
                                      (src_rate, src_sensor)))
    return cases


def pick_regret(rows):
    print("### The picks where they were not picked: regret and rank correlation\n")
    print("Pick: per rate and sensor, the causal estimator with the lowest geometric mean of held-out "
          "tuned_all RMSE over the motions. Regret: the pick's held-out RMSE where it was not picked "
          "(a left-out motion, with LOSO parameters; another sensor at the same rate, or a "
          "neighbouring rate, with that cell's tuned_all parameters) over the best causal "
          "estimator's there. rho: Spearman's rank correlation of the causal ranking where picked "
          "and where scored.\n")
    print("| metric | left out | cases | regret median | regret worst | rho median | rho worst |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for metric, label in (("vel_rmse", "velocity"), ("acc_rmse", "acceleration")):
        cases = regret_cases(rows, metric)
        for kind in ("scenario", "sensor", "rate"):
            regrets = [c[1] for c in cases if c[0] == kind and math.isfinite(c[1])]
            rhos = [c[2] for c in cases if c[0] == kind and math.isfinite(c[2])]
            if regrets:
                print(f"| {label} | {kind} | {len(regrets)} | {statistics.median(regrets):.2f} | "
                      f"{max(regrets):.2f} | {g(statistics.median(rhos), 2) if rhos else '—'} | "
                      f"{g(min(rhos), 2) if rhos else '—'} |")
    print()


def regret_text(cases, kind, cell):
    values = [c[1] for c in cases if c[0] == kind and c[3] == cell and math.isfinite(c[1])]
    return f"{statistics.median(values):.3g} / {max(values):.3g}" if values else "—"


def picks(rows):
    """Per (rate, sensor): the pick by velocity and by acceleration, each with its regret
    (median / worst) where it was not picked: a left-out motion, another sensor at the same
    rate, a neighbouring rate (regret_cases)."""
    scenarios = sorted({r["scenario"] for r in rows})
    order = sensor_order(rows)
    cells = sorted({(r["rate_hz"], r["sensor"]) for r in rows}, key=lambda c: (order.index(c[1]), float(c[0])))
    for metric, label, unit in (("vel_rmse", "velocity", "rad/s"), ("acc_rmse", "acceleration", "rad/s²")):
        cases = regret_cases(rows, metric)
        print(f"### The pick per rate and sensor by {label} (causal, geometric mean over the motions)\n")
        print(f"| sensor | rate (Hz) | pick (geomean {unit}) | runner-up | regret, other motions "
              "(median / worst) | on other sensors | at the next rates |")
        print("|---|---:|---|---|---:|---:|---:|")
        for rate, sensor in cells:
            chosen, means = pick(rows, rate, sensor, metric, scenarios)
            if not chosen:
                continue
            ranked = sorted(means, key=means.get)
            second = f"{ranked[1]} {g(means[ranked[1]])}" if len(ranked) > 1 else "—"
            regrets = " | ".join(regret_text(cases, kind, (rate, sensor)) for kind in ("scenario", "sensor", "rate"))
            print(f"| {sensor} | {rate} | {chosen} {g(means[chosen])} | {second} | {regrets} |")
        print()


def at_bound(rows):
    print("### Tuned values at an end of their search range (tuned_all)\n")
    hits = [r for r in rows if r.get("at_bound") and r["protocol"] == "tuned_all"]
    seen = set()
    for r in hits:
        key = (r["estimator"], r["rate_hz"], r["sensor"], r["at_bound"])
        if key in seen:
            continue
        seen.add(key)
        print(f"- {r['estimator']} at {r['rate_hz']} Hz, {r['sensor']}: {params_text(r)}: {r['at_bound']}")
    if not hits:
        print("- none" if "at_bound" in (rows[0] if rows else {}) else "- (no at_bound column)")
    print()


def still_periods(folder, scenario, sensor):
    """Sweep rows with rest: each estimator's best configuration by vel_rest_rmse."""
    print(f"### At rest: {scenario}, {sensor} (sweep; the configuration with the least "
          "false motion RMS per estimator)\n")
    sweep = read(folder / "leaderboard.csv")
    rates = sorted({r["rate_hz"] for r in sweep}, key=float)
    print("| estimator | " + " | ".join(f"{rate} Hz: rest RMS / max (rad/s)" for rate in rates) + " |")
    print("|---|" + "---:|" * len(rates))
    estimators = sorted({r["estimator"] for r in sweep if r["causal"] in ("1", "true")})
    for estimator in estimators:
        cells = []
        for rate in rates:
            candidates = [r for r in sweep if r["scenario"] == scenario and r["sensor"] == sensor
                          and r["rate_hz"] == rate and r["estimator"] == estimator
                          and math.isfinite(num(r.get("vel_rest_rmse_mean")))]
            if not candidates:
                cells.append("—")
                continue
            best = min(candidates, key=lambda r: num(r["vel_rest_rmse_mean"]))
            cells.append(f"{g(num(best['vel_rest_rmse_mean']), 2)} / {g(num(best['vel_rest_max_abs_max']), 2)}")
        print(f"| {estimator} | " + " | ".join(cells) + " |")
    print()


def sweep_row(sweep, estimator, params_prefix, scenario, rate, sensor):
    for r in sweep:
        if (r["estimator"] == estimator and r["params"].startswith(params_prefix)
                and r["scenario"] == scenario and r["rate_hz"] == rate and r["sensor"] == sensor):
            return r
    return None


def claims(folder):
    """The figures of the README's "The paper's claims, answered" (sweep rows)."""
    print("### The paper's claims (leaderboard.csv)\n")
    sweep = read(folder / "leaderboard.csv")
    kf = lambda q: f"q={q};"
    best0, best1 = "band=0;window_max=16;acceleration_band=0;window_max_s=0;band_test=0", \
        "band=0;window_max=16;acceleration_band=0;window_max_s=0;band_test=1"
    end16 = "band=0;window_max=16;acceleration_band=0;window_max_s=0;"
    end20ms = "band=0;window_max=16;acceleration_band=0;window_max_s=0.02"
    for label, estimator, prefix in (("KF q=0.01", "kalman", kf("0.01")), ("best-fit band 0", "foaw_bestfit", best0),
                                     ("best-fit band 1", "foaw_bestfit", best1),
                                     ("end-fit cap 16", "foaw_endfit", end16),
                                     ("end-fit 20 ms", "foaw_endfit", end20ms),
                                     ("finite difference", "finite_difference", "")):
        for scenario in ("periodic_toy", "pick_and_place"):
            line = []
            for rate in ("50", "100", "500", "1000", "10000"):
                r = sweep_row(sweep, estimator, prefix, scenario, rate, "paper_uniform")
                if r:
                    line.append(f"{rate} Hz vel {g(num(r['vel_rmse_mean']))} ± {g(num(r['vel_rmse_ci95']), 2)}"
                                f" acc {g(num(r['acc_rmse_mean']))}")
            print(f"- {label}, {scenario}, paper: " + "; ".join(line))
    print()
    for q in ("1e-04", "0.001", "0.01", "0.1", "1", "10", "100"):
        r = sweep_row(sweep, "kalman", kf(q), "periodic_toy", "50", "paper_uniform")
        if r:
            print(f"- periodic_toy 50 Hz KF q={q}: delay {g(num(r['vel_delay_s_mean']), 2)} s, jitter "
                  f"{g(num(r['vel_jitter_mean']))}, within 3 sigma {g(num(r['vel_within_3sigma_mean']), 2)}")
    print()
    for estimator, prefix in (("kalman", ""), ("foaw_endfit", ""), ("foaw_bestfit", "")):
        costs = [num(r["ns_per_sample_median"]) for r in sweep
                 if r["estimator"] == estimator and r["sensor"] == "paper_uniform"]
        if costs:
            print(f"- CPU {estimator} (paper sensor, all rates and configurations): "
                  f"{min(costs):.0f}–{max(costs):.0f} ns per joint-sample")
    for rate in ("50", "100", "500", "1000", "10000"):
        r = sweep_row(sweep, "finite_difference", "", "pick_and_place", rate, "jaco2_encoder")
        if r:
            print(f"- encoder, pick_and_place, {rate} Hz: finite difference vel {g(num(r['vel_rmse_mean']), 2)}")
    print()


def main():
    folder = Path(sys.argv[1] if len(sys.argv) > 1 else "results/default")
    rows = tuned_rows(folder)
    scenarios = sorted({r["scenario"] for r in rows},
                       key=lambda s: ["pick_and_place", "periodic_toy", "chirp"].index(s)
                       if s in ("pick_and_place", "periodic_toy", "chirp") else 9)
    rates = sorted({r["rate_hz"] for r in rows}, key=float)
    sensors = sensor_order(rows)
    winners(rows, scenarios, rates, sensors)
    smoother_ratios(rows, scenarios, rates, sensors)
    headline(rows, "pick_and_place", "50", "paper_uniform")
    kalman_orders(rows, folder)
    robustness(folder)
    picks(rows)
    pick_regret(rows)
    at_bound(rows)
    claims(folder)
    for scenario in ("handover", "pick_and_place"):
        if any(r["scenario"] == scenario for r in rows):
            still_periods(folder, scenario, "paper_uniform")
            still_periods(folder, scenario, "jaco2_encoder")


if __name__ == "__main__":
    main()
