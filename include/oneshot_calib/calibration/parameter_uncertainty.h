#pragma once
/// Uncertainty of the reported parameters from the covariance of the parameter
/// blocks: propagation to tx, ty, tz (t_right_left = baseline * direction), scaling by the
/// residual variance, correlations and the weakly-constrained flags; the board-level
/// sigmas next to them.
#include <vector>

#include <Eigen/Core>

#include "oneshot_calib/calibration/board_jackknife.h"
#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"

namespace oneshot_calib::core {

/// Fills result->parameters, covariance, correlation and weakly_constrained from the
/// unscaled block covariance (BundleAdjustment::blockCovariance) and the residual
/// variance by which it is scaled.
void fillParameterUncertainty(const CalibrationParameters& parameters, const Eigen::MatrixXd& block_covariance,
                              double residual_variance, const CalibrationProblem& problem,
                              CalibrationResult* result);

/// Fills result->board_covariance and every board_sigma from the board-level covariance
/// of the reported parameters, and flags the weak parameters again, now by the larger
/// sigma (ParameterEstimate::reportedSigma). Throws InvalidInputError when its size is
/// not the number of reported parameters.
void fillBoardSigmas(const BoardCovariance& board, const CalibrationProblem& problem, CalibrationResult* result);

/// Jacobian of the reported parameters with respect to the ambient block
/// coordinates (left 9, right 9, rotation 3, direction 3, baseline 1).
Eigen::MatrixXd reportedParameterJacobian(const CalibrationParameters& parameters, bool stereo);

}  // namespace oneshot_calib::core
