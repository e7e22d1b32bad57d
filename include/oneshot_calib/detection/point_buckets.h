#pragma once
/// Points bucketed on a coarse grid for neighbourhood queries (stage 4: junctions,
/// segment ends, short-side neighbours).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

namespace oneshot_calib::core {

/// add() every point, then finish(), then forEachNear(). The grid is dense (cells in one
/// array, each cell's points contiguous, in the order they were added) and covers the
/// points' bounding box.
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
    // Placing a point moves its cell's start one on: afterwards first_[c] is cell c + 1's
    // start, so the starts move back one place.
    for (const Entry& e : points_) ids_[first_[cell(e.x, e.y)]++] = e.id;
    for (size_t c = first_.size() - 1; c > 0; --c) first_[c] = first_[c - 1];
    first_[0] = 0;
  }
  /// Calls f(id) for every point in the cells within `radius` of p (a superset of the
  /// points within that distance), cell row by cell row, each cell's in order.
  template <typename F>
  void forEachNear(const cv::Point2d& p, double radius, F f) const {
    forEachInBox(p, radius, radius, f);
  }
  /// The same for the points within half_u along u and half_v along v of p.
  template <typename F>
  void forEachInBox(const cv::Point2d& p, double half_u, double half_v, F f) const {
    if (ids_.empty()) return;
    const int ru = static_cast<int>(std::ceil(half_u / cell_)), rv = static_cast<int>(std::ceil(half_v / cell_));
    const int cx = cellOf(p.x), cy = cellOf(p.y);
    for (int y = std::max(cy - rv, y0_); y <= std::min(cy + rv, y1_); ++y)
      for (int x = std::max(cx - ru, x0_); x <= std::min(cx + ru, x1_); ++x) {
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

}  // namespace oneshot_calib::core
