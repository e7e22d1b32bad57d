#pragma once
/// The stereo camera the odometry back end works in: a rectified pair sharing one
/// camera matrix K_rect (the 3x3 block of P_rect_00), the right camera at +baseline on
/// the rectified x axis (geometry/stereo_rectification.h). Points are in the rectified
/// left camera frame [m] (x right, y down, z forward).
#include <Eigen/Core>

#include "oneshot_calib/odometry/track_file.h"

namespace oneshot_calib::core {

/// The row of a stereo observation: the mean of both images' v [px]. Under the
/// calibration the images were rectified with the two agree; under another one they
/// keep a vertical disparity that no motion explains (both images of a point share one
/// projected row), so triangulation, the inlier test and the refinement compare rows
/// with this mean and a mis-set calibration shifts the points instead of discarding them.
inline double observedRow(const StereoObservation& observation) {
  return 0.5 * (static_cast<double>(observation.v_left_px) + observation.v_right_px);
}

struct RectifiedStereoCamera {
  double fx_px = 0.0, fy_px = 0.0;  ///< focal lengths [px]
  double cx_px = 0.0, cy_px = 0.0;  ///< principal point [px]
  double baseline_m = 0.0;          ///< right camera at (+baseline_m, 0, 0)

  /// From KITTI's P_rect_00 = [K | 0] and P_rect_01 = [K | (-fx b, 0, 0)]; throws
  /// InvalidInputError when they are no such pair (different K, no positive baseline).
  static RectifiedStereoCamera fromProjections(const Eigen::Matrix<double, 3, 4>& P_rect_00,
                                               const Eigen::Matrix<double, 3, 4>& P_rect_01);
  /// The camera of a track set's header.
  static RectifiedStereoCamera fromTracks(const TrackSet& tracks) {
    return fromProjections(tracks.P_rect_00, tracks.P_rect_01);
  }

  /// Projects a point of the rectified left frame (Z > 0) into both images: u in the
  /// left and the right image, v in both (rows are aligned) [px].
  template <typename T>
  void project(const T* X_m, T* u_left_px, T* u_right_px, T* v_px) const {
    const T inverse_z = T(1) / X_m[2];
    *u_left_px = T(fx_px) * X_m[0] * inverse_z + T(cx_px);
    *u_right_px = T(fx_px) * (X_m[0] - T(baseline_m)) * inverse_z + T(cx_px);
    *v_px = T(fy_px) * X_m[1] * inverse_z + T(cy_px);
  }

  /// The point of an observation from its disparity (row: the mean of both images'
  /// v); false if the disparity is below min_disparity_px.
  bool triangulate(const StereoObservation& observation, double min_disparity_px, Eigen::Vector3d* X_m) const;
};

}  // namespace oneshot_calib::core
