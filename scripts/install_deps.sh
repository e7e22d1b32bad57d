#!/usr/bin/env bash
# Installs the Debian packages oneshot_calib needs (idempotent).
set -euo pipefail
export PATH=/usr/bin:$PATH
PACKAGES=(
  build-essential cmake catkin python3-catkin-pkg python3-rospkg
  ros-core-dev ros-message-generation ros-message-runtime
  libcv-bridge-dev libimage-transport-dev libtf2-ros-dev libtf2-geometry-msgs-dev
  libcamera-calibration-parsers-dev librosbag-dev python3-rosbag python3-rostest
  libmessage-filters-dev libnodeletlib-dev libnodeletlib-tools pluginlib-dev
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  libstd-srvs-dev libsensor-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev libnav-msgs-dev
  libceres-dev libopencv-dev libeigen3-dev libgtest-dev rosbash python3-roslaunch
  python3-rospy python3-rosnode python3-std-srvs
  slurm-wlm munge  # test_sensitivity_cli runs a local Slurm cluster (scripts/slurm_local_cluster.sh)
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi
