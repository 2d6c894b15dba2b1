#!/bin/sh
# Installs every Debian package the RATTLE workspace needs. Idempotent: when all packages are
# already present it changes nothing and asks no network. Works as root or through sudo.
# Usage: scripts/setup.sh [--gui]   (--gui adds rviz, which a headless run does not need)
set -eu

PACKAGES="
  build-essential cmake pkg-config git
  ros-base-dev catkin python3-catkin-pkg python3-roslaunch rosbash python3-rostest librostest-dev
  python3-rosmsg python3-rostopic python3-rosnode python3-rosservice python3-rosparam python3-rosbag
  libnodeletlib-dev libnodeletlib-tools libnodelet-dev pluginlib-dev libclass-loader-dev
  libtf2-ros-dev libtf2-eigen-dev libtf2-msgs-dev python3-tf2-ros libtf-conversions-dev librosbag-dev
  libgeometry-msgs-dev libnav-msgs-dev libsensor-msgs-dev libstd-msgs-dev libstd-srvs-dev
  libdiagnostic-msgs-dev libvisualization-msgs-dev libros-rosgraph-msgs-dev
  python3-geometry-msgs python3-nav-msgs python3-sensor-msgs python3-std-msgs python3-std-srvs
  python3-diagnostic-msgs python3-visualization-msgs python3-rosgraph-msgs python3-tf2-msgs
  ros-message-generation ros-message-runtime
  libgtest-dev googletest
  libeigen3-dev libompl-dev libbullet-dev coinor-libipopt-dev liblapack-dev libblas-dev libyaml-cpp-dev
  libopenblas0-serial
  python3-yaml python3-numpy python3-scipy python3-matplotlib python3-nose python3-dask python3-distributed python3-psutil
  catkin-tools catkin-lint clang-format flake8 black
  iproute2 valgrind
"
if [ "${1:-}" = "--gui" ]; then
  PACKAGES="$PACKAGES rviz"
fi

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "setup: all $(echo $PACKAGES | wc -w) Debian packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  SUDO=""
elif command -v sudo >/dev/null 2>&1; then
  SUDO="sudo"
else
  echo "setup: missing packages:$missing" >&2
  echo "setup: run as root or install sudo" >&2
  exit 1
fi

echo "setup: installing$missing"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
# shellcheck disable=SC2086
$SUDO apt-get install -y -q --no-install-recommends $missing
echo "setup: done"
