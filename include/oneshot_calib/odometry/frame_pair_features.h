#pragma once
/// The features two consecutive frames share, as motion estimation takes them: each
/// track seen in both, triangulated at the first frame, observed in the second.
#include <vector>

#include <Eigen/Core>

#include "oneshot_calib/odometry/rectified_stereo_camera.h"
#include "oneshot_calib/odometry/track_file.h"

namespace oneshot_calib::core {

struct FramePairFeatures {
  std::vector<Eigen::Vector3d> X_prev_m;   ///< points of frame t (rectified left frame) [m]
  std::vector<StereoObservation> next;     ///< the same tracks in frame t+1
};

/// Pairs the frames' tracks by id (both sorted); tracks with less than
/// min_disparity_px at frame t are left out. Reuses out's storage.
void pairFrames(const TrackedFrame& previous, const TrackedFrame& next, const RectifiedStereoCamera& camera,
                double min_disparity_px, FramePairFeatures* out);

}  // namespace oneshot_calib::core
