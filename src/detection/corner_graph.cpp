#include "oneshot_calib/detection/corner_graph.h"

#include <algorithm>
#include <cmath>

#include "oneshot_calib/detection/norm_bounds.h"
#include "oneshot_calib/detection/point_buckets.h"
#include "oneshot_calib/detection/short_side_corners.h"

namespace oneshot_calib::core {
namespace {

double cross(const cv::Point2d& a, const cv::Point2d& b) { return a.x * b.y - a.y * b.x; }

constexpr double kBucketCell = 16.0;

}  // namespace

std::vector<Junction> findJunctions(const std::vector<EdgeSegment>& segs, bool horizontal, const DetectorOptions& o) {
  // The starts of each sign apart: a segment meets only starts of the other sign (in the
  // same order as from one grid of both).
  size_t positives = 0, negatives = 0;
  for (const EdgeSegment& s : segs)
    if (isHorizontal(s.edge_class) == horizontal) ++(isPositive(s.edge_class) ? positives : negatives);
  PointBuckets positive_starts(kBucketCell, positives), negative_starts(kBucketCell, negatives);
  for (size_t i = 0; i < segs.size(); ++i)
    if (isHorizontal(segs[i].edge_class) == horizontal)
      (isPositive(segs[i].edge_class) ? positive_starts : negative_starts).add(segs[i].start_px, static_cast<int>(i));
  positive_starts.finish();
  negative_starts.finish();
  const double cos_max = std::cos(o.max_collinear_angle_deg * CV_PI / 180.0);
  struct Pair {
    double score;
    int a, b;
  };
  std::vector<Pair> pairs;
  pairs.reserve(segs.size());
  for (size_t ia = 0; ia < segs.size(); ++ia) {
    const EdgeSegment& a = segs[ia];
    if (isHorizontal(a.edge_class) != horizontal) continue;
    const double search = o.max_end_gap_px + o.max_end_gap_ratio * a.length_px;
    (isPositive(a.edge_class) ? negative_starts : positive_starts).forEachNear(a.end_px, search, [&](int ib) {
      const EdgeSegment& b = segs[ib];
      const double min_len = std::min(a.length_px, b.length_px);
      if (std::max(a.length_px, b.length_px) > o.max_segment_length_ratio * min_len) return;
      const cv::Point2d gap = b.start_px - a.end_px;
      if (normExceeds(gap, o.max_end_gap_px + o.max_end_gap_ratio * min_len)) return;
      const double gap_px = std::hypot(gap.x, gap.y);
      if (a.direction.dot(b.direction) < cos_max) return;
      if (gap.dot(a.direction) < -1.5) return;  // overlapping, not meeting end to start
      const double lateral = std::max(std::fabs(cross(a.direction, b.start_px - a.centroid_px)),
                                      std::fabs(cross(b.direction, a.end_px - b.centroid_px)));
      if (lateral > 1.5 + 0.2 * gap_px) return;
      pairs.push_back({gap_px + lateral, static_cast<int>(ia), ib});
    });
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& l, const Pair& r) { return l.score < r.score; });
  std::vector<char> used(2 * segs.size(), 0);  // 2 i: segment i's end taken, 2 i + 1: its start
  std::vector<Junction> junctions;
  junctions.reserve(pairs.size());
  for (const Pair& p : pairs) {
    if (used[2 * p.a] || used[2 * p.b + 1]) continue;
    used[2 * p.a] = used[2 * p.b + 1] = 1;
    Junction j;
    j.first = p.a;
    j.second = p.b;
    j.point_px = 0.5 * (segs[p.a].end_px + segs[p.b].start_px);
    const cv::Point2d d = segs[p.a].direction + segs[p.b].direction;
    j.direction = d * (1.0 / std::hypot(d.x, d.y));
    j.min_length_px = std::min(segs[p.a].length_px, segs[p.b].length_px);
    junctions.push_back(j);
  }
  return junctions;
}

namespace {

/// Corners where one of the four segments is missing (occluded, or too short to
/// survive): a junction left unmatched meets the end of a single perpendicular
/// segment. `vertical` tells whether the junctions are V junctions.
void addThreeSegmentCorners(const std::vector<EdgeSegment>& segs, const std::vector<Junction>& junctions,
                            const std::vector<bool>& junction_used, bool vertical, const DetectorOptions& o,
                            std::vector<CornerCandidate>* corners) {
  std::vector<char> end_used(2 * segs.size(), 0);  // 2 s: segment s's low end in a corner, 2 s + 1: its high end
  for (const CornerCandidate& c : *corners) {
    for (int s : {c.left, c.up}) if (s >= 0) end_used[2 * s + 1] = 1;
    for (int s : {c.right, c.down}) if (s >= 0) end_used[2 * s] = 1;
  }
  PointBuckets ends(kBucketCell, 2 * segs.size());
  for (size_t i = 0; i < segs.size(); ++i)
    if (isHorizontal(segs[i].edge_class) == vertical) {
      ends.add(segs[i].start_px, static_cast<int>(2 * i));
      ends.add(segs[i].end_px, static_cast<int>(2 * i + 1));
    }
  ends.finish();
  for (size_t ij = 0; ij < junctions.size(); ++ij) {
    if (junction_used[ij]) continue;
    const Junction& j = junctions[ij];
    const bool positive = isPositive(segs[j.first].edge_class);
    double best = 1e9;
    CornerCandidate best_corner;
    ends.forEachNear(j.point_px, o.max_end_gap_px + 0.5 * j.min_length_px, [&](int id) {
      const int is = id / 2;
      const bool at_high_end = (id & 1) != 0;  // the segment ends at the corner: it is the left / up one
      if (end_used[2 * is + at_high_end]) return;
      const EdgeSegment& seg = segs[is];
      // Sign rule of a checkerboard corner: sign(left) = sign(up) != sign(right) = sign(down).
      if ((isPositive(seg.edge_class) == positive) != at_high_end) return;
      if (std::max(seg.length_px, j.min_length_px) > o.max_segment_length_ratio * std::min(seg.length_px, j.min_length_px)) return;
      const double denom = cross(j.direction, seg.direction);
      if (std::fabs(denom) < 0.5) return;
      const double lambda = cross(seg.centroid_px - j.point_px, seg.direction) / denom;
      const cv::Point2d p = j.point_px + lambda * j.direction;
      const cv::Point2d tip = at_high_end ? seg.end_px : seg.start_px;
      const cv::Point2d to_j(p.x - j.point_px.x, p.y - j.point_px.y), to_tip(p.x - tip.x, p.y - tip.y);
      if (normExceeds(to_j, 1.5 + 0.35 * std::min(j.min_length_px, seg.length_px)) ||
          normExceeds(to_tip, o.max_end_gap_px + o.max_end_gap_ratio * seg.length_px))
        return;
      // The segment must point away from the corner.
      if ((at_high_end ? -1.0 : 1.0) * (seg.centroid_px - p).dot(seg.direction) <= 0.0) return;
      const double d_j = std::hypot(to_j.x, to_j.y), d_s = std::hypot(to_tip.x, to_tip.y);
      if (d_j + d_s >= best) return;
      best = d_j + d_s;
      CornerCandidate c;
      c.position_px = p;
      int& low = vertical ? c.up : c.left;
      int& high = vertical ? c.down : c.right;
      low = j.first;
      high = j.second;
      int& single = vertical ? (at_high_end ? c.left : c.right) : (at_high_end ? c.up : c.down);
      single = is;
      c.positive = positive;
      best_corner = c;
    });
    if (best > 1e8) continue;
    for (int s : {best_corner.left, best_corner.up}) if (s >= 0) end_used[2 * s + 1] = 1;
    for (int s : {best_corner.right, best_corner.down}) if (s >= 0) end_used[2 * s] = 1;
    corners->push_back(best_corner);
  }
}

}  // namespace

namespace {

/// Corners of four segments: each H junction matched to the nearest V junction that
/// crosses it, at most one corner per junction; appended to *corners.
void addFourSegmentCorners(const std::vector<EdgeSegment>& segments, const std::vector<Junction>& h,
                           const std::vector<Junction>& v, std::vector<bool>* h_used, std::vector<bool>* v_used,
                           std::vector<CornerCandidate>* corners) {
  PointBuckets v_points(kBucketCell, v.size());
  for (size_t i = 0; i < v.size(); ++i) v_points.add(v[i].point_px, static_cast<int>(i));
  v_points.finish();
  struct Match {
    double distance;
    int h, v;
    cv::Point2d point;
  };
  std::vector<Match> matches;
  matches.reserve(h.size());
  for (size_t ih = 0; ih < h.size(); ++ih) {
    const Junction& jh = h[ih];
    const bool positive = isPositive(segments[jh.first].edge_class);
    v_points.forEachNear(jh.point_px, 2.0 + 0.5 * jh.min_length_px, [&](int iv) {
      const Junction& jv = v[iv];
      if (isPositive(segments[jv.first].edge_class) != positive) return;
      const double denom = cross(jh.direction, jv.direction);
      if (std::fabs(denom) < 0.5) return;  // not a crossing of two distinct directions
      const double lambda = cross(jv.point_px - jh.point_px, jv.direction) / denom;
      const cv::Point2d p = jh.point_px + lambda * jh.direction;
      const cv::Point2d to_h(p.x - jh.point_px.x, p.y - jh.point_px.y), to_v(p.x - jv.point_px.x, p.y - jv.point_px.y);
      const double limit = 1.5 + 0.35 * std::min(jh.min_length_px, jv.min_length_px);
      if (normExceeds(to_h, limit) || normExceeds(to_v, limit)) return;
      matches.push_back({std::hypot(to_h.x, to_h.y) + std::hypot(to_v.x, to_v.y), static_cast<int>(ih), iv, p});
    });
  }
  std::sort(matches.begin(), matches.end(), [](const Match& l, const Match& r) { return l.distance < r.distance; });
  h_used->assign(h.size(), false);
  v_used->assign(v.size(), false);
  for (const Match& m : matches) {
    if ((*h_used)[m.h] || (*v_used)[m.v]) continue;
    (*h_used)[m.h] = (*v_used)[m.v] = true;
    CornerCandidate c;
    c.position_px = m.point;
    c.left = h[m.h].first;
    c.right = h[m.h].second;
    c.up = v[m.v].first;
    c.down = v[m.v].second;
    c.positive = isPositive(segments[c.left].edge_class);
    corners->push_back(c);
  }
}

}  // namespace

std::vector<CornerCandidate> findCornerCandidates(const std::vector<EdgeSegment>& segments,
                                                  const DetectorOptions& options, DetectorThreadPool* pool,
                                                  int threads) {
  const bool two = threads >= 2 && pool != nullptr;
  std::vector<Junction> h, v;
  const auto search = [&](int k) {
    if (k == 0) h = findJunctions(segments, true, options);
    if (k == 1 || !two) v = findJunctions(segments, false, options);
  };
  // At most one corner per H junction and per V junction: the list is sized once.
  std::vector<CornerCandidate> corners;
  std::vector<bool> h_used, v_used;
  std::vector<ShortSideNeighbours> across_h, across_v;
  // The junctions' neighbours across their edges need the junctions only: on the second
  // thread while the first matches the junctions into corners.
  const auto match = [&](int k) {
    if (k == 0) {
      corners.reserve(h.size() + v.size());
      addFourSegmentCorners(segments, h, v, &h_used, &v_used, &corners);
      addThreeSegmentCorners(segments, h, h_used, false, options, &corners);
      addThreeSegmentCorners(segments, v, v_used, true, options, &corners);
    }
    if ((k == 1 || !two) && options.short_side_corners) {
      across_v = findShortSideNeighbours(segments, v, true, options);
      across_h = findShortSideNeighbours(segments, h, false, options);
    }
  };
  if (two) {
    pool->run(2, search);
    pool->run(2, match);
  } else {
    search(0);
    match(0);
  }
  if (options.short_side_corners) addShortSideCorners(segments, h, v, across_h, across_v, &corners);
  return corners;
}

void linkCornerCandidates(std::vector<CornerCandidate>* corners, const std::vector<bool>& dropped, size_t segment_count) {
  std::vector<int> ends_at(segment_count, -1);  // corner whose left / up segment it is
  for (size_t i = 0; i < corners->size(); ++i) {
    if (dropped[i]) continue;
    const CornerCandidate& c = (*corners)[i];
    for (int s : {c.left, c.up}) if (s >= 0) ends_at[s] = static_cast<int>(i);
  }
  for (size_t i = 0; i < corners->size(); ++i) {
    CornerCandidate& c = (*corners)[i];
    c.right_neighbour = c.down_neighbour = -1;
    if (dropped[i]) continue;
    const int r = c.right >= 0 ? ends_at[c.right] : -1, d = c.down >= 0 ? ends_at[c.down] : -1;
    if (r >= 0 && (*corners)[r].positive != c.positive) c.right_neighbour = r;
    if (d >= 0 && (*corners)[d].positive != c.positive) c.down_neighbour = d;
    // Neighbours across a short side (short_side_corners.h) share no segment.
    const auto across = [&](int k) { return k >= 0 && !dropped[k] && (*corners)[k].positive != c.positive ? k : -1; };
    if (c.right_neighbour < 0) c.right_neighbour = across(c.across_right);
    if (c.down_neighbour < 0) c.down_neighbour = across(c.across_down);
  }
}

}  // namespace oneshot_calib::core
