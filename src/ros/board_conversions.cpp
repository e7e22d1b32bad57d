#include "oneshot_calib/ros/board_conversions.h"

#include <string>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/board_validation.h"
#include "oneshot_calib/io/calibration_validation.h"

namespace oneshot_calib {

oneshot_calib::Board toMsg(const core::Board& board) {
  oneshot_calib::Board msg;
  msg.id = static_cast<uint32_t>(board.id);
  msg.rows = static_cast<uint32_t>(board.rows);
  msg.cols = static_cast<uint32_t>(board.cols);
  msg.corners.resize(board.corners_px.size());
  for (size_t i = 0; i < board.corners_px.size(); ++i) {
    msg.corners[i].x = board.corners_px[i].x;
    msg.corners[i].y = board.corners_px[i].y;
    msg.corners[i].z = 0.0;
  }
  msg.covariances.reserve(3 * board.covariances_px2.size());
  for (const cv::Vec3d& c : board.covariances_px2) msg.covariances.insert(msg.covariances.end(), {c[0], c[1], c[2]});
  return msg;
}

core::Board fromMsg(const oneshot_calib::Board& msg) {
  const size_t n = static_cast<size_t>(msg.rows) * msg.cols;
  if (msg.corners.size() != n || msg.covariances.size() != 3 * n) {
    throw core::InvalidInputError("board " + std::to_string(msg.id) + ": " + std::to_string(msg.rows) + "x" +
                            std::to_string(msg.cols) + " needs " + std::to_string(n) + " corners and " +
                            std::to_string(3 * n) + " covariance values, got " +
                            std::to_string(msg.corners.size()) + " and " + std::to_string(msg.covariances.size()));
  }
  core::Board board;
  board.id = static_cast<int>(msg.id);
  board.rows = static_cast<int>(msg.rows);
  board.cols = static_cast<int>(msg.cols);
  board.corners_px.reserve(n);
  board.covariances_px2.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    board.corners_px.emplace_back(msg.corners[i].x, msg.corners[i].y);
    board.covariances_px2.emplace_back(msg.covariances[3 * i], msg.covariances[3 * i + 1], msg.covariances[3 * i + 2]);
  }
  // Nothing invalid reaches the calibrator: finite corners, positive-definite covariances.
  core::checkBoard(board);
  return board;
}

cv::Size imageSizeFromMsg(const oneshot_calib::BoardDetections& msg) {
  core::checkMessageImageSize(msg.image_width, msg.image_height, "BoardDetections image_width x image_height");
  return {static_cast<int>(msg.image_width), static_cast<int>(msg.image_height)};
}

}  // namespace oneshot_calib
