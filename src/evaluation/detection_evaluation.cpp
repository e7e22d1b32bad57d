#include "oneshot_calib/evaluation/detection_evaluation.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace oneshot_calib::core {
namespace {

/// Maps a detected corner (row i, col j) to the index of a true corner.
using GridMap = std::function<int(int i, int j)>;

/// The grid symmetries that turn a detected rows x cols grid into the true board's
/// order; the first, if present, is the identity.
std::vector<std::pair<GridMap, bool>> gridMaps(const Board& truth, const Board& detected) {
  const int R = truth.rows, C = truth.cols;
  std::vector<std::pair<GridMap, bool>> maps;
  if (detected.rows == R && detected.cols == C) {
    maps.emplace_back([C](int i, int j) { return i * C + j; }, true);
    maps.emplace_back([R, C](int i, int j) { return (R - 1 - i) * C + j; }, false);
    maps.emplace_back([C](int i, int j) { return i * C + (C - 1 - j); }, false);
    maps.emplace_back([R, C](int i, int j) { return (R - 1 - i) * C + (C - 1 - j); }, false);
  }
  if (detected.rows == C && detected.cols == R) {
    maps.emplace_back([C](int i, int j) { return j * C + i; }, false);
    maps.emplace_back([R, C](int i, int j) { return (R - 1 - j) * C + i; }, false);
    maps.emplace_back([C](int i, int j) { return j * C + (C - 1 - i); }, false);
    maps.emplace_back([R, C](int i, int j) { return (R - 1 - j) * C + (C - 1 - i); }, false);
  }
  return maps;
}

double rms(const std::vector<double>& errors) {
  double sum = 0.0;
  for (double e : errors) sum += e * e;
  return errors.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(errors.size()));
}

/// The detection's corner errors in the best order, or an empty match if the sizes differ.
BoardMatch bestMatch(const Board& truth, const Board& detected) {
  BoardMatch best;
  double best_rms = HUGE_VAL;
  const size_t n = static_cast<size_t>(truth.rows) * static_cast<size_t>(truth.cols);
  if (truth.corners_px.size() != n || detected.corners_px.size() != n) return best;
  for (const auto& [map, identity] : gridMaps(truth, detected)) {
    std::vector<double> errors(n);
    std::vector<int> indices(n);
    for (int i = 0; i < detected.rows; ++i) {
      for (int j = 0; j < detected.cols; ++j) {
        const int t = map(i, j);
        errors[t] = cv::norm(detected.corner(i, j) - truth.corners_px[t]);
        indices[t] = i * detected.cols + j;
      }
    }
    const double r = rms(errors);
    if (r < best_rms) {
      best_rms = r;
      best.same_order = identity;
      best.corner_errors_px = std::move(errors);
      best.detected_corners = std::move(indices);
    }
  }
  return best;
}

/// The nearest true corner's (row, col) within max_px of p, or (-1, -1).
cv::Point2i nearestCorner(const Board& truth, const cv::Point2d& p, double max_px) {
  cv::Point2i best(-1, -1);
  double best_px = max_px;
  for (int r = 0; r < truth.rows; ++r) {
    for (int c = 0; c < truth.cols; ++c) {
      const double d = cv::norm(truth.corner(r, c) - p);
      if (d <= best_px) {
        best_px = d;
        best = cv::Point2i(c, r);
      }
    }
  }
  return best;
}

/// The match of `detected` as a sub-grid of `truth`: each detected corner lies
/// within max_px of the true corner an axis-aligned unit-step grid map gives it.
/// Empty corner_errors_px if it is not one.
BoardMatch subGridMatch(const Board& truth, const Board& detected, double max_px) {
  BoardMatch match;
  if (truth.corners_px.size() != static_cast<size_t>(truth.rows) * truth.cols || detected.rows < 2 ||
      detected.cols < 2 || detected.corners_px.size() != static_cast<size_t>(detected.rows) * detected.cols) {
    return match;
  }
  // Grid positions (x = col, y = row) of the detection's first corner and its two neighbours.
  const cv::Point2i origin = nearestCorner(truth, detected.corner(0, 0), max_px);
  const cv::Point2i along_col = nearestCorner(truth, detected.corner(0, 1), max_px) - origin;
  const cv::Point2i along_row = nearestCorner(truth, detected.corner(1, 0), max_px) - origin;
  const auto unit = [](const cv::Point2i& d) { return std::abs(d.x) + std::abs(d.y) == 1; };
  if (origin.x < 0 || !unit(along_col) || !unit(along_row) || along_col.dot(along_row) != 0) return match;
  std::vector<double> errors;
  for (int i = 0; i < detected.rows; ++i) {
    for (int j = 0; j < detected.cols; ++j) {
      const cv::Point2i g = origin + i * along_row + j * along_col;
      if (g.x < 0 || g.y < 0 || g.x >= truth.cols || g.y >= truth.rows) return match;
      const double e = cv::norm(detected.corner(i, j) - truth.corner(g.y, g.x));
      if (e > max_px) return match;
      errors.push_back(e);
    }
  }
  match.same_order = along_col == cv::Point2i(1, 0) && along_row == cv::Point2i(0, 1);
  match.corner_errors_px = std::move(errors);
  return match;
}

}  // namespace

ErrorStats errorStats(std::vector<double> errors_px) {
  ErrorStats stats;
  stats.count = errors_px.size();
  if (errors_px.empty()) return stats;
  std::sort(errors_px.begin(), errors_px.end());
  stats.rms_px = rms(errors_px);
  const size_t rank = static_cast<size_t>(std::ceil(0.95 * static_cast<double>(errors_px.size())));
  stats.p95_px = errors_px[std::max<size_t>(rank, 1) - 1];
  stats.max_px = errors_px.back();
  return stats;
}

DetectionEvaluation evaluateDetections(const std::vector<Board>& truth, const std::vector<Board>& detected,
                                       const EvaluationOptions& options) {
  std::vector<std::pair<double, BoardMatch>> candidates;
  for (size_t t = 0; t < truth.size(); ++t) {
    for (size_t d = 0; d < detected.size(); ++d) {
      BoardMatch m = bestMatch(truth[t], detected[d]);
      if (m.corner_errors_px.empty()) continue;
      const double r = rms(m.corner_errors_px);
      if (r > options.max_match_rms_px) continue;
      m.truth_index = static_cast<int>(t);
      m.detected_index = static_cast<int>(d);
      candidates.emplace_back(r, std::move(m));
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });

  DetectionEvaluation result;
  std::vector<bool> truth_used(truth.size(), false), detected_used(detected.size(), false);
  std::vector<double> all_errors;
  for (auto& [r, m] : candidates) {
    if (truth_used[m.truth_index] || detected_used[m.detected_index]) continue;
    truth_used[m.truth_index] = detected_used[m.detected_index] = true;
    all_errors.insert(all_errors.end(), m.corner_errors_px.begin(), m.corner_errors_px.end());
    result.matches.push_back(std::move(m));
  }
  std::sort(result.matches.begin(), result.matches.end(),
            [](const BoardMatch& a, const BoardMatch& b) { return a.truth_index < b.truth_index; });
  for (size_t t = 0; t < truth.size(); ++t) {
    if (!truth_used[t]) result.missed.push_back(static_cast<int>(t));
  }
  for (size_t d = 0; d < detected.size(); ++d) {
    if (detected_used[d]) continue;
    for (int t : result.missed) {
      BoardMatch m = subGridMatch(truth[t], detected[d], options.max_match_rms_px);
      if (m.corner_errors_px.empty()) continue;
      m.truth_index = t;
      m.detected_index = static_cast<int>(d);
      result.partial.push_back(std::move(m));
      detected_used[d] = true;
      break;
    }
    if (!detected_used[d]) result.false_boards.push_back(static_cast<int>(d));
  }
  result.corners = errorStats(std::move(all_errors));
  return result;
}

}  // namespace oneshot_calib::core
