#pragma once
/// Frame-to-frame motion of a rectified stereo camera: points triangulated at frame t,
/// their observations in both images of t+1. RANSAC over minimal samples of 3 points
/// (P3P in the left image, cv::solveP3P), inliers by the reprojection error in both
/// images; then Ceres refines the motion on every point (stereo_reprojection_error.h),
/// Huber within huber_px, the weight falling smoothly to 0 at outlier_px.
#include <vector>

#include <Eigen/Geometry>

#include "oneshot_calib/odometry/odometry_back_end.h"
#include "oneshot_calib/odometry/rectified_stereo_camera.h"

namespace oneshot_calib::core {

struct MotionEstimate {
  Eigen::Isometry3d T_next_prev = Eigen::Isometry3d::Identity();  ///< frame t points into frame t+1
  int inliers = 0;
  bool valid = false;  ///< at least min_inliers
};

class MotionEstimator {
 public:
  MotionEstimator(const RectifiedStereoCamera& camera, const OdometryBackEndOptions& options);

  /// X_prev_m[i] (frame t) is seen as next[i] in frame t+1; `seed` makes the samples.
  MotionEstimate estimate(const std::vector<Eigen::Vector3d>& X_prev_m, const std::vector<StereoObservation>& next,
                          unsigned seed) const;

 private:
  /// Indices of the points whose reprojection under T is below the threshold in both images.
  std::vector<int> inliersOf(const Eigen::Isometry3d& T_next_prev, const std::vector<Eigen::Vector3d>& X_prev_m,
                             const std::vector<StereoObservation>& next) const;
  /// The motion minimising the robust reprojection error of `points` (indices), from `initial`.
  Eigen::Isometry3d refine(const Eigen::Isometry3d& initial, const std::vector<Eigen::Vector3d>& X_prev_m,
                           const std::vector<StereoObservation>& next, const std::vector<int>& points) const;

  RectifiedStereoCamera camera_;
  OdometryBackEndOptions options_;
};

}  // namespace oneshot_calib::core
