#include "oneshot_calib/refinement/odometry_candidate_evaluator.h"

#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/odometry/odometry_metric.h"

namespace oneshot_calib::core {

OdometryCandidateEvaluator::OdometryCandidateEvaluator(CalibrationProblem problem, StereoCalibration reference,
                                                       std::vector<RefinementDrive> drives,
                                                       std::shared_ptr<const CandidateOdometry> odometry)
    : problem_(std::move(problem)),
      reference_(std::move(reference)),
      drives_(std::move(drives)),
      odometry_(std::move(odometry)) {
  if (!problem_.stereo) throw InvalidInputError("the grid search needs a stereo calibration problem");
  if (drives_.empty()) throw InvalidInputError("the grid search needs at least one drive with ground truth");
  if (!odometry_ || odometry_->driveCount() != drives_.size())
    throw InvalidInputError("the grid search's odometry runs on another number of drives than " +
                            std::to_string(drives_.size()));
  for (size_t i = 0; i < drives_.size(); ++i) {
    const RefinementDrive& drive = drives_[i];
    if (drive.ground_truth.size() != odometry_->frameCount(i))
      throw InvalidInputError("drive " + drive.name + ": its ground truth has " +
                              std::to_string(drive.ground_truth.size()) + " poses for " +
                              std::to_string(odometry_->frameCount(i)) + " frames");
    if (sequenceErrors(drive.ground_truth, drive.ground_truth).empty())
      throw InvalidInputError("drive " + drive.name + ": its ground truth is shorter than the KITTI metric's " +
                              "shortest segment (100 m)");
  }
  problem_.options.leave_one_board_out = false;
  one_shot_ = StereoCalibrator().calibrate(problem_);
}

CalibrationResult OdometryCandidateEvaluator::solve(const Candidate& candidate) const {
  CalibrationProblem problem = problem_;
  problem.options.fixed = fixedWithCandidate(problem_.options.fixed, candidate);
  return StereoCalibrator().calibrateFrom(problem, one_shot_);
}

StereoCalibration OdometryCandidateEvaluator::rectified(const StereoRig& rig) const {
  StereoCalibration calibration;
  calibration.rig = rig;
  RectificationOptions rectification;
  rectification.size_rect_px = reference_.rectification.size_rect_px;
  calibration.rectification = computeRectification(rig, rectification);
  return calibration;
}

DriveErrors OdometryCandidateEvaluator::odometryErrors(const CalibrationResult& solution) const {
  const StereoCalibration calibration = rectified(solution.rig);
  DriveErrors errors;
  std::vector<SegmentError> pooled;
  for (size_t i = 0; i < drives_.size(); ++i) {
    const std::vector<SegmentError> segments =
        sequenceErrors(drives_[i].ground_truth, odometry_->poses(i, calibration, solution));
    const MeanError mean = meanError(segments);
    errors.t_err_pct.push_back(mean.t_err_percent());
    errors.r_err_deg_per_100m.push_back(mean.r_err_deg_per_100m());
    pooled.insert(pooled.end(), segments.begin(), segments.end());
  }
  const MeanError mean = meanError(pooled);
  errors.pooled_t_err_pct = mean.t_err_percent();
  errors.pooled_r_err_deg_per_100m = mean.r_err_deg_per_100m();
  return errors;
}

CandidateResult OdometryCandidateEvaluator::evaluate(const Candidate& candidate) const {
  const CalibrationResult solution = solve(candidate);
  const DriveErrors errors = odometryErrors(solution);
  CandidateResult result;
  result.candidate = candidate;
  result.values = candidate.values;
  result.values.emplace_back("rms_total_px", solution.rms_total_px);
  result.values.emplace_back("t_err_pct", errors.pooled_t_err_pct);
  result.values.emplace_back("r_err_deg_per_100m", errors.pooled_r_err_deg_per_100m);
  for (size_t i = 0; i < drives_.size(); ++i) {
    result.values.emplace_back("t_err_pct." + drives_[i].name, errors.t_err_pct[i]);
    result.values.emplace_back("r_err_deg_per_100m." + drives_[i].name, errors.r_err_deg_per_100m[i]);
  }
  return result;
}

}  // namespace oneshot_calib::core
