#include "oneshot_calib/calibration/board_jackknife.h"

#include <string>

#include "oneshot_calib/calibration/parameter_uncertainty.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

BoardCovariance boardJackknife(const std::vector<BoardInfluence>& influences) {
  BoardCovariance result;
  std::vector<const Eigen::VectorXd*> shifts;
  for (const BoardInfluence& influence : influences) {
    if (!influence.solved) {
      ++result.unsolved;
      continue;
    }
    if (!shifts.empty() && influence.shift.size() != shifts.front()->size())
      throw InvalidInputError("board influences with " + std::to_string(shifts.front()->size()) + " and " +
                              std::to_string(influence.shift.size()) + " parameters");
    shifts.push_back(&influence.shift);
  }
  result.boards = static_cast<int>(shifts.size());
  if (result.boards < kMinJackknifeBoards)
    throw CalibrationError("only " + std::to_string(result.boards) + " of " + std::to_string(influences.size()) +
                           " boards can be left out without a degenerate problem; the jackknife needs " +
                           std::to_string(kMinJackknifeBoards));
  const Eigen::Index size = shifts.front()->size();
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(size);
  for (const Eigen::VectorXd* shift : shifts) mean += *shift;
  mean /= result.boards;
  result.covariance = Eigen::MatrixXd::Zero(size, size);
  for (const Eigen::VectorXd* shift : shifts) {
    const Eigen::VectorXd centred = *shift - mean;
    result.covariance += centred * centred.transpose();
  }
  result.covariance *= static_cast<double>(result.boards - 1) / result.boards;
  return result;
}

void addBoardSigmas(const std::vector<BoardInfluence>& influences, const CalibrationProblem& problem,
                    CalibrationResult* result) {
  try {
    const BoardCovariance board = boardJackknife(influences);
    fillBoardSigmas(board, problem, result);
    if (board.unsolved > 0)
      result->warnings.push_back("board-level sigmas from " + std::to_string(board.boards) + " of " +
                                 std::to_string(influences.size()) + " boards: " + std::to_string(board.unsolved) +
                                 " cannot be left out without a degenerate problem");
  } catch (const CalibrationError& e) {
    result->warnings.push_back(std::string("no board-level sigmas: ") + e.what());
  }
}

}  // namespace oneshot_calib::core
