#!/usr/bin/env bash
# A real Slurm run of scripts/slurm_matrix.sh: starts munged (a key made here) and a one-node
# Slurm cluster (slurmctld + slurmd, on 127.0.0.1 only, on free ports, every state, spool and
# log file in a scratch folder), submits a small matrix as the script does (truth job, shard
# array, merge job), waits for the merge (bounded), and checks that the merged leaderboard.csv
# and runs.csv equal those of one whole `estbench run` of the same matrix in every column but
# the CPU-timing ones (ns_*). Stops every daemon it started, whatever happens, and prints its
# wall time.
#
#   tests/slurm/test_slurm_matrix.sh ESTBENCH_BINARY [MATRIX.yaml [SHARDS]]
#
# Exit status: 0 passed, 1 failed, 77 skipped: Slurm or munge is not installed, or their
# daemons cannot start here (the line printed says which, and the daemon's log follows).
set -euo pipefail

started=$(date +%s.%N)
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
estbench=$(realpath "${1:?usage: $0 ESTBENCH_BINARY [MATRIX.yaml [SHARDS]]}")
matrix=$(realpath "${2:-$source_dir/tests/fixtures/matrix/tiny_matrix.yaml}")
shards=${3:-3}
wait_limit_s=${SLURM_TEST_WAIT_S:-240}
SKIP=77

say() { echo "slurm_test: $*"; }
skip() { echo "SKIPPED: $*"; exit $SKIP; }
fail() { echo "slurm_test: FAILED: $*"; exit 1; }

for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol; do
  command -v "$tool" >/dev/null || skip "'$tool' not found: install Debian's slurm-wlm and munge"
done
[ -x "$estbench" ] || fail "$estbench is not an executable"

scratch=$(mktemp -d /tmp/estbench_slurm_XXXXXX)
chmod 700 "$scratch"
pids=()
cleanup() {
  status=$?
  # Our daemons only, by the ids we started them with; then their scratch folder.
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ "$status" -ne 0 ] && [ "$status" -ne $SKIP ]; then
    for log in "$scratch"/*.log "$scratch"/out/logs/*.log; do
      [ -f "$log" ] && { echo "--- $log (last lines)"; tail -n 15 "$log"; }
    done
  fi
  rm -rf "$scratch"
  say "wall time $(awk -v a="$started" -v b="$(date +%s.%N)" 'BEGIN{printf "%.1f", b-a}') s"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# Two free TCP ports on the loopback (the kernel picks them; closed again before use).
read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
sockets = [socket.socket() for _ in range(2)]
for s in sockets: s.bind(("127.0.0.1", 0))
print(*(s.getsockname()[1] for s in sockets))')

# munge: a fresh key, its socket in the scratch folder.
mkdir -m 711 "$scratch/munge"
mungekey --create --keyfile="$scratch/munge/munge.key" --bits=1024 >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$scratch/munge/munge.key" bs=128 count=1 status=none
chmod 400 "$scratch/munge/munge.key"
munge_socket=$scratch/munge/munge.socket
munged --foreground --force --key-file="$scratch/munge/munge.key" --socket="$munge_socket" \
  --pid-file="$scratch/munge/munged.pid" --log-file="$scratch/munged.log" \
  --seed-file="$scratch/munge/munged.seed" > "$scratch/munged.out.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$munge_socket" ] && break; sleep 0.1; done
if ! [ -S "$munge_socket" ]; then
  cat "$scratch/munged.out.log" "$scratch/munged.log" 2>/dev/null | tail -n 5
  skip "munged did not start (no socket $munge_socket after 5 s)"
fi

# One controller and one node, both this host on 127.0.0.1.
host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$scratch/state" "$scratch/spool"
export SLURM_CONF=$scratch/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=estbenchtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/slurmctld.log
SlurmdLogFile=$scratch/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MailProg=/bin/true
InactiveLimit=0
KillWait=5
MinJobAge=300
NodeName=estbenchnode NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=100 State=UNKNOWN
PartitionName=estbench Nodes=estbenchnode Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -D -i -f "$SLURM_CONF" > "$scratch/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -N estbenchnode -f "$SLURM_CONF" > "$scratch/slurmd.out.log" 2>&1 &
pids+=($!)

# The node must register and be idle.
state=""
for _ in $(seq 60); do
  state=$(sinfo -h -n estbenchnode -o %t 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  for pid in "${pids[@]}"; do
    kill -0 "$pid" 2>/dev/null || { tail -n 5 "$scratch"/slurm*.log 2>/dev/null;
                                    skip "a Slurm daemon exited at start (logs above)"; }
  done
  sleep 0.5
done
if [ "$state" != "idle" ]; then
  tail -n 8 "$scratch/slurmctld.log" "$scratch/slurmd.log" 2>/dev/null
  skip "the Slurm node did not become idle within 30 s (state '${state:-none}')"
fi
say "cluster up: slurmctld on 127.0.0.1:$ctld_port, slurmd on :$slurmd_port, $cpus CPUs," \
    "after $(awk -v a="$started" -v b="$(date +%s.%N)" 'BEGIN{printf "%.1f", b-a}') s"

# Submit as a user would; one CPU per task so that two shards run at once on two cores.
out=$scratch/out
submitted=$(date +%s.%N)
submit_output=$(cd "$scratch" && ESTBENCH=$estbench CPUS_PER_TASK=1 \
                "$source_dir/scripts/slurm_matrix.sh" "$matrix" "$shards" "$out")
echo "$submit_output"
merge_job=$(sed -n 's/.*merge job \([0-9]*\).*/\1/p' <<< "$submit_output")
[ -n "$merge_job" ] || fail "slurm_matrix.sh printed no merge job id"

job_state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p'; }
deadline=$(( $(date +%s) + wait_limit_s ))
while :; do
  merge_state=$(job_state "$merge_job")
  case "$merge_state" in
    COMPLETED) break ;;
    FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE)
      squeue -a 2>/dev/null || true
      fail "merge job $merge_job ended $merge_state" ;;
  esac
  if [ "$(date +%s)" -ge "$deadline" ]; then
    squeue -a -o '%i %j %T %r' 2>/dev/null || true
    fail "merge job $merge_job not done within $wait_limit_s s (state '${merge_state:-unknown}')"
  fi
  sleep 1
done
say "truth, $shards shard tasks and the merge ran in" \
    "$(awk -v a="$submitted" -v b="$(date +%s.%N)" 'BEGIN{printf "%.1f", b-a}') s after submission"
for i in $(seq 1 "$shards"); do
  [ -f "$out/shard-$i-of-$shards/runs.csv" ] || fail "shard $i wrote no runs.csv"
done

# The same matrix as one whole run, and the comparison without the CPU-timing columns.
"$estbench" run "$matrix" -o "$scratch/whole" --jobs 2 > "$scratch/whole.log" 2>&1 ||
  fail "the whole run failed: $(tail -n 3 "$scratch/whole.log")"
/usr/bin/python3 "$here/compare_without_timing.py" "$out/merged" "$scratch/whole" \
  leaderboard.csv runs.csv || fail "the merged shards differ from the whole run"
say "passed"
