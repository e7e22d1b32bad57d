#include "oneshot_calib/refinement/track_odometry.h"

#include "oneshot_calib/errors.h"
#include "oneshot_calib/odometry/track_converter.h"

namespace oneshot_calib::core {

TrackOdometry::TrackOdometry(StereoCalibration reference, std::vector<TrackSet> tracks,
                             OdometryBackEndOptions back_end)
    : reference_(std::move(reference)), tracks_(std::move(tracks)), back_end_(back_end) {
  for (size_t i = 0; i < tracks_.size(); ++i)
    if (!tracksMatchRectification(tracks_[i], reference_.rectification))
      throw InvalidInputError("drive " + std::to_string(i + 1) +
                              ": its tracks were not made under the reference calibration");
}

PoseSequence TrackOdometry::poses(size_t drive, const StereoCalibration& calibration,
                                  const CalibrationResult&) const {
  const TrackConverter converter(reference_, calibration);
  return back_end_.run(converter.convert(tracks_.at(drive))).poses;
}

}  // namespace oneshot_calib::core
