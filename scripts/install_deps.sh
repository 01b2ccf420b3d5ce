#!/usr/bin/env bash
# Installs every Debian package estbench needs, when it is missing. Safe to run again.
set -euo pipefail

packages=(
  build-essential cmake git pkg-config
  libsimbody-dev          # multibody dynamics: the ground-truth simulation
  libeigen3-dev           # linear algebra in estimators and scoring
  libboost-dev libboost-filesystem-dev  # Boost.DLL plugin loading
  libspdlog-dev           # logging
  libfccp-dev             # Fast C++ CSV Parser: reading logs
  libyaml-cpp-dev         # scenario and matrix files
  libcli11-dev            # command line
  liburdfdom-dev          # robot description (URDF)
  libtbb-dev              # parallel loops
  libnlopt-dev libnlopt-cxx-dev  # NLopt: the derivative-free searches of `estbench tune`
  libssl-dev              # SHA-256 (OpenSSL libcrypto): run ids, file hashes, truth cache keys
  libgtest-dev            # tests
  libbenchmark-dev        # CPU cost benchmarks
  clang-14 libfuzzer-14-dev  # fuzz/: libFuzzer targets with ASan + UBSan (scripts/fuzz.sh)
  python3 python3-matplotlib python3-numpy  # figures and report
  librosbag-dev libsensor-msgs-dev  # ROS 1 bags as `estbench apply` input (rosbag_storage, JointState)
  python3-rosbag python3-sensor-msgs python3-std-msgs  # the ROS bag tests write test bags with them
  python3-rostopic        # `rostopic echo -p -b`: the bag test's independent rostopic CSV
  slurm-wlm munge         # the Slurm test starts a one-node cluster on the loopback
  chromium python3-websocket  # the leaderboard page's test drives headless Chromium (DevTools)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
