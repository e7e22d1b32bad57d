#include "oneshot_calib/detection/short_side_corners.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace oneshot_calib::core {
namespace {

/// Neighbours across a short side are at least this far apart [px].
constexpr double kMinShortSidePx = 2.0;
/// Neighbours across a short side are at most this times the long side apart along
/// the edge: a board yawed and rolled shears its grid, so that the row through two
/// neighbours across the short side slants against the long edges (by tan(roll) over
/// the foreshortening, up to 35 deg at 10 deg roll and 4 px over 18 px squares). The
/// neighbouring edge's junctions alternate in sign every long side, so the one of
/// opposite sign within half a long side is the neighbour.
constexpr double kMaxAlongRatio = 0.5;

/// The nearest junction on either side of each junction, across its edge.
struct Across {
  int before = -1, after = -1;  ///< left / up neighbour, right / down neighbour
  double before_px = 0.0, after_px = 0.0;
};

/// For the junctions of one direction (`vertical`: V junctions, neighbours along u).
std::vector<Across> findAcross(const std::vector<EdgeSegment>& segs, const std::vector<Junction>& junctions,
                               bool vertical, const DetectorOptions& o) {
  const auto across_coordinate = [&](int j) { return vertical ? junctions[j].point_px.x : junctions[j].point_px.y; };
  std::vector<int> order(junctions.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return across_coordinate(a) < across_coordinate(b); });
  std::vector<double> sorted(order.size());
  for (size_t k = 0; k < order.size(); ++k) sorted[k] = across_coordinate(order[k]);
  const double cos_max = std::cos(o.max_collinear_angle_deg * CV_PI / 180.0);
  // The long side of a junction's squares: its segments' mean length plus its gap.
  std::vector<double> long_side(junctions.size());
  for (size_t j = 0; j < junctions.size(); ++j) {
    const EdgeSegment &a = segs[junctions[j].first], &b = segs[junctions[j].second];
    long_side[j] = 0.5 * (a.length_px + b.length_px) + cv::norm(b.start_px - a.end_px);
  }
  std::vector<Across> across(junctions.size());
  for (size_t j = 0; j < junctions.size(); ++j) {
    const Junction& a = junctions[j];
    const bool positive = isPositive(segs[a.first].edge_class);
    // Normal of the edge pointing to +u (V junctions) or +v (H junctions).
    const cv::Point2d n = vertical ? cv::Point2d(a.direction.y, -a.direction.x) : cv::Point2d(-a.direction.y, a.direction.x);
    const double reach = o.max_short_side_ratio * long_side[j];
    const double c = across_coordinate(static_cast<int>(j));
    for (auto it = std::lower_bound(sorted.begin(), sorted.end(), c - reach); it != sorted.end() && *it <= c + reach; ++it) {
      const int k = order[it - sorted.begin()];
      const Junction& b = junctions[k];
      if (isPositive(segs[b.first].edge_class) == positive || std::fabs(a.direction.dot(b.direction)) < cos_max) continue;
      const double min_length = std::min(a.min_length_px, b.min_length_px);
      const cv::Point2d q = b.point_px - a.point_px;
      const double distance = std::fabs(q.dot(n));
      if (distance < kMinShortSidePx || distance > o.max_short_side_ratio * std::min(long_side[j], long_side[k]) ||
          std::fabs(q.dot(a.direction)) > std::max(1.5 + 0.35 * min_length, kMaxAlongRatio * std::min(long_side[j], long_side[k])))
        continue;
      const bool after = q.dot(n) > 0.0;
      int& best = after ? across[j].after : across[j].before;
      double& best_px = after ? across[j].after_px : across[j].before_px;
      if (best < 0 || distance < best_px) {
        best = k;
        best_px = distance;
      }
    }
  }
  return across;
}

void addAlong(const std::vector<EdgeSegment>& segs, const std::vector<Junction>& junctions, bool vertical,
              const DetectorOptions& o, std::vector<CornerCandidate>* corners) {
  const std::vector<Across> across = findAcross(segs, junctions, vertical, o);
  // The corner holding each junction: an existing one with both its segments, or a new one.
  std::vector<int> junction_of_first(segs.size(), -1);
  for (size_t j = 0; j < junctions.size(); ++j) junction_of_first[junctions[j].first] = static_cast<int>(j);
  std::vector<int> corner_of(junctions.size(), -1);
  std::vector<bool> low_end_used(segs.size(), false), high_end_used(segs.size(), false);
  for (size_t i = 0; i < corners->size(); ++i) {
    const CornerCandidate& c = (*corners)[i];
    for (int s : {c.left, c.up}) if (s >= 0) high_end_used[s] = true;
    for (int s : {c.right, c.down}) if (s >= 0) low_end_used[s] = true;
    const int first = vertical ? c.up : c.left, second = vertical ? c.down : c.right;
    if (first < 0 || second < 0 || junction_of_first[first] < 0) continue;
    if (junctions[junction_of_first[first]].second == second) corner_of[junction_of_first[first]] = static_cast<int>(i);
  }
  for (size_t j = 0; j < junctions.size(); ++j) {
    const Junction& jn = junctions[j];
    if (corner_of[j] >= 0 || high_end_used[jn.first] || low_end_used[jn.second]) continue;
    if (across[j].before < 0 && across[j].after < 0) continue;  // in no grid across the short side
    CornerCandidate c;
    c.position_px = jn.point_px;
    (vertical ? c.up : c.left) = jn.first;
    (vertical ? c.down : c.right) = jn.second;
    c.positive = isPositive(segs[jn.first].edge_class);
    corner_of[j] = static_cast<int>(corners->size());
    corners->push_back(c);
  }
  for (size_t j = 0; j < junctions.size(); ++j) {
    if (corner_of[j] < 0) continue;
    CornerCandidate& c = (*corners)[corner_of[j]];
    const Across& a = across[j];
    if (a.after >= 0) (vertical ? c.across_right : c.across_down) = corner_of[a.after];
    for (const auto& [k, distance] : {std::make_pair(a.before, a.before_px), std::make_pair(a.after, a.after_px)})
      if (k >= 0 && corner_of[k] >= 0 && (c.short_side_px == 0.0 || distance < c.short_side_px)) c.short_side_px = distance;
  }
}

}  // namespace

void addShortSideCorners(const std::vector<EdgeSegment>& segments, const std::vector<Junction>& h,
                         const std::vector<Junction>& v, const DetectorOptions& options,
                         std::vector<CornerCandidate>* corners) {
  addAlong(segments, v, true, options, corners);
  addAlong(segments, h, false, options, corners);
}

}  // namespace oneshot_calib::core
