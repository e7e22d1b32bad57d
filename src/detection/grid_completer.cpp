#include "oneshot_calib/detection/grid_completer.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "oneshot_calib/detection/point_buckets.h"
#include "oneshot_calib/detection/symmetric_corner_locator.h"

namespace oneshot_calib::core {
namespace {

constexpr double kBucketCellPx = 16.0;
/// A corner of the new row (column) lies within this times the grid's smaller step of
/// its prediction.
constexpr double kMaxPredictionError = 0.3;
/// A segment meeting the predicted corner: its end within this times the grid's step
/// along its line of the prediction (at least kMinEndReachPx) ...
constexpr double kEndReach = 0.5;
constexpr double kMinEndReachPx = 1.5;
/// ... and its end and centroid within this times the step across its line of the
/// predicted line (clamped to [kMinLateralPx, kMaxLateralPx]).
constexpr double kLateral = 0.25;
constexpr double kMinLateralPx = 0.75, kMaxLateralPx = 1.5;
/// The segment ends are bucketed in a square of this many grid steps to either side of
/// the first prediction that needs them (and again where a prediction lies outside).
constexpr double kEndsRegionSteps = 8.0;

double cross(const cv::Point2d& a, const cv::Point2d& b) { return a.x * b.y - a.y * b.x; }

cv::Point2d unit(const cv::Point2d& d) { return d * (1.0 / std::hypot(d.x, d.y)); }

}  // namespace

struct GridCompleter::Context {
  std::vector<CornerCandidate>* candidates;
  std::vector<RefinedCorner>* refined;
  std::vector<char>* dropped;
  GridCompleterBuffers* b;
  std::vector<int>& owner;     ///< per candidate, the grid holding it, -1 if none
  std::vector<char>& removed;  ///< per grid, absorbed by another
  int grid = -1;              ///< the grid being extended
  CornerRefiner::Workspace* ws;
  PointBuckets kept;                   ///< refined positions of the kept candidates
  std::unique_ptr<PointBuckets> ends;  ///< segment ends (2 s: start, 2 s + 1: end) within ends_region
  cv::Rect2d ends_region;
  Context(size_t n, GridCompleterBuffers* buffers)
      : b(buffers), owner(buffers->owner), removed(buffers->removed), kept(kBucketCellPx, n) {}
};

GridCompleter::GridCompleter(const cv::Mat& smoothed, const std::vector<EdgeSegment>& segments,
                             const CornerRefiner& refiner, const DetectorOptions& options)
    : smoothed_(smoothed), segments_(segments), refiner_(refiner), options_(options) {}

bool GridCompleter::squaresAlternate(const cv::Point2d& p, bool positive, const cv::Point2d& along_c,
                                     const cv::Point2d& along_r) const {
  // The pixel nearest each square's centre: a cheap look before any segment is searched.
  double value[4];  // top-left, top-right, bottom-left, bottom-right
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d q = p + 0.5 * ((k & 1) ? along_c : -along_c) + 0.5 * ((k & 2) ? along_r : -along_r);
    const int x = cvRound(q.x), y = cvRound(q.y);
    if (x < 0 || y < 0 || x >= smoothed_.cols || y >= smoothed_.rows) return false;
    value[k] = smoothed_.at<float>(y, x);
  }
  // positive: the top-left square is dark, so TL and BR are dark, TR and BL bright.
  const double dark = positive ? std::max(value[0], value[3]) : std::max(value[1], value[2]);
  const double bright = positive ? std::min(value[1], value[2]) : std::min(value[0], value[3]);
  const double range = *std::max_element(value, value + 4) - *std::min_element(value, value + 4);
  return bright - dark > std::max(options_.min_gradient, 0.25 * range);
}

void GridCompleter::complete(std::vector<CornerCandidate>* candidates, std::vector<RefinedCorner>* refined,
                             std::vector<char>* dropped, std::vector<CornerGrid>* grids,
                             CornerRefiner::Workspace* ws, GridCompleterBuffers* buffers) const {
  if (grids->empty()) return;
  Context context(candidates->size(), buffers);
  context.candidates = candidates;
  context.refined = refined;
  context.dropped = dropped;
  context.ws = ws;
  context.owner.assign(candidates->size(), -1);
  context.removed.assign(grids->size(), 0);
  for (size_t g = 0; g < grids->size(); ++g)
    for (int i : (*grids)[g].corners) context.owner[i] = static_cast<int>(g);
  for (size_t i = 0; i < candidates->size(); ++i)
    if (!(*dropped)[i]) context.kept.add((*refined)[i].position_px, static_cast<int>(i));
  context.kept.finish();
  std::vector<int>& order = buffers->order;
  order.resize(grids->size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return (*grids)[a].corners.size() > (*grids)[b].corners.size(); });
  for (int g : order) {
    if (context.removed[g]) continue;
    context.grid = g;
    for (bool extended = true; extended;) {
      extended = false;
      for (int side = 0; side < 4; ++side) extended = extend(&(*grids)[g], side, &context) || extended;
    }
  }
  size_t kept = 0;
  for (size_t g = 0; g < grids->size(); ++g)
    if (!context.removed[g]) {
      if (kept != g) (*grids)[kept] = std::move((*grids)[g]);
      ++kept;
    }
  grids->resize(kept);
}

bool GridCompleter::extend(CornerGrid* grid, int side, Context* context) const {
  const bool rows_side = side < 2;  // a new row (top, bottom) or a new column (left, right)
  const int depth = rows_side ? grid->rows : grid->cols;
  if (depth < 2) return false;
  const int length = rows_side ? grid->cols : grid->rows;
  const bool low = side == 0 || side == 2;  // the new line comes before row (column) 0
  // The k-th corner of the grid's line `line` (counted from the side being extended).
  const auto corner_at = [&](int line, int k) -> const RefinedCorner& {
    const int from_side = low ? line : depth - 1 - line;
    const int index = rows_side ? from_side * grid->cols + k : k * grid->cols + from_side;
    return (*context->refined)[grid->corners[index]];
  };
  const auto at = [&](int line, int k) { return corner_at(line, k).position_px; };
  const bool positive0 = (*context->candidates)[grid->corners[0]].positive;
  // The new line's (row, column) relative to the grid's corner 0.
  const int new_line = low ? -1 : depth;
  GridCompleterBuffers& b = *context->b;
  std::vector<int>& found = b.found;
  std::vector<std::pair<CornerCandidate, RefinedCorner>>& located = b.located;
  std::vector<cv::Point2d>&predicted = b.predicted, &steps_r = b.steps_r, &steps_c = b.steps_c;
  std::vector<char>& positives = b.positives;
  found.assign(static_cast<size_t>(length), -1);
  located.clear();
  predicted.resize(length);
  steps_r.resize(length);
  steps_c.resize(length);
  positives.resize(length);
  for (int k = 0; k < length; ++k) {
    const cv::Point2d a = at(0, k), b = at(1, k);
    const cv::Point2d p = depth >= 3 ? 3.0 * a - 3.0 * b + at(2, k) : 2.0 * a - b;
    // The grid's steps at the new corner: outwards (a - b) and along the line.
    const cv::Point2d outward = a - b;
    const cv::Point2d along = k + 1 < length ? at(0, k + 1) - a : a - at(0, k - 1);
    // Steps to the next row and the next column.
    const cv::Point2d along_r = rows_side ? (low ? -outward : outward) : along;
    const cv::Point2d along_c = rows_side ? along : (low ? -outward : outward);
    const int row = rows_side ? new_line : k, col = rows_side ? k : new_line;
    const bool positive = positive0 != (((row + col) & 1) != 0);
    predicted[k] = p;
    steps_r[k] = along_r;
    steps_c[k] = along_c;
    positives[k] = positive;
    const double tolerance = kMaxPredictionError * std::min(cv::norm(along_r), cv::norm(along_c));
    // A corner of another grid first (two partial views of one board); then a corner
    // refined from the segments at the prediction; then a kept candidate in no grid (the
    // refiner's corner of such a candidate, left out of every grid, is often off).
    int free_candidate = -1;
    double best = tolerance, best_free = tolerance;
    context->kept.forEachNear(p, tolerance, [&](int i) {
      if (context->owner[i] == context->grid || (*context->candidates)[i].positive != positive) return;
      const double d = cv::norm((*context->refined)[i].position_px - p);
      if (context->owner[i] >= 0 && d < best) {
        best = d;
        found[k] = i;
      } else if (context->owner[i] < 0 && d < best_free) {
        best_free = d;
        free_candidate = i;
      }
    });
    if (found[k] >= 0) continue;
    if (!squaresAlternate(p, positive, along_c, along_r)) {
      if (free_candidate < 0) return false;  // no corner there (beyond a board's rim)
      found[k] = free_candidate;
      continue;
    }
    RefinedCorner corner;
    CornerCandidate candidate;
    if (locate(p, positive, along_c, along_r, context, &corner, &candidate) && cv::norm(corner.position_px - p) <= tolerance) {
      found[k] = -2 - static_cast<int>(located.size());
      located.emplace_back(candidate, corner);
    } else {
      found[k] = free_candidate;
      // Without a segment of its long edge the corner is not located below either.
      const bool long_is_v = cv::norm(along_r) >= cv::norm(along_c);
      if (free_candidate < 0 && (long_is_v ? candidate.up < 0 && candidate.down < 0 : candidate.left < 0 && candidate.right < 0))
        return false;
    }
  }
  // Corners still missing: along their long edge, the line through the corners next to
  // them on it (on the new line where it is a long edge, else the grid's column or row).
  const auto known = [&](int k) { return k >= 0 && k < length && found[k] != -1; };
  for (int k = 0; k < length; ++k) {
    if (found[k] != -1) continue;
    const cv::Point2d& p = predicted[k];
    // It has one segment of its long edge at least (above): the edge is there, its junction lost.
    const bool long_is_v = cv::norm(steps_r[k]) >= cv::norm(steps_c[k]);
    const bool line_is_long = long_is_v != rows_side;
    // The long edge through the corners before and after it on that edge (c1 p1 + c2 p2
    // + c3 p3), its offset's variance from theirs across it.
    LongEdge edge;
    std::pair<cv::Point2d, cv::Vec3d> points[3];
    double weights[3] = {0.0, 0.0, 0.0};
    const auto pair_of = [](const RefinedCorner& r) { return std::make_pair(r.position_px, r.covariance_px2); };
    const auto corner_of = [&](int j) {
      return pair_of(found[j] >= 0 ? (*context->refined)[found[j]] : located[static_cast<size_t>(-2 - found[j])].second);
    };
    const auto on_grid_line = [&](int line) { return pair_of(corner_at(line, k)); };
    if (!line_is_long) {
      points[0] = on_grid_line(0), points[1] = on_grid_line(1);
      weights[0] = 2.0, weights[1] = -1.0;
      if (depth >= 3) points[2] = on_grid_line(2), weights[0] = 3.0, weights[1] = -3.0, weights[2] = 1.0;
      edge.t = unit(points[0].first - points[1].first);
    } else if (known(k - 1) && known(k + 1)) {
      points[0] = corner_of(k - 1), points[1] = corner_of(k + 1);
      weights[0] = weights[1] = 0.5;
      edge.t = unit(points[1].first - points[0].first);
    } else if (known(k - 1) && known(k - 2)) {
      points[0] = corner_of(k - 1), points[1] = corner_of(k - 2);
      weights[0] = 2.0, weights[1] = -1.0;
      edge.t = unit(points[0].first - points[1].first);
    } else if (known(k + 1) && known(k + 2)) {
      points[0] = corner_of(k + 1), points[1] = corner_of(k + 2);
      weights[0] = 2.0, weights[1] = -1.0;
      edge.t = unit(points[1].first - points[0].first);
    } else {
      return false;
    }
    edge.n = cv::Point2d(-edge.t.y, edge.t.x);
    for (int j = 0; j < 3; ++j) {
      if (weights[j] == 0.0) continue;
      const cv::Vec3d& c = points[j].second;
      edge.origin += weights[j] * points[j].first;
      edge.var_a_px2 += weights[j] * weights[j] *
                        (edge.n.x * edge.n.x * c[0] + 2.0 * edge.n.x * edge.n.y * c[1] + edge.n.y * edge.n.y * c[2]);
    }
    const double short_px = std::min(cv::norm(steps_r[k]), cv::norm(steps_c[k]));
    const double long_px = std::max(cv::norm(steps_r[k]), cv::norm(steps_c[k]));
    RefinedCorner corner;
    if (!SymmetricCornerLocator(smoothed_, options_)
             .locate(edge, std::clamp(0.4 * short_px, 1.0, 3.0), std::clamp(0.25 * long_px, 1.5, 3.0), &corner) ||
        cv::norm(corner.position_px - p) > kMaxPredictionError * short_px ||
        !squaresAlternate(corner.position_px, positives[k], steps_c[k], steps_r[k]))
      return false;
    CornerCandidate candidate;
    candidate.position_px = corner.position_px;
    candidate.positive = positives[k];
    found[k] = -2 - static_cast<int>(located.size());
    located.emplace_back(candidate, corner);
  }
  // Every corner found: the new line joins the grid.
  for (int& i : found) {
    if (i <= -2) {
      const auto& [candidate, corner] = located[static_cast<size_t>(-2 - i)];
      i = static_cast<int>(context->candidates->size());
      context->candidates->push_back(candidate);
      context->refined->push_back(corner);
      context->dropped->push_back(0);
      context->owner.push_back(-1);
    }
    const int other = context->owner[i];
    if (other >= 0 && other != context->grid && !context->removed[other]) context->removed[other] = 1;
    context->owner[i] = context->grid;
  }
  // An absorbed grid's other corners are free for the next lines.
  for (size_t i = 0; i < context->owner.size(); ++i) {
    const int o = context->owner[i];
    if (o >= 0 && o != context->grid && context->removed[o]) context->owner[i] = -1;
  }
  std::vector<int>& corners = b.corners;
  corners.clear();
  if (rows_side) {
    if (low) corners.insert(corners.end(), found.begin(), found.end());
    corners.insert(corners.end(), grid->corners.begin(), grid->corners.end());
    if (!low) corners.insert(corners.end(), found.begin(), found.end());
    ++grid->rows;
  } else {
    for (int r = 0; r < grid->rows; ++r) {
      if (low) corners.push_back(found[r]);
      corners.insert(corners.end(), grid->corners.begin() + r * grid->cols, grid->corners.begin() + (r + 1) * grid->cols);
      if (!low) corners.push_back(found[r]);
    }
    ++grid->cols;
  }
  grid->corners.assign(corners.begin(), corners.end());
  return true;
}

bool GridCompleter::locate(const cv::Point2d& p, bool positive, const cv::Point2d& along_c,
                           const cv::Point2d& along_r, Context* context, RefinedCorner* out,
                           CornerCandidate* candidate) const {
  const double step_c = cv::norm(along_c), step_r = cv::norm(along_r);
  const cv::Point2d t_c = unit(along_c), t_r = unit(along_r);
  // Slots: left, right (H, along the row), up, down (V, along the column).
  int slot[4] = {-1, -1, -1, -1};
  double slot_px[4] = {0, 0, 0, 0};
  const double reach = std::max(kEndReach * std::max(step_c, step_r), kMinEndReachPx);
  // The segment ends of a region around p (the lines of a board), bucketed when first needed there.
  if (!context->ends || !context->ends_region.contains(p - cv::Point2d(reach, reach)) ||
      !context->ends_region.contains(p + cv::Point2d(reach, reach))) {
    const double half = kEndsRegionSteps * std::max(step_c, step_r) + reach;
    context->ends_region = cv::Rect2d(p.x - half, p.y - half, 2.0 * half, 2.0 * half);
    context->ends = std::make_unique<PointBuckets>(kBucketCellPx, 64);
    for (size_t s = 0; s < segments_.size(); ++s) {
      if (context->ends_region.contains(segments_[s].start_px)) context->ends->add(segments_[s].start_px, static_cast<int>(2 * s));
      if (context->ends_region.contains(segments_[s].end_px)) context->ends->add(segments_[s].end_px, static_cast<int>(2 * s + 1));
    }
    context->ends->finish();
  }
  context->ends->forEachNear(p, reach, [&](int id) {
    const int s = id / 2;
    const bool at_end = (id & 1) != 0;  // the segment ends at the corner: left or up
    const EdgeSegment& seg = segments_[s];
    const bool horizontal = isHorizontal(seg.edge_class);
    if ((isPositive(seg.edge_class) == positive) != at_end) return;
    const cv::Point2d& t = horizontal ? t_c : t_r;
    const double step = horizontal ? step_c : step_r, across = horizontal ? step_r : step_c;
    const cv::Point2d tip = at_end ? seg.end_px : seg.start_px;
    const double along = (tip - p).dot(t);
    if (std::fabs(along) > std::max(kEndReach * step, kMinEndReachPx) || seg.length_px > 1.2 * step + 1.0) return;
    const double lateral = std::clamp(kLateral * across, kMinLateralPx, kMaxLateralPx);
    if (std::fabs(cross(t, tip - p)) > lateral || std::fabs(cross(t, seg.centroid_px - p)) > lateral) return;
    // The segment lies on the corner's side it stands for.
    if ((at_end ? -1.0 : 1.0) * (seg.centroid_px - p).dot(t) <= 0.0) return;
    const int k = (horizontal ? 0 : 2) + (at_end ? 0 : 1);
    const double distance = cv::norm(tip - p);
    if (slot[k] < 0 || distance < slot_px[k]) {
      slot[k] = s;
      slot_px[k] = distance;
    }
  });
  *candidate = CornerCandidate();
  candidate->position_px = p;
  candidate->left = slot[0];
  candidate->right = slot[1];
  candidate->up = slot[2];
  candidate->down = slot[3];
  candidate->positive = positive;
  if (!((slot[0] >= 0 && slot[1] >= 0) || (slot[2] >= 0 && slot[3] >= 0))) return false;
  candidate->short_side_px = std::min(step_c, step_r);
  // The long edge and the point symmetry first: a short side's few points fit its line poorly.
  const bool long_is_v = step_r >= step_c;
  if (long_is_v ? slot[2] >= 0 && slot[3] >= 0 : slot[0] >= 0 && slot[1] >= 0) {
    CornerCandidate long_only = *candidate;
    (long_is_v ? long_only.left : long_only.up) = -1;
    (long_is_v ? long_only.right : long_only.down) = -1;
    if (refiner_.refine(long_only, out, context->ws)) {
      *candidate = long_only;
      return true;
    }
  }
  return refiner_.refine(*candidate, out, context->ws);
}

}  // namespace oneshot_calib::core
