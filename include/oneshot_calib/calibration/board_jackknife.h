#pragma once
/// Board-level covariance of the reported parameters: the delete-one-board jackknife
/// over the leave-one-board-out re-solves (docs/calibration.md, "Board-level sigmas").
/// Boards are the unit, so errors correlated within a board (a whole-board warp of
/// its corners) enter it, where the formal covariance assumes independent corners.
#include <vector>

#include <Eigen/Core>

#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_result.h"

namespace oneshot_calib::core {

/// Fewest solved removals from which a board-level covariance is formed.
constexpr int kMinJackknifeBoards = 3;

struct BoardCovariance {
  /// (n - 1) / n * sum_i (d_i - mean d)(d_i - mean d)^T over the n solved removals,
  /// d_i the shift of the reported parameters without board i.
  Eigen::MatrixXd covariance;
  int boards = 0;    ///< solved removals (n)
  int unsolved = 0;  ///< removals that left the problem degenerate, not in the estimate
};

/// The jackknife covariance from every board's influence; throws CalibrationError when
/// fewer than kMinJackknifeBoards removals were solved, InvalidInputError when the
/// solved shifts differ in length.
BoardCovariance boardJackknife(const std::vector<BoardInfluence>& influences);

/// The board-level sigmas of result (fillBoardSigmas) from the re-solves without each
/// board; a warning in result instead when too few boards can be left out, and one
/// naming how many were when some cannot.
void addBoardSigmas(const std::vector<BoardInfluence>& influences, const CalibrationProblem& problem,
                    CalibrationResult* result);

}  // namespace oneshot_calib::core
