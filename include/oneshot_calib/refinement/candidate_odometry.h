#pragma once
/// The odometry a grid-search candidate is scored by (docs/refinement.md): the poses of
/// each training drive under the candidate's calibration, which OdometryCandidateEvaluator
/// scores with the KITTI metric. TrackOdometry (track_odometry.h, `--odometry builtin`)
/// runs the back end on cached tracks; CommandOdometry (command_odometry.h,
/// `--odometry-command`) runs an external program on images rectified with the candidate.
#include <cstddef>

#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/geometry/stereo_calibration.h"
#include "oneshot_calib/odometry/pose_file.h"

namespace oneshot_calib::core {

class CandidateOdometry {
 public:
  virtual ~CandidateOdometry() = default;
  /// The drives the odometry runs on.
  virtual size_t driveCount() const = 0;
  /// The number of frames of drive `drive` (< driveCount()).
  virtual size_t frameCount(size_t drive) const = 0;
  /// The poses T_0_k of drive `drive`, one per frame, under `calibration` (the
  /// candidate's rig and its rectification, what the odometry runs in); `solution` is the
  /// candidate's whole calibration (for files of every format). Throws ExecutionError when
  /// the odometry fails (the candidate then is a failed result), IoError when the drive's
  /// inputs cannot be read.
  virtual PoseSequence poses(size_t drive, const StereoCalibration& calibration,
                             const CalibrationResult& solution) const = 0;
};

}  // namespace oneshot_calib::core
