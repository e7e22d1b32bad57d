#!/usr/bin/env bash
# The demo on the project's embedded default: installs the dependencies, builds,
# renders a synthetic KITTI-like stereo scene with exact ground truth (synth_scene),
# detects the boards in both images (detect_boards), prints the detection accuracy
# against the truth (evaluate_detections), calibrates the pair (calibrate, if built;
# else the scene's true rig, true_calib_cam_to_cam.txt), rectifies it (rectify) and
# prints the vertical disparity of the true corners after rectification
# (rectification_error).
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
CALIB="$OUT/true_calib_cam_to_cam.txt"
if [ -x "$ROOT/build_ws/devel/lib/oneshot_calib/calibrate" ]; then
  echo "== calibrate: left.png + right.png"
  rosrun oneshot_calib calibrate --left "$OUT/left.png" --right "$OUT/right.png" --out "$OUT/calibration"
  CALIB="$OUT/calibration/calib_cam_to_cam.txt"
else
  echo "== no calibrate tool in this build: rectifying with the scene's true rig ($CALIB)"
fi
echo "== rectify: with $CALIB into $OUT/rectified"
rosrun oneshot_calib rectify --calib "$CALIB" --left "$OUT/left.png" --right "$OUT/right.png" --out "$OUT/rectified"
echo "== rectification_error: the true corners in the rectified images"
rosrun oneshot_calib rectification_error --truth "$OUT/ground_truth.yaml" --calib "$CALIB"
echo "Images, detections (JSON), annotated images and the rectified pair (rectified/) are in $OUT"
