#!/usr/bin/env bash
# Builds oneshot_calib in the catkin workspace build_ws/ inside the repository (Release).
# Usage: scripts/build.sh [extra catkin_make arguments, e.g. tests]
set -euo pipefail
export PATH=/usr/bin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mkdir -p "$ROOT/build_ws/src"
[ -L "$ROOT/build_ws/src/oneshot_calib" ] || ln -sfn "$ROOT" "$ROOT/build_ws/src/oneshot_calib"
cd "$ROOT/build_ws"
set +u; source /opt/ros/*/setup.bash 2>/dev/null || true; set -u
catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -j2 "$@"
