#!/usr/bin/env bash
# Runs a scenario matrix on a Slurm cluster: one job warms the shared truth cache, a job array
# of N tasks runs one shard each (`estbench run --shard I/N`), and a final job merges the
# shards (`estbench leaderboard`). Every folder must be on a file system all nodes share.
#
#   scripts/slurm_matrix.sh MATRIX.yaml N OUT_DIR [extra sbatch options...]
#
# Shard I writes OUT_DIR/shard-I-of-N; the merged run folder is OUT_DIR/merged. A task that
# fails or is preempted can be rerun with the same command line plus --resume (see
# docs/running-a-matrix.md); the merge exits with status 3 while runs are missing.
# Environment: ESTBENCH (default: build/bin/estbench), CPUS_PER_TASK (default: 2).
set -euo pipefail

if [ "${1:-}" = "--task" ]; then
  # Inside Slurm: --task truth|shard|merge MATRIX N OUT
  step=$2 matrix=$3 n=$4 out=$5
  estbench=${ESTBENCH:-build/bin/estbench}
  case "$step" in
    truth) exec "$estbench" run "$matrix" --truth-only --cache-dir "$out/cache" ;;
    shard)
      i=${SLURM_ARRAY_TASK_ID:?not inside a Slurm job array}
      shard_dir="$out/shard-$i-of-$n"
      resume=()
      [ -f "$shard_dir/plan.csv" ] && resume=(--resume)  # a requeued task finishes its shard
      exec "$estbench" run "$matrix" --shard "$i/$n" -o "$shard_dir" --cache-dir "$out/cache" \
           --jobs "${SLURM_CPUS_PER_TASK:-2}" "${resume[@]}" ;;
    merge)
      shards=()
      for i in $(seq 1 "$n"); do shards+=("$out/shard-$i-of-$n"); done
      exec "$estbench" leaderboard "${shards[@]}" -o "$out/merged" ;;
  esac
  echo "slurm_matrix: unknown step '$step'" >&2
  exit 2
fi

if [ $# -lt 3 ]; then
  sed -n '2,14p' "$0" >&2
  exit 2
fi
matrix=$1 n=$2 out=$3
shift 3
command -v sbatch >/dev/null || { echo "slurm_matrix: sbatch not found (not a Slurm cluster?)" >&2; exit 1; }
mkdir -p "$out/logs"
cpus=${CPUS_PER_TASK:-2}
self=$(realpath "$0")
truth=$(sbatch --parsable "$@" --job-name=estbench-truth --cpus-per-task="$cpus" \
        --output="$out/logs/truth-%j.log" --wrap="'$self' --task truth '$matrix' $n '$out'")
array=$(sbatch --parsable "$@" --job-name=estbench-shard --array="1-$n" --cpus-per-task="$cpus" \
        --dependency="afterok:$truth" --output="$out/logs/shard-%a-%j.log" \
        --wrap="'$self' --task shard '$matrix' $n '$out'")
merge=$(sbatch --parsable "$@" --job-name=estbench-merge --dependency="afterany:$array" \
        --output="$out/logs/merge-%j.log" --wrap="'$self' --task merge '$matrix' $n '$out'")
echo "slurm_matrix: truth job $truth, shard array $array (1-$n), merge job $merge; results in $out/merged"
