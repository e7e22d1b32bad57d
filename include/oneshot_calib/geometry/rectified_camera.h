#pragma once
/// One camera of a rectified stereo calibration, seen as a pixel mapping between
/// its raw (distorted) image and its rectified image.
///
/// raw pixel -> ray through the raw model (undistortion) -> rotated by R_rect into
/// the rectified orientation -> projected with the left 3x3 block of P_rect. The
/// fourth column of P_rect (the baseline term) moves points at finite depth, not
/// rays, so it plays no part in the pixel mapping.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "oneshot_calib/geometry/camera_model.h"
#include "oneshot_calib/geometry/stereo_calibration.h"
#include "oneshot_calib/geometry/camera_id.h"

namespace oneshot_calib::core {

class RectifiedCamera {
 public:
  /// Throws InvalidInputError if P_rect's 3x3 block is singular or a size is empty.
  RectifiedCamera(const CameraModel& raw, const Eigen::Matrix3d& R_rect, const Eigen::Matrix<double, 3, 4>& P_rect,
                  const cv::Size& size_rect_px);
  /// Camera 00 (left) or 01 (right) of a stereo calibration.
  static RectifiedCamera fromCalibration(const StereoCalibration& calibration, CameraId side);

  /// Raw distorted pixel -> rectified pixel; false if the undistortion does not
  /// converge, lands beyond the radius where the distortion folds back, or the
  /// ray points behind the rectified camera.
  bool rawToRectified(const Eigen::Vector2d& uv_raw_px, Eigen::Vector2d* uv_rect_px) const;
  /// Rectified pixel -> raw distorted pixel; false if the ray points behind the raw
  /// camera or beyond the radius where the distortion folds back.
  bool rectifiedToRaw(const Eigen::Vector2d& uv_rect_px, Eigen::Vector2d* uv_raw_px) const;

  /// For every rectified pixel its raw position (CV_32FC1 each, rectified size),
  /// computed by cv::initUndistortRectifyMap.
  void rectifiedToRawMaps(cv::Mat* map_x, cv::Mat* map_y) const;

  const CameraModel& raw() const { return raw_; }
  const Eigen::Matrix3d& R_rect() const { return R_rect_; }
  const Eigen::Matrix<double, 3, 4>& P_rect() const { return P_rect_; }
  const cv::Size& rectifiedSize() const { return size_rect_px_; }
  cv::Size rawSize() const { return {raw_.width_px, raw_.height_px}; }

 private:
  CameraModel raw_;
  Eigen::Matrix3d R_rect_;
  Eigen::Matrix<double, 3, 4> P_rect_;
  Eigen::Matrix3d ray_from_rect_;  ///< (K_rect R_rect)^-1
  cv::Size size_rect_px_;
};

}  // namespace oneshot_calib::core
