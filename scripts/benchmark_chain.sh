#!/usr/bin/env bash
# Whole-chain calibration benchmark on rendered scenes: synth_scene -> calibrate
# (detector + solver) -> compare_calibration against the truth -> vertical disparity
# of the true corners after rectification with the estimate. Figures: docs/benchmarks.md.
# Usage: scripts/benchmark_chain.sh [SEEDS (default "1 2 3 4 5")] [OUT_DIR]
# Environment: SYNTH_ARGS (extra synth_scene options, e.g. "--blur 1.3 --noise 3"),
# CALIBRATE_ARGS (extra calibrate options, e.g. "--junction_max_square_px 9").
set -euo pipefail
export PATH=/usr/bin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SEEDS="${1:-1 2 3 4 5}"
OUT="${2:-$ROOT/out/benchmark_chain}"
read -r -a SYNTH_EXTRA <<< "${SYNTH_ARGS:-}"
read -r -a CALIBRATE_EXTRA <<< "${CALIBRATE_ARGS:-}"
set +u; source "$ROOT/build_ws/devel/setup.bash"; set -u
printf '| seed | RMS [px] | fx0 err | cx0 err | cy0 err | fx1 err | cx1 err | cy1 err [px] | baseline err [mm] | max abs(err/sigma) | vertical disparity RMS [px] | calibrate tool, wall [s] |\n'
printf '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n'
for seed in $SEEDS; do
  dir="$OUT/seed$seed"
  rosrun oneshot_calib synth_scene --out "$dir" --seed "$seed" "${SYNTH_EXTRA[@]}" > /dev/null
  start=$(date +%s.%N)
  rm -f "$dir/compare.txt"
  if ! rosrun oneshot_calib calibrate --left "$dir/left.png" --right "$dir/right.png" --square 0.06 --out "$dir/cal" "${CALIBRATE_EXTRA[@]}" > "$dir/calibrate.txt" 2> "$dir/calibrate.err"; then
    # A failed seed is a row of the table (with the tool's error), not the end of the run.
    printf '| %s | calibrate failed: %s |\n' "$seed" "$(tail -n 1 "$dir/calibrate.err")"
    continue
  fi
  end=$(date +%s.%N)
  rosrun oneshot_calib compare_calibration --truth "$dir/ground_truth.yaml" --report "$dir/cal/report.yaml" > "$dir/compare.txt"
  disparity=$(rosrun oneshot_calib rectification_error --truth "$dir/ground_truth.yaml" --calib "$dir/cal/calib_cam_to_cam.txt" | sed -n 's/.*RMS \([0-9.e+-]*\) px.*/\1/p')
  awk -v seed="$seed" -v disp="$disparity" -v secs="$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" '
    $1 == "left.fx" { fx0 = $5 } $1 == "left.cx" { cx0 = $5 } $1 == "left.cy" { cy0 = $5 }
    $1 == "right.fx" { fx1 = $5 } $1 == "right.cx" { cx1 = $5 } $1 == "right.cy" { cy1 = $5 }
    $1 ~ /^(left|right|extrinsics)\./ { r = ($6 < 0 ? -$6 : $6); if (r > maxr) maxr = r }
    $1 == "baseline_m" { b = $4 * 1000 } $1 == "rms_px:" { rms = $7 }
    END { printf "| %s | %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.3f | %.2f | %s | %.2f |\n", seed, rms, fx0, cx0, cy0, fx1, cx1, cy1, b, maxr, disp, secs }
  ' "$dir/compare.txt"
done
for seed in $SEEDS; do if [ -f "$OUT/seed$seed/compare.txt" ]; then cat "$OUT/seed$seed/compare.txt"; fi; done | awk '$1 ~ /^(left|right|extrinsics)\./ { n++; r = ($6 < 0 ? -$6 : $6); if (r <= 3) k++ }
  END { printf "\n%d of %d parameter estimates (%.1f %%) have |error/sigma| <= 3\n", k, n, 100 * k / n }'
