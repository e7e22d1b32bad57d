#pragma once
/// Checks that turn malformed or degenerate calibration input into clear errors
/// instead of a meaningless solution.
#include <vector>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_target.h"

namespace oneshot_calib::core {

/// Options and boards: throws InvalidInputError for bad options or malformed boards
/// (corner or covariance counts that disagree with the size, non-finite corners,
/// right boards in mono mode), CalibrationError for no frames, image sizes that differ
/// between frames, or corners outside their image.
void validateCalibrationProblem(const CalibrationProblem& problem);

/// Board counts: throws CalibrationError when a camera has no board or fewer than two,
/// or (stereo, right pose free) when no board is seen by both cameras.
void checkTargetCounts(const std::vector<CalibrationTarget>& targets, const CalibrationProblem& problem);

/// Geometry of the board poses: throws CalibrationError when every board of a camera
/// is fronto-parallel (focal length unobservable unless fx and fy are fixed) or all
/// boards of a camera lie in one plane (fx, fy, cx, cy unobservable unless at most
/// two of them are free).
void checkBoardGeometry(const std::vector<CalibrationTarget>& targets, const CalibrationParameters& parameters,
                        const CalibrationProblem& problem);

}  // namespace oneshot_calib::core
