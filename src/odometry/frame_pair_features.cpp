#include "oneshot_calib/odometry/frame_pair_features.h"

namespace oneshot_calib::core {

void pairFrames(const TrackedFrame& previous, const TrackedFrame& next, const RectifiedStereoCamera& camera,
                double min_disparity_px, FramePairFeatures* out) {
  out->X_prev_m.clear();
  out->next.clear();
  for (size_t i = 0, j = 0; i < previous.size() && j < next.size();) {
    if (previous[i].track_id < next[j].track_id) {
      ++i;
    } else if (next[j].track_id < previous[i].track_id) {
      ++j;
    } else {
      Eigen::Vector3d X;
      if (camera.triangulate(previous[i], min_disparity_px, &X)) {
        out->X_prev_m.push_back(X);
        out->next.push_back(next[j]);
      }
      ++i;
      ++j;
    }
  }
}

}  // namespace oneshot_calib::core
