#pragma once
/// Ceres residual of the motion refinement: a point of frame t (rectified left frame
/// [m]) moved by the motion block (angle-axis, translation [m]) into frame t+1 and
/// projected into both rectified images, minus its observation there: 4 residuals
/// (u, v left; u, v right) [px], the rows against the observation's mean row
/// (observedRow: the vertical disparity is no motion's error).
#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include <Eigen/Core>

#include "oneshot_calib/odometry/rectified_stereo_camera.h"

namespace oneshot_calib::core {

class StereoReprojectionError {
 public:
  StereoReprojectionError(const RectifiedStereoCamera& camera, const Eigen::Vector3d& X_prev_m,
                          const StereoObservation& observed)
      : camera_(camera), X_prev_m_(X_prev_m), observed_(observed), row_px_(observedRow(observed)) {}

  template <typename T>
  bool operator()(const T* motion, T* residuals) const {
    const T X[3] = {T(X_prev_m_.x()), T(X_prev_m_.y()), T(X_prev_m_.z())};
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

  static ceres::CostFunction* Create(const RectifiedStereoCamera& camera, const Eigen::Vector3d& X_prev_m,
                                     const StereoObservation& observed) {
    return new ceres::AutoDiffCostFunction<StereoReprojectionError, 4, 6>(
        new StereoReprojectionError(camera, X_prev_m, observed));
  }

 private:
  RectifiedStereoCamera camera_;
  Eigen::Vector3d X_prev_m_;
  StereoObservation observed_;
  double row_px_;
};

}  // namespace oneshot_calib::core
