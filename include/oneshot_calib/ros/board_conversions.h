#pragma once
/// Conversions between the core's Board and the oneshot_calib/Board message, and the
/// image size of a oneshot_calib/BoardDetections message.
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/Board.h"
#include "oneshot_calib/BoardDetections.h"
#include "oneshot_calib/detection/board.h"

namespace oneshot_calib {

oneshot_calib::Board toMsg(const core::Board& board);
/// Throws InvalidInputError if the message's corner or covariance count does not
/// match rows * cols.
core::Board fromMsg(const oneshot_calib::Board& msg);
/// image_width x image_height; throws InvalidInputError if a side is 0 or the image has
/// more than kMaxImagePixels pixels (a side of 2^31 or more would be negative as int).
cv::Size imageSizeFromMsg(const oneshot_calib::BoardDetections& msg);

}  // namespace oneshot_calib
