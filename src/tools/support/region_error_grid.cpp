#include "region_error_grid.h"

#include <algorithm>
#include <cmath>

namespace oneshot_calib::tools {

std::vector<CornerError> matchedCornerErrors(const std::vector<core::Board>& truth,
                                             const std::vector<core::Board>& detected,
                                             const core::DetectionEvaluation& evaluation) {
  std::vector<CornerError> errors;
  for (const core::BoardMatch& match : evaluation.matches) {
    const core::Board& found = detected[static_cast<size_t>(match.detected_index)];
    const std::vector<cv::Point2d>& true_corners = truth[static_cast<size_t>(match.truth_index)].corners_px;
    for (size_t k = 0; k < true_corners.size(); ++k)
      errors.push_back({true_corners[k], found.corners_px[static_cast<size_t>(match.detected_corners[k])] - true_corners[k]});
  }
  return errors;
}

RegionErrorGrid::RegionErrorGrid(const cv::Size& image_size, const cv::Point2d& centre_px)
    : image_size_(image_size), centre_px_(centre_px) {}

void RegionErrorGrid::add(const CornerError& error) {
  const auto index = [](double x, int extent) {
    return std::clamp(static_cast<int>(std::floor((x + 0.5) * kSize / extent)), 0, kSize - 1);
  };
  Sums& s = sums_[static_cast<size_t>(index(error.truth_px.y, image_size_.height) * kSize +
                                      index(error.truth_px.x, image_size_.width))];
  ++s.count;
  s.squared += error.error_px.dot(error.error_px);
  s.vector += error.error_px;
  const cv::Point2d outward = error.truth_px - centre_px_;
  const double length = cv::norm(outward);
  if (length > 0.0) s.radial += error.error_px.dot(outward) / length;
}

void RegionErrorGrid::add(const std::vector<CornerError>& errors) {
  for (const CornerError& e : errors) add(e);
}

RegionErrorGrid::Cell RegionErrorGrid::cell(int row, int col) const {
  const Sums& s = sums_[static_cast<size_t>(row * kSize + col)];
  Cell cell;
  cell.count = s.count;
  if (s.count == 0) return cell;
  const double n = static_cast<double>(s.count);
  cell.rms_px = std::sqrt(s.squared / n);
  cell.mean_px = s.vector / n;
  cell.mean_radial_px = s.radial / n;
  return cell;
}

}  // namespace oneshot_calib::tools
