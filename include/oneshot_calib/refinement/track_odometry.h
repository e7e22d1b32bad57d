#pragma once
/// `--odometry builtin` (docs/refinement.md): each drive's front-end tracks, made once
/// under the reference calibration, converted into the candidate's rectification
/// (TrackConverter) and run through the odometry back end.
#include <vector>

#include "oneshot_calib/odometry/odometry_back_end.h"
#include "oneshot_calib/refinement/candidate_odometry.h"

namespace oneshot_calib::core {

class TrackOdometry : public CandidateOdometry {
 public:
  /// Throws InvalidInputError when some tracks were not made under `reference`'s
  /// rectification (naming the drive's index).
  TrackOdometry(StereoCalibration reference, std::vector<TrackSet> tracks, OdometryBackEndOptions back_end = {});

  size_t driveCount() const override { return tracks_.size(); }
  size_t frameCount(size_t drive) const override { return tracks_.at(drive).frames.size(); }
  PoseSequence poses(size_t drive, const StereoCalibration& calibration,
                     const CalibrationResult& solution) const override;

 private:
  StereoCalibration reference_;
  std::vector<TrackSet> tracks_;
  OdometryBackEnd back_end_;
};

}  // namespace oneshot_calib::core
