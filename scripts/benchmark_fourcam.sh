#!/usr/bin/env bash
# Four-camera calibration benchmark on rendered KITTI rigs: synth_scene --cameras 4 ->
# calibrate --camera 00..03 (detector + one N-camera solve) -> compare_calibration of
# each pair (00, 0k) against the truth (the last line also with the board-level sigmas,
# err/max of compare_calibration). Figures: docs/benchmarks.md, "Four cameras".
# Usage: scripts/benchmark_fourcam.sh [SEEDS (default "11 12 13 14 15")] [OUT_DIR] [SYNTH_SCENE_OPTIONS]
set -euo pipefail
export PATH=/usr/bin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SEEDS="${1:-11 12 13 14 15}"
OUT="${2:-$ROOT/out/benchmark_fourcam}"
SCENE_OPTIONS="${3:-}"
set +u; source "$ROOT/build_ws/devel/setup.bash"; set -u
printf '| seed | camera | RMS [px] | fx err | fy err | cx err | cy err [px] | baseline err [mm] | rotation err [mrad] | max abs(err/sigma) of the camera and its pose |\n'
printf '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n'
for seed in $SEEDS; do
  dir="$OUT/seed$seed"
  # shellcheck disable=SC2086
  rosrun oneshot_calib synth_scene --out "$dir" --seed "$seed" --cameras 4 $SCENE_OPTIONS > /dev/null
  rosrun oneshot_calib calibrate --camera 00="$dir/left.png" --camera 01="$dir/right.png" \
    --camera 02="$dir/camera_02.png" --camera 03="$dir/camera_03.png" --square 0.06 --out "$dir/cal" > "$dir/calibrate.txt"
  for k in 1 2 3; do
    truth="$dir/ground_truth_0$k.yaml"
    [ "$k" = 1 ] && truth="$dir/ground_truth.yaml"
    rosrun oneshot_calib compare_calibration --truth "$truth" --report "$dir/cal/report_0$k.yaml" > "$dir/compare_0$k.txt"
    # Camera 00's row once (from pair 00-01), then camera 0k's.
    for side in left right; do
      [ "$side" = left ] && [ "$k" != 1 ] && continue
      camera="0$k"; [ "$side" = left ] && camera="00"
      awk -v seed="$seed" -v camera="$camera" -v side="$side" '
        $1 == side ".fx" { fx = $5 } $1 == side ".fy" { fy = $5 } $1 == side ".cx" { cx = $5 } $1 == side ".cy" { cy = $5 }
        $1 ~ "^" side "\\." || (side == "right" && $1 ~ /^extrinsics\./) { r = ($6 < 0 ? -$6 : $6); if (r > maxr) maxr = r }
        $1 ~ /^extrinsics\.r/ { rot += $5 * $5 }
        $1 == "baseline_m" { b = $4 * 1000 } $1 == "rms_px:" { rms = (side == "left" ? $3 : $5); sub(",", "", rms) }
        END {
          if (side == "left") printf "| %s | %s | %s | %.2f | %.2f | %.2f | %.2f | | | %.2f |\n", seed, camera, rms, fx, fy, cx, cy, maxr
          else printf "| %s | %s | %s | %.2f | %.2f | %.2f | %.2f | %.3f | %.3f | %.2f |\n", seed, camera, rms, fx, fy, cx, cy, b, 1000 * sqrt(rot), maxr }
      ' "$dir/compare_0$k.txt"
    done
  done
done
# Against the issue's bounds: |fx| <= 1 px, |cx|, |cy| <= 1.5 px, baseline <= 0.5 mm, |err/sigma| <= 3.
for seed in $SEEDS; do for k in 2 3; do cat "$OUT/seed$seed/compare_0$k.txt"; done; done | awk '
  $1 == "right.fx" { n++; if ($5 <= 1 && $5 >= -1) f++ }
  $1 == "right.cx" || $1 == "right.cy" { m++; if ($5 <= 1.5 && $5 >= -1.5) c++ }
  $1 == "baseline_m" { if ($4 <= 0.0005 && $4 >= -0.0005) b++ }
  $1 ~ /^(right|extrinsics)\./ { z++; r = ($6 < 0 ? -$6 : $6); if (r <= 3) zk++ }
  $1 ~ /^(right|extrinsics)\./ && NF >= 8 { zb++; r = ($8 < 0 ? -$8 : $8); if (r <= 3) zbk++ }
  END { printf "\ncolour cameras 02, 03: |fx err| <= 1 px in %d of %d, |cx|, |cy| err <= 1.5 px in %d of %d, baseline err <= 0.5 mm in %d of %d, |err/sigma| <= 3 in %d of %d (%.1f %%) of their parameters and poses\n", f, n, c, m, b, n, zk, z, 100 * zk / z
        if (zb > 0) printf "with the larger of the formal and the board-level sigma: |err/sigma| <= 3 in %d of %d (%.1f %%)\n", zbk, zb, 100 * zbk / zb }'
