#include "oneshot_calib/odometry/odometry_back_end.h"

#include "oneshot_calib/odometry/incremental_odometry.h"
#include "oneshot_calib/odometry/odometry_options_schema.h"

namespace oneshot_calib::core {

OdometryBackEnd::OdometryBackEnd(const OdometryBackEndOptions& options) : options_(options) { checkOptions(options); }

OdometryResult OdometryBackEnd::run(const TrackSet& tracks) const {
  IncrementalOdometry odometry(RectifiedStereoCamera::fromTracks(tracks), options_);
  OdometryResult result;
  for (const TrackedFrame& frame : tracks.frames) {
    const bool first = odometry.frames() == 0;
    const OdometryStep step = odometry.add(frame);
    const size_t refined = step.refined_T_0.size();
    for (size_t j = 0; j < refined; ++j) {
      result.poses[result.poses.size() - refined + j] = step.refined_T_0[j].matrix();
    }
    result.poses.push_back(step.T_0_k.matrix());
    if (first) continue;
    result.inliers.push_back(step.inliers);
    if (!step.valid) ++result.failed_frames;
  }
  return result;
}

}  // namespace oneshot_calib::core
