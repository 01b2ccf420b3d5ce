#!/usr/bin/env python3
"""Writes tests/fixtures/plot_run/: a small run folder in the runner's schema
(docs/running-a-matrix.md "The run folder schema", docs/figures.md) for the plotting tests.

The motions are analytic (so the truth is exact), the sensor adds seeded noise, and the
estimates come from small Python versions of three estimators: backward finite differences,
central differences (non-causal) and the triple-integrator Kalman filter with a sweep of q
(reporting variances). The metrics are computed from those estimates with the documented
definitions. CPU costs are fixed numbers, since timing Python says nothing about the plugins;
one configuration "crashes" in one run so that failed runs appear. Deterministic: running it
again gives the same bytes.  Usage: make_fixture_run.py [OUT_DIR]
"""

import csv
import json
import math
import os
import sys

import numpy as np

JOINTS = 3
DURATION_S = 3.0
TRUTH_RATE_HZ = 200.0
RATES_HZ = (50.0, 100.0)
SEEDS = (1, 2)
SENSORS = {"uniform": {"noise_bound_rad": 0.026, "step_rad": 0.0},
           "quantized": {"noise_bound_rad": 0.002, "step_rad": 0.01}}
KALMAN_Q = ("0.001", "0.01", "0.1")
KEEP = (("toy_sine", 50.0, "uniform", 1), ("reach", 100.0, "quantized", 1))
NS_PER_SAMPLE = {"finite_difference": 4.0, "central_difference": 5.0, "kalman": 21.0,
                 "sometimes_crashes": 3.0}
T_975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306,
         9: 2.262, 10: 2.228, 11: 2.201}  # Student t quantiles for the 95 % interval

RUNS_HEADER = ("estimator,params,scenario,rate_hz,sensor,seed,joint,status,message,vel_rmse,"
               "acc_rmse,vel_nrmse,acc_nrmse,vel_max_abs,acc_max_abs,vel_delay_s,acc_delay_s,"
               "vel_jitter,acc_jitter,vel_within_3sigma,acc_within_3sigma,ns_per_sample,ns_p99,"
               "ns_max,vel_nees,acc_nees").split(",")
LEADERBOARD_HEADER = ("scenario,rate_hz,sensor,causal,rank,estimator,params,runs,failed,"
                      "vel_rmse_mean,vel_rmse_ci95,acc_rmse_mean,acc_rmse_ci95,vel_nrmse_mean,"
                      "acc_nrmse_mean,vel_delay_s_mean,acc_delay_s_mean,vel_jitter_mean,"
                      "acc_jitter_mean,vel_within_3sigma_mean,acc_within_3sigma_mean,"
                      "ns_per_sample_median").split(",")


# ---- analytic motions: (q, qd, qdd) arrays of shape (len(t), JOINTS) ------------------------

def toy_sine(t):
    amplitude = np.array([0.6, 0.4, 0.25])
    omega = 2 * math.pi * np.array([0.3, 0.5, 0.8])
    phase = np.array([0.0, 0.7, 1.9])
    arg = np.outer(t, omega) + phase
    return (amplitude * np.sin(arg), amplitude * omega * np.cos(arg),
            -amplitude * omega ** 2 * np.sin(arg))


def reach(t):
    """Minimum-jerk moves from 0 to a target between t = 0.3 s and 2.3 s, then rest."""
    target = np.array([0.8, -0.5, 0.3])
    start_s, move_s = 0.3, 2.0
    s = np.clip((t - start_s) / move_s, 0.0, 1.0)[:, None]
    inside = ((t > start_s) & (t < start_s + move_s))[:, None]
    shape = 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5
    rate = (30 * s ** 2 - 60 * s ** 3 + 30 * s ** 4) / move_s * inside
    curvature = (60 * s - 180 * s ** 2 + 120 * s ** 3) / move_s ** 2 * inside
    return shape * target, rate * target, curvature * target


SCENARIOS = {"toy_sine": toy_sine, "reach": reach}


# ---- estimators: (q, qd, qdd, variances or None) at the sample times ------------------------

def finite_difference(t, y):
    qd = np.full_like(y, np.nan)
    qdd = np.full_like(y, np.nan)
    dt = np.diff(t)[:, None]
    qd[1:] = np.diff(y, axis=0) / dt
    qdd[2:] = np.diff(qd[1:], axis=0) / dt[1:]
    return y.copy(), qd, qdd, None


def central_difference(t, y):
    qd = np.full_like(y, np.nan)
    qdd = np.full_like(y, np.nan)
    h = (t[2:] - t[:-2])[:, None] / 2
    qd[1:-1] = (y[2:] - y[:-2]) / (2 * h)
    qdd[1:-1] = (y[2:] - 2 * y[1:-1] + y[:-2]) / h ** 2
    return y.copy(), qd, qdd, None


def two_step_difference(t, y):
    """Causal: v_k = (y_k - y_{k-2}) / (t_k - t_{k-2}); acceleration from the same slopes."""
    qd = np.full_like(y, np.nan)
    qdd = np.full_like(y, np.nan)
    qd[2:] = (y[2:] - y[:-2]) / (t[2:] - t[:-2])[:, None]
    qdd[4:] = (qd[4:] - qd[2:-2]) / (t[4:] - t[2:-2])[:, None]
    return y.copy(), qd, qdd, None


def kalman(q_per_step, noise_bound_rad):
    def estimate(t, y):
        r = max(noise_bound_rad, 1e-4) ** 2 / 3
        count, joints = y.shape
        out = np.zeros((3, count, joints))
        var = np.zeros((3, count, joints))
        for j in range(joints):
            x = np.array([y[0, j], 0.0, 0.0])
            p = np.diag([r, 1.0, 10.0])
            for k in range(count):
                if k:
                    dt = t[k] - t[k - 1]
                    f = np.array([[1, dt, dt * dt / 2], [0, 1, dt], [0, 0, 1]])
                    x = f @ x
                    p = f @ p @ f.T + np.diag([0, 0, q_per_step])
                gain = p[:, 0] / (p[0, 0] + r)
                x = x + gain * (y[k, j] - x[0])
                p = p - np.outer(gain, p[0, :])
                out[:, k, j] = x
                var[:, k, j] = np.diag(p)
        return out[0], out[1], out[2], var
    return estimate


def configurations(sensor):
    configs = [("finite_difference", "", True, finite_difference),
               ("central_difference", "", False, central_difference)]
    for q in KALMAN_Q:
        configs.append(("kalman", f"q={q};continuous=0", True,
                        kalman(float(q), SENSORS[sensor]["noise_bound_rad"])))
    configs.append(("sometimes_crashes", "", True, two_step_difference))
    return configs


# ---- metrics (docs/metrics.md) ----------------------------------------------------------

def delay_and_jitter(motion, t, estimate, derivative, joint, max_shift_s):
    """tau* = argmin over tau of RMSE(xhat(t), x(t - tau)): a 2 ms grid, then 0.05 ms around
    the best point; returns tau* and the RMSE there (the jitter)."""
    def rmse(shift):
        return np.sqrt(np.mean((estimate - motion(t - shift)[derivative][:, joint]) ** 2))

    coarse = np.arange(-0.02, max_shift_s + 1e-12, 2e-3)
    best = coarse[int(np.argmin([rmse(s) for s in coarse]))]
    fine = np.arange(best - 2e-3, best + 2e-3 + 1e-12, 5e-5)
    errors = [rmse(s) for s in fine]
    return fine[int(np.argmin(errors))], min(errors)


def score(motion, t, estimates, joint):
    truth = motion(t)
    metrics = {}
    for derivative, prefix in ((1, "vel"), (2, "acc")):
        estimate = estimates[derivative][:, joint]
        valid = np.isfinite(estimate)
        error = estimate[valid] - truth[derivative][valid, joint]
        rms_truth = np.sqrt(np.mean(truth[derivative][valid, joint] ** 2))
        metrics[f"{prefix}_rmse"] = np.sqrt(np.mean(error ** 2))
        metrics[f"{prefix}_nrmse"] = metrics[f"{prefix}_rmse"] / rms_truth
        metrics[f"{prefix}_max_abs"] = np.max(np.abs(error))
        delay, jitter = delay_and_jitter(motion, t[valid], estimate[valid], derivative, joint, 0.3)
        metrics[f"{prefix}_delay_s"] = delay
        metrics[f"{prefix}_jitter"] = jitter
        if estimates[3] is not None:
            sigma = np.sqrt(estimates[3][derivative][valid, joint])
            metrics[f"{prefix}_within_3sigma"] = np.mean(np.abs(error) <= 3 * sigma)
            metrics[f"{prefix}_nees"] = np.mean((error / sigma) ** 2)
    return metrics


def measure(motion, rate_hz, sensor, seed, scenario_index):
    t = np.arange(0.0, DURATION_S + 1e-9, 1.0 / rate_hz)
    rng = np.random.default_rng(1000 * seed + 10 * scenario_index + int(rate_hz))
    settings = SENSORS[sensor]
    y = motion(t)[0] + rng.uniform(-settings["noise_bound_rad"], settings["noise_bound_rad"],
                                   (t.size, JOINTS))
    if settings["step_rad"]:
        y = np.round(y / settings["step_rad"]) * settings["step_rad"]
    return t, y


# ---- writing ------------------------------------------------------------------------------

def text(value):
    if isinstance(value, str):
        return value
    if value is None or not math.isfinite(value):
        return ""
    return f"{value:.7g}"


def write_csv(path, header, rows):
    with open(path, "w", newline="", encoding="utf-8") as stream:
        writer = csv.writer(stream, lineterminator="\n")
        writer.writerow(header)
        for row in rows:
            writer.writerow([text(row.get(name)) for name in header])


def write_kinematic(path, t, q, qd, qdd, variances=None, position_variance=True):
    """Variances: q_var (if `position_variance`), qd_var and qdd_var columns. The schema allows
    q_var; `estbench apply` writes only qd_var and qdd_var: the fixture has both kinds."""
    header = ["t"] + [f"{p}{j}" for p in ("q", "qd", "qdd") for j in range(1, JOINTS + 1)]
    blocks = [t[:, None], q, qd, qdd]
    if variances is not None:
        kept = ("q", "qd", "qdd") if position_variance else ("qd", "qdd")
        header += [f"{p}{j}_var" for p in kept for j in range(1, JOINTS + 1)]
        blocks += [variances[("q", "qd", "qdd").index(p)] for p in kept]
    data = np.hstack(blocks)
    with open(path, "w", encoding="utf-8") as stream:
        stream.write(",".join(header) + "\n")
        for row in data:
            stream.write(",".join(text(float(v)) for v in row) + "\n")


def main(out_dir):
    os.makedirs(os.path.join(out_dir, "estimates"), exist_ok=True)
    os.makedirs(os.path.join(out_dir, "truth"), exist_ok=True)
    runs, index = [], []
    for scenario_index, (scenario, motion) in enumerate(SCENARIOS.items()):
        for rate in RATES_HZ:
            for sensor in SENSORS:
                for seed in SEEDS:
                    t, y = measure(motion, rate, sensor, seed, scenario_index)
                    for estimator, params, _, function in configurations(sensor):
                        base = {"estimator": estimator, "params": params, "scenario": scenario,
                                "rate_hz": rate, "sensor": sensor, "seed": seed}
                        if estimator == "sometimes_crashes" and seed == 2 and rate == 100.0:
                            for joint in range(1, JOINTS + 1):
                                runs.append(dict(base, joint=joint, status="crashed",
                                                 message="worker exited on signal 11 (SIGSEGV)"))
                            continue
                        estimates = function(t, y)
                        for joint in range(1, JOINTS + 1):
                            ns = NS_PER_SAMPLE[estimator] * (1 + 0.05 * joint)
                            runs.append(dict(base, joint=joint, status="ok", message="",
                                             ns_per_sample=ns, ns_p99=2 * ns, ns_max=5 * ns,
                                             **score(motion, t, estimates, joint - 1)))
                        if (scenario, rate, sensor, seed) in KEEP:
                            name = (f"{scenario}_{int(rate)}hz_{sensor}_seed{seed}_{estimator}"
                                    f"{'_' + params.replace(';', '_') if params else ''}.csv")
                            write_kinematic(os.path.join(out_dir, "estimates", name), t,
                                            *estimates, position_variance=scenario != "reach")
                            index.append(dict(base, file=name))
    write_csv(os.path.join(out_dir, "runs.csv"), RUNS_HEADER, runs)
    write_csv(os.path.join(out_dir, "estimates", "index.csv"),
              ["estimator", "params", "scenario", "rate_hz", "sensor", "seed", "file"], index)
    write_leaderboard(out_dir, runs)
    truth_t = np.arange(0.0, DURATION_S + 1e-9, 1.0 / TRUTH_RATE_HZ)
    for scenario, motion in SCENARIOS.items():
        write_kinematic(os.path.join(out_dir, "truth", f"{scenario}.csv"), truth_t,
                        *motion(truth_t))
    write_provenance(out_dir)


def write_leaderboard(out_dir, runs):
    causal = {}
    for sensor in SENSORS:
        for estimator, params, is_causal, _ in configurations(sensor):
            causal[(estimator, params)] = is_causal
    cells = {}
    for row in runs:
        key = (row["scenario"], row["rate_hz"], row["sensor"])
        cells.setdefault(key, {}).setdefault((row["estimator"], row["params"]), []).append(row)
    rows = []
    for (scenario, rate, sensor), by_config in cells.items():
        board = []
        for config, config_runs in by_config.items():
            ok = [r for r in config_runs if r["status"] == "ok"]
            entry = {"scenario": scenario, "rate_hz": rate, "sensor": sensor,
                     "causal": "true" if causal[config] else "false", "estimator": config[0],
                     "params": config[1], "runs": len(config_runs),
                     "failed": len(config_runs) - len(ok)}
            for metric in ("vel_rmse", "acc_rmse", "vel_nrmse", "acc_nrmse", "vel_delay_s",
                           "acc_delay_s", "vel_jitter", "acc_jitter", "vel_within_3sigma",
                           "acc_within_3sigma"):
                values = np.array([r[metric] for r in ok if metric in r])
                entry[f"{metric}_mean"] = float(np.mean(values)) if values.size else math.nan
                if metric in ("vel_rmse", "acc_rmse") and values.size > 1:
                    entry[f"{metric}_ci95"] = (T_975[values.size - 1] * np.std(values, ddof=1) /
                                               math.sqrt(values.size))
            entry["ns_per_sample_median"] = float(np.median([r["ns_per_sample"] for r in ok])) \
                if ok else math.nan
            board.append(entry)
        for is_causal in ("true", "false"):
            group = sorted((e for e in board if e["causal"] == is_causal),
                           key=lambda e: (math.isnan(e["vel_rmse_mean"]), e["vel_rmse_mean"]))
            for rank, entry in enumerate(group, 1):
                entry["rank"] = str(rank)
                rows.append(entry)
    write_csv(os.path.join(out_dir, "leaderboard.csv"), LEADERBOARD_HEADER, rows)


def write_provenance(out_dir):
    provenance = {
        "estbench_version": "fixture (tests/plot/make_fixture_run.py)",
        "git_commit": "0000000000000000000000000000000000000000",
        "date": "2000-01-01T00:00:00Z",
        "command_line": "tests/plot/make_fixture_run.py",
        "matrix_sha256": "fixture",
        "host": {"cpu": "fixture host (costs are made-up constants)", "cores": 2},
        "compiler": "none (Python fixture)",
        "plugins": [{"id": e, "version": "fixture", "sha256": "-"} for e in NS_PER_SAMPLE],
    }
    with open(os.path.join(out_dir, "provenance.json"), "w", encoding="utf-8") as stream:
        json.dump(provenance, stream, indent=2)
        stream.write("\n")
    benchmarks = {"context": {"num_cpus": 2, "library_build_type": "fixture"},
                  "benchmarks": [{"name": f"BM_{e}/50", "iterations": 1000,
                                  "real_time": NS_PER_SAMPLE[e], "cpu_time": NS_PER_SAMPLE[e],
                                  "time_unit": "ns"} for e in NS_PER_SAMPLE]}
    with open(os.path.join(out_dir, "benchmarks.json"), "w", encoding="utf-8") as stream:
        json.dump(benchmarks, stream, indent=2)
        stream.write("\n")


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    main(sys.argv[1] if len(sys.argv) > 1 else
         os.path.join(here, "..", "fixtures", "plot_run"))
