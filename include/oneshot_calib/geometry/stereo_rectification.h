#pragma once
/// Rectification of a calibrated stereo rig, in KITTI's form.
///
/// A raw left point X_0 maps into the rectified left frame as R_rect_00 X_0; P_rect_00
/// and P_rect_01 both project that rectified left-frame point (KITTI's devkit), the
/// fourth column of P_rect_01 being (-fx * baseline_m, 0, 0). A raw right point X_1
/// rotates as R_rect_01 X_1 = R_rect_00 X_0 + (-baseline_m, 0, 0), projected with
/// the shared left 3x3 block K_rect: rows are aligned, the right camera sits at
/// +baseline on the rectified x axis.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "oneshot_calib/geometry/camera_model.h"

namespace oneshot_calib::core {

struct StereoRectification {
  cv::Size size_rect_px;  ///< rectified image size (KITTI 2011_09_26: 1242x375)
  Eigen::Matrix3d R_rect_00 = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R_rect_01 = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 3, 4> P_rect_00 = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Matrix<double, 3, 4> P_rect_01 = Eigen::Matrix<double, 3, 4>::Zero();

  double baseline_m() const { return -P_rect_01(0, 3) / P_rect_01(0, 0); }
};

/// Options of computeRectification.
struct RectificationOptions {
  cv::Size size_rect_px{1242, 375};  ///< rectified image size [px]
  /// Scales the common focal length: 0 keeps only valid pixels (crop), 1 keeps
  /// the whole raw field of view (cv::stereoRectify's alpha).
  double alpha = 0.0;
};

/// Rectification for a rig (cv::stereoRectify semantics, KITTI's matrices).
StereoRectification computeRectification(const StereoRig& rig, const RectificationOptions& options = {});

}  // namespace oneshot_calib::core
