#!/usr/bin/env python3
"""Compares the non-timing columns of two matrix run folders' runs.csv, byte for byte.

  compare_run_folders.py BASELINE_DIR NEW_DIR [--ignore-param NAME=VALUE ...]

Rows are matched on (estimator, params, scenario, rate_hz, sensor, seed, joint); the timing
columns (ns_per_sample, ns_p99, ns_max) are left out. --ignore-param drops a parameter that the
new code added with its default from the params text of NEW_DIR (e.g. window_max_s=0), so that
old and new configurations match. Exit status 0 when every row is present in both and equal.
"""
import argparse
import csv
import sys

TIMING = {"ns_per_sample", "ns_p99", "ns_max"}
KEY = ("estimator", "params", "scenario", "rate_hz", "sensor", "seed", "joint")


def rows(path, ignored):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        out = {}
        for row in reader:
            params = [p for p in row["params"].split(";") if p and p not in ignored]
            row["params"] = ";".join(params)
            out[tuple(row[k] for k in KEY)] = row
        return reader.fieldnames, out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("baseline")
    parser.add_argument("new")
    parser.add_argument("--ignore-param", action="append", default=[])
    args = parser.parse_args()
    ignored = set(args.ignore_param)
    base_fields, base = rows(f"{args.baseline}/runs.csv", ignored)
    new_fields, new = rows(f"{args.new}/runs.csv", ignored)
    columns = [c for c in base_fields if c not in TIMING]
    if [c for c in new_fields if c not in TIMING] != columns:
        print("the non-timing columns differ:", columns, new_fields)
        return 1
    missing = sorted(set(base) ^ set(new))
    differing = 0
    for key in sorted(set(base) & set(new)):
        for c in columns:
            if base[key][c] != new[key][c]:
                differing += 1
                if differing <= 10:
                    print(f"{key}: {c}: {base[key][c]!r} -> {new[key][c]!r}")
    print(f"{len(set(base) & set(new))} rows compared on {len(columns)} non-timing columns: "
          f"{differing} values differ; {len(missing)} rows in only one folder")
    return 0 if differing == 0 and not missing else 1


if __name__ == "__main__":
    sys.exit(main())
