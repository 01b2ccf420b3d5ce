#!/usr/bin/env bash
# Usage: out_of_tree_plugin_test.sh CMAKE BUILD_DIR EXAMPLE_SOURCE_DIR
# Installs BUILD_DIR into a temporary prefix, builds the example plugin out of tree against the
# installed SDK, and runs it through the installed estbench. Exits non-zero on any failure.
set -euo pipefail
cmake_command=$1
build_dir=$2
example_dir=$3

scratch=$(mktemp -d "${TMPDIR:-/tmp}/estbench-sdk-test.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/prefix

fail() { echo "FAIL: $*" >&2; exit 1; }

echo "== install into $prefix"
"$cmake_command" --install "$build_dir" --prefix "$prefix" > "$scratch/install.log" ||
  { cat "$scratch/install.log"; fail "cmake --install"; }
[ -f "$prefix/include/estbench/estimator.hpp" ] || fail "estimator.hpp not installed"
[ -f "$prefix/include/estbench/estimator_abi.h" ] || fail "estimator_abi.h not installed"
config=$(find "$prefix" -name estbenchConfig.cmake | head -n 1)
[ -n "$config" ] || fail "estbenchConfig.cmake not installed"
estbench=$prefix/bin/estbench
[ -x "$estbench" ] || fail "estbench not installed"

echo "== configure and build the example against $prefix"
# No package registry and only the temporary prefix: the build tree must not leak in.
"$cmake_command" -S "$example_dir" -B "$scratch/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DCMAKE_INSTALL_PREFIX="$scratch/user-prefix" > "$scratch/configure.log" ||
  { cat "$scratch/configure.log"; fail "configure"; }
found_dir=$(sed -n 's/^estbench_DIR:PATH=//p' "$scratch/build/CMakeCache.txt")
case "$found_dir" in
  "$prefix"/*) ;;
  *) fail "find_package(estbench) found '$found_dir', not the installed package" ;;
esac
"$cmake_command" --build "$scratch/build" > "$scratch/build.log" 2>&1 ||
  { cat "$scratch/build.log"; fail "build"; }
grep -q -- "-fno-gnu-unique" "$scratch/build/CMakeFiles/lowpass_difference.dir/flags.make" ||
  fail "estbench_add_plugin did not add -fno-gnu-unique"

echo "== drop the plugin into a folder"
mkdir "$scratch/drop"
cp "$scratch/build/lowpass_difference.so" "$scratch/drop/"

listing=$("$estbench" plugins --plugin-dir "$scratch/drop")
echo "$listing"
grep -q "^lowpass_difference  1.0.0  ($scratch/drop/lowpass_difference.so)" <<<"$listing" ||
  fail "estbench plugins does not list the dropped plugin"
grep -q -- "--set time_constant_s=0.01 \[s\]" <<<"$listing" || fail "parameter not listed"
grep -q "^finite_difference .*($prefix/" <<<"$listing" ||
  fail "the installed estbench does not find its installed plugins"
env_listing=$(ESTBENCH_PLUGIN_PATH="$scratch/drop" "$estbench" plugins)  # whole: grep -q may close a pipe early
grep -q "^lowpass_difference " <<<"$env_listing" ||
  fail "ESTBENCH_PLUGIN_PATH does not find the dropped plugin"

echo "== apply it to a ramp"
# t = k/8 s, q1 = 0.5 + t, q2 = -3 t: exact binary fractions, so the velocity is exact.
{
  echo "t,q1,q2"
  for k in $(seq 0 16); do
    awk -v k="$k" 'BEGIN { t = k / 8; printf "%.17g,%.17g,%.17g\n", t, 0.5 + t, -3 * t }'
  done
} > "$scratch/ramp.csv"
"$estbench" apply lowpass_difference --plugin-dir "$scratch/drop" -i "$scratch/ramp.csv" \
  -o "$scratch/estimates.csv" --set time_constant_s=0.05
head -n 1 "$scratch/estimates.csv" | grep -qx "t,q1,q2,qd1,qd2,qdd1,qdd2" || fail "header"
[ "$(wc -l < "$scratch/estimates.csv")" -eq 18 ] || fail "expected 17 estimate rows"
# From the second sample on, the velocity is the slope exactly and the acceleration 0.
awk -F, 'NR >= 3 && ($4 != "1" || $5 != "-3") { bad = 1; print "row " NR ": " $0 }
         NR >= 4 && ($6 != "0" || $7 != "0") { bad = 1; print "row " NR ": " $0 }
         END { exit bad }' "$scratch/estimates.csv" || fail "velocity or acceleration not exact"

echo "== install the plugin where the installed estbench looks by default"
"$cmake_command" --install "$scratch/build" --prefix "$scratch/unused" > /dev/null
installed=$(find "$prefix" -name lowpass_difference.so)
[ -n "$installed" ] || fail "install(TARGETS ... DESTINATION \${ESTBENCH_PLUGIN_INSTALL_DIR})"
"$estbench" plugins | grep -q "^lowpass_difference  1.0.0  ($installed)" ||
  fail "the installed plugin is not found without --plugin-dir"
echo "PASS"
