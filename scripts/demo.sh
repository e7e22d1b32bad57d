#!/usr/bin/env bash
# The demo on the project's embedded default: installs the dependencies, builds,
# renders a synthetic KITTI-like stereo scene with exact ground truth (synth_scene),
# detects the boards in both images (detect_boards), prints the detection accuracy
# against the truth (evaluate_detections), calibrates the rig from the image pair
# (calibrate), prints the estimated against the true parameters (compare_calibration),
# rectifies the pair with the new calibration (rectify) and prints the vertical
# disparity of the true corners after rectification (rectification_error), also for
# the scene's true rig (true_calib_cam_to_cam.txt) as the reference.
# Usage: scripts/demo.sh [OUT_DIR]   (default out/demo; extra synth_scene options in
#        SYNTH_SCENE_ARGS, e.g. SYNTH_SCENE_ARGS="--seed 3 --gain 1.6")
set -euo pipefail
export PATH=/usr/bin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$(mkdir -p "${1:-$ROOT/out/demo}" && cd "${1:-$ROOT/out/demo}" && pwd)"

"$ROOT/scripts/install_deps.sh"
"$ROOT/scripts/build.sh"
set +u; source "$ROOT/build_ws/devel/setup.bash"; set -u

echo "== synth_scene: rendering a synthetic stereo scene into $OUT"
# shellcheck disable=SC2086
rosrun oneshot_calib synth_scene --out "$OUT" --seed 1 ${SYNTH_SCENE_ARGS:-}
for camera in left right; do
  echo "== detect_boards: $camera.png"
  rosrun oneshot_calib detect_boards "$OUT/$camera.png" --json "$OUT/${camera}_boards.json" \
    --annotated "$OUT/${camera}_annotated.png"
done
echo "== evaluate_detections"
rosrun oneshot_calib evaluate_detections "$OUT/ground_truth.yaml" "$OUT/left_boards.json" "$OUT/right_boards.json"
echo "== calibrate: left.png + right.png (square 0.06 m)"
rosrun oneshot_calib calibrate --left "$OUT/left.png" --right "$OUT/right.png" --square 0.06 --out "$OUT/calibration"
echo "== compare_calibration: estimated vs true parameters"
rosrun oneshot_calib compare_calibration --truth "$OUT/ground_truth.yaml" --report "$OUT/calibration/report.yaml"
echo "== rectify: the pair with the new calibration into $OUT/rectified"
rosrun oneshot_calib rectify --calib "$OUT/calibration/calib_cam_to_cam.txt" --left "$OUT/left.png" \
  --right "$OUT/right.png" --out "$OUT/rectified"
echo "== rectification_error: the true corners in the rectified images, new calibration"
rosrun oneshot_calib rectification_error --truth "$OUT/ground_truth.yaml" --calib "$OUT/calibration/calib_cam_to_cam.txt"
echo "== rectification_error: the same with the true rig, for reference"
rosrun oneshot_calib rectification_error --truth "$OUT/ground_truth.yaml" --calib "$OUT/true_calib_cam_to_cam.txt"
echo "Images, detections (JSON), annotated images, the calibration (calibration/) and the rectified pair"
echo "(rectified/) are in $OUT"
