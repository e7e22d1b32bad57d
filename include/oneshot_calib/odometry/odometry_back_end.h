#pragma once
/// The odometry back end: a track set (track_file.h) to poses. Each pair of consecutive
/// frames: the features of both triangulated at frame t, the motion to t+1 by RANSAC and
/// refinement of the reprojection error in both images of t+1 (motion_estimator.h);
/// the motions chained into T_0_k, in the frame of the left camera of the tracks'
/// rectification. Runs again under another calibration after track_converter.h.
#include <vector>

#include "oneshot_calib/odometry/pose_file.h"
#include "oneshot_calib/odometry/track_file.h"

namespace oneshot_calib::core {

/// Options of the back end (schema: odometry_options_schema.h).
struct OdometryBackEndOptions {
  double min_disparity_px = 1.0;     ///< features with less disparity at frame t are not used [px]
  double inlier_threshold_px = 1.5;  ///< RANSAC inlier: reprojection error below this in both images [px]
  int ransac_iterations = 200;       ///< most minimal samples per frame (fewer once confident)
  double ransac_confidence = 0.999;  ///< stop sampling once a better sample is this unlikely
  int min_inliers = 12;              ///< fewer: the frame keeps the previous motion
  double huber_px = 1.0;             ///< Huber loss scale of the refinement [px]
  double outlier_px = 4.5;           ///< the refinement's weight of a point falls smoothly to 0 at this error [px]
  int refinement_iterations = 10;    ///< Ceres iterations of the refinement
  int window_frames = 0;             ///< poses of the last N frames refined jointly at every frame (0 or 1: off)
  int window_iterations = 5;         ///< Ceres iterations of the sliding-window refinement
  int seed = 1;                      ///< RANSAC's random seed (runs are repeatable)
};

/// The poses and how each frame's motion went.
struct OdometryResult {
  PoseSequence poses;             ///< T_0_k, one per frame
  std::vector<int> inliers;       ///< per frame k >= 1: inliers of the motion k-1 -> k
  int failed_frames = 0;          ///< motions with fewer than min_inliers (previous motion kept)
};

class OdometryBackEnd {
 public:
  /// Throws InvalidInputError for options out of range.
  explicit OdometryBackEnd(const OdometryBackEndOptions& options = {});

  /// Throws InvalidInputError when the tracks' header is not a rectified pair.
  OdometryResult run(const TrackSet& tracks) const;

 private:
  OdometryBackEndOptions options_;
};

}  // namespace oneshot_calib::core
