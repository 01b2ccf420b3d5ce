#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (ASan + UBSan) into build/fuzz and runs each
# for N executions on a copy of its seed corpus (fuzz/corpus/<target>/), printing per target
# the executions done, the time taken and the outcome. A crash, sanitizer report, leak or
# timeout makes the script fail and leaves the reproducer in build/fuzz/findings/<target>/.
#
# Usage: scripts/fuzz.sh [-n RUNS] [-j JOBS] [-t MAX_SECONDS] [--build-only | --no-build] [TARGET...]
#   -n RUNS         executions per target (default 100000)
#   -j JOBS         run each target as JOBS libFuzzer jobs sharing one corpus, RUNS/JOBS each
#                   (default 1); the executions printed are the jobs' sum
#   -t MAX_SECONDS  stop each target after this many seconds whatever RUNS (default: none)
#   --no-build      run the targets as built (ctest builds once, then runs targets in parallel)
#   TARGET          fuzz_plain_csv fuzz_rostopic_csv fuzz_matrix_yaml fuzz_sensor_yaml
#                   fuzz_scenario_yaml fuzz_urdf (default: all)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=100000
jobs=1
max_time=0
build_only=0
no_build=0
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    -n) runs="$2"; shift 2 ;;
    -j) jobs="$2"; shift 2 ;;
    -t) max_time="$2"; shift 2 ;;
    --build-only) build_only=1; shift ;;
    --no-build) no_build=1; shift ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) targets+=("$1"); shift ;;
  esac
done
all=(fuzz_plain_csv fuzz_rostopic_csv fuzz_matrix_yaml fuzz_sensor_yaml fuzz_scenario_yaml fuzz_urdf)
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")

cc=$(command -v clang-14 || command -v clang)
cxx=$(command -v clang++-14 || command -v clang++)
build="${ESTBENCH_FUZZ_BUILD:-build/fuzz}"  # ctest points it into its own build tree
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
if [ "$no_build" -eq 0 ]; then
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S fuzz -B "$build" -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" "${launcher[@]}" > /dev/null
  fi
  cmake --build "$build" -j"$(nproc 2>/dev/null || echo 2)" --target "${targets[@]}" > "$build/build.log" 2>&1 ||
    { tail -30 "$build/build.log"; exit 1; }
fi
[ "$build_only" -eq 1 ] && exit 0
build=$(realpath "$build")

status=0
for target in "${targets[@]}"; do
  # Absolute paths: the fuzzer runs in a folder of its own (where jobs write their logs).
  work=$(realpath -m "${ESTBENCH_FUZZ_WORK:-$build/work}/$target")  # ctest's smoke runs use their own
  findings=$(realpath -m "${ESTBENCH_FUZZ_WORK:-$build}/findings/$target")
  log=$(realpath -m "${ESTBENCH_FUZZ_WORK:-$build}/$target.log")
  rm -rf "$work"
  mkdir -p "$work" "$findings"
  cp -r "fuzz/corpus/$target/." "$work/"
  start=$(date +%s.%N)
  # A hang is an input taking 10 s; the scenario target's seeds solve inverse kinematics on the
  # Simbody model (seconds under ASan on a loaded machine), so it gets 60 s.
  timeout=10
  [ "$target" = fuzz_scenario_yaml ] && timeout=60
  args=(-runs="$((runs / jobs))" -timeout="$timeout" -rss_limit_mb=2048 -artifact_prefix="$findings/" -print_final_stats=1)
  [ "$max_time" != 0 ] && args+=(-max_total_time="$max_time")
  # The scenario reader's cost per input spans 1 ms to 0.6 s (inverse kinematics with restarts,
  # peaks sampled at 1 kHz over long motions), and its corpus drifts toward the slow inputs:
  # libFuzzer's entropic schedule then weighs each input's energy by its speed (up to 30x).
  [ "$target" = fuzz_scenario_yaml ] && args+=(-entropic_scale_per_exec_time=1)
  # With jobs, libFuzzer writes each job's log to fuzz-<job>.log in the working folder and
  # copies each into its own output when the job ends.
  [ "$jobs" -gt 1 ] && args+=(-jobs="$jobs" -workers="$jobs")
  logs="$log.jobs"
  rm -rf "$logs"
  mkdir -p "$logs"
  if (cd "$logs" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
       "$build/$target" "${args[@]}" "$work") > "$log" 2>&1; then
    outcome="0 crashes"
  else
    outcome="FAILED (see $log and $findings/)"
    tail -n 40 "$log"
    status=1
  fi
  end=$(date +%s.%N)
  executions=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' |
               awk '{ sum += $1 } END { print NR ? sum : "?" }')
  printf '%-20s %12s executions in %8.1f s: %s\n' "$target" "$executions" "$(awk "BEGIN { print $end - $start }")" "$outcome"
done
exit $status
