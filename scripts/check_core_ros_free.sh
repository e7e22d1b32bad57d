#!/usr/bin/env bash
# Builds the ROS-free libraries (oneshot_calib_core, oneshot_calib_sim) with plain CMake,
# no catkin, every installed ROS header shadowed by an #error (cmake/core_only/): fails
# when a core or simulation source includes a ROS header, directly or indirectly.
# Usage: scripts/check_core_ros_free.sh [BUILD_DIR]   (default build_ws/core_only)
set -euo pipefail
export PATH=/usr/bin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build_ws/core_only}"
mkdir -p "$(dirname "$BUILD")"
cmake -S "$ROOT/cmake/core_only" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release > "$BUILD.log" 2>&1 ||
  { cat "$BUILD.log"; exit 1; }
grep "ROS headers shadowed" "$BUILD.log"
cmake --build "$BUILD" -j2
echo "core is ROS-free: oneshot_calib_core and oneshot_calib_sim built without ROS headers"
