#include "oneshot_calib/odometry/stereo_matcher.h"

#include <algorithm>
#include <cmath>

namespace oneshot_calib::core {
namespace {

/// Sub-pixel offset of a peak from the parabola through its score and its neighbours'.
float parabolaOffset(float before, float at, float after) {
  const float curvature = before - 2.0f * at + after;
  return curvature < 0.0f ? 0.5f * (before - after) / curvature : 0.0f;
}

/// Sub-pixel offset (along j, along the rows) of the peak of the 3x3 scores s[row][j]
/// around it: the maximum of the quadratic through them (the peak of a patch shifted
/// both ways is a tilted ridge: two separate parabolas would bias each other), each
/// direction's parabola where the quadratic has no maximum.
cv::Point2f quadraticPeak(const float s[3][3]) {
  const float gx = 0.5f * (s[1][2] - s[1][0]), gy = 0.5f * (s[2][1] - s[0][1]);
  const float hxx = s[1][2] - 2.0f * s[1][1] + s[1][0], hyy = s[2][1] - 2.0f * s[1][1] + s[0][1];
  const float hxy = 0.25f * (s[2][2] - s[2][0] - s[0][2] + s[0][0]);
  const float det = hxx * hyy - hxy * hxy;
  if (hxx < 0.0f && det > 0.0f) {
    const cv::Point2f offset((hxy * gy - hyy * gx) / det, (hxy * gx - hxx * gy) / det);
    if (std::abs(offset.x) <= 1.0f && std::abs(offset.y) <= 1.0f) return offset;
  }
  return {parabolaOffset(s[1][0], s[1][1], s[1][2]), parabolaOffset(s[0][1], s[1][1], s[2][1])};
}

int peakOf(const std::vector<float>& scores) {
  return static_cast<int>(std::max_element(scores.begin(), scores.end()) - scores.begin());
}

}  // namespace

std::vector<float> StereoMatcher::rowScores(const cv::Mat& from, const cv::Mat& to, const cv::Point& p, int direction,
                                            int row_offset, int max_disparity) const {
  const int half = options_.patch_size_px / 2, patch = 2 * half + 1, n = patch * patch;
  const int u = p.x, v = p.y, v_to = v + row_offset;
  std::vector<float> scores(static_cast<size_t>(max_disparity + 1), -1.0f);
  if (v_to < half || v_to >= to.rows - half) return scores;
  // Columns of `to` from x0 = the leftmost searched patch's left edge; their sums and
  // sums of squares over the patch's rows.
  const int x0 = direction < 0 ? u - max_disparity - half : u - half;
  const int columns = max_disparity + patch;
  std::vector<int> column_sum(static_cast<size_t>(columns), 0), column_sum2(static_cast<size_t>(columns), 0);
  int template_sum = 0, template_sum2 = 0;
  for (int r = -half; r <= half; ++r) {
    const unsigned char* row_to = to.ptr<unsigned char>(v_to + r) + x0;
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
  if (!(template_variance > 0.0)) return scores;
  // cross[j]: the patch's products with the j-th searched patch, one template pixel at
  // a time over every j (a loop the compiler vectorises; integer sums, exact).
  const int searched = max_disparity + 1;
  std::vector<int> cross(static_cast<size_t>(searched), 0);
  int* const cross_j = cross.data();
  for (int r = -half; r <= half; ++r) {
    const unsigned char* row_to = to.ptr<unsigned char>(v_to + r) + x0;
    const unsigned char* row_from = from.ptr<unsigned char>(v + r) + u - half;
    for (int c = 0; c < patch; ++c) {
      const int f = row_from[c];
      const unsigned char* t = row_to + c;
      for (int j = 0; j < searched; ++j) cross_j[j] += f * t[j];
    }
  }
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
    const double variance = window_sum2 - static_cast<double>(window_sum) * window_sum / n;
    const double covariance = cross_j[j] - static_cast<double>(template_sum) * window_sum / n;
    if (variance > 0.0) {
      scores[static_cast<size_t>(j)] = static_cast<float>(covariance / std::sqrt(template_variance * variance));
    }
  }
  return scores;
}

std::optional<StereoMatch> StereoMatcher::match(const cv::Mat& left, const cv::Mat& right, const cv::Point2f& left_px,
                                                std::optional<float> expected_offset_px) const {
  const int half = options_.patch_size_px / 2;
  const cv::Point p(cvRound(left_px.x), cvRound(left_px.y));
  if (p.x < half || p.y < half || p.x >= left.cols - half || p.y >= left.rows - half) return std::nullopt;
  const int max_disparity = std::min(options_.max_disparity_px, p.x - half);
  if (max_disparity < 2) return std::nullopt;
  const int reach = options_.max_vertical_offset_px;
  // rows[dv + reach]: the scores at row offset dv, computed when first needed.
  std::vector<std::vector<float>> rows(static_cast<size_t>(2 * reach + 1));
  const auto scores = [&](int dv) -> const std::vector<float>& {
    std::vector<float>& row = rows[static_cast<size_t>(dv + reach)];
    if (row.empty()) row = rowScores(left, right, p, -1, dv, max_disparity);
    return row;
  };
  const auto best = [&](int dv) {
    const std::vector<float>& s = scores(dv);
    return s[static_cast<size_t>(peakOf(s))];
  };
  int dv = 0;
  if (expected_offset_px) {
    dv = std::clamp(static_cast<int>(std::lround(*expected_offset_px)), -reach, reach);
    for (;;) {
      const float here = best(dv);
      const float up = dv > -reach ? best(dv - 1) : -2.0f, down = dv < reach ? best(dv + 1) : -2.0f;
      if (up > here && up >= down) {
        --dv;
      } else if (down > here) {
        ++dv;
      } else {
        break;
      }
    }
  } else {
    for (int d = -reach; d <= reach; ++d) {
      if (best(d) > best(dv)) dv = d;
    }
  }
  if (dv == -reach || dv == reach) return std::nullopt;
  const std::vector<float>& at = scores(dv);
  const int j = peakOf(at);
  const size_t jj = static_cast<size_t>(j);
  if (!(at[jj] >= options_.min_match_score) || j == 0 || j == max_disparity) return std::nullopt;
  float around[3][3];
  for (int r = 0; r < 3; ++r) {
    const std::vector<float>& row = scores(dv - 1 + r);
    for (int c = 0; c < 3; ++c) around[r][c] = row[jj - 1 + static_cast<size_t>(c)];
  }
  const cv::Point2f peak = quadraticPeak(around);
  const float disparity = static_cast<float>(max_disparity - j) - peak.x;
  const float row_offset = static_cast<float>(dv) + peak.y;
  // The right patch matched back along its row into the left image.
  const float u_right = left_px.x - disparity;
  const cv::Point q(cvRound(u_right), p.y + dv);
  if (q.x < half || q.y < half || q.x >= right.cols - half || q.y >= right.rows - half) return std::nullopt;
  const int back_max = std::min(options_.max_disparity_px, left.cols - 1 - half - q.x);
  if (back_max < 2) return std::nullopt;
  const std::vector<float> back = rowScores(right, left, q, +1, -dv, back_max);
  const int k = peakOf(back);
  const size_t kk = static_cast<size_t>(k);
  if (!(back[kk] >= options_.min_match_score) || k == 0 || k == back_max) return std::nullopt;
  const float back_disparity = static_cast<float>(k) + parabolaOffset(back[kk - 1], back[kk], back[kk + 1]);
  if (std::abs(back_disparity - disparity) > options_.max_left_right_px) return std::nullopt;
  return StereoMatch{u_right, left_px.y + row_offset};
}

}  // namespace oneshot_calib::core
