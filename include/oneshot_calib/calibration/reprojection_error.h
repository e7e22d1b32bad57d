#pragma once
/// Ceres residuals of the calibration: one board corner seen by one camera.
///
/// The residual is the whitened reprojection error W (projection - observation),
/// where W^T W is the inverse of the corner's 2x2 covariance, so that squared
/// residuals are chi-square distributed when the covariances are right.
#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include <Eigen/Core>

#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/geometry/distortion.h"

namespace oneshot_calib::core {

/// Projects a point of a camera frame with an intrinsic block (fx, fy, cx, cy, k1, k2,
/// p1, p2, k3; camera_model.h's model, distortion.h's distortion); false if the point
/// is not in front.
template <typename T>
bool projectWithIntrinsics(const T* intrinsics, const T* X_cam, T* uv) {
  if (!(X_cam[2] > T(0))) return false;
  const T x = X_cam[0] / X_cam[2];
  const T y = X_cam[1] / X_cam[2];
  T xd, yd;
  distortNormalized(x, y, intrinsics + 4, &xd, &yd);
  uv[0] = intrinsics[0] * xd + intrinsics[2];
  uv[1] = intrinsics[1] * yd + intrinsics[3];
  return true;
}

/// Board point into the left camera frame through a pose block (angle-axis, t).
template <typename T>
void boardToLeftCamera(const T* pose, const Eigen::Vector3d& X_board_m, T* X_0) {
  const T X_b[3] = {T(X_board_m.x()), T(X_board_m.y()), T(X_board_m.z())};
  ceres::AngleAxisRotatePoint(pose, X_b, X_0);
  for (int i = 0; i < 3; ++i) X_0[i] += pose[3 + i];
}

/// Shared data of a corner residual: observation and whitening matrix.
class CornerObservation {
 public:
  CornerObservation(const Eigen::Vector2d& observed_px, const Eigen::Matrix2d& whitening,
                    const Eigen::Vector3d& X_board_m)
      : observed_px_(observed_px), whitening_(whitening), X_board_m_(X_board_m) {}

 protected:
  template <typename T>
  bool whitenedResidual(const T* intrinsics, const T* X_cam, T* residuals) const {
    T uv[2];
    if (!projectWithIntrinsics(intrinsics, X_cam, uv)) return false;
    const T du = uv[0] - T(observed_px_.x());
    const T dv = uv[1] - T(observed_px_.y());
    residuals[0] = T(whitening_(0, 0)) * du + T(whitening_(0, 1)) * dv;
    residuals[1] = T(whitening_(1, 0)) * du + T(whitening_(1, 1)) * dv;
    return true;
  }

  Eigen::Vector2d observed_px_;
  Eigen::Matrix2d whitening_;
  Eigen::Vector3d X_board_m_;
};

/// A corner in the left camera. Parameters: left intrinsics (9), board pose (6).
class LeftReprojectionError : public CornerObservation {
 public:
  using CornerObservation::CornerObservation;

  template <typename T>
  bool operator()(const T* intrinsics, const T* pose, T* residuals) const {
    T X_0[3];
    boardToLeftCamera(pose, X_board_m_, X_0);
    return whitenedResidual(intrinsics, X_0, residuals);
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& observed_px, const Eigen::Matrix2d& whitening,
                                     const Eigen::Vector3d& X_board_m) {
    return new ceres::AutoDiffCostFunction<LeftReprojectionError, 2, kNumIntrinsics, 6>(
        new LeftReprojectionError(observed_px, whitening, X_board_m));
  }
};

/// A corner in the right camera. Parameters: right intrinsics (9), board pose (6),
/// R_right_left as angle-axis (3), direction of t_right_left (3, unit), baseline
/// |t_right_left| (1): X_right = R_right_left X_left + baseline * direction.
class RightReprojectionError : public CornerObservation {
 public:
  using CornerObservation::CornerObservation;

  template <typename T>
  bool operator()(const T* intrinsics, const T* pose, const T* rotation_right_left, const T* direction_right_left,
                  const T* baseline, T* residuals) const {
    T X_left[3];
    boardToLeftCamera(pose, X_board_m_, X_left);
    T X_right[3];
    ceres::AngleAxisRotatePoint(rotation_right_left, X_left, X_right);
    for (int i = 0; i < 3; ++i) X_right[i] += baseline[0] * direction_right_left[i];
    return whitenedResidual(intrinsics, X_right, residuals);
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& observed_px, const Eigen::Matrix2d& whitening,
                                     const Eigen::Vector3d& X_board_m) {
    return new ceres::AutoDiffCostFunction<RightReprojectionError, 2, kNumIntrinsics, 6, 3, 3, 1>(
        new RightReprojectionError(observed_px, whitening, X_board_m));
  }
};

}  // namespace oneshot_calib::core
