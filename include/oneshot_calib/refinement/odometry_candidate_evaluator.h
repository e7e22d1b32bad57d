#pragma once
/// The grid search's evaluation of a candidate (docs/refinement.md): the candidate's
/// fx0, cx0, cy0 and baseline_m held fixed (CalibrationOptions::fixed), the rest of the
/// rig re-solved from the one-shot solution (StereoCalibrator::calibrateFrom), its
/// rectification computed, and on every training drive the odometry run in it
/// (candidate_odometry.h: the cached-track back end, or an external command); scored by
/// the KITTI metric against each drive's ground truth, pooled over the segments of all
/// drives.
#include <memory>
#include <string>
#include <vector>

#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/geometry/stereo_calibration.h"
#include "oneshot_calib/refinement/candidate.h"
#include "oneshot_calib/refinement/candidate_odometry.h"

namespace oneshot_calib::core {

/// A training drive: its name (e.g. "00" or a folder's name) and the ground truth, one
/// pose per frame.
struct RefinementDrive {
  std::string name;
  PoseSequence ground_truth;
};

/// The odometry of one calibration on the drives.
struct DriveErrors {
  std::vector<double> t_err_pct, r_err_deg_per_100m;  ///< per drive
  double pooled_t_err_pct = 0.0, pooled_r_err_deg_per_100m = 0.0;
};

class OdometryCandidateEvaluator {
 public:
  /// Solves the one-shot problem (the warm start of every candidate); `odometry` runs on
  /// the drives in their order, every candidate rectified to `reference`'s rectified
  /// size. Throws InvalidInputError for a mono problem, no drive, another number of
  /// drives than the odometry has, a drive whose ground truth has another number of
  /// poses than it has frames, or a drive too short for any KITTI segment;
  /// CalibrationError as StereoCalibrator::calibrate.
  OdometryCandidateEvaluator(CalibrationProblem problem, StereoCalibration reference,
                             std::vector<RefinementDrive> drives, std::shared_ptr<const CandidateOdometry> odometry);

  const CalibrationResult& oneShotSolution() const { return one_shot_; }
  const std::vector<RefinementDrive>& drives() const { return drives_; }

  /// The calibration of a candidate (its values held, the rest re-solved). Throws
  /// CalibrationError when it is degenerate there, InvalidInputError for a value that
  /// cannot be fixed.
  CalibrationResult solve(const Candidate& candidate) const;
  /// A rig with its rectification to the reference's rectified size (what the odometry
  /// of a candidate runs in).
  StereoCalibration rectified(const StereoRig& rig) const;
  /// The odometry errors of a candidate's calibration on the drives (throws as
  /// CandidateOdometry::poses).
  DriveErrors odometryErrors(const CalibrationResult& solution) const;
  /// The result's values: the candidate's own, "rms_total_px", "t_err_pct",
  /// "r_err_deg_per_100m" (pooled), then "t_err_pct.NAME" and "r_err_deg_per_100m.NAME"
  /// per drive.
  CandidateResult evaluate(const Candidate& candidate) const;

 private:
  CalibrationProblem problem_;
  StereoCalibration reference_;
  std::vector<RefinementDrive> drives_;
  std::shared_ptr<const CandidateOdometry> odometry_;
  CalibrationResult one_shot_;
};

}  // namespace oneshot_calib::core
