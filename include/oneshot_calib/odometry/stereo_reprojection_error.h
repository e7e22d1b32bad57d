#pragma once
/// Ceres residual of the odometry's refinements: a point moved by a motion block
/// (angle-axis, translation [m]) into a frame's rectified left camera and projected
/// into both rectified images, minus its observation there: 4 residuals (u, v left;
/// u, v right) [px], the rows against the observation's mean row (observedRow: the
/// vertical disparity is no motion's error). The frame-to-frame refinement
/// (motion_estimator.h) holds the point fixed (Create); the sliding window
/// (sliding_window_refiner.h) refines it too (CreateWithPoint).
#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "oneshot_calib/odometry/rectified_stereo_camera.h"

namespace oneshot_calib::core {

/// The motion block of T: angle-axis [rad], then translation [m].
inline void toMotionBlock(const Eigen::Isometry3d& T, double* motion) {
  const Eigen::Matrix3d R = T.linear();
  ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(R.data()), motion);
  for (int i = 0; i < 3; ++i) motion[3 + i] = T.translation()[i];
}

/// The transform of a motion block.
inline Eigen::Isometry3d fromMotionBlock(const double* motion) {
  Eigen::Matrix3d R;
  ceres::AngleAxisToRotationMatrix(motion, ceres::ColumnMajorAdapter3x3(R.data()));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(motion[3], motion[4], motion[5]);
  return T;
}

class StereoReprojectionError {
 public:
  StereoReprojectionError(const RectifiedStereoCamera& camera, const Eigen::Vector3d& X_m,
                          const StereoObservation& observed)
      : camera_(camera), X_m_(X_m), observed_(observed), row_px_(observedRow(observed)) {}

  /// The point fixed (X_m of the constructor): the motion block only.
  template <typename T>
  bool operator()(const T* motion, T* residuals) const {
    const T X[3] = {T(X_m_.x()), T(X_m_.y()), T(X_m_.z())};
    return residualsOf(motion, X, residuals);
  }

  /// The point a parameter block too [m].
  template <typename T>
  bool operator()(const T* motion, const T* X_m, T* residuals) const {
    return residualsOf(motion, X_m, residuals);
  }

  /// The motion block alone: X_m (the point in the frame the motion starts from) fixed.
  static ceres::CostFunction* Create(const RectifiedStereoCamera& camera, const Eigen::Vector3d& X_m,
                                     const StereoObservation& observed) {
    return new ceres::AutoDiffCostFunction<StereoReprojectionError, 4, 6>(
        new StereoReprojectionError(camera, X_m, observed));
  }

  /// The motion block and a point block (3 values [m]).
  static ceres::CostFunction* CreateWithPoint(const RectifiedStereoCamera& camera, const StereoObservation& observed) {
    return new ceres::AutoDiffCostFunction<StereoReprojectionError, 4, 6, 3>(
        new StereoReprojectionError(camera, Eigen::Vector3d::Zero(), observed));
  }

 private:
  template <typename T>
  bool residualsOf(const T* motion, const T* X, T* residuals) const {
    T X_next[3];
    ceres::AngleAxisRotatePoint(motion, X, X_next);
    for (int i = 0; i < 3; ++i) X_next[i] += motion[3 + i];
    if (!(X_next[2] > T(0))) return false;
    T u_left, u_right, v;
    camera_.project(X_next, &u_left, &u_right, &v);
    residuals[0] = u_left - T(observed_.u_left_px);
    residuals[1] = v - T(row_px_);
    residuals[2] = u_right - T(observed_.u_right_px);
    residuals[3] = v - T(row_px_);
    return true;
  }

  RectifiedStereoCamera camera_;
  Eigen::Vector3d X_m_;
  StereoObservation observed_;
  double row_px_;
};

}  // namespace oneshot_calib::core
