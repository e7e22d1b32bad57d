#include "oneshot_calib/calibration/multi_camera_calibrator.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "oneshot_calib/calibration/board_jackknife.h"
#include "oneshot_calib/calibration/board_pose_reseeder.h"
#include "oneshot_calib/calibration/bundle_adjustment.h"
#include "oneshot_calib/calibration/calibration_diagnostics.h"
#include "oneshot_calib/calibration/focal_scaled_matching.h"
#include "oneshot_calib/calibration/mono_consistency_check.h"
#include "oneshot_calib/calibration/multi_camera_adjustment.h"
#include "oneshot_calib/calibration/multi_camera_board_influence.h"
#include "oneshot_calib/calibration/pair_repairer.h"
#include "oneshot_calib/calibration/parameter_uncertainty.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

std::string pairName(int k) { return "cameras 00 and " + kittiCameraNumber(k); }

/// The number of cameras; throws for input the N-camera calibration does not take.
int validateMultiCameraProblem(const MultiCameraProblem& problem) {
  if (problem.frames.empty()) throw CalibrationError("no frames to calibrate from");
  const size_t cameras = problem.frames.front().sizes_px.size();
  if (cameras < 2) throw InvalidInputError("a multi-camera calibration needs at least two cameras");
  for (size_t f = 0; f < problem.frames.size(); ++f) {
    const MultiCameraFrame& frame = problem.frames[f];
    if (frame.sizes_px.size() != cameras || frame.boards.size() != cameras)
      throw InvalidInputError("frame " + std::to_string(f) + " has " + std::to_string(frame.sizes_px.size()) +
                              " image sizes and " + std::to_string(frame.boards.size()) + " board lists, frame 0 " +
                              std::to_string(cameras) + " cameras");
  }
  for (int k = static_cast<int>(cameras); k < kMaxFixedCameras; ++k)
    if (problem.options.fixed.camera(k).count() > 0)
      throw InvalidInputError("fixed parameters of camera " + kittiCameraNumber(k) + ", but " +
                              std::to_string(cameras) + " cameras");
  return static_cast<int>(cameras);
}

/// Pair (0, k)'s start, solved as a stereo problem, and its mean squared residual.
struct SolvedPair {
  CalibrationStart start;
  double mean_squared_residual = 0.0;
  int paired = 0;  ///< targets both cameras see
};

SolvedPair solvedPair(const CalibrationProblem& problem, int k) {
  try {
    SolvedPair solved{startCalibration(problem)};
    BundleAdjustment adjustment(solved.start.targets, problem.options, true, solved.start.weighted,
                                &solved.start.parameters);
    solveWithReseededPoses(&adjustment, solved.start.targets, &solved.start.parameters);
    solved.mean_squared_residual = adjustment.sumSquaredResiduals() / adjustment.numResiduals();
    for (const CalibrationTarget& t : solved.start.targets) solved.paired += t.seenLeft() && t.seenRight();
    return solved;
  } catch (const CalibrationError& e) {
    throw CalibrationError(pairName(k) + ": " + e.what());
  }
}

/// A wrong pair of boards (two boards taken for one) raises a pair's residuals many
/// times (0.02 px RMS to 0.5 px and more); a correct matching with a board more or
/// less changes them little.
constexpr double kWrongPairResidualRatio = 2.0;

/// Pair (0, k) solved with the focal-scaled matching (pairProblem) and, for a colour
/// camera, with the stereo matcher's own too: the scaled matching pairs more boards of
/// cameras of other focal lengths, but its focal ratio comes from one-shot homographies
/// and can mislead it; the one with more pairs is kept unless its residuals show a
/// wrong pair (kWrongPairResidualRatio times the other's).
SolvedPair bestSolvedPair(const CalibrationProblem& problem, int k) {
  if (k < 2) return solvedPair(problem, k);
  CalibrationProblem plain = problem;
  for (CalibrationFrame& frame : plain.frames) frame.matching.reset();
  std::optional<SolvedPair> scaled, unscaled;
  try {
    scaled = solvedPair(problem, k);
  } catch (const CalibrationError&) {
    return solvedPair(plain, k);
  }
  try {
    unscaled = solvedPair(plain, k);
  } catch (const CalibrationError&) {
    return *scaled;
  }
  const bool scaled_first = scaled->paired >= unscaled->paired;
  SolvedPair& more = scaled_first ? *scaled : *unscaled;
  SolvedPair& fewer = scaled_first ? *unscaled : *scaled;
  return more.mean_squared_residual <= kWrongPairResidualRatio * kWrongPairResidualRatio * fewer.mean_squared_residual
             ? more
             : fewer;
}

/// Pair (0, k)'s solved start, repaired as StereoCalibrator::calibrate repairs a stereo
/// solve when it fits far worse than each camera alone (a pair of views showing
/// different corners: mono_consistency_check.h, pair_repairer.h); warnings name the
/// pairs repaired, or the failed check.
/// camera0_mono_rms_px: camera 0's mono RMS, the same in every pair (monoRmsPx).
CalibrationStart repairedStart(const CalibrationProblem& problem, CalibrationStart start, int k,
                               std::optional<double> camera0_mono_rms_px, std::vector<std::string>* warnings) {
  const double rms_px = cornerRmsPx(start.targets, start.parameters, problem);
  const std::optional<double> camera_k_mono_rms_px =
      camera0_mono_rms_px ? monoRmsPx(problem, CameraId::kRight) : std::nullopt;
  if (!camera_k_mono_rms_px) return start;
  const double mono_rms_px = std::max(*camera0_mono_rms_px, *camera_k_mono_rms_px);
  if (fitsLikeMono(rms_px, mono_rms_px)) return start;
  std::optional<PairRepair> repair = repairMispairedPairs(start.targets, rms_px, mono_rms_px, problem);
  if (!repair || !repair->fits) {
    warnings->push_back(pairName(k) + ": " + mispairingWarning(rms_px, mono_rms_px));
    return start;
  }
  for (const RepairStep& step : repair->steps) warnings->push_back(pairName(k) + ": " + repairWarning(step, mono_rms_px));
  start.targets = std::move(repair->targets);
  start.parameters = std::move(repair->parameters);
  return start;
}

/// Pair (0, k)'s stereo result from the joint solution.
CalibrationResult pairResult(const CalibrationProblem& problem, const CalibrationStart& start,
                             const CalibrationParameters& parameters, const Eigen::MatrixXd& covariance,
                             const MultiCameraResult& joint) {
  CalibrationResult result;
  result.stereo = true;
  std::vector<double> squares_m;
  for (const CalibrationTarget& t : start.targets) squares_m.push_back(t.square_m);
  result.square_m = mostCommonSquare(squares_m);
  result.left_out_boards = start.left_out;
  result.residual_variance = joint.residual_variance;
  result.num_residuals = joint.num_residuals;
  result.num_free_parameters = joint.num_free_parameters;
  result.iterations = joint.iterations;
  result.warnings = joint.warnings;
  fillParameterUncertainty(parameters, covariance, joint.residual_variance, problem, &result);
  fillResidualDiagnostics(start.targets, parameters, problem, &result);
  const CalibrationFrame& frame = problem.frames.front();
  result.rig = parameters.rig(frame.left_size_px, frame.right_size_px);
  return result;
}

}  // namespace

CalibrationProblem pairProblem(const MultiCameraProblem& problem, int k) {
  CalibrationProblem pair;
  pair.stereo = true;
  pair.options = problem.options;
  // Camera k is the pair's right camera; the fixed baseline and pose are camera 01's.
  FixedParameters& fixed = pair.options.fixed;
  fixed.right = problem.options.fixed.camera(k);
  fixed.colour = {};
  if (k != 1) {
    fixed.baseline_m.reset();
    fixed.right_pose.reset();
  }
  pair.boards = problem.boards;
  for (const MultiCameraFrame& frame : problem.frames) {
    pair.frames.push_back({frame.sizes_px[0], frame.sizes_px[k], frame.boards[0], frame.boards[k], std::nullopt});
    if (k >= 2)
      pair.frames.back().matching =
          matchAcrossFocalLengths(frame.boards[0], frame.sizes_px[0], frame.boards[k], frame.sizes_px[k], pair);
  }
  return pair;
}

MultiCameraResult MultiCameraCalibrator::calibrate(const MultiCameraProblem& problem) const {
  const auto start_time = std::chrono::steady_clock::now();
  const int cameras = validateMultiCameraProblem(problem);
  std::vector<CalibrationProblem> pair_problems;
  std::vector<CalibrationStart> starts;
  std::vector<std::vector<CalibrationTarget>> pair_targets;
  std::vector<CalibrationParameters> pair_parameters;
  bool weighted = true;
  std::vector<std::string> repair_warnings;
  std::optional<double> camera0_mono_rms_px;
  for (int k = 1; k < cameras; ++k) {
    pair_problems.push_back(pairProblem(problem, k));
    if (k == 1) camera0_mono_rms_px = monoRmsPx(pair_problems.back(), CameraId::kLeft);
    starts.push_back(repairedStart(pair_problems.back(), bestSolvedPair(pair_problems.back(), k).start, k,
                                   camera0_mono_rms_px, &repair_warnings));
    pair_targets.push_back(starts.back().targets);
    pair_parameters.push_back(starts.back().parameters);
    weighted = weighted && starts.back().weighted;
  }
  const MultiCameraTargets merged = mergePairTargets(pair_targets, pair_parameters);
  MultiCameraParameters parameters = mergePairParameters(pair_parameters, merged);

  MultiCameraResult result;
  result.warnings = std::move(repair_warnings);
  if (problem.options.use_corner_covariances && !weighted)
    result.warnings.push_back("some boards carry no corner covariances: every corner is weighted alike");
  MultiCameraAdjustment adjustment(merged.targets, problem.options, weighted, &parameters);
  const CalibrationSolveSummary summary = adjustment.solve();
  if (!summary.converged) result.warnings.push_back("the solver stopped at the iteration limit before converging");
  result.iterations = summary.iterations;
  result.num_targets = static_cast<int>(merged.targets.size());
  result.num_residuals = adjustment.numResiduals();
  result.num_free_parameters = adjustment.numFreeParameters();
  result.residual_variance =
      residualVariance(adjustment.sumSquaredResiduals(), result.num_residuals, result.num_free_parameters);

  for (int k = 1; k < cameras; ++k) {
    const CalibrationParameters pair = parameters.pair(k, merged.links[k - 1]);
    result.pairs.push_back(
        pairResult(pair_problems[k - 1], starts[k - 1], pair, adjustment.pairCovariance(k), result));
    if (k == 1) result.rms_px.push_back(result.pairs.back().rms_left_px);
    result.rms_px.push_back(result.pairs.back().rms_right_px);
  }
  if (problem.options.board_sigmas || problem.options.leave_one_board_out) {
    const std::vector<std::vector<BoardInfluence>> influences =
        multiCameraLeaveOneBoardOut(merged, parameters, problem.options, weighted);
    for (int k = 1; k < cameras; ++k) {
      CalibrationResult& pair = result.pairs[k - 1];
      if (problem.options.board_sigmas) addBoardSigmas(influences[k - 1], pair_problems[k - 1], &pair);
      if (problem.options.leave_one_board_out) pair.leave_one_out = pairLeaveOneBoardOut(influences[k - 1], merged.links[k - 1]);
    }
  }
  result.square_m = result.pairs.front().square_m;
  result.rig = parameters.rig(problem.frames.front().sizes_px);
  result.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

}  // namespace oneshot_calib::core
