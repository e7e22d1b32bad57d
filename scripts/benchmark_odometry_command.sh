#!/usr/bin/env bash
# The cost of refine_calibration --odometry-command's rectified images per candidate
# (docs/benchmarks.md, "Grid search", --odometry-command): a 300 m drive of FRAMES frames
# (the rendered one-shot scene's pair repeated: rectification and PNG costs depend on the
# size and the texture, not on the motion), the fake odometry program of the tests
# (build it with scripts/build.sh fake_odometry) as the command. Run 1 rectifies every
# candidate's images; run 2 uses another template (other inputs: every candidate is
# evaluated again) on the same cache, so the images are reused: the difference is the
# images' cost. Usage: scripts/benchmark_odometry_command.sh DIR
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
B="$ROOT/build_ws/devel/lib/oneshot_calib"
D="${1:?usage: $0 DIR}"
FRAMES=${FRAMES:-273}  # 300 m at ~1.1 m a frame (KITTI's 10 Hz at 40 km/h)
mkdir -p "$D"
[ -f "$D/scene/left.png" ] || "$B/synth_scene" --out "$D/scene" --seed 5 > /dev/null
if [ ! -f "$D/drive/poses.txt" ]; then
  mkdir -p "$D/drive/image_00/data" "$D/drive/image_01/data"
  : > "$D/drive/poses.txt.partial"
  for k in $(seq 0 $((FRAMES - 1))); do
    n=$(printf %010d "$k")
    cp "$D/scene/left.png" "$D/drive/image_00/data/$n.png"
    cp "$D/scene/right.png" "$D/drive/image_01/data/$n.png"
    echo "1 0 0 0 0 1 0 0 0 0 1 $(echo "$k * 1.1" | bc)" >> "$D/drive/poses.txt.partial"
  done
  mv "$D/drive/poses.txt.partial" "$D/drive/poses.txt"
fi
ARGS=(--left "$D/scene/left.png" --right "$D/scene/right.png" --square 0.06 --drive "$D/drive" --search coordinate
      --range-px 1 --step-px 1 --baseline-range-mm 0 --max_coordinate_rounds 1 --stage_passes 1 --jobs 1
      --cache "$D/cache")
FAKE="$B/fake_odometry {calib_txt} {left_dir} {right_dir} $D/drive/poses.txt {poses_out}"
for run in 1 2; do
  uptime
  /usr/bin/time -o "$D/time$run.txt" -f "run$run: user %U s, sys %S s, wall %e s" "$B/refine_calibration" "${ARGS[@]}" --out "$D/run$run" \
    --odometry-command "$FAKE $((699 + run))" > "$D/run$run.log" 2>&1
  cat "$D/time$run.txt"
  python3 - "$D/run$run/candidates.csv" <<'PY'
import csv, sys
times = [float(r["evaluation_s"]) for r in csv.DictReader(open(sys.argv[1]))]
print(f"{len(times)} candidates, evaluation_s mean {sum(times) / len(times):.2f} s, min {min(times):.2f}, max {max(times):.2f}")
PY
done
uptime
du -sh "$D/cache/odometry/rectified"
