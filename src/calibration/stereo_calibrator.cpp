#include "oneshot_calib/calibration/stereo_calibrator.h"

#include <chrono>
#include <limits>
#include <optional>

#include "oneshot_calib/calibration/board_jackknife.h"
#include "oneshot_calib/calibration/board_pose_reseeder.h"
#include "oneshot_calib/calibration/bundle_adjustment.h"
#include "oneshot_calib/calibration/calibration_checks.h"
#include "oneshot_calib/calibration/calibration_diagnostics.h"
#include "oneshot_calib/calibration/calibration_target.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/homography_initializer.h"
#include "oneshot_calib/calibration/mono_consistency_check.h"
#include "oneshot_calib/calibration/pair_repairer.h"
#include "oneshot_calib/calibration/parameter_uncertainty.h"
#include "oneshot_calib/calibration/sub_grid_pairer.h"

namespace oneshot_calib::core {
namespace {

bool allBoardsHaveCovariances(const std::vector<CalibrationTarget>& targets, bool stereo) {
  for (const CalibrationTarget& t : targets) {
    if (t.seenLeft() && t.left.covariances_px2.empty()) return false;
    if (stereo && t.seenRight() && t.right.covariances_px2.empty()) return false;
  }
  return true;
}

/// Re-solves without each target in turn, starting from the solution.
std::vector<BoardInfluence> leaveOneBoardOut(const std::vector<CalibrationTarget>& targets,
                                             const CalibrationParameters& solution, const CalibrationProblem& problem,
                                             bool weighted) {
  const Eigen::VectorXd reference = reportedValues(solution, problem.stereo);
  std::vector<BoardInfluence> influences;
  for (size_t i = 0; i < targets.size(); ++i) {
    BoardInfluence influence;
    influence.target = static_cast<int>(i);
    try {
      std::vector<CalibrationTarget> remaining = targets;
      remaining.erase(remaining.begin() + i);
      checkTargetCounts(remaining, problem);
      CalibrationParameters parameters = solution;
      BundleAdjustment adjustment(targets, problem.options, problem.stereo, weighted, &parameters,
                                  static_cast<int>(i));
      adjustment.solve();
      influence.shift = reportedValues(parameters, problem.stereo) - reference;
      influence.solved = true;
    } catch (const CalibrationError& e) {
      influence.reason = e.what();
      influence.shift = Eigen::VectorXd::Constant(reference.size(), std::numeric_limits<double>::quiet_NaN());
    }
    influences.push_back(influence);
  }
  return influences;
}

/// From the homography start (zero distortion), strong lens distortion such as
/// KITTI's (k1 about -0.37) can lead Levenberg-Marquardt into a local minimum when
/// every term is free at once. A first solve with k1 the only free distortion term
/// (k2, p1, p2, k3 held at zero unless the caller fixed them) gets the dominant
/// term right; the full solve starts from there.
void solveRadialFirst(const std::vector<CalibrationTarget>& targets, const CalibrationProblem& problem, bool weighted,
                      CalibrationParameters* parameters) {
  CalibrationOptions staged = problem.options;
  for (CameraFixes* fixes : {&staged.fixed.left, &staged.fixed.right})
    for (const Intrinsic term : {Intrinsic::k2, Intrinsic::p1, Intrinsic::p2, Intrinsic::k3})
      if (!fixes->isFixed(term)) fixes->fix(term, 0.0);
  BundleAdjustment(targets, staged, problem.stereo, weighted, parameters).solve();
}

/// The parameters of `start` with the fixed ones at their fixed values.
CalibrationParameters startParameters(const CalibrationResult& start, const CalibrationProblem& problem,
                                      size_t num_targets) {
  if (start.stereo != problem.stereo || start.board_poses.size() != num_targets)
    throw InvalidInputError("the warm start is a " + std::string(start.stereo ? "stereo" : "mono") + " result with " +
                            std::to_string(start.board_poses.size()) + " board poses, the problem is " +
                            (problem.stereo ? "stereo" : "mono") + " with " + std::to_string(num_targets));
  CalibrationParameters parameters;
  parameters.left = intrinsicBlock(start.rig.left);
  parameters.right = intrinsicBlock(start.rig.right);
  parameters.setRightPose(start.rig.R_right_left, start.rig.t_right_left_m);
  for (const BoardPoseEstimate& pose : start.board_poses)
    parameters.board_poses.push_back(poseBlock(pose.R_0b, pose.t_0b_m));
  const FixedParameters& fixed = problem.options.fixed;
  for (int i = 0; i < kNumIntrinsics; ++i) {
    if (fixed.left.values[i]) parameters.left[i] = *fixed.left.values[i];
    if (fixed.right.values[i]) parameters.right[i] = *fixed.right.values[i];
  }
  if (fixed.baseline_m) parameters.baseline_m[0] = *fixed.baseline_m;
  if (fixed.right_pose) parameters.setRightPose(fixed.right_pose->R_right_left, fixed.right_pose->t_right_left_m);
  return parameters;
}

bool isWeighted(const std::vector<CalibrationTarget>& targets, const CalibrationProblem& problem) {
  return problem.options.use_corner_covariances && allBoardsHaveCovariances(targets, problem.stereo);
}

/// The problem's targets; their counts checked (the error names the boards that fit no
/// entry of the board catalogue, which are in *left_out).
std::vector<CalibrationTarget> checkedTargets(const CalibrationProblem& problem, std::vector<LeftOutBoard>* left_out) {
  std::vector<CalibrationTarget> targets = buildCalibrationTargets(problem, left_out);
  try {
    checkTargetCounts(targets, problem);
  } catch (const CalibrationError& e) {
    if (left_out->empty()) throw;
    throw CalibrationError(std::string(e.what()) + " (" + std::to_string(left_out->size()) +
                           " detected boards fit no entry of the board catalogue, e.g. " + leftOutText(left_out->front()) +
                           ")");
  }
  return targets;
}

/// The one-shot start: homography initialisation, a radial-first solve, board poses
/// reseeded, then sub-grids paired with fuller views (their targets merged into *targets).
CalibrationParameters initialSolution(std::vector<CalibrationTarget>* targets, const CalibrationProblem& problem) {
  CalibrationParameters parameters = HomographyInitializer(problem.options)
                                         .initialize(*targets, problem.frames.front().left_size_px,
                                                     problem.frames.front().right_size_px, problem.stereo);
  checkBoardGeometry(*targets, parameters, problem);
  const bool weighted = isWeighted(*targets, problem);
  solveRadialFirst(*targets, problem, weighted, &parameters);
  reseedBoardPoses(*targets, &parameters);
  if (problem.stereo && hasSubGridCandidates(*targets)) {
    // Sub-grids are placed on the fuller views predicted through a solved rig, whose
    // board poses are checked for their mirror images (a sub-grid paired with a mirrored
    // view inherits its pose).
    BundleAdjustment adjustment(*targets, problem.options, problem.stereo, weighted, &parameters);
    solveWithReseededPoses(&adjustment, *targets, &parameters);
    pairSubGrids(targets, &parameters);
  }
  return parameters;
}

/// The final solve from `parameters` and everything computed from its solution.
CalibrationResult solveFrom(const std::vector<CalibrationTarget>& targets, const CalibrationProblem& problem,
                            CalibrationParameters parameters, const std::vector<LeftOutBoard>& left_out,
                            std::chrono::steady_clock::time_point start) {
  const CalibrationOptions& options = problem.options;
  CalibrationResult result;
  result.stereo = problem.stereo;
  std::vector<double> squares_m;
  for (const CalibrationTarget& t : targets) squares_m.push_back(t.square_m);
  result.square_m = mostCommonSquare(squares_m);
  result.left_out_boards = left_out;
  const bool weighted = isWeighted(targets, problem);
  if (options.use_corner_covariances && !weighted)
    result.warnings.push_back("some boards carry no corner covariances: every corner is weighted alike");

  BundleAdjustment adjustment(targets, options, problem.stereo, weighted, &parameters);
  const BundleAdjustment::SolveSummary summary = solveWithReseededPoses(&adjustment, targets, &parameters);
  result.iterations = summary.iterations;
  if (!summary.converged)
    result.warnings.push_back("the solver stopped at the iteration limit before converging");
  checkBoardGeometry(targets, parameters, problem);

  result.num_residuals = adjustment.numResiduals();
  result.num_free_parameters = adjustment.numFreeParameters();
  result.residual_variance =
      residualVariance(adjustment.sumSquaredResiduals(), result.num_residuals, result.num_free_parameters);
  fillParameterUncertainty(parameters, adjustment.blockCovariance(), result.residual_variance, problem, &result);
  fillResidualDiagnostics(targets, parameters, problem, &result);
  if (options.leave_one_board_out || options.board_sigmas) {
    std::vector<BoardInfluence> influences = leaveOneBoardOut(targets, parameters, problem, weighted);
    if (options.board_sigmas) addBoardSigmas(influences, problem, &result);
    if (options.leave_one_board_out) result.leave_one_out = std::move(influences);
  }

  const cv::Size left_size = problem.frames.front().left_size_px;
  const cv::Size right_size = problem.frames.front().right_size_px;
  result.rig = parameters.rig(left_size, right_size);
  if (!problem.stereo) {
    result.rig.right = CameraModel();
    result.rig.R_right_left.setIdentity();
    result.rig.t_right_left_m.setZero();
  }
  result.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

/// After `flagged` failed the check against the mono solves (mono_consistency_check.h):
/// the pairs that show different corners split and, where their views are placed on
/// each other, re-paired (pair_repairer.h); the repaired start solved when it passes
/// the check (with a warning naming each pair), else `flagged` with the check's warning.
CalibrationResult repairedResult(const CalibrationStart& one_shot, const CalibrationProblem& problem,
                                 double mono_rms_px, CalibrationResult flagged,
                                 std::chrono::steady_clock::time_point start) {
  const std::optional<PairRepair> repair =
      repairMispairedPairs(one_shot.targets, flagged.rms_total_px, mono_rms_px, problem);
  if (!repair || !repair->fits) {
    flagged.warnings.push_back(mispairingWarning(flagged.rms_total_px, mono_rms_px));
    return flagged;
  }
  CalibrationResult result = solveFrom(repair->targets, problem, repair->parameters, one_shot.left_out, start);
  for (const RepairStep& step : repair->steps) result.warnings.push_back(repairWarning(step, mono_rms_px));
  return result;
}

/// Whether the targets are the placements of `result`, in its order (frame, views, grid).
bool samePlacements(const std::vector<CalibrationTarget>& targets, const CalibrationResult& result) {
  if (targets.size() != result.board_poses.size()) return false;
  for (size_t i = 0; i < targets.size(); ++i) {
    const CalibrationTarget& t = targets[i];
    const BoardPoseEstimate& p = result.board_poses[i];
    if (p.frame != t.frame || p.left_id != (t.seenLeft() ? t.left.id : -1) ||
        p.right_id != (t.seenRight() ? t.right.id : -1) || p.rows != t.rows || p.cols != t.cols)
      return false;
  }
  return true;
}

/// The repair StereoCalibrator::calibrate makes of the problem's one-shot start;
/// nullopt when its solve passes the check against the mono solves.
std::optional<PairRepair> repairOfOneShot(const CalibrationProblem& problem) {
  CalibrationStart one_shot = startCalibration(problem);
  BundleAdjustment adjustment(one_shot.targets, problem.options, true, one_shot.weighted, &one_shot.parameters);
  solveWithReseededPoses(&adjustment, one_shot.targets, &one_shot.parameters);  // as solveFrom solves
  const double rms_px = cornerRmsPx(one_shot.targets, one_shot.parameters, problem);
  const std::optional<double> mono_rms_px = largerMonoRmsPx(problem);
  if (!mono_rms_px || fitsLikeMono(rms_px, *mono_rms_px)) return std::nullopt;
  return repairMispairedPairs(one_shot.targets, rms_px, *mono_rms_px, problem);
}

}  // namespace

CalibrationStart startCalibration(const CalibrationProblem& problem) {
  validateCalibrationProblem(problem);
  CalibrationStart start;
  start.targets = checkedTargets(problem, &start.left_out);
  start.parameters = initialSolution(&start.targets, problem);
  start.weighted = isWeighted(start.targets, problem);
  return start;
}

CalibrationParameters solvedStartFrom(std::vector<CalibrationTarget>* targets, const CalibrationProblem& problem) {
  CalibrationParameters parameters = initialSolution(targets, problem);
  BundleAdjustment adjustment(*targets, problem.options, problem.stereo, isWeighted(*targets, problem), &parameters);
  solveWithReseededPoses(&adjustment, *targets, &parameters);
  return parameters;
}

CalibrationResult StereoCalibrator::calibrate(const CalibrationProblem& problem) const {
  const auto start = std::chrono::steady_clock::now();
  const CalibrationStart one_shot = startCalibration(problem);
  CalibrationResult result = solveFrom(one_shot.targets, problem, one_shot.parameters, one_shot.left_out, start);
  if (!problem.stereo) return result;
  const std::optional<double> mono_rms_px = largerMonoRmsPx(problem);
  if (!mono_rms_px || fitsLikeMono(result.rms_total_px, *mono_rms_px)) return result;
  return repairedResult(one_shot, problem, *mono_rms_px, std::move(result), start);
}

CalibrationResult StereoCalibrator::calibrateFrom(const CalibrationProblem& problem,
                                                  const CalibrationResult& start_result) const {
  const auto start = std::chrono::steady_clock::now();
  validateCalibrationProblem(problem);
  std::vector<LeftOutBoard> left_out;
  std::vector<CalibrationTarget> targets = checkedTargets(problem, &left_out);
  // The start's board poses are those of the targets after sub-grid pairing: pair the same.
  if (problem.stereo && hasSubGridCandidates(targets)) initialSolution(&targets, problem);
  if (problem.stereo && !samePlacements(targets, start_result)) {
    // A start whose mispaired views were repaired has the repair's placements.
    const std::optional<PairRepair> repair = repairOfOneShot(problem);
    if (repair && repair->fits) targets = repair->targets;
    if (targets.size() == start_result.board_poses.size() && !samePlacements(targets, start_result))
      throw InvalidInputError("the warm start's board placements are not those of the problem's one-shot solve");
  }
  return solveFrom(targets, problem, startParameters(start_result, problem, targets.size()), left_out, start);
}

}  // namespace oneshot_calib::core
