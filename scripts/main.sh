#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the default scenario matrix from scratch
# (truth included) into results/default, and draws its figures and report.
# To finish an interrupted run without starting over:
#   build/bin/estbench run scenarios/default_matrix.yaml -o results/default --resume
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh

out=results/default
# A fresh run: the previous run's state (per-run results, plan, kept estimates, truth cache)
# goes; the committed tables are rewritten by the run.
rm -rf "$out/runs" "$out/estimates" "$out/truth" "$out/cache" "$out/tuning" \
       "$out/plan.csv" "$out/shard.txt" "$out/matrix.yaml"
start=$(date +%s)
build/bin/estbench run scenarios/default_matrix.yaml -o "$out"
echo "main: default matrix done in $(( $(date +%s) - start )) s (truth included)"
# Every estimator tuned per rate and sensor on training seeds, scored on held-out seeds and
# left-out scenarios (docs/tuning.md); reuses the run's truth cache.
rm -rf "$out/tuning"
start=$(date +%s)
build/bin/estbench tune scenarios/default_matrix.yaml -o "$out"
echo "main: tuning done in $(( $(date +%s) - start )) s"

# Each plugin's Google Benchmark figure, for the report beside the per-run CPU cost.
build/bin/benchmarks/estimator_benchmarks --benchmark_min_time=0.2 \
  --benchmark_out="$out/benchmarks.json" --benchmark_out_format=json > /dev/null

if [ -f scripts/plot_results.py ]; then
  # Debian's python3, which has python3-matplotlib and python3-numpy (a PATH python may not).
  /usr/bin/python3 scripts/plot_results.py "$out"
fi
# The static leaderboard page, results/default/index.html (tables, figures, provenance).
/usr/bin/python3 scripts/leaderboard_page.py "$out"
