#pragma once
/// Output of MultiCameraCalibrator: the estimated rig and, per camera pair (0, k), the
/// stereo calibrator's result made from the joint solve (so the pair's parameters,
/// sigmas, RMS per board and report.yaml are those of a stereo result).
#include <string>
#include <vector>

#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/geometry/multi_camera_calibration.h"

namespace oneshot_calib::core {

struct MultiCameraResult {
  MultiCameraRig rig;
  /// pairs[k - 1]: cameras 0 ("left") and k ("right") from the joint solve: parameters
  /// with the sigmas of the joint covariance (scaled by its residual variance), RMS per
  /// board and camera, board poses, warnings.
  std::vector<CalibrationResult> pairs;
  std::vector<double> rms_px;  ///< per camera: sqrt(mean squared corner distance) [px]
  double square_m = 0.0;       ///< KITTI's corner_dist (the square of the most boards)
  int num_targets = 0;         ///< board placements (poses)
  double residual_variance = 0.0;
  int num_residuals = 0;
  int num_free_parameters = 0;
  int iterations = 0;
  double solve_time_s = 0.0;
  std::vector<std::string> warnings;
};

}  // namespace oneshot_calib::core
