#pragma once
/// Rectification of stereo pairs: both cameras' fixed-point maps built once, then
/// one cv::remap per image. Raw pairs -> rectified, or pairs rectified with
/// calibration A -> rectified with calibration B (re-rectification, one resampling).
#include <opencv2/core.hpp>

#include "oneshot_calib/geometry/camera_rectifier.h"
#include "oneshot_calib/geometry/stereo_calibration.h"
#include "oneshot_calib/geometry/camera_id.h"

namespace oneshot_calib::core {

class StereoRectifier {
 public:
  /// Raw pairs -> pairs rectified with `calibration` (its S_rect, R_rect, P_rect).
  explicit StereoRectifier(const StereoCalibration& calibration, const RectifierOptions& options = {});
  /// Pairs rectified with `input` -> pairs rectified with `target`.
  StereoRectifier(const StereoCalibration& input, const StereoCalibration& target, const RectifierOptions& options = {});
  /// From the two cameras' models and rectifications (e.g. two camera_info files).
  StereoRectifier(const RectifiedCamera& left, const RectifiedCamera& right, const RectifierOptions& options = {});

  /// Throws InvalidInputError naming both sizes if an image does not fit.
  void rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat* left_rect, cv::Mat* right_rect) const;
  const CameraRectifier& camera(CameraId side) const { return side == CameraId::kLeft ? left_ : right_; }

 private:
  CameraRectifier left_;
  CameraRectifier right_;
};

}  // namespace oneshot_calib::core
