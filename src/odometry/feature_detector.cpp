#include "oneshot_calib/odometry/feature_detector.h"

#include <algorithm>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace oneshot_calib::core {

std::vector<cv::Point2f> FeatureDetector::detect(const cv::Mat& image, const std::vector<cv::Point2f>& tracked) const {
  std::vector<cv::KeyPoint> corners;
  cv::FAST(image, corners, options_.fast_threshold, true);
  std::sort(corners.begin(), corners.end(),
            [](const cv::KeyPoint& a, const cv::KeyPoint& b) { return a.response > b.response; });
  const int cell = options_.cell_size_px;
  const int cols = (image.cols + cell - 1) / cell, rows = (image.rows + cell - 1) / cell;
  std::vector<int> count(static_cast<size_t>(cols * rows), 0);
  // Taken: one byte per pixel, set within min_distance_px of every feature.
  cv::Mat taken(image.size(), CV_8UC1, cv::Scalar(0));
  const int radius = static_cast<int>(std::ceil(options_.min_distance_px));
  const auto take = [&](const cv::Point2f& p) {
    const int cx = std::clamp(static_cast<int>(p.x) / cell, 0, cols - 1);
    const int cy = std::clamp(static_cast<int>(p.y) / cell, 0, rows - 1);
    ++count[static_cast<size_t>(cy * cols + cx)];
    cv::circle(taken, cv::Point(cvRound(p.x), cvRound(p.y)), radius, cv::Scalar(1), cv::FILLED);
  };
  for (const cv::Point2f& p : tracked) take(p);
  const int margin = options_.patch_size_px / 2 + 1;
  std::vector<cv::Point2f> found;
  for (const cv::KeyPoint& corner : corners) {
    const cv::Point2f& p = corner.pt;
    const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
    if (x < margin || y < margin || x >= image.cols - margin || y >= image.rows - margin) continue;
    if (count[static_cast<size_t>((y / cell) * cols + x / cell)] >= options_.features_per_cell) continue;
    if (taken.at<unsigned char>(y, x) != 0) continue;
    take(p);
    found.push_back(p);
  }
  return found;
}

}  // namespace oneshot_calib::core
