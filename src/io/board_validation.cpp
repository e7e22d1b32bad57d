#include "oneshot_calib/io/board_validation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

void checkBoardCounts(const Board& board) {
  const size_t n = static_cast<size_t>(std::max(board.rows, 0)) * static_cast<size_t>(std::max(board.cols, 0));
  if (board.corners_px.size() != n || board.covariances_px2.size() != n) {
    throw InvalidInputError("board " + std::to_string(board.id) + ": " + std::to_string(board.rows) + "x" +
                            std::to_string(board.cols) + " needs " + std::to_string(n) + " corners and covariances, has " +
                            std::to_string(board.corners_px.size()) + " and " +
                            std::to_string(board.covariances_px2.size()));
  }
}

void checkBoard(const Board& board) {
  const std::string where = "board " + std::to_string(board.id) + ": ";
  if (board.rows < 1 || board.cols < 1) throw InvalidInputError(where + "rows and cols must be at least 1");
  checkBoardCounts(board);
  for (size_t i = 0; i < board.corners_px.size(); ++i) {
    const cv::Point2d& p = board.corners_px[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw InvalidInputError(where + "corner " + std::to_string(i) + " is not finite");
    }
    const cv::Vec3d& s = board.covariances_px2[i];
    if (!(s[0] > 0.0 && s[2] > 0.0 && s[0] * s[2] - s[1] * s[1] > 0.0) || !std::isfinite(s[0] * s[2])) {
      throw InvalidInputError(where + "covariance " + std::to_string(i) + " is not positive definite");
    }
  }
}

}  // namespace oneshot_calib::core
