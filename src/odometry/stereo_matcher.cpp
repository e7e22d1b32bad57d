#include "oneshot_calib/odometry/stereo_matcher.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace oneshot_calib::core {

std::optional<float> StereoMatcher::disparityAlongRow(const cv::Mat& from, const cv::Mat& to, const cv::Point2f& p,
                                                      int direction) const {
  const int patch = options_.patch_size_px, half = patch / 2;
  if (p.x < half + 1 || p.y < half + 1 || p.x > from.cols - half - 2 || p.y > from.rows - half - 2) {
    return std::nullopt;
  }
  // The disparities 0..max whose patch in `to` stays inside the image.
  const int room = direction < 0 ? static_cast<int>(std::floor(p.x)) - half - 1
                                 : static_cast<int>(std::floor(to.cols - 2 - half - p.x));
  const int max_disparity = std::min(options_.max_disparity_px, room);
  if (max_disparity < 2) return std::nullopt;
  cv::Mat templ, strip, scores;
  cv::getRectSubPix(from, cv::Size(patch, patch), p, templ, CV_32F);
  // Strip column i is at u = p.x + direction * max_disparity / 2 - (max_disparity + half) + i: the
  // template at score column j sits at disparity j (direction +1) or max_disparity - j (-1).
  cv::getRectSubPix(to, cv::Size(max_disparity + patch, patch),
                    cv::Point2f(p.x + 0.5f * static_cast<float>(direction * max_disparity), p.y), strip, CV_32F);
  cv::matchTemplate(strip, templ, scores, cv::TM_CCOEFF_NORMED);
  cv::Point best;
  double best_score = 0.0;
  cv::minMaxLoc(scores, nullptr, &best_score, nullptr, &best);
  const int j = best.x;
  if (!(best_score >= options_.min_match_score) || j == 0 || j == scores.cols - 1) return std::nullopt;
  const float before = scores.at<float>(0, j - 1), at = scores.at<float>(0, j), after = scores.at<float>(0, j + 1);
  const float curvature = before - 2.0f * at + after;
  const float peak = static_cast<float>(j) + (curvature < 0.0f ? 0.5f * (before - after) / curvature : 0.0f);
  return direction < 0 ? static_cast<float>(max_disparity) - peak : peak;
}

std::optional<float> StereoMatcher::match(const cv::Mat& left, const cv::Mat& right,
                                          const cv::Point2f& left_px) const {
  const std::optional<float> disparity = disparityAlongRow(left, right, left_px, -1);
  if (!disparity) return std::nullopt;
  const float u_right = left_px.x - *disparity;
  const std::optional<float> back = disparityAlongRow(right, left, cv::Point2f(u_right, left_px.y), +1);
  if (!back || std::abs(*back - *disparity) > options_.max_left_right_px) return std::nullopt;
  return u_right;
}

}  // namespace oneshot_calib::core
