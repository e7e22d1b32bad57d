#include "oneshot_calib/detection/corner_graph.h"

#include <algorithm>
#include <cmath>

#include "oneshot_calib/detection/short_side_corners.h"

namespace oneshot_calib::core {
namespace {

/// Buckets points on a coarse grid for neighbourhood queries: add() every point, then
/// finish(), then forEachNear(). The grid is dense (cells in one array, each cell's
/// points contiguous, in the order they were added) and covers the points' bounding box.
class PointBuckets {
 public:
  /// `expected`: about how many points will be added (their list is sized once).
  PointBuckets(double cell_px, size_t expected) : cell_(cell_px) { points_.reserve(expected); }
  void add(const cv::Point2d& p, int id) { points_.push_back({cellOf(p.x), cellOf(p.y), id}); }
  void finish() {
    if (points_.empty()) return;
    x0_ = x1_ = points_[0].x;
    y0_ = y1_ = points_[0].y;
    for (const Entry& e : points_) {
      x0_ = std::min(x0_, e.x), x1_ = std::max(x1_, e.x);
      y0_ = std::min(y0_, e.y), y1_ = std::max(y1_, e.y);
    }
    width_ = x1_ - x0_ + 1;
    first_.assign(static_cast<size_t>(width_) * (y1_ - y0_ + 1) + 1, 0);
    for (const Entry& e : points_) ++first_[cell(e.x, e.y) + 1];
    for (size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
    ids_.resize(points_.size());
    std::vector<int> fill(first_.begin(), first_.end() - 1);
    for (const Entry& e : points_) ids_[fill[cell(e.x, e.y)]++] = e.id;
  }
  template <typename F>
  void forEachNear(const cv::Point2d& p, double radius, F f) const {
    if (ids_.empty()) return;
    const int r = static_cast<int>(std::ceil(radius / cell_));
    const int cx = cellOf(p.x), cy = cellOf(p.y);
    for (int y = std::max(cy - r, y0_); y <= std::min(cy + r, y1_); ++y)
      for (int x = std::max(cx - r, x0_); x <= std::min(cx + r, x1_); ++x) {
        const size_t c = cell(x, y);
        for (int k = first_[c]; k < first_[c + 1]; ++k) f(ids_[k]);
      }
  }

 private:
  struct Entry {
    int x, y, id;
  };
  int cellOf(double v) const { return static_cast<int>(std::floor(v / cell_)); }
  size_t cell(int x, int y) const { return static_cast<size_t>(y - y0_) * width_ + (x - x0_); }
  double cell_;
  std::vector<Entry> points_;
  int x0_ = 0, x1_ = -1, y0_ = 0, y1_ = -1, width_ = 0;
  std::vector<int> first_;  ///< cell c's points are ids_[first_[c], first_[c + 1])
  std::vector<int> ids_;
};

double cross(const cv::Point2d& a, const cv::Point2d& b) { return a.x * b.y - a.y * b.x; }

constexpr double kBucketCell = 16.0;

}  // namespace

std::vector<Junction> findJunctions(const std::vector<EdgeSegment>& segs, bool horizontal, const DetectorOptions& o) {
  PointBuckets starts(kBucketCell, segs.size());
  double max_length = 0.0;
  for (size_t i = 0; i < segs.size(); ++i)
    if (isHorizontal(segs[i].edge_class) == horizontal) {
      starts.add(segs[i].start_px, static_cast<int>(i));
      max_length = std::max(max_length, segs[i].length_px);
    }
  starts.finish();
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
    starts.forEachNear(a.end_px, search, [&](int ib) {
      const EdgeSegment& b = segs[ib];
      if (isPositive(b.edge_class) == isPositive(a.edge_class)) return;
      const double min_len = std::min(a.length_px, b.length_px);
      if (std::max(a.length_px, b.length_px) > o.max_segment_length_ratio * min_len) return;
      const cv::Point2d gap = b.start_px - a.end_px;
      const double gap_px = std::hypot(gap.x, gap.y);
      if (gap_px > o.max_end_gap_px + o.max_end_gap_ratio * min_len) return;
      if (a.direction.dot(b.direction) < cos_max) return;
      if (gap.dot(a.direction) < -1.5) return;  // overlapping, not meeting end to start
      const double lateral = std::max(std::fabs(cross(a.direction, b.start_px - a.centroid_px)),
                                      std::fabs(cross(b.direction, a.end_px - b.centroid_px)));
      if (lateral > 1.5 + 0.2 * gap_px) return;
      pairs.push_back({gap_px + lateral, static_cast<int>(ia), ib});
    });
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& l, const Pair& r) { return l.score < r.score; });
  std::vector<bool> end_used(segs.size(), false), start_used(segs.size(), false);
  std::vector<Junction> junctions;
  junctions.reserve(pairs.size());
  for (const Pair& p : pairs) {
    if (end_used[p.a] || start_used[p.b]) continue;
    end_used[p.a] = start_used[p.b] = true;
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
  std::vector<bool> low_end_used(segs.size(), false), high_end_used(segs.size(), false);
  for (const CornerCandidate& c : *corners) {
    for (int s : {c.left, c.up}) if (s >= 0) high_end_used[s] = true;
    for (int s : {c.right, c.down}) if (s >= 0) low_end_used[s] = true;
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
      if (at_high_end ? high_end_used[is] : low_end_used[is]) return;
      const EdgeSegment& seg = segs[is];
      // Sign rule of a checkerboard corner: sign(left) = sign(up) != sign(right) = sign(down).
      if ((isPositive(seg.edge_class) == positive) != at_high_end) return;
      if (std::max(seg.length_px, j.min_length_px) > o.max_segment_length_ratio * std::min(seg.length_px, j.min_length_px)) return;
      const double denom = cross(j.direction, seg.direction);
      if (std::fabs(denom) < 0.5) return;
      const double lambda = cross(seg.centroid_px - j.point_px, seg.direction) / denom;
      const cv::Point2d p = j.point_px + lambda * j.direction;
      const cv::Point2d tip = at_high_end ? seg.end_px : seg.start_px;
      const double d_j = std::hypot(p.x - j.point_px.x, p.y - j.point_px.y);
      const double d_s = std::hypot(p.x - tip.x, p.y - tip.y);
      if (d_j > 1.5 + 0.35 * std::min(j.min_length_px, seg.length_px) || d_s > o.max_end_gap_px + o.max_end_gap_ratio * seg.length_px) return;
      // The segment must point away from the corner.
      if ((at_high_end ? -1.0 : 1.0) * (seg.centroid_px - p).dot(seg.direction) <= 0.0) return;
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
    for (int s : {best_corner.left, best_corner.up}) if (s >= 0) high_end_used[s] = true;
    for (int s : {best_corner.right, best_corner.down}) if (s >= 0) low_end_used[s] = true;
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
      const double d_h = std::hypot(p.x - jh.point_px.x, p.y - jh.point_px.y);
      const double d_v = std::hypot(p.x - jv.point_px.x, p.y - jv.point_px.y);
      const double limit = 1.5 + 0.35 * std::min(jh.min_length_px, jv.min_length_px);
      if (d_h > limit || d_v > limit) return;
      matches.push_back({d_h + d_v, static_cast<int>(ih), iv, p});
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
