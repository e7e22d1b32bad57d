#include "oneshot_calib/odometry/odometry_back_end.h"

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
  std::vector<Eigen::Vector3d> X_prev_m;
  std::vector<StereoObservation> next;
  for (size_t k = 1; k < tracks.frames.size(); ++k) {
    const TrackedFrame& a = tracks.frames[k - 1];
    const TrackedFrame& b = tracks.frames[k];
    X_prev_m.clear();
    next.clear();
    // Both frames are sorted by track id: one merge pairs them.
    for (size_t i = 0, j = 0; i < a.size() && j < b.size();) {
      if (a[i].track_id < b[j].track_id) {
        ++i;
      } else if (b[j].track_id < a[i].track_id) {
        ++j;
      } else {
        Eigen::Vector3d X;
        if (camera.triangulate(a[i], options_.min_disparity_px, &X)) {
          X_prev_m.push_back(X);
          next.push_back(b[j]);
        }
        ++i;
        ++j;
      }
    }
    const MotionEstimate motion =
        estimator.estimate(X_prev_m, next, static_cast<unsigned>(options_.seed) * 2654435761u + static_cast<unsigned>(k));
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
