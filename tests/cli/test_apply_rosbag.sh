#!/usr/bin/env bash
# `estbench apply` on a ROS 1 bag made here (tests/cli/make_test_bag.py, python3-rosbag) gives
# the same estimates, byte for byte, as on the CSV that ROS's own `rostopic echo -p -b` writes
# from the same bag: the bag reader and the rostopic CSV reader agree on times (header stamps),
# positions and gaps (seq jumps). Also: the default topic is the bag's one JointState topic,
# and with two the error lists them.
#
#   tests/cli/test_apply_rosbag.sh ESTBENCH_BINARY
#
# Exit status 0 passed, 1 failed, 77 skipped (python3-rosbag or rostopic missing).
set -euo pipefail
estbench=$(realpath "${1:?usage: $0 ESTBENCH_BINARY}")
here=$(cd "$(dirname "$0")" && pwd)
python=/usr/bin/python3
fail() { echo "apply_rosbag: FAILED: $*"; exit 1; }

$python -c 'import rosbag, sensor_msgs.msg, std_msgs.msg' 2>/dev/null ||
  { echo "SKIPPED: python3-rosbag, python3-sensor-msgs or python3-std-msgs is missing"; exit 77; }
command -v rostopic >/dev/null ||
  { echo "SKIPPED: rostopic (Debian's python3-rostopic) is missing"; exit 77; }

scratch=$(mktemp -d /tmp/estbench_apply_rosbag_XXXXXX)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"

$python "$here/make_test_bag.py" test.bag
rostopic echo -p -b test.bag /joint_states > joint_states.csv
rows=$(($(wc -l < joint_states.csv) - 1))
[ "$rows" -eq 120 ] || fail "rostopic wrote $rows rows, expected 120"
echo "apply_rosbag: rostopic echo -p -b wrote $rows rows of /joint_states"

settings=(--noise-bound 0.01 --set q=0.01)
"$estbench" apply kalman -i test.bag --topic /joint_states -o from_bag.csv "${settings[@]}"
"$estbench" apply kalman -i joint_states.csv -o from_csv.csv "${settings[@]}"
cmp from_bag.csv from_csv.csv || fail "the estimates from the bag and from its rostopic CSV differ"
lines=$(wc -l < from_bag.csv)
echo "apply_rosbag: kalman estimates from the bag and from the rostopic CSV are identical ($lines lines)"

# The gaps are seen: 120 samples over 123 periods (119 steps, 4 messages lost).
last_t=$(tail -n 1 from_bag.csv | cut -d, -f1)
[ "$last_t" = "2.46" ] || fail "last sample time $last_t s, expected 2.46 (119 steps + 4 lost)"

# Two JointState topics and no --topic: an error that lists both; one topic: found by itself.
if "$estbench" apply kalman -i test.bag -o none.csv "${settings[@]}" 2> two_topics.err; then
  fail "no error without --topic on a bag with two JointState topics"
fi
grep -q "choose one with --topic: /gripper/joint_states, 60 messages, /joint_states, 120 messages" \
  two_topics.err || fail "unexpected message: $(cat two_topics.err)"
[ ! -e none.csv ] || fail "an output file was written despite the error"
$python "$here/make_test_bag.py" one_topic.bag --one-joint-state-topic
"$estbench" apply kalman -i one_topic.bag -o default_topic.csv "${settings[@]}"
cmp default_topic.csv from_bag.csv || fail "the default topic gave other estimates"
"$estbench" apply kalman -i test.bag --topic /joint_states --joints j2n6s300_joint_3,j2n6s300_joint_1 \
  -o two_joints.csv "${settings[@]}"
[ "$(head -n 1 two_joints.csv | cut -d, -f1-8)" = "t,q1,q2,qd1,qd2,qdd1,qdd2,qd1_var" ] ||
  fail "--joints: header $(head -n 1 two_joints.csv), expected two joints"
# Joint 3 of the bag is q1 there: its positions equal column q3 of the six-joint estimates.
[ "$(cut -d, -f2 two_joints.csv | tail -n +2)" = "$(cut -d, -f4 from_bag.csv | tail -n +2)" ] ||
  fail "--joints j2n6s300_joint_3,...: q1 is not the bag's third joint"
echo "apply_rosbag: passed"
