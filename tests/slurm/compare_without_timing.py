#!/usr/bin/env python3
"""compare_without_timing.py DIR_A DIR_B FILE.csv...: the named CSV files of two run folders
hold the same rows (in any order) in every column but the CPU-timing ones (ns_*), and the same
columns. Prints what differs and exits 1; exits 0 when they agree."""

import csv
import sys


def table(path):
    with open(path, newline="", encoding="utf-8") as stream:
        rows = list(csv.reader(stream))
    header, body = rows[0], rows[1:]
    kept = [i for i, name in enumerate(header) if not name.startswith("ns_")]
    return [header[i] for i in kept], sorted(tuple(row[i] for i in kept) for row in body)


def main():
    first, second, names = sys.argv[1], sys.argv[2], sys.argv[3:]
    same = True
    for name in names:
        header_a, rows_a = table(f"{first}/{name}")
        header_b, rows_b = table(f"{second}/{name}")
        if header_a != header_b:
            print(f"{name}: columns differ:\n  {header_a}\n  {header_b}")
            same = False
            continue
        if rows_a != rows_b:
            only_a = sorted(set(rows_a) - set(rows_b))
            only_b = sorted(set(rows_b) - set(rows_a))
            print(f"{name}: {len(rows_a)} and {len(rows_b)} rows; {len(only_a)} only in {first},"
                  f" {len(only_b)} only in {second}; first of each:")
            for row in (only_a[:1] + only_b[:1]):
                print("  " + ",".join(row))
            same = False
            continue
        print(f"compare: {name}: {len(rows_a)} rows equal in {len(header_a)} non-timing columns")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
