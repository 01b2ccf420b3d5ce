#!/usr/bin/env bash
# Runs a scenario matrix as N shards with GNU parallel, on this machine or, with
# PARALLEL_ARGS="--sshloginfile hosts.txt" (and OUT_DIR on a file system they share), on
# several; then merges the shards into one run folder.
#
#   scripts/parallel_matrix.sh MATRIX.yaml N OUT_DIR
#
# Shard I writes OUT_DIR/shard-I-of-N (resumed when it already holds a run); the merged folder
# is OUT_DIR/merged. Environment: ESTBENCH (default: build/bin/estbench, resolved to an
# absolute path), JOBS_PER_SHARD (worker processes per shard, default 1), PARALLEL_JOBS
# (shards at once per host, default: its CPU count / JOBS_PER_SHARD).
set -euo pipefail

if [ $# -ne 3 ]; then
  sed -n '2,11p' "$0" >&2
  exit 2
fi
matrix=$(realpath "$1") n=$2 out=$(realpath -m "$3")
estbench=$(realpath "${ESTBENCH:-build/bin/estbench}")
command -v parallel >/dev/null || { echo "parallel_matrix: GNU parallel not found (apt-get install parallel)" >&2; exit 1; }
per_shard=${JOBS_PER_SHARD:-1}
at_once=${PARALLEL_JOBS:-$(( $(nproc) / per_shard > 0 ? $(nproc) / per_shard : 1 ))}
mkdir -p "$out"

# The truth once, before the shards, so that they do not all simulate it.
"$estbench" run "$matrix" --truth-only --cache-dir "$out/cache"

# shellcheck disable=SC2086  # PARALLEL_ARGS is a list of options
parallel ${PARALLEL_ARGS:-} --jobs "$at_once" --halt never --line-buffer --tag \
  "d='$out/shard-{}-of-$n'; r=; [ -f \"\$d/plan.csv\" ] && r=--resume; \
   '$estbench' run '$matrix' --shard {}/$n -o \"\$d\" --cache-dir '$out/cache' --jobs $per_shard \$r" \
  ::: $(seq 1 "$n") || true   # a failed shard shows up as missing runs in the merge

shards=()
for i in $(seq 1 "$n"); do shards+=("$out/shard-$i-of-$n"); done
exec "$estbench" leaderboard "${shards[@]}" -o "$out/merged"
