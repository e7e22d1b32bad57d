#pragma once
/// Static-scene combination of calibration frames.
///
/// Frames showing the same boards at the same place (every corner moved less than a
/// threshold) are averaged per board: the mean corner, with the covariance of a mean
/// (sum of the covariances / n^2). Frames of a moving scene stay separate, so each
/// keeps its own board poses.
#include <vector>

#include "oneshot_calib/calibration/calibration_problem.h"

namespace oneshot_calib::core {

/// A frame built from one or more input frames.
struct CombinedFrame {
  std::vector<int> source_frames;  ///< indices of the input frames averaged here
  CalibrationFrame frame;          ///< boards and matching of the first source frame, averaged
};

/// Groups the frames that show the same static scene as an earlier frame (the same
/// boards in each camera, every corner within threshold_px) and averages each group.
/// threshold_px <= 0 keeps every frame on its own.
std::vector<CombinedFrame> combineStaticFrames(const std::vector<CalibrationFrame>& frames,
                                               double threshold_px);

}  // namespace oneshot_calib::core
