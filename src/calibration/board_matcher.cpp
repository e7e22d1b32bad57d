#include "oneshot_calib/calibration/board_matcher.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "oneshot_calib/calibration/disparity_model.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// Calls step(corner(r, c + 1) - corner(r, c)) for every pair of neighbours along the
/// columns, or along the rows (corner(r + 1, c) - corner(r, c)).
template <typename Step>
void forEachNeighbourStep(const Board& board, bool along_cols, Step step) {
  const int dr = along_cols ? 0 : 1;
  const int dc = along_cols ? 1 : 0;
  for (int r = 0; r + dr < board.rows; ++r)
    for (int c = 0; c + dc < board.cols; ++c) step(board.corner(r + dr, c + dc) - board.corner(r, c));
}

/// Mean step between neighbouring corners along the columns (or the rows).
cv::Point2d meanStep(const Board& board, bool along_cols) {
  cv::Point2d sum(0.0, 0.0);
  int count = 0;
  forEachNeighbourStep(board, along_cols, [&](const cv::Point2d& d) {
    sum += d;
    ++count;
  });
  return count > 0 ? sum * (1.0 / count) : sum;
}

double angleBetweenDeg(const cv::Point2d& a, const cv::Point2d& b) {
  const double norms = std::hypot(a.x, a.y) * std::hypot(b.x, b.y);
  if (norms <= 0.0) return 180.0;
  return std::acos(std::clamp(a.dot(b) / norms, -1.0, 1.0)) * 180.0 / M_PI;
}

/// What the gates need of a board, computed once per board.
struct BoardFeatures {
  cv::Point2d centroid;
  double square_px = 0.0;
  cv::Point2d col_step;  ///< mean step along the columns [px]
  cv::Point2d row_step;  ///< mean step along the rows [px]
};

BoardFeatures featuresOf(const Board& board) {
  return {board.centroid(), apparentSquareSize(board), meanStep(board, true), meanStep(board, false)};
}

struct Candidate {
  int left = 0;
  int right = 0;
  int quarter_turns = 0;
  DisparityCandidate model;
};

/// The quarter turns of `right` that best align its grid with `left`'s, or -1 when no
/// turn gives the same size within the angle tolerance. A quarter turn maps the mean
/// steps (along cols, along rows) to (along rows, -along cols) (rotateGrid's indexing).
int bestQuarterTurns(const Board& left, const BoardFeatures& lf, const Board& right, const BoardFeatures& rf,
                     double max_angle_deg) {
  int best = -1;
  double best_angle = max_angle_deg;
  cv::Point2d col_step = rf.col_step, row_step = rf.row_step;
  for (int turns = 0; turns < 4; ++turns) {
    const bool swapped = turns % 2 == 1;
    const int rows = swapped ? right.cols : right.rows;
    const int cols = swapped ? right.rows : right.cols;
    if (rows == left.rows && cols == left.cols) {
      const double angle = std::max(angleBetweenDeg(lf.col_step, col_step), angleBetweenDeg(lf.row_step, row_step));
      if (angle <= best_angle) {
        best_angle = angle;
        best = turns;
      }
    }
    const cv::Point2d turned_col = row_step;
    row_step = -col_step;
    col_step = turned_col;
  }
  return best;
}

std::vector<int> indicesByCentroidU(const std::vector<BoardFeatures>& features) {
  std::vector<int> order(features.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return features[a].centroid.x < features[b].centroid.x; });
  return order;
}

void checkGrids(const std::vector<Board>& boards) {
  for (const Board& b : boards) {
    if (b.rows < 2 || b.cols < 2 || static_cast<int>(b.corners_px.size()) != b.rows * b.cols)
      throw InvalidInputError("BoardMatcher: board " + std::to_string(b.id) + " has " +
                              std::to_string(b.corners_px.size()) + " corners for a " + std::to_string(b.rows) + "x" +
                              std::to_string(b.cols) + " grid");
  }
}

}  // namespace

double apparentSquareSize(const Board& board) {
  double sum = 0.0;
  int count = 0;
  for (bool along_cols : {true, false}) {
    forEachNeighbourStep(board, along_cols, [&](const cv::Point2d& d) {
      sum += cv::norm(d);
      ++count;
    });
  }
  return count > 0 ? sum / count : 0.0;
}

double smallestGridStep(const Board& board) {
  return std::min(cv::norm(meanStep(board, true)), cv::norm(meanStep(board, false)));
}

Board rotateGrid(const Board& board, int quarter_turns) {
  Board out = board;
  const int turns = ((quarter_turns % 4) + 4) % 4;
  for (int t = 0; t < turns; ++t) {
    Board turned = out;
    turned.rows = out.cols;
    turned.cols = out.rows;
    const bool has_covariances = !out.covariances_px2.empty();
    for (int r = 0; r < turned.rows; ++r) {
      for (int c = 0; c < turned.cols; ++c) {
        const int from = c * out.cols + (out.cols - 1 - r);
        turned.corners_px[r * turned.cols + c] = out.corners_px[from];
        if (has_covariances) turned.covariances_px2[r * turned.cols + c] = out.covariances_px2[from];
      }
    }
    out = std::move(turned);
  }
  return out;
}

BoardMatcher::BoardMatcher(const BoardMatcherOptions& options) : options_(options) {}

BoardMatching BoardMatcher::match(const std::vector<Board>& left, const std::vector<Board>& right,
                                  const std::vector<double>& left_square_m) const {
  checkGrids(left);
  checkGrids(right);
  if (!left_square_m.empty() && left_square_m.size() != left.size())
    throw InvalidInputError("BoardMatcher: " + std::to_string(left_square_m.size()) + " square sizes for " +
                            std::to_string(left.size()) + " left boards");
  std::vector<BoardFeatures> lf, rf;
  for (const Board& b : left) lf.push_back(featuresOf(b));
  for (const Board& b : right) rf.push_back(featuresOf(b));
  // Right boards by centroid v: each left board looks only at those within the
  // vertical gate.
  std::vector<int> by_v(right.size());
  std::iota(by_v.begin(), by_v.end(), 0);
  std::sort(by_v.begin(), by_v.end(), [&](int a, int b) { return rf[a].centroid.y < rf[b].centroid.y; });
  std::vector<Candidate> candidates;
  for (int l = 0; l < static_cast<int>(left.size()); ++l) {
    const cv::Point2d cl = lf[l].centroid;
    const double sl = lf[l].square_px;
    const double square_m = left_square_m.empty() ? 1.0 : left_square_m[l];
    auto it = std::lower_bound(by_v.begin(), by_v.end(), cl.y - options_.max_vertical_offset_px,
                               [&](int r, double v) { return rf[r].centroid.y < v; });
    for (; it != by_v.end() && rf[*it].centroid.y <= cl.y + options_.max_vertical_offset_px; ++it) {
      const int r = *it;
      if (left[l].corners_px.size() != right[r].corners_px.size()) continue;
      const double sr = rf[r].square_px;
      const double disparity = cl.x - rf[r].centroid.x;
      if (disparity < options_.min_disparity_px || disparity > options_.max_disparity_px) continue;
      if (sl <= 0.0 || sr <= 0.0 || std::max(sl / sr, sr / sl) > options_.max_scale_ratio) continue;
      const int turns = bestQuarterTurns(left[l], lf[l], right[r], rf[r], options_.max_direction_angle_deg);
      if (turns < 0) continue;
      const double square_px = 0.5 * (sl + sr);
      candidates.push_back({l, r, turns, {l, disparity, square_px, square_px / square_m}});
    }
  }
  if (candidates.size() >= 3) {
    std::vector<DisparityCandidate> points;
    for (const Candidate& c : candidates) points.push_back(c.model);
    const double tolerance = options_.max_disparity_model_error_squares;
    const DisparityModel model = fitDisparityModel(points, static_cast<int>(left.size()), tolerance);
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [&](const Candidate& c) { return model.errorSquares(c.model) > tolerance; }),
                     candidates.end());
  }
  // The paper's rule on the gated candidates: left boards by u, each taking the first
  // free right board by u.
  const std::vector<int> right_order = indicesByCentroidU(rf);
  std::vector<int> right_rank(right.size());
  for (size_t i = 0; i < right_order.size(); ++i) right_rank[right_order[i]] = static_cast<int>(i);
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
    return a.left < b.left || (a.left == b.left && right_rank[a.right] < right_rank[b.right]);
  });
  std::vector<size_t> first_of_left(left.size() + 1, candidates.size());
  for (size_t k = candidates.size(); k-- > 0;) first_of_left[candidates[k].left] = k;
  for (size_t l = left.size(); l-- > 0;) first_of_left[l] = std::min(first_of_left[l], first_of_left[l + 1]);
  BoardMatching matching;
  std::vector<bool> right_used(right.size(), false);
  for (int l : indicesByCentroidU(lf)) {
    size_t k = first_of_left[l];
    while (k < first_of_left[l + 1] && right_used[candidates[k].right]) ++k;
    if (k == first_of_left[l + 1]) {
      matching.unpaired_left.push_back(l);
      continue;
    }
    right_used[candidates[k].right] = true;
    matching.pairs.push_back({l, candidates[k].right, candidates[k].quarter_turns});
  }
  for (int r = 0; r < static_cast<int>(right.size()); ++r)
    if (!right_used[r]) matching.unpaired_right.push_back(r);
  std::sort(matching.unpaired_left.begin(), matching.unpaired_left.end());
  return matching;
}

}  // namespace oneshot_calib::core
