#pragma once
/// One-shot mono calibration from the boards of a single image: every board its own
/// pose, pinhole + radial-tangential (k1 k2 p1 p2 k3), cv::calibrateCamera. The
/// residual RMS measures how consistent the corners are with one lens model.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board.h"
#include "oneshot_calib/geometry/camera_model.h"

namespace oneshot_calib::tools {

/// Where cv::calibrateCamera starts. Its own start (homographies, zero distortion)
/// can end in a wrong local minimum on frames as distorted as KITTI's.
enum class MonoCalibrationStart {
  kOpenCv,       ///< OpenCV's own initialisation; `initial` is not used
  kGuess,        ///< all five distortion terms free from `initial`
  kStagedGuess,  ///< from `initial`'s K and k1, k1 the only free distortion term; then all five
};

struct MonoCalibrationOptions {
  double square_m = 0.1;  ///< square side of every board [m]; only scales the poses
  MonoCalibrationStart start = MonoCalibrationStart::kStagedGuess;
  core::CameraModel initial;  ///< the guess of kGuess and kStagedGuess
};

struct MonoCalibrationResult {
  core::CameraModel camera;
  double rms_px = 0.0;               ///< over every corner of every board [px]
  std::vector<double> board_rms_px;  ///< per board, in the order given
};

/// Board b's corner (r, c) sits at (c, r, 0) * square_m in its own frame. Needs at
/// least one board; throws core::CalibrationError if OpenCV fails.
MonoCalibrationResult calibrateOneShotMono(const std::vector<core::Board>& boards, const cv::Size& image_size,
                                           const MonoCalibrationOptions& options);

}  // namespace oneshot_calib::tools
