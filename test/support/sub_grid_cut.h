#pragma once
/// Test helper: one camera's view of a board cut to a sub-grid (as a board at the image
/// border is found), for the sub-grid pairing tests of the stereo and the N-camera
/// calibrators.
#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::test {

/// rows x cols corners of `board` from (r0, c0), covariances with them.
inline core::Board cropBoard(const core::Board& board, int r0, int c0, int rows, int cols) {
  core::Board out = board;
  out.rows = rows;
  out.cols = cols;
  out.corners_px.clear();
  out.covariances_px2.clear();
  for (int r = r0; r < r0 + rows; ++r)
    for (int c = c0; c < c0 + cols; ++c) {
      out.corners_px.push_back(board.corner(r, c));
      if (!board.covariances_px2.empty()) out.covariances_px2.push_back(board.covariances_px2[r * board.cols + c]);
    }
  return out;
}

}  // namespace oneshot_calib::test
