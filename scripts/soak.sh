#!/usr/bin/env bash
# The soak (docs/benchmarks.md, "Soak"): both board detectors, the calibrator and the
# rectifier, a node each (launch/soak.launch), on a 10 Hz rendered stereo bag played in
# a loop for SECONDS; scripts/soak_monitor.py counts frames and outputs, measures the
# latencies and samples every node's memory, CPU time and page faults, then prints the
# table and writes OUT_DIR/soak.md, OUT_DIR/soak.csv and OUT_DIR/samples.csv.
# Usage: scripts/soak.sh [SECONDS (600)] [OUT_DIR (out/soak)]
# Environment: SOAK_WARMUP_S (not counted at the start; default a quarter of SECONDS, at
# most 30), SOAK_CALIBRATE_PERIOD_S (a ~calibrate call every; default 30), SOAK_SEEDS
# (the scenes one after the other in the bag, 10 frames each; default "1 2 3"),
# SOAK_MAX_FRAMES (the calibrator's ~max_frames; default 5), SOAK_DEVEL (the catkin
# devel space; default build_ws/devel).
# Needs the nodes and synth_scene built (scripts/build.sh). Runs its own master on a
# free port, so it does not meet another master on the machine. Exit code: the monitor's
# (0 measured, 3 a node died, 2 a node never came up).
set -euo pipefail
export PATH=/usr/bin:$PATH
ROOT="$(cd -P "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DURATION_S="${1:-600}"
OUT="$(mkdir -p "${2:-$ROOT/out/soak}" && cd "${2:-$ROOT/out/soak}" && pwd)"
WARMUP_S="${SOAK_WARMUP_S:-$(( DURATION_S / 4 < 30 ? DURATION_S / 4 : 30 ))}"
DEVEL="${SOAK_DEVEL:-$ROOT/build_ws/devel}"
set +u; source "$DEVEL/setup.bash"; set -u
TOOLS="$DEVEL/lib/oneshot_calib"

bags=() renders=()
for seed in ${SOAK_SEEDS:-1 2 3}; do
  "$TOOLS/synth_scene" --out "$OUT/scene_$seed" --seed "$seed" --supersampling 4 --bag --bag-frames 10 > /dev/null &
  renders+=($!)
  bags+=("$OUT/scene_$seed/scene.bag")
done
for pid in "${renders[@]}"; do wait "$pid"; done
/usr/bin/python3 "$ROOT/scripts/concat_bags.py" "$OUT/soak.bag" 0.1 "${bags[@]}"
rm -rf "$OUT"/scene_*

PORT="$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')"
export ROS_MASTER_URI="http://localhost:$PORT" ROS_HOSTNAME=localhost ROS_HOME="$OUT/ros_home"
roslaunch -p "$PORT" oneshot_calib soak.launch bag:="$OUT/soak.bag" max_frames:="${SOAK_MAX_FRAMES:-5}" \
  > "$OUT/launch.log" 2>&1 &
LAUNCH_PID=$!
stop_launch() {
  kill -INT "$LAUNCH_PID" 2> /dev/null || return 0
  for _ in $(seq 30); do kill -0 "$LAUNCH_PID" 2> /dev/null || return 0; sleep 0.5; done
  kill -TERM "$LAUNCH_PID" 2> /dev/null || true
}
trap 'stop_launch; rm -f "$OUT/soak.bag"' EXIT
status=0
# The monitor keeps its freed memory like the nodes (node_main.h) and the player
# (soak.launch): it receives every raw and rectified image.
MALLOC_MMAP_THRESHOLD_=33554432 MALLOC_TRIM_THRESHOLD_=268435456 /usr/bin/python3 "$ROOT/scripts/soak_monitor.py" --duration-s "$DURATION_S" --warmup-s "$WARMUP_S" \
  --calibrate-period-s "${SOAK_CALIBRATE_PERIOD_S:-30}" --out "$OUT" || status=$?
exit "$status"
