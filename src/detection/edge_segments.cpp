#include "oneshot_calib/detection/edge_segments.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "oneshot_calib/detection/norm_bounds.h"

namespace oneshot_calib::core {
namespace {

/// Root of i's tree (path halving). Every parent has a smaller index than its child.
int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

/// Joins the trees of i and j under the smaller of their roots, so that a root is the
/// first pixel of its component.
void unite(std::vector<int>& parent, int i, int j) {
  const int ri = findRoot(parent, i), rj = findRoot(parent, j);
  if (ri < rj) parent[rj] = ri;
  else if (rj < ri) parent[ri] = rj;
}

/// Principal axis of the given points: centroid and unit direction.
void principalAxis(const EdgePixels& edges, const std::vector<int>& pixels, cv::Point2d* mean, cv::Point2d* dir) {
  cv::Point2d m(0, 0);
  for (int i : pixels) m += cv::Point2d(edges.pixels[i].point_px);
  m *= 1.0 / static_cast<double>(pixels.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (int i : pixels) {
    const cv::Point2d d = cv::Point2d(edges.pixels[i].point_px) - m;
    sxx += d.x * d.x;
    sxy += d.x * d.y;
    syy += d.y * d.y;
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  *mean = m;
  *dir = {std::cos(angle), std::sin(angle)};
}

/// Fits the segment's line. Pixels near a corner, where the perpendicular edge bends
/// the gradient, would tilt the axis: a second fit leaves out the pixels whose
/// gradient is not perpendicular to the first axis or which lie off it.
void fitSegment(const EdgePixels& edges, EdgeSegment* s, std::vector<int>* core_pixels) {
  constexpr double kMaxGradientTiltDeg = 20.0;
  constexpr double kMaxOffAxisPx = 0.75;
  cv::Point2d mean, dir;
  principalAxis(edges, s->pixels, &mean, &dir);
  if (s->pixels.size() >= 4) {
    const double cos_max = std::cos(kMaxGradientTiltDeg * CV_PI / 180.0);
    std::vector<int>& core = *core_pixels;
    core.clear();
    for (int i : s->pixels) {
      const EdgePixel& p = edges.pixels[i];
      const cv::Point2d g(p.gradient);
      const cv::Point2d d = cv::Point2d(p.point_px) - mean;
      // |g . normal| / |g| >= cos_max: the gradient within kMaxGradientTiltDeg of the normal.
      if (ratioToNormAtLeast(std::fabs(g.x * -dir.y + g.y * dir.x), g, cos_max) &&
          std::fabs(d.x * -dir.y + d.y * dir.x) <= kMaxOffAxisPx)
        core.push_back(i);
    }
    if (core.size() >= 2 && core.size() < s->pixels.size()) principalAxis(edges, core, &mean, &dir);
  }
  if (isHorizontal(s->edge_class) ? dir.x < 0 : dir.y < 0) dir = -dir;
  double lo = 0, hi = 0;
  for (int i : s->pixels) {
    const double t = (cv::Point2d(edges.pixels[i].point_px) - mean).dot(dir);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  s->centroid_px = mean;
  s->direction = dir;
  s->start_px = mean + lo * dir;
  s->end_px = mean + hi * dir;
  s->length_px = hi - lo;
}

}  // namespace

std::vector<EdgeSegment> groupEdgeSegments(const EdgePixels& edges, double min_length_px) {
  EdgeSegmentBuffers buffers;
  std::vector<EdgeSegment> segments;
  groupEdgeSegments(edges, min_length_px, &buffers, &segments);
  return segments;
}

void groupEdgeSegments(const EdgePixels& edges, double min_length_px, EdgeSegmentBuffers* b,
                       std::vector<EdgeSegment>* segments, DetectorThreadPool* pool, int threads) {
  const int n = static_cast<int>(edges.pixels.size());
  std::vector<int>& parent = b->parent;
  parent.resize(static_cast<size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  const cv::Mat& index = edges.index;
  // Each pixel joins the four neighbours that come earlier in row order (left, and the
  // three above) that lie in [lowest, i). A neighbour already in the tree of an earlier
  // one of them is skipped: the left one was joined with its own upper neighbours
  // (above[-1], above[0]) and above[0] with its left and right ones (above[-1], above[1]),
  // so the components, and with them their roots (each the component's first pixel), are
  // the same.
  const auto join_earlier = [&](int i, int lowest) {
    const EdgePixel& p = edges.pixels[i];
    const auto same = [&](int j) { return j >= lowest && edges.pixels[j].edge_class == p.edge_class; };
    const bool has_left = p.x > 0, has_right = p.x + 1 < index.cols;
    const int left = has_left ? index.ptr<int>(p.y)[p.x - 1] : -1;
    const bool left_same = same(left);
    if (left_same) unite(parent, i, left);
    if (p.y > 0) {
      const int* above = index.ptr<int>(p.y - 1) + p.x;
      if (same(above[0])) {
        unite(parent, i, above[0]);
        return;
      }
      if (has_left && !left_same && same(above[-1])) unite(parent, i, above[-1]);
      if (has_right && same(above[1])) unite(parent, i, above[1]);
    }
  };
  // In bands of rows, one per thread: a band's pixels join those of the band only (their
  // trees stay inside it), then each band's first row joins the band above. Joining under
  // the smaller root makes every component's root its first pixel, whatever the order.
  const int bands = pool != nullptr ? std::max(1, std::min(threads, index.rows)) : 1;
  std::vector<int>& band_start = b->band_start;
  band_start.resize(static_cast<size_t>(bands) + 1);
  for (int k = 0; k <= bands; ++k) {
    const int row = index.rows * k / bands;
    band_start[k] = static_cast<int>(std::partition_point(edges.pixels.begin(), edges.pixels.end(),
                                                          [&](const EdgePixel& p) { return p.y < row; }) -
                                     edges.pixels.begin());
  }
  const auto join_band = [&](int k) {
    for (int i = band_start[k]; i < band_start[k + 1]; ++i) join_earlier(i, band_start[k]);
  };
  if (bands > 1) pool->run(bands, join_band);
  else join_band(0);
  for (int k = 1; k < bands; ++k) {
    const int first_row = index.rows * k / bands;
    for (int i = band_start[k]; i < band_start[k + 1] && edges.pixels[i].y == first_row; ++i) join_earlier(i, 0);
  }
  // Every parent precedes its child, so one pass in order leaves each pixel pointing at
  // its root, the component's first pixel.
  std::vector<int>& size_of_root = b->size_of_root;
  size_of_root.assign(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    parent[i] = parent[parent[i]];
    ++size_of_root[parent[i]];
  }
  // Groups of two pixels or more, in the order of their first pixel, each sized once.
  // Group g is always buffers->groups[g] and output segment k always (*segments)[k] or,
  // beyond the output's size, the spares in order: on similar images each pixel list
  // gets a list of about its own size back and keeps its memory.
  std::vector<int>& segment_of_root = b->segment_of_root;
  segment_of_root.assign(static_cast<size_t>(n), -1);
  std::vector<EdgeSegment>& groups = b->groups;
  size_t group_count = 0;
  for (int i = 0; i < n; ++i) {
    const int r = parent[i];
    if (size_of_root[r] < 2) continue;
    if (segment_of_root[r] < 0) {
      segment_of_root[r] = static_cast<int>(group_count);
      if (group_count == groups.size()) groups.emplace_back();
      EdgeSegment& group = groups[group_count++];
      group.edge_class = edges.pixels[i].edge_class;
      group.pixels.clear();
      group.pixels.reserve(static_cast<size_t>(size_of_root[r]));
    }
    groups[segment_of_root[r]].pixels.push_back(i);
  }
  // Thread k fits the k-th block of groups.
  const int fitters = pool != nullptr ? std::max(threads, 1) : 1;
  if (b->core_pixels.size() < static_cast<size_t>(fitters)) b->core_pixels.resize(static_cast<size_t>(fitters));
  const auto fit = [&](int k) {
    const size_t begin = group_count * k / fitters, end = group_count * (k + 1) / fitters;
    for (size_t g = begin; g < end; ++g) fitSegment(edges, &groups[g], &b->core_pixels[k]);
  };
  if (fitters > 1) pool->run(fitters, fit);
  else fit(0);
  size_t kept = 0;
  for (size_t g = 0; g < group_count; ++g) {
    if (groups[g].length_px < min_length_px) continue;
    if (kept == segments->size()) {
      if (b->spare.empty()) {
        segments->emplace_back();
      } else {
        segments->push_back(std::move(b->spare.back()));
        b->spare.pop_back();
      }
    }
    (*segments)[kept++] = groups[g];
  }
  // The rest become spares, the first of them last (taken first next time).
  while (segments->size() > kept) {
    b->spare.push_back(std::move(segments->back()));
    segments->pop_back();
  }
}

}  // namespace oneshot_calib::core
