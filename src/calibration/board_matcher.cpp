#include "oneshot_calib/calibration/board_matcher.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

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

/// Largest angle between the grid directions of two boards of equal size [deg].
double gridDirectionAngleDeg(const Board& a, const Board& b) {
  return std::max(angleBetweenDeg(meanStep(a, true), meanStep(b, true)),
                  angleBetweenDeg(meanStep(a, false), meanStep(b, false)));
}

struct Candidate {
  int left = 0;
  int right = 0;
  int quarter_turns = 0;
  double disparity_px = 0.0;
  double square_px = 0.0;
};

struct DisparityModel {
  double slope = 0.0;   ///< disparity per apparent square size
  double offset_px = 0.0;
  double errorSquares(const Candidate& c) const {
    return std::abs(c.disparity_px - (slope * c.square_px + offset_px)) / c.square_px;
  }
};

/// The quarter turns of `right` that best align its grid with `left`'s, or -1 when no
/// turn gives the same size within the angle tolerance.
int bestQuarterTurns(const Board& left, const Board& right, double max_angle_deg) {
  int best = -1;
  double best_angle = max_angle_deg;
  for (int turns = 0; turns < 4; ++turns) {
    const bool swapped = turns % 2 == 1;
    const int rows = swapped ? right.cols : right.rows;
    const int cols = swapped ? right.rows : right.cols;
    if (rows != left.rows || cols != left.cols) continue;
    const double angle = gridDirectionAngleDeg(left, rotateGrid(right, turns));
    if (angle <= best_angle) {
      best_angle = angle;
      best = turns;
    }
  }
  return best;
}

/// Robust fit of disparity = slope * square + offset over the candidates: lines
/// through two candidates of clearly different square size, and constant disparities
/// through one, scored by the number of left boards with an inlier candidate.
DisparityModel fitDisparityModel(const std::vector<Candidate>& candidates, double tolerance_squares) {
  std::vector<DisparityModel> hypotheses;
  for (size_t i = 0; i < candidates.size(); ++i) {
    hypotheses.push_back({0.0, candidates[i].disparity_px});
    for (size_t j = i + 1; j < candidates.size(); ++j) {
      const Candidate& a = candidates[i];
      const Candidate& b = candidates[j];
      if (a.left == b.left || a.right == b.right) continue;
      if (std::abs(a.square_px - b.square_px) < 0.1 * std::max(a.square_px, b.square_px)) continue;
      const double slope = (b.disparity_px - a.disparity_px) / (b.square_px - a.square_px);
      hypotheses.push_back({slope, a.disparity_px - slope * a.square_px});
    }
  }
  DisparityModel best;
  int best_count = -1;
  double best_error = 0.0;
  for (const DisparityModel& model : hypotheses) {
    std::set<int> lefts;
    double error = 0.0;
    for (const Candidate& c : candidates) {
      const double e = model.errorSquares(c);
      if (e <= tolerance_squares) {
        lefts.insert(c.left);
        error += e;
      }
    }
    const int count = static_cast<int>(lefts.size());
    if (count > best_count || (count == best_count && error < best_error)) {
      best = model;
      best_count = count;
      best_error = error;
    }
  }
  return best;
}

std::vector<int> indicesByCentroidU(const std::vector<Board>& boards) {
  std::vector<int> order(boards.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return boards[a].centroid().x < boards[b].centroid().x; });
  return order;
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

BoardMatching BoardMatcher::match(const std::vector<Board>& left, const std::vector<Board>& right) const {
  for (const std::vector<Board>* boards : {&left, &right}) {
    for (const Board& b : *boards) {
      if (b.rows < 2 || b.cols < 2 || static_cast<int>(b.corners_px.size()) != b.rows * b.cols)
        throw InvalidInputError("BoardMatcher: board " + std::to_string(b.id) + " has " +
                                std::to_string(b.corners_px.size()) + " corners for a " + std::to_string(b.rows) +
                                "x" + std::to_string(b.cols) + " grid");
    }
  }
  std::vector<Candidate> candidates;
  for (int l = 0; l < static_cast<int>(left.size()); ++l) {
    const cv::Point2d cl = left[l].centroid();
    const double sl = apparentSquareSize(left[l]);
    for (int r = 0; r < static_cast<int>(right.size()); ++r) {
      if (left[l].corners_px.size() != right[r].corners_px.size()) continue;
      const cv::Point2d cr = right[r].centroid();
      const double sr = apparentSquareSize(right[r]);
      const double disparity = cl.x - cr.x;
      if (std::abs(cl.y - cr.y) > options_.max_vertical_offset_px) continue;
      if (disparity < options_.min_disparity_px || disparity > options_.max_disparity_px) continue;
      if (sl <= 0.0 || sr <= 0.0 || std::max(sl / sr, sr / sl) > options_.max_scale_ratio) continue;
      const int turns = bestQuarterTurns(left[l], right[r], options_.max_direction_angle_deg);
      if (turns < 0) continue;
      candidates.push_back({l, r, turns, disparity, 0.5 * (sl + sr)});
    }
  }
  if (candidates.size() >= 3) {
    const DisparityModel model = fitDisparityModel(candidates, options_.max_disparity_model_error_squares);
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [&](const Candidate& c) {
                                      return model.errorSquares(c) > options_.max_disparity_model_error_squares;
                                    }),
                     candidates.end());
  }
  // The paper's rule on the gated candidates: left boards by u, each taking the first
  // free right board by u.
  const std::vector<int> right_order = indicesByCentroidU(right);
  std::vector<int> right_rank(right.size());
  for (size_t i = 0; i < right_order.size(); ++i) right_rank[right_order[i]] = static_cast<int>(i);
  std::sort(candidates.begin(), candidates.end(),
            [&](const Candidate& a, const Candidate& b) { return right_rank[a.right] < right_rank[b.right]; });
  BoardMatching matching;
  std::vector<bool> right_used(right.size(), false);
  for (int l : indicesByCentroidU(left)) {
    const auto it = std::find_if(candidates.begin(), candidates.end(),
                                 [&](const Candidate& c) { return c.left == l && !right_used[c.right]; });
    if (it == candidates.end()) {
      matching.unpaired_left.push_back(l);
      continue;
    }
    right_used[it->right] = true;
    matching.pairs.push_back({l, it->right, it->quarter_turns});
  }
  for (int r = 0; r < static_cast<int>(right.size()); ++r)
    if (!right_used[r]) matching.unpaired_right.push_back(r);
  std::sort(matching.unpaired_left.begin(), matching.unpaired_left.end());
  return matching;
}

}  // namespace oneshot_calib::core
