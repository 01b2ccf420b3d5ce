#!/usr/bin/env python3
"""Measures that a runaway allocation stops at the configured memory limit.

Runs the hostile test plugin `misbehaves` in mode 5 (16 MiB blocks, each touched, until malloc
fails) under `estbench apply` and under a one-job `estbench run` of a tiny matrix, both with
--memory-limit LIMIT_MIB, while a thread samples /proc/meminfo's MemAvailable every 10 ms.
Prints per command: the status and exit code, the worker's peak resident memory (from the
status message, which the host takes from the worker's getrusage), MemAvailable before and its
minimum during the command, and the floor it must stay above: the memory available at the
start less the limit (the limit's margin: what the rest of the machine keeps).

It also samples the resident memory of estbench's whole process tree (parent, scanner, workers):
that is the command's own share of any fall in MemAvailable, which on a shared machine also
moves with everything else running.

With --check it fails (exit 1) unless each command gave status out_of_memory, the worker's peak
resident memory is at most the limit, and estbench's process tree stayed within the limit plus a
slack (--slack-mib, default 256 MiB) for the parent. --check-available adds: the minimum
MemAvailable stayed above the floor less the slack (meaningful on a quiet machine only).

Usage: scripts/memory_limit_check.py --estbench BUILD/core/cli/estbench \
         --plugin-dir BUILD/hostile_plugins/misbehaves [--limit-mib 512] [--check]
"""
import argparse
import csv
import os
import re
import subprocess
import sys
import tempfile
import threading
import time

SAMPLE_PERIOD_S = 0.010


def mem_available_kib():
    with open("/proc/meminfo") as meminfo:
        for line in meminfo:
            if line.startswith("MemAvailable:"):
                return int(line.split()[1])
    raise RuntimeError("/proc/meminfo has no MemAvailable")


def mem_total_kib():
    with open("/proc/meminfo") as meminfo:
        for line in meminfo:
            if line.startswith("MemTotal:"):
                return int(line.split()[1])
    raise RuntimeError("/proc/meminfo has no MemTotal")


def tree_rss_kib(root_pid):
    """Resident memory (KiB) of a process and all its descendants (the parent and its workers)."""
    total, pending, page_kib = 0, [root_pid], os.sysconf("SC_PAGE_SIZE") // 1024
    while pending:
        pid = pending.pop()
        try:
            with open(f"/proc/{pid}/statm") as statm:
                total += int(statm.read().split()[1]) * page_kib
            for task in os.listdir(f"/proc/{pid}/task"):
                with open(f"/proc/{pid}/task/{task}/children") as children:
                    pending += [int(child) for child in children.read().split()]
        except (FileNotFoundError, ProcessLookupError, ValueError):
            pass  # ended between two reads
    return total


class Sampler:
    """Every 10 ms while a command runs: the minimum MemAvailable (KiB) and the peak resident
    memory of the command's process tree (KiB), which is the command's own share of the drop."""

    def __init__(self, root_pid):
        self.root_pid = root_pid
        self.minimum_kib = mem_available_kib()
        self.tree_peak_kib = 0
        self.samples = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        while not self._stop.is_set():
            self.minimum_kib = min(self.minimum_kib, mem_available_kib())
            self.tree_peak_kib = max(self.tree_peak_kib, tree_rss_kib(self.root_pid))
            self.samples += 1
            time.sleep(SAMPLE_PERIOD_S)

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join()


def small_log(path):
    with open(path, "w") as log:
        log.write("t,q1,q2\n")
        for k in range(40):
            log.write(f"{k / 64.0},{0.5 + k / 64.0},{-(k / 32.0)}\n")


def tiny_matrix(path, scenario):
    with open(path, "w") as matrix:
        matrix.write(
            "name: runaway\n"
            f"scenarios: [{scenario}]\n"
            "rates_hz: [50]\ntruth_rate_hz: 1000\n"
            "sensors:\n  uniform:\n    noise: {kind: uniform, bound_rad: 0.01}\n"
            "seeds: [1]\n"
            "estimators:\n  - plugin: misbehaves\n    parameters: {mode: 5}\n"
            "limits:\n  timeout_s: 300\n"
            "keep: none\n")


def peak_mib(message):
    found = re.search(r"peak resident ([0-9.]+) MiB", message)
    return float(found.group(1)) if found else None


def measure(name, command, cwd, read_outcome):
    before_kib = mem_available_kib()
    start = time.monotonic()
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        process = subprocess.Popen(command, cwd=cwd, stdout=out, stderr=err, text=True)
        with Sampler(process.pid) as sampler:
            returncode = process.wait()
        out.seek(0)
        err.seek(0)
        done = subprocess.CompletedProcess(command, returncode, out.read(), err.read())
    wall_s = time.monotonic() - start
    status, message = read_outcome(done)
    return {"name": name, "exit": done.returncode, "status": status, "message": message,
            "peak_mib": peak_mib(message), "before_kib": before_kib,
            "minimum_kib": sampler.minimum_kib, "tree_peak_kib": sampler.tree_peak_kib, "samples": sampler.samples, "wall_s": wall_s}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--estbench", required=True)
    parser.add_argument("--plugin-dir", required=True, help="the folder holding misbehaves.so")
    parser.add_argument("--limit-mib", type=int, default=512)
    parser.add_argument("--slack-mib", type=int, default=256)
    parser.add_argument("--check", action="store_true")
    parser.add_argument("--check-available", action="store_true",
                        help="with --check, also fail when MemAvailable fell below the floor (quiet machine only)")
    args = parser.parse_args()
    args.estbench = os.path.abspath(args.estbench)  # the commands run in a scratch folder
    args.plugin_dir = os.path.abspath(args.plugin_dir)
    source_dir = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    scenario = os.path.join(source_dir, "tests", "fixtures", "matrix", "short_toy.yaml")
    limit = str(args.limit_mib)

    with tempfile.TemporaryDirectory(prefix="estbench-memory-") as work:
        os.environ["ESTBENCH_SCAN_CACHE"] = os.path.join(work, "scan-cache")
        env_cache = []  # estbench itself is the sampled root process
        small_log(os.path.join(work, "log.csv"))
        tiny_matrix(os.path.join(work, "runaway.yaml"), scenario)

        def apply_outcome(done):
            status = "out_of_memory" if "out_of_memory" in done.stderr else "not out_of_memory"
            return status, done.stderr.strip()

        def run_outcome(done):
            runs = os.path.join(work, "out", "runs.csv")
            if not os.path.exists(runs):
                return "no runs.csv", done.stderr.strip()
            with open(runs) as table:
                rows = [row for row in csv.DictReader(table) if row["estimator"] == "misbehaves"]
            if not rows:
                return "no misbehaves row", done.stderr.strip()
            return ",".join(sorted({row["status"] for row in rows})), rows[0]["message"]

        results = [
            measure("apply", env_cache + [args.estbench, "apply", "misbehaves", "--plugin-dir", args.plugin_dir,
                              "--set", "mode=5", "--memory-limit", limit, "-i", "log.csv", "-o", "est.csv"],
                    work, apply_outcome),
            measure("run", env_cache + [args.estbench, "run", "runaway.yaml", "-o", "out", "-j", "1",
                              "--memory-limit", limit, "--plugin-dir", args.plugin_dir],
                    work, run_outcome),
        ]

    total_mib = mem_total_kib() / 1024
    print(f"MemTotal {total_mib:.0f} MiB, limit {args.limit_mib} MiB: total - limit = "
          f"{total_mib - args.limit_mib:.0f} MiB; MemAvailable sampled every {SAMPLE_PERIOD_S * 1000:.0f} ms")
    failures, notes = [], []
    for r in results:
        before, minimum = r["before_kib"] / 1024, r["minimum_kib"] / 1024
        floor = before - args.limit_mib
        peak = "?" if r["peak_mib"] is None else f"{r['peak_mib']:.0f}"
        tree = r["tree_peak_kib"] / 1024
        print(f"{r['name']:5}: exit {r['exit']}, status {r['status']}, worker peak resident {peak} MiB, "
              f"estbench's processes together at most {tree:.0f} MiB resident, "
              f"MemAvailable {before:.0f} MiB before, minimum {minimum:.0f} MiB "
              f"(floor: before - limit = {floor:.0f} MiB; {minimum - floor:+.0f} MiB above it), "
              f"{r['samples']} samples in {r['wall_s']:.1f} s")
        if r["status"] != "out_of_memory":
            failures.append(f"{r['name']}: status {r['status']}: {r['message']}")
        if r["peak_mib"] is None or r["peak_mib"] > args.limit_mib:
            failures.append(f"{r['name']}: peak resident {peak} MiB beyond the limit: {r['message']}")
        if tree > args.limit_mib + args.slack_mib:
            failures.append(f"{r['name']}: estbench's processes reached {tree:.0f} MiB resident, beyond "
                            f"the limit {args.limit_mib} MiB plus {args.slack_mib} MiB for the parent")
        if minimum < floor - args.slack_mib:
            (failures if args.check_available else notes).append(f"{r['name']}: MemAvailable fell to {minimum:.0f} MiB, below the floor "
                            f"{floor:.0f} MiB less {args.slack_mib} MiB slack")
    for note in notes:
        print("NOTE " + note + " (other processes share the machine: see estbench's own peak above)")
    for failure in failures:
        print("FAIL " + failure)
    return 1 if args.check and failures else 0


if __name__ == "__main__":
    sys.exit(main())
