#pragma once
/// A check of a stereo solve against each camera's own solve of the same boards.
///
/// Each camera alone fits its boards as well as the stereo solve can (the rig only adds
/// constraints that hold when every pair shows the same corners), so a stereo RMS far
/// above both mono RMS values means that some pair is not the same corners: two views
/// of different parts of one board, of the same size, that the matcher paired (a board
/// found partially in both images, e.g. under blur). Nothing else in the result shows it:
/// every board's RMS rises alike, so none is an outlier against the typical board
/// (docs/benchmarks.md, "Board matcher", session 6).
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"

namespace oneshot_calib::core {

/// The stereo RMS above this times the larger mono RMS is flagged.
constexpr double kStereoOverMonoRmsRatio = 2.0;

/// Solves each camera of the stereo `problem` alone (no board sigmas, no leave-one-out)
/// and adds a warning to *result when result->rms_total_px exceeds
/// kStereoOverMonoRmsRatio times the larger of the two mono RMS values. Returns that
/// larger mono RMS [px], or 0 when a camera cannot be solved alone (then no warning).
double checkAgainstMonoSolves(const CalibrationProblem& problem, CalibrationResult* result);

}  // namespace oneshot_calib::core
