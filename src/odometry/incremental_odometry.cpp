#include "oneshot_calib/odometry/incremental_odometry.h"

#include <utility>

#include "oneshot_calib/odometry/frame_pair_features.h"
#include "oneshot_calib/odometry/odometry_options_schema.h"

namespace oneshot_calib::core {
namespace {

const OdometryBackEndOptions& checked(const OdometryBackEndOptions& options) {
  checkOptions(options);
  return options;
}

}  // namespace

IncrementalOdometry::IncrementalOdometry(const RectifiedStereoCamera& camera, const OdometryBackEndOptions& options)
    : camera_(camera), options_(checked(options)), estimator_(camera, options) {
  if (options.window_frames >= 2) window_.emplace(camera, options);
}

OdometryStep IncrementalOdometry::add(const TrackedFrame& frame) {
  OdometryStep step;
  if (frames_ > 0) {
    FramePairFeatures pair;
    pairFrames(previous_, frame, camera_, options_.min_disparity_px, &pair);
    const unsigned seed = static_cast<unsigned>(options_.seed) * 2654435761u + static_cast<unsigned>(frames_);
    const MotionEstimate motion = estimator_.estimate(pair.X_prev_m, pair.next, seed);
    if (motion.valid) last_motion_ = motion.T_next_prev;
    step.inliers = motion.inliers;
    step.valid = motion.valid;
    T_0_prev_ = T_0_prev_ * last_motion_.inverse();
  }
  if (window_) {
    const std::deque<Eigen::Isometry3d>& window = window_->add(frame, T_0_prev_);
    T_0_prev_ = window.back();
    step.refined_T_0.assign(window.begin(), window.end() - 1);
  }
  step.T_0_k = T_0_prev_;
  previous_ = frame;
  ++frames_;
  return step;
}

}  // namespace oneshot_calib::core
