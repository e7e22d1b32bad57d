#pragma once
/// The repair of a stereo start whose solve fits far worse than each camera alone
/// (mono_consistency_check.h): some pair shows different corners in the two cameras,
/// e.g. two same-size views of different parts of one board (a 7x5 found as rows 0-5
/// on the left and rows 1-6 on the right, docs/benchmarks.md, "Board matcher").
///
/// Greedy, at most kMaxRepairedPairs rounds. A round solves the start once with each
/// pair in turn split into two boards, one per camera, and keeps the split of the
/// lowest RMS; then the split's right view is placed on its left view's board through
/// the split's solved rig, at every quarter turn its grid allows and every offset
/// sharing kMinSharedGridLines rows and columns (sub_grid_pairer.h, pairShiftedView,
/// the test that pairs sub-grids), and when placed the two views are re-paired there
/// and solved once more; the re-pairing is kept when its RMS is within
/// kRePairedRmsRatio of the split's, else the two boards stay. The rounds end when
/// the solve fits like the mono solves or no split lowers the RMS. Cost: at most
/// kMaxRepairedPairs x (pairs + 1) solves of the one-shot start (each from the
/// homography initialisation, StereoCalibrator's startCalibration without the
/// matcher), only for a start that failed the check.
#include <optional>
#include <string>
#include <vector>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_target.h"
#include "oneshot_calib/calibration/sub_grid_pairer.h"

namespace oneshot_calib::core {

/// Rounds of the greedy repair: pairs split (and perhaps re-paired) at most.
constexpr int kMaxRepairedPairs = 3;
/// A re-pairing at the placed offset is kept when its RMS is at most this times the
/// RMS of the split it came from: the views' corners then agree with the rig.
constexpr double kRePairedRmsRatio = 1.25;

/// One pair the repair took apart.
struct RepairStep {
  int frame = 0;
  int left_id = -1;   ///< Board::id of the left view
  int right_id = -1;  ///< Board::id of the right view
  double rms_before_px = 0.0;  ///< the solve's RMS with the pair as the matcher paired it
  double rms_px = 0.0;         ///< after the step
  /// Re-paired: the right view's turns (relative to the matcher's) and its offset from
  /// the left view's grid [corners]. Nullopt: left as two boards, one per camera.
  std::optional<ViewPlacement> re_paired;
};

struct PairRepair {
  std::vector<CalibrationTarget> targets;
  CalibrationParameters parameters;  ///< the repaired start, solved
  double rms_px = 0.0;               ///< its corner RMS over both cameras
  std::vector<RepairStep> steps;
  int solves = 0;     ///< solves of the start tried
  bool fits = false;  ///< the repaired solve fits like the mono solves (fitsLikeMono)
};

/// The corner RMS [px] over both cameras of `targets` at `parameters`.
double cornerRmsPx(const std::vector<CalibrationTarget>& targets, const CalibrationParameters& parameters,
                   const CalibrationProblem& problem);

/// Repairs the stereo start `targets`, whose solve has corner RMS rms_px against the
/// larger mono RMS mono_rms_px, as above; nullopt when no split lowers the RMS.
std::optional<PairRepair> repairMispairedPairs(const std::vector<CalibrationTarget>& targets, double rms_px,
                                               double mono_rms_px, const CalibrationProblem& problem);

/// The warning naming a step's pair and what was done with it.
std::string repairWarning(const RepairStep& step, double mono_rms_px);

}  // namespace oneshot_calib::core
