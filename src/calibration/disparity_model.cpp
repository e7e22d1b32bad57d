#include "oneshot_calib/calibration/disparity_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace oneshot_calib::core {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// A candidate entering (+1) or leaving (-1) the inliers at a slope.
struct SlopeEvent {
  double slope;
  int change;
  int left;
};

/// The best slope of the lines through the anchor: the interval of slopes with the
/// most left boards inlying, and its number of boards.
struct AnchorSweep {
  int count = 0;
  double lo = -kInfinity;
  double hi = kInfinity;
};

AnchorSweep sweepAnchor(const std::vector<DisparityCandidate>& candidates, const DisparityCandidate& anchor,
                        int left_count, double tolerance_squares, std::vector<SlopeEvent>* events,
                        std::vector<int>* open) {
  events->clear();
  open->assign(left_count, 0);
  int inlying = 0;
  const auto enter = [&](int left) { inlying += (*open)[left]++ == 0; };
  for (const DisparityCandidate& c : candidates) {
    // Through the anchor, c is an inlier for |(d_c - d_a) - slope (q_c - q_a)| <= tol s_c.
    const double dd = c.disparity_px - anchor.disparity_px;
    const double dq = c.scale_px_per_m - anchor.scale_px_per_m;
    const double band = tolerance_squares * c.square_px;
    if (std::abs(dq) <= 1e-12 * std::max(c.scale_px_per_m, anchor.scale_px_per_m)) {
      if (std::abs(dd) <= band) enter(c.left);
      continue;
    }
    const double a = (dd - band) / dq, b = (dd + band) / dq;
    events->push_back({std::min(a, b), +1, c.left});
    events->push_back({std::max(a, b), -1, c.left});
  }
  // At equal slopes, entries first: the intervals are closed.
  std::sort(events->begin(), events->end(), [](const SlopeEvent& x, const SlopeEvent& y) {
    return x.slope < y.slope || (x.slope == y.slope && x.change > y.change);
  });
  AnchorSweep best;
  best.count = inlying;
  best.hi = events->empty() ? kInfinity : events->front().slope;
  for (size_t k = 0; k < events->size(); ++k) {
    const SlopeEvent& e = (*events)[k];
    if (e.change > 0) {
      enter(e.left);
    } else {
      inlying -= --(*open)[e.left] == 0;
    }
    if (inlying > best.count) {
      best.count = inlying;
      best.lo = e.slope;
      best.hi = k + 1 < events->size() ? (*events)[k + 1].slope : kInfinity;
    }
  }
  return best;
}

/// A slope of the interval: its middle, its finite end, or 0 when it is unbounded.
double slopeOf(const AnchorSweep& sweep) {
  if (std::isfinite(sweep.lo) && std::isfinite(sweep.hi)) return 0.5 * (sweep.lo + sweep.hi);
  if (std::isfinite(sweep.lo)) return std::max(sweep.lo, 0.0);
  if (std::isfinite(sweep.hi)) return std::min(sweep.hi, 0.0);
  return 0.0;
}

/// Indices of the anchor boards: all left boards, or kMaxAnchorBoards spread evenly.
std::vector<bool> anchorBoards(int left_count) {
  std::vector<bool> anchor(left_count, left_count <= kMaxAnchorBoards);
  if (left_count > kMaxAnchorBoards)
    for (int k = 0; k < kMaxAnchorBoards; ++k)
      anchor[static_cast<int>((k + 0.5) * left_count / kMaxAnchorBoards)] = true;
  return anchor;
}

}  // namespace

double DisparityModel::errorSquares(const DisparityCandidate& c) const {
  return std::abs(c.disparity_px - (slope * c.scale_px_per_m + offset_px)) / c.square_px;
}

DisparityModel fitDisparityModel(const std::vector<DisparityCandidate>& candidates, int left_count,
                                 double tolerance_squares) {
  const std::vector<bool> anchor_board = anchorBoards(left_count);
  std::vector<SlopeEvent> events;
  std::vector<int> open;
  DisparityModel best;
  int best_count = -1;
  double best_error = 0.0;
  for (const DisparityCandidate& anchor : candidates) {
    if (!anchor_board[anchor.left]) continue;
    const AnchorSweep sweep = sweepAnchor(candidates, anchor, left_count, tolerance_squares, &events, &open);
    if (sweep.count < best_count) continue;
    DisparityModel model;
    model.slope = slopeOf(sweep);
    model.offset_px = anchor.disparity_px - model.slope * anchor.scale_px_per_m;
    double error = 0.0;
    for (const DisparityCandidate& c : candidates) {
      const double e = model.errorSquares(c);
      if (e <= tolerance_squares) error += e;
    }
    if (sweep.count > best_count || error < best_error) {
      best = model;
      best_count = sweep.count;
      best_error = error;
    }
  }
  return best;
}

}  // namespace oneshot_calib::core
