#pragma once
/// Input of an N-camera calibration (KITTI's four cameras): frames of detected boards
/// of every camera and the options. Camera k's index is its KITTI number, camera 0 the
/// reference (docs/calibration.md, "Four cameras").
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/calibration/board_catalogue.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::core {

/// The boards detected in one image of each camera, taken at the same time.
struct MultiCameraFrame {
  std::vector<cv::Size> sizes_px;            ///< camera k's image size
  std::vector<std::vector<Board>> boards;    ///< camera k's boards
};

struct MultiCameraProblem {
  std::vector<MultiCameraFrame> frames;
  /// As for a stereo calibration; `fixed` holds camera k's intrinsics by
  /// FixedParameters::camera(k) (fx2 ... k33 of cameras 02, 03), its baseline and pose
  /// are camera 01's.
  CalibrationOptions options;
  BoardCatalogue boards;  ///< the boards' squares by grid size; empty: options.square_m
};

}  // namespace oneshot_calib::core
