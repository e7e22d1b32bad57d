#pragma once
/// The back end's per-frame step (odometry_back_end.h), one frame at a time: the
/// features of the previous and this frame paired (frame_pair_features.h), the motion
/// between them (motion_estimator.h) chained into T_0_k. A frame whose motion fails
/// keeps the previous motion. With window_frames, the last frames' poses are then
/// refined together (sliding_window_refiner.h) and the chain goes on from the refined
/// T_0_k. OdometryBackEnd::run drives it over a whole track set; stereo_odometry_node
/// over live frames.
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "oneshot_calib/odometry/motion_estimator.h"
#include "oneshot_calib/odometry/odometry_back_end.h"
#include "oneshot_calib/odometry/rectified_stereo_camera.h"
#include "oneshot_calib/odometry/sliding_window_refiner.h"
#include "oneshot_calib/odometry/track_file.h"

namespace oneshot_calib::core {

/// One frame's result.
struct OdometryStep {
  Eigen::Isometry3d T_0_k = Eigen::Isometry3d::Identity();  ///< pose of frame k in the first frame's left camera
  int inliers = 0;     ///< inliers of the motion k-1 -> k (0 for the first frame)
  bool valid = false;  ///< the motion k-1 -> k had min_inliers (false for the first frame)
  /// With a sliding window: the refined poses T_0_j of the window's frames before k,
  /// oldest first (frames k - size .. k - 1); empty without.
  std::vector<Eigen::Isometry3d> refined_T_0;
};

class IncrementalOdometry {
 public:
  /// Throws InvalidInputError for options out of range.
  IncrementalOdometry(const RectifiedStereoCamera& camera, const OdometryBackEndOptions& options = {});

  /// The next frame's features (the front end's, in this camera); the first is the origin.
  OdometryStep add(const TrackedFrame& frame);

  /// Frames added so far.
  size_t frames() const { return frames_; }

 private:
  RectifiedStereoCamera camera_;
  OdometryBackEndOptions options_;
  MotionEstimator estimator_;
  std::optional<SlidingWindowRefiner> window_;
  TrackedFrame previous_;
  Eigen::Isometry3d T_0_prev_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d last_motion_ = Eigen::Isometry3d::Identity();
  size_t frames_ = 0;
};

}  // namespace oneshot_calib::core
