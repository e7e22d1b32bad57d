#!/usr/bin/env bash
# Installs the dependencies, builds oneshot_calib with its tests and runs them all
# (gtests on the core, rostests on the nodes and tools), after checking that the core
# builds without ROS headers (scripts/check_core_ros_free.sh). Ends with catkin_test_results
# and a line "N passed, N failed"; exits non-zero when a test failed or none ran.
# Usage: scripts/test.sh
set -euo pipefail
export PATH=/usr/bin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RESULTS="$ROOT/build_ws/build/test_results"

"$ROOT/scripts/install_deps.sh"
# The ROS-free rule of the core, enforced: the core built with every ROS header poisoned.
"$ROOT/scripts/check_core_ros_free.sh"
"$ROOT/scripts/build.sh"
"$ROOT/scripts/build.sh" tests
# Results of tests that no longer exist must not count.
rm -rf "$RESULTS"
# catkin_make run_tests exits 0 even when tests fail: the verdict comes from the results.
"$ROOT/scripts/build.sh" run_tests -j1 || echo "catkin_make run_tests failed (exit $?)" >&2

status=0
catkin_test_results "$RESULTS" || status=1
"$ROOT/scripts/count_test_results.py" "$RESULTS" || status=1
exit $status
