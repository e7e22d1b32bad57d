#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::core {

cv::Point2d Board::centroid() const {
  cv::Point2d sum(0.0, 0.0);
  for (const cv::Point2d& c : corners_px) sum += c;
  return corners_px.empty() ? sum : sum * (1.0 / static_cast<double>(corners_px.size()));
}

}  // namespace oneshot_calib::core
