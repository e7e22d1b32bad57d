#pragma once
/// How well a calibration aligns rows: the exact corners of a synthetic scene
/// (its ground truth in both raw images) mapped into the rectified images of the
/// calibration, and the difference of their rows, v_left - v_right [px]. Zero for
/// a perfect calibration (up to the rectification's own accuracy).
#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/geometry/rectified_camera.h"

namespace oneshot_calib::core {

struct VerticalDisparity {
  int corners = 0;         ///< corners inside both raw images with an image in both rectified ones
  double rms_px = 0.0;     ///< RMS of v_left - v_right [px]
  double mean_px = 0.0;    ///< mean of v_left - v_right [px]
  double max_abs_px = 0.0; ///< largest |v_left - v_right| [px]
};

/// Maps every true corner that lies in both raw images through left (camera 00)
/// and right (camera 01) with RectifiedCamera::rawToRectified. Throws
/// InvalidInputError if a camera's raw size differs from the ground truth's rig or
/// no corner can be mapped.
VerticalDisparity measureVerticalDisparity(const GroundTruth& truth, const RectifiedCamera& left,
                                           const RectifiedCamera& right);

}  // namespace oneshot_calib::core
