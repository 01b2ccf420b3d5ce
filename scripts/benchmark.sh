#!/usr/bin/env bash
# Builds the Google Benchmark targets and runs each one, writing its results as JSON.
#
#   scripts/benchmark.sh [-o OUT_DIR] [NAME...] [-- BENCHMARK_FLAGS...]
#   scripts/benchmark.sh --summary [--matrix] [-o OUT_DIR]
#
# --summary: issue 12's speed figures beside their targets (scripts/benchmark_summary.py): the
# truth at 10 kHz (`estbench simulate scenarios/pick_and_place.yaml --rate 10000`, x real
# time), best-fit FOAW's worst-case ns per window step at caps 16, 64, 256 and the Kalman
# filter's ns per joint-sample (estimator_benchmarks); with --matrix also the wall and CPU time
# of `estbench run scenarios/speed_matrix.yaml` into a fresh folder (about a minute of both
# cores: run it on an idle machine).
#
# NAME: benchmark executables to build and run (e.g. estimator_benchmarks,
# simulation_benchmarks); default: build
# everything and run every executable in <build>/bin/benchmarks. Results: OUT_DIR/NAME.json
# (default OUT_DIR: <build>/benchmarks). Flags after -- go to every benchmark, e.g.
# -- --benchmark_repetitions=5 --benchmark_filter=kalman. The build folder is ./build, or
# $ESTBENCH_BUILD_DIR.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${ESTBENCH_BUILD_DIR:-build}
out_dir=""
names=()
flags=()
summary=0
matrix=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    -o) out_dir=$2; shift 2 ;;
    --summary) summary=1; shift ;;
    --matrix) matrix=1; shift ;;
    --) shift; flags=("$@"); break ;;
    *) names+=("$1"); shift ;;
  esac
done
out_dir=${out_dir:-$build/benchmarks}
jobs=$(nproc 2>/dev/null || echo 2)

if [[ $summary -eq 1 ]]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j"$jobs" --target estbench estimator_benchmarks finite_difference \
    kalman foaw_endfit foaw_bestfit
  mkdir -p "$out_dir"
  echo "host: $(uname -n), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores; load: $(cut -d' ' -f1-3 /proc/loadavg)"
  "$build/bin/benchmarks/estimator_benchmarks" \
    --benchmark_filter='^(update/kalman/|worst_case(_curved)?/foaw_bestfit(_anchored)?/cap)' \
    --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_out="$out_dir/estimator_benchmarks.json" --benchmark_out_format=json "${flags[@]}"
  truth_log=$("$build/bin/estbench" simulate scenarios/pick_and_place.yaml --rate 10000 \
    -o "$out_dir/pick_and_place_truth.csv" 2>&1)
  echo "$truth_log"
  truth_x=$(sed -n 's/.*(\([0-9.]*\)x real time).*/\1/p' <<<"$truth_log" | head -1)
  summary_args=(--estimators "$out_dir/estimator_benchmarks.json" --truth-x "$truth_x")
  if [[ $matrix -eq 1 ]]; then
    run_dir=$(mktemp -d "${TMPDIR:-/tmp}/estbench-speed-run.XXXXXX")
    rmdir "$run_dir"
    TIMEFORMAT='%R %U %S'
    timing=$( { time "$build/bin/estbench" run scenarios/speed_matrix.yaml -o "$run_dir" \
      >"$out_dir/speed_matrix.log" 2>&1; } 2>&1 | tail -1)
    read -r wall user sys <<<"$timing"
    summary_args+=(--matrix-wall-s "$wall" --matrix-cpu-s "$(python3 -c "print($user + $sys)")")
    echo "speed matrix results: $run_dir"
  fi
  python3 scripts/benchmark_summary.py "${summary_args[@]}" --load "$(cut -d' ' -f1-3 /proc/loadavg)"
  exit 0
fi

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
if [[ ${#names[@]} -gt 0 ]]; then
  cmake --build "$build" -j"$jobs" --target "${names[@]}"
else
  cmake --build "$build" -j"$jobs"
  for exe in "$build"/bin/benchmarks/*; do
    [[ -x $exe && -f $exe ]] && names+=("$(basename "$exe")")
  done
fi
if [[ ${#names[@]} -eq 0 ]]; then
  echo "benchmark.sh: no benchmark executables in $build/bin/benchmarks" >&2
  exit 1
fi

mkdir -p "$out_dir"
echo "host: $(uname -n), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
for name in "${names[@]}"; do
  exe=$build/bin/benchmarks/$name
  if [[ ! -x $exe ]]; then
    echo "benchmark.sh: $exe not found (is $name a benchmark target?)" >&2
    exit 1
  fi
  echo "== $name -> $out_dir/$name.json"
  "$exe" --benchmark_out="$out_dir/$name.json" --benchmark_out_format=json "${flags[@]}"
done
