#include "oneshot_calib/odometry/stereo_matcher.h"

#include <cmath>
#include <vector>

namespace oneshot_calib::core {

std::optional<float> StereoMatcher::disparityAlongRow(const cv::Mat& from, const cv::Mat& to, const cv::Point2f& p,
                                                      int direction) const {
  const int half = options_.patch_size_px / 2, patch = 2 * half + 1, n = patch * patch;
  const int u = cvRound(p.x), v = cvRound(p.y);
  if (u < half || v < half || u >= from.cols - half || v >= from.rows - half) return std::nullopt;
  // The disparities 0..max whose patch in `to` stays inside the image.
  const int room = direction < 0 ? u - half : to.cols - 1 - half - u;
  const int max_disparity = std::min(options_.max_disparity_px, room);
  if (max_disparity < 2) return std::nullopt;
  // Columns of `to` from x0 = the leftmost searched patch's left edge; their sums and
  // sums of squares over the patch's rows.
  const int x0 = direction < 0 ? u - max_disparity - half : u - half;
  const int columns = max_disparity + patch;
  std::vector<int> column_sum(static_cast<size_t>(columns), 0), column_sum2(static_cast<size_t>(columns), 0);
  int template_sum = 0, template_sum2 = 0;
  for (int r = -half; r <= half; ++r) {
    const unsigned char* row_to = to.ptr<unsigned char>(v + r) + x0;
    for (int x = 0; x < columns; ++x) {
      column_sum[static_cast<size_t>(x)] += row_to[x];
      column_sum2[static_cast<size_t>(x)] += row_to[x] * row_to[x];
    }
    const unsigned char* row_from = from.ptr<unsigned char>(v + r) + u - half;
    for (int c = 0; c < patch; ++c) {
      template_sum += row_from[c];
      template_sum2 += row_from[c] * row_from[c];
    }
  }
  const double template_variance = template_sum2 - static_cast<double>(template_sum) * template_sum / n;
  if (!(template_variance > 0.0)) return std::nullopt;
  // scores[j]: the patch of `to` whose left edge is at x0 + j.
  std::vector<float> scores(static_cast<size_t>(max_disparity + 1));
  int window_sum = 0, window_sum2 = 0;
  for (int c = 0; c < patch; ++c) {
    window_sum += column_sum[static_cast<size_t>(c)];
    window_sum2 += column_sum2[static_cast<size_t>(c)];
  }
  for (int j = 0; j <= max_disparity; ++j) {
    if (j > 0) {
      window_sum += column_sum[static_cast<size_t>(j + patch - 1)] - column_sum[static_cast<size_t>(j - 1)];
      window_sum2 += column_sum2[static_cast<size_t>(j + patch - 1)] - column_sum2[static_cast<size_t>(j - 1)];
    }
    int cross = 0;
    for (int r = -half; r <= half; ++r) {
      const unsigned char* row_to = to.ptr<unsigned char>(v + r) + x0 + j;
      const unsigned char* row_from = from.ptr<unsigned char>(v + r) + u - half;
      for (int c = 0; c < patch; ++c) cross += row_from[c] * row_to[c];
    }
    const double variance = window_sum2 - static_cast<double>(window_sum) * window_sum / n;
    const double covariance = cross - static_cast<double>(template_sum) * window_sum / n;
    scores[static_cast<size_t>(j)] =
        variance > 0.0 ? static_cast<float>(covariance / std::sqrt(template_variance * variance)) : -1.0f;
  }
  int j = 0;
  for (int k = 1; k <= max_disparity; ++k) {
    if (scores[static_cast<size_t>(k)] > scores[static_cast<size_t>(j)]) j = k;
  }
  if (!(scores[static_cast<size_t>(j)] >= options_.min_match_score) || j == 0 || j == max_disparity) {
    return std::nullopt;
  }
  const float before = scores[static_cast<size_t>(j - 1)], at = scores[static_cast<size_t>(j)];
  const float after = scores[static_cast<size_t>(j + 1)];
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
