#pragma once
/// The odometry back end's optional sliding-window refinement (window_frames of
/// OdometryBackEndOptions): the poses of the last N frames and the points of the tracks
/// they share refined jointly by Ceres, on the reprojection error of every observation
/// in both images of each frame (stereo_reprojection_error.h, rows against the
/// observation's mean row) with the frame-to-frame refinement's robust loss
/// (robust_reprojection_loss.h). The oldest frame's pose is held fixed (the stereo
/// baseline fixes the scale). A track's point starts where its first observation in
/// the window triangulates; tracks seen in one frame of the window only are left out.
#include <deque>
#include <vector>

#include <Eigen/Geometry>

#include "oneshot_calib/odometry/odometry_back_end.h"
#include "oneshot_calib/odometry/rectified_stereo_camera.h"
#include "oneshot_calib/odometry/track_file.h"

namespace oneshot_calib::core {

class SlidingWindowRefiner {
 public:
  /// The last options.window_frames frames are refined together (fewer than 2: none).
  SlidingWindowRefiner(const RectifiedStereoCamera& camera, const OdometryBackEndOptions& options);

  /// Frame k's features and its pose T_0_k as the frame-to-frame motion has it; the
  /// oldest frame leaves a full window. Refines and returns the window's poses T_0_j,
  /// oldest first, the last frame k's.
  const std::deque<Eigen::Isometry3d>& add(const TrackedFrame& frame, const Eigen::Isometry3d& T_0_k);

 private:
  void refine();

  RectifiedStereoCamera camera_;
  OdometryBackEndOptions options_;
  std::deque<TrackedFrame> frames_;
  std::deque<Eigen::Isometry3d> T_0_;  ///< T_0_j of each frame of the window
};

}  // namespace oneshot_calib::core
