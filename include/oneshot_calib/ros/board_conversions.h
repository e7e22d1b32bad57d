#pragma once
/// Conversions between the core's Board and the oneshot_calib/Board message.
#include <vector>

#include "oneshot_calib/Board.h"
#include "oneshot_calib/detection/board.h"

namespace oneshot_calib {

oneshot_calib::Board toMsg(const core::Board& board);
/// Throws InvalidInputError if the message's corner or covariance count does not
/// match rows * cols.
core::Board fromMsg(const oneshot_calib::Board& msg);

}  // namespace oneshot_calib
