#!/usr/bin/env bash
# Kill test of calibrate's output folder (docs/robustness.md, "Kill test"): TRIALS times
# (default 50) calibrate writes a new calibration over an old one and is killed with
# SIGKILL at a random moment of the write (ONESHOT_CALIB_WRITE_DELAY_MS stretches the
# write to about 140 ms); after each kill the folder must show one complete calibration,
# the old or the new one. Then the fixed fault points (ONESHOT_CALIB_FAULT_AFTER_FILES).
# Needs the test binary: scripts/build.sh tools_test_calibrate_kill_cli.
# Usage: scripts/kill_test.sh [TRIALS] [SEED]  (about 6 s per trial on a loaded 2-core machine)
set -euo pipefail
export PATH=/usr/bin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TEST="$ROOT/build_ws/devel/lib/oneshot_calib/tools_test_calibrate_kill_cli"
[ -x "$TEST" ] || { echo "kill_test: $TEST missing: run scripts/build.sh tools_test_calibrate_kill_cli" >&2; exit 2; }
cd "$ROOT"
ONESHOT_KILL_TRIALS="${1:-50}" ONESHOT_KILL_SEED="${2:-$RANDOM}" "$TEST" --gtest_brief=1
