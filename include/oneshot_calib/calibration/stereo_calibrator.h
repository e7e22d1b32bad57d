#pragma once
/// Stereo (or mono) calibration from detected boards: matching, homography
/// initialisation, Levenberg-Marquardt on the reprojection error (Ceres), the
/// covariance of the estimate and diagnostics. docs/calibration.md describes the
/// model and the solver.
#include <vector>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/calibration/calibration_target.h"

namespace oneshot_calib::core {

/// The one-shot start of a problem, what StereoCalibrator::calibrate solves from: the
/// targets (sub-grids paired with fuller views), the parameters after the homography
/// initialisation, the radial-first solve and the reseeding of the board poses, and
/// the boards the catalogue left out. MultiCameraCalibrator starts each camera pair
/// from it.
struct CalibrationStart {
  std::vector<CalibrationTarget> targets;
  CalibrationParameters parameters;  ///< one board pose per target
  std::vector<LeftOutBoard> left_out;
  bool weighted = false;  ///< corners weighted by their covariances (option on, every board has them)
};

/// Validates the problem and computes its start; throws as StereoCalibrator::calibrate.
CalibrationStart startCalibration(const CalibrationProblem& problem);

/// The start of `problem` from the given targets instead of the matcher's (pairs split
/// or re-paired, pair_repairer.h), computed as startCalibration computes it (sub-grids
/// paired into *targets), then solved (Levenberg-Marquardt, board poses reseeded after
/// the solve as in every joint solve, board_pose_reseeder.h; no covariance). Throws
/// CalibrationError as StereoCalibrator::calibrate.
CalibrationParameters solvedStartFrom(std::vector<CalibrationTarget>* targets, const CalibrationProblem& problem);

class StereoCalibrator {
 public:
  /// Calibrates; throws InvalidInputError for malformed input (bad options, boards
  /// whose corner count disagrees with their size) and CalibrationError, naming the
  /// cause, for input from which no calibration can be computed: fewer than two
  /// boards in a camera, a camera without boards, no board seen by both cameras,
  /// boards all fronto-parallel or all in one plane, image sizes that differ between
  /// frames or do not hold the corners, a rank-deficient problem.
  CalibrationResult calibrate(const CalibrationProblem& problem) const;

  /// Warm start: the same solve, started from `start` (an earlier result of a problem
  /// with the same frames, e.g. with other fixed values) instead of the homography
  /// initialisation; fixed parameters enter at their fixed values. The refinement's
  /// grid searches and sensitivity curves step through neighbouring solutions with it.
  /// Throws as calibrate(), and InvalidInputError when `start` has another number of
  /// board poses or another mode (mono / stereo).
  CalibrationResult calibrateFrom(const CalibrationProblem& problem, const CalibrationResult& start) const;
};

}  // namespace oneshot_calib::core
