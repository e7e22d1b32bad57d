#include "oneshot_calib/detection/short_side_corners.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "oneshot_calib/detection/point_buckets.h"

namespace oneshot_calib::core {
namespace {

/// Neighbours across a short side are at least this far apart [px].
constexpr double kMinShortSidePx = 2.0;
/// Cell of the junctions' buckets [px].
constexpr double kBucketCellPx = 16.0;
/// Neighbours across a short side are at most this times the long side apart along
/// the edge: a board yawed and rolled shears its grid, so that the row through two
/// neighbours across the short side slants against the long edges (by tan(roll) over
/// the foreshortening, up to 35 deg at 10 deg roll and 4 px over 18 px squares). The
/// neighbouring edge's junctions alternate in sign every long side, so the one of
/// opposite sign within half a long side is the neighbour.
constexpr double kMaxAlongRatio = 0.5;

}  // namespace

// Each junction's neighbours are those within `reach` of it along the image axis across
// its edge (the strip its across coordinate allows), found in a grid of buckets rather
// than by walking the whole strip: of equally near ones the first in the order of the
// across coordinate wins.
std::vector<ShortSideNeighbours> findShortSideNeighbours(const std::vector<EdgeSegment>& segs,
                                                         const std::vector<Junction>& junctions, bool vertical,
                                                         const DetectorOptions& o) {
  const auto across_coordinate = [&](int j) { return vertical ? junctions[j].point_px.x : junctions[j].point_px.y; };
  std::vector<int> order(junctions.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return across_coordinate(a) < across_coordinate(b); });
  PointBuckets points(kBucketCellPx, junctions.size());
  for (size_t j = 0; j < junctions.size(); ++j) points.add(junctions[j].point_px, static_cast<int>(j));
  points.finish();
  const double cos_max = std::cos(o.max_collinear_angle_deg * CV_PI / 180.0);
  std::vector<ShortSideNeighbours> across(junctions.size());
  std::vector<int> rank(junctions.size());  // a junction's place in the order of the across coordinate
  for (size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<int>(k);
  // The long side of a junction's squares: its segments' mean length plus its gap.
  std::vector<double> long_side(junctions.size());
  for (size_t j = 0; j < junctions.size(); ++j) {
    const EdgeSegment &a = segs[junctions[j].first], &b = segs[junctions[j].second];
    long_side[j] = 0.5 * (a.length_px + b.length_px) + cv::norm(b.start_px - a.end_px);
  }
  for (size_t j = 0; j < junctions.size(); ++j) {
    const Junction& a = junctions[j];
    const bool positive = isPositive(segs[a.first].edge_class);
    // Normal of the edge pointing to +u (V junctions) or +v (H junctions).
    const cv::Point2d n = vertical ? cv::Point2d(a.direction.y, -a.direction.x) : cv::Point2d(-a.direction.y, a.direction.x);
    const double reach = o.max_short_side_ratio * long_side[j];
    const double c = across_coordinate(static_cast<int>(j));
    // A neighbour lies within reach across the edge (and along the image axis across it)
    // and at most `along` along it (the test below): within the box below (1 px to spare).
    const double along = std::max(1.5 + 0.35 * a.min_length_px, kMaxAlongRatio * long_side[j]);
    const double half_along_axis = along * std::fabs(vertical ? a.direction.y : a.direction.x) +
                                   reach * std::fabs(vertical ? a.direction.x : a.direction.y) + 1.0;
    const double half_u = vertical ? reach + 1.0 : half_along_axis, half_v = vertical ? half_along_axis : reach + 1.0;
    points.forEachInBox(a.point_px, half_u, half_v, [&](int k) {
      const double ck = across_coordinate(k);
      if (!(ck >= c - reach && ck <= c + reach)) return;
      const Junction& b = junctions[k];
      if (isPositive(segs[b.first].edge_class) == positive || std::fabs(a.direction.dot(b.direction)) < cos_max) return;
      const double min_length = std::min(a.min_length_px, b.min_length_px);
      const cv::Point2d q = b.point_px - a.point_px;
      const double distance = std::fabs(q.dot(n));
      if (distance < kMinShortSidePx || distance > o.max_short_side_ratio * std::min(long_side[j], long_side[k]) ||
          std::fabs(q.dot(a.direction)) > std::max(1.5 + 0.35 * min_length, kMaxAlongRatio * std::min(long_side[j], long_side[k])))
        return;
      const bool after = q.dot(n) > 0.0;
      int& best = after ? across[j].after : across[j].before;
      double& best_px = after ? across[j].after_px : across[j].before_px;
      if (best < 0 || distance < best_px || (distance == best_px && rank[k] < rank[best])) {
        best = k;
        best_px = distance;
      }
    });
  }
  return across;
}

namespace {

void addAlong(const std::vector<EdgeSegment>& segs, const std::vector<Junction>& junctions,
              const std::vector<ShortSideNeighbours>& across, bool vertical, std::vector<CornerCandidate>* corners) {
  // The corner holding each junction: an existing one with both its segments, or a new one.
  std::vector<int> junction_of_first(segs.size(), -1);
  for (size_t j = 0; j < junctions.size(); ++j) junction_of_first[junctions[j].first] = static_cast<int>(j);
  std::vector<int> corner_of(junctions.size(), -1);
  std::vector<char> end_used(2 * segs.size(), 0);  // 2 s: segment s's low end in a corner, 2 s + 1: its high end
  for (size_t i = 0; i < corners->size(); ++i) {
    const CornerCandidate& c = (*corners)[i];
    for (int s : {c.left, c.up}) if (s >= 0) end_used[2 * s + 1] = 1;
    for (int s : {c.right, c.down}) if (s >= 0) end_used[2 * s] = 1;
    const int first = vertical ? c.up : c.left, second = vertical ? c.down : c.right;
    if (first < 0 || second < 0 || junction_of_first[first] < 0) continue;
    if (junctions[junction_of_first[first]].second == second) corner_of[junction_of_first[first]] = static_cast<int>(i);
  }
  for (size_t j = 0; j < junctions.size(); ++j) {
    const Junction& jn = junctions[j];
    if (corner_of[j] >= 0 || end_used[2 * jn.first + 1] || end_used[2 * jn.second]) continue;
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
    const ShortSideNeighbours& a = across[j];
    if (a.after >= 0) (vertical ? c.across_right : c.across_down) = corner_of[a.after];
    for (const auto& [k, distance] : {std::make_pair(a.before, a.before_px), std::make_pair(a.after, a.after_px)})
      if (k >= 0 && corner_of[k] >= 0 && (c.short_side_px == 0.0 || distance < c.short_side_px)) c.short_side_px = distance;
  }
}

}  // namespace

void addShortSideCorners(const std::vector<EdgeSegment>& segments, const std::vector<Junction>& h,
                         const std::vector<Junction>& v, const std::vector<ShortSideNeighbours>& across_h,
                         const std::vector<ShortSideNeighbours>& across_v, std::vector<CornerCandidate>* corners) {
  addAlong(segments, v, across_v, true, corners);
  addAlong(segments, h, across_h, false, corners);
}

}  // namespace oneshot_calib::core
