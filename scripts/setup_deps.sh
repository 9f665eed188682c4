#!/usr/bin/env bash
# Installs the Debian packages hairl needs (see README), only those missing.
# Runs apt directly as root, otherwise through sudo, and says what it installs.
set -euo pipefail

packages=(
  catkin ros-message-generation ros-message-runtime
  libroscpp-dev ros-std-msgs libstd-msgs-dev ros-sensor-msgs libsensor-msgs-dev
  ros-geometry-msgs libgeometry-msgs-dev ros-std-srvs libstd-srvs-dev
  ros-rosgraph-msgs libros-rosgraph-msgs-dev
  libtf2-dev libtf2-ros-dev libtf2-eigen-dev libtf2-msgs-dev librosbag-dev librostest-dev
  python3-roslaunch python3-rosmaster rosout python3-rostest rosbash python3-rosbag
  python3-rosservice python3-rostopic python3-rosnode python3-rosparam
  python3-sensor-msgs python3-geometry-msgs python3-std-srvs python3-tf2-msgs
  python3-rosgraph-msgs libvisualization-msgs-dev python3-visualization-msgs
  libeigen3-dev libgtest-dev libyaml-cpp-dev libmujoco-dev libqhull-dev libgl-dev
  libtorch-dev libopenblas0-pthread zlib1g-dev gnuplot-nox
  rviz xvfb ffmpeg libosmesa6-dev
  cmake g++ make clang-format catkin-lint
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "hairl setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "hairl setup: not root and no sudo; install as root: apt-get install ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
