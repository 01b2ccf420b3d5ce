#!/usr/bin/env python3
"""Prints issue 12's speed figures side by side with their targets, from the Google Benchmark
JSON written by scripts/benchmark.sh and (optionally) the truth and matrix timings it measured.

  benchmark_summary.py --estimators build/benchmarks/estimator_benchmarks.json
                       [--truth-x REALTIME_FACTOR] [--matrix-wall-s S --matrix-cpu-s S]

A missing input prints "not measured" in its row; nothing here is a hard-coded result.
"""
import argparse
import json
import sys


def counters(path):
    """name -> counters of each benchmark (the median aggregate if repetitions were run)."""
    with open(path) as f:
        data = json.load(f)
    found = {}
    for b in data.get("benchmarks", []):
        name = b.get("run_name", b["name"])
        kind = b.get("aggregate_name")
        if kind not in (None, "median"):
            continue
        if kind is None and name in found and found[name].get("_median"):
            continue
        entry = dict(b)
        entry["_median"] = kind == "median"
        found[name] = entry
    return found


def figure(found, name, counter):
    entry = found.get(name)
    return None if entry is None or counter not in entry else float(entry[counter])


def worst(*values):
    present = [v for v in values if v is not None]
    return max(present) if present else None


def text(value, digits=1):
    return "not measured" if value is None else f"{value:.{digits}f}"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--estimators", help="estimator_benchmarks.json")
    parser.add_argument("--truth-x", type=float, help="estbench simulate: x real time at 10 kHz")
    parser.add_argument("--matrix-wall-s", type=float, help="speed matrix wall time (s)")
    parser.add_argument("--matrix-cpu-s", type=float, help="speed matrix user+sys CPU time (s)")
    parser.add_argument("--load", default="", help="load average while measuring")
    args = parser.parse_args()

    found = counters(args.estimators) if args.estimators else {}
    rows = []  # (figure, measured, target, met)

    rows.append(("truth: simulate pick_and_place at 10 kHz (x real time)", text(args.truth_x),
                 ">= 20", None if args.truth_x is None else args.truth_x >= 20.0))
    matrix = text(args.matrix_wall_s)
    if args.matrix_wall_s is not None and args.matrix_cpu_s is not None:
        matrix += f" (CPU {args.matrix_cpu_s:.1f})"
    rows.append(("matrix: run scenarios/speed_matrix.yaml, wall s", matrix, "<= 60",
                 None if args.matrix_wall_s is None else args.matrix_wall_s <= 60.0))

    steps = {}
    for cap in (16, 64, 256):
        # The worst of the straight line (every window passes, short hulls) and the slow sine
        # (every window passes, every point a hull vertex), both band tests.
        steps[cap] = worst(*(figure(found, f"{kind}/{name}/cap{cap}", "ns_per_window_step")
                             for kind in ("worst_case", "worst_case_curved")
                             for name in ("foaw_bestfit", "foaw_bestfit_anchored")))
        rows.append((f"best-fit FOAW worst case, ns per window step, cap {cap}",
                     text(steps[cap], 2), "flat", None))
    ratio = None
    if steps[16] and steps[256]:
        ratio = steps[256] / steps[16]
    rows.append(("best-fit FOAW: cap 256 / cap 16", text(ratio, 2), "<= 1.5",
                 None if ratio is None else ratio <= 1.5))
    kalman = worst(*(figure(found, f"update/kalman/{rate}Hz", "ns_per_joint_sample")
                     for rate in (50, 1000, 10000)))
    rows.append(("Kalman, ns per joint-sample (worst of 50 Hz, 1 kHz, 10 kHz)", text(kalman, 2),
                 "<= 5", None if kalman is None else kalman <= 5.0))

    width = max(len(r[0]) for r in rows)
    print(f"{'figure'.ljust(width)}  {'measured':>22}  {'target':>8}  met")
    for name, measured, target, met in rows:
        verdict = "-" if met is None else ("yes" if met else "NO")
        print(f"{name.ljust(width)}  {measured:>22}  {target:>8}  {verdict}")
    if args.load:
        print(f"load average while measuring: {args.load}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
