#include "oneshot_calib/odometry/odometry_back_end.h"

#include "oneshot_calib/odometry/frame_pair_features.h"
#include "oneshot_calib/odometry/motion_estimator.h"
#include "oneshot_calib/odometry/odometry_options_schema.h"

namespace oneshot_calib::core {

OdometryBackEnd::OdometryBackEnd(const OdometryBackEndOptions& options) : options_(options) { checkOptions(options); }

OdometryResult OdometryBackEnd::run(const TrackSet& tracks) const {
  const RectifiedStereoCamera camera = RectifiedStereoCamera::fromTracks(tracks);
  const MotionEstimator estimator(camera, options_);
  OdometryResult result;
  if (tracks.frames.empty()) return result;
  result.poses.push_back(Eigen::Matrix4d::Identity());
  Eigen::Isometry3d T_0_prev = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d last_motion = Eigen::Isometry3d::Identity();
  FramePairFeatures pair;
  for (size_t k = 1; k < tracks.frames.size(); ++k) {
    pairFrames(tracks.frames[k - 1], tracks.frames[k], camera, options_.min_disparity_px, &pair);
    const unsigned seed = static_cast<unsigned>(options_.seed) * 2654435761u + static_cast<unsigned>(k);
    const MotionEstimate motion = estimator.estimate(pair.X_prev_m, pair.next, seed);
    if (motion.valid) {
      last_motion = motion.T_next_prev;
    } else {
      ++result.failed_frames;
    }
    result.inliers.push_back(motion.inliers);
    T_0_prev = T_0_prev * last_motion.inverse();
    result.poses.push_back(T_0_prev.matrix());
  }
  return result;
}

}  // namespace oneshot_calib::core
