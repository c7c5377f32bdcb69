#!/usr/bin/env bash
# Installs the Debian 12 packages activemap needs to build, test and run.
# Idempotent: when every package is already installed it does nothing (no apt-get call).
set -euo pipefail

PACKAGES=(
  # toolchain
  cmake ninja-build g++ make pkg-config git python3
  # core maths, config, CLI, logging, JSON
  libeigen3-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  # headless rendering: EGL surfaceless on Mesa llvmpipe; GLM for the GL-side matrices
  libegl-dev libopengl-dev libgl-dev libgl1-mesa-dri libegl-mesa0 libgbm1 libglm-dev
  # images, meshes, glTF (read in tests, later for the AR models)
  libopencv-dev libopencv-contrib-dev libtinyobjloader-dev libtinygltf-dev
  # the SLAM core: optimisation, the table plane
  libceres-dev libpcl-dev
  # the arm: URDF + KDL kinematics, collision
  liburdfdom-dev liborocos-kdl-dev libfcl-dev
  # physics (the AR world, the grasp world) and the AR window viewer
  libbullet-dev libglfw3-dev
  # recorded and live RGB-D input: ROS 1 bags (rosbag_storage; sensor_msgs for the bag
  # interoperability test), OpenNI2 cameras
  librosbag-storage-dev libsensor-msgs-dev libopenni2-dev
  # the bench in shards on one machine (bench --shard K/N through GNU parallel; its test)
  parallel
  # a rebuild of unchanged sources from the cache (used when present)
  ccache
  # tests and benchmarks; xvfb + xauth for the window viewer under xvfb-run
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth
  # make fuzz: libFuzzer with clang 14
  clang-14 libfuzzer-14-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
