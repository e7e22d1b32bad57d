#pragma once
/// Drawing of detected boards for inspection (detect_boards --annotated, the
/// detector node's image_annotated topic).
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::core {

/// A bgr8 copy of `image` with every board drawn on it: the grid's row and column
/// lines, a circle on each corner, the first corner (row 0, col 0) marked with a
/// square, and a label "<id>: <rows>x<cols>" beside it. Each board gets its own colour.
/// `image` may be CV_8UC1, CV_8UC3 (BGR), CV_8UC4 (BGRA), CV_16UC1 (shown as its
/// upper 8 bits) or CV_32FC1 (grey levels 0..255, clipped); throws InvalidInputError
/// on an empty image, another type, or a board whose corner count is not rows * cols.
cv::Mat drawBoards(const cv::Mat& image, const std::vector<Board>& boards);

}  // namespace oneshot_calib::core
