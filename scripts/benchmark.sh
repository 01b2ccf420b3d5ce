#!/usr/bin/env bash
# Builds the Google Benchmark targets and runs each one, writing its results as JSON.
#
#   scripts/benchmark.sh [-o OUT_DIR] [NAME...] [-- BENCHMARK_FLAGS...]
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
while [[ $# -gt 0 ]]; do
  case "$1" in
    -o) out_dir=$2; shift 2 ;;
    --) shift; flags=("$@"); break ;;
    *) names+=("$1"); shift ;;
  esac
done
out_dir=${out_dir:-$build/benchmarks}
jobs=$(nproc 2>/dev/null || echo 2)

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
