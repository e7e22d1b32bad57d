#pragma once
/// Checks of a board that arrives from outside (a detections file, a Board message)
/// before it can reach the calibrator: each throws InvalidInputError "board <id>: ...".
#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::core {

/// rows * cols corners and as many covariances (what a writer needs).
void checkBoardCounts(const Board& board);
/// At least 1 x 1 corners, checkBoardCounts, finite corners, finite positive-definite
/// covariances (sxx > 0, syy > 0, sxx syy - sxy^2 > 0).
void checkBoard(const Board& board);

}  // namespace oneshot_calib::core
