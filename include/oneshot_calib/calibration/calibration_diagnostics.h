#pragma once
/// Residual diagnostics of a solved calibration: RMS per board, camera and in all,
/// and the boards whose RMS is far above the others'.
#include <vector>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/calibration/calibration_target.h"

namespace oneshot_calib::core {

/// Fills result->boards, rms_left_px, rms_right_px, rms_total_px and board_poses, and
/// adds a warning per outlier board.
void fillResidualDiagnostics(const std::vector<CalibrationTarget>& targets, const CalibrationParameters& parameters,
                             const CalibrationProblem& problem, CalibrationResult* result);

}  // namespace oneshot_calib::core
