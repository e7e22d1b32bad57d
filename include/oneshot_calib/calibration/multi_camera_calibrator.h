#pragma once
/// N-camera calibration (KITTI's four cameras) in one solve: each camera its own
/// intrinsics and pose relative to camera 0, the board poses shared. Every pair (0, k)
/// is started as the stereo calibrator starts (startCalibration: matching, homography
/// start, radial-first solve, reseeding, sub-grids) and solved, and repaired as the
/// stereo calibration repairs a pair of views showing different corners
/// (pair_repairer.h); the pairs' targets are
/// merged into one placement per board camera 0 sees (multi_camera_target.h), then
/// Levenberg-Marquardt on the reprojection error of all cameras
/// (multi_camera_adjustment.h). With two cameras it is the stereo calibration.
/// Board-level sigmas and leave_one_board_out: the joint problem re-solved without each
/// placement (multi_camera_board_influence.h), each pair's jackknife over those.
#include "oneshot_calib/calibration/multi_camera_problem.h"
#include "oneshot_calib/calibration/multi_camera_result.h"

namespace oneshot_calib::core {

class MultiCameraCalibrator {
 public:
  /// Throws InvalidInputError for malformed input (fewer than two cameras, frames
  /// whose camera counts differ, fixed parameters of a camera the rig has not, and as
  /// StereoCalibrator), CalibrationError naming the camera pair for a pair from which
  /// no calibration can be computed (as StereoCalibrator::calibrate).
  MultiCameraResult calibrate(const MultiCameraProblem& problem) const;
};

/// Cameras 0 and k of the problem as a stereo problem (camera k the right camera); for
/// k >= 2 (KITTI's colour cameras, of other focal lengths) each frame carries the
/// matching of matchAcrossFocalLengths (focal_scaled_matching.h), pair (0, 1) is
/// matched as a stereo pair.
CalibrationProblem pairProblem(const MultiCameraProblem& problem, int k);

}  // namespace oneshot_calib::core
