#include "oneshot_calib/simulation/road_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

RoadMap::RoadMap(const RoadPath& path, double half_width_m, double cell_m) : cell_m_(cell_m) {
  if (!(half_width_m > 0.0) || !(cell_m > 0.0)) throw InvalidInputError("RoadMap: need half_width_m, cell_m > 0");
  const std::vector<RoadSample>& samples = path.samples();
  Eigen::Vector2d lo = samples.front().xy_m, hi = lo;
  for (const RoadSample& r : samples) {
    lo = lo.cwiseMin(r.xy_m);
    hi = hi.cwiseMax(r.xy_m);
  }
  lo.array() -= half_width_m;
  hi.array() += half_width_m;
  origin_m_ = lo;
  cols_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_m)) + 1;
  rows_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_m)) + 1;
  const size_t cells = static_cast<size_t>(cols_) * static_cast<size_t>(rows_);
  std::vector<float> best_m2(cells, std::numeric_limits<float>::infinity());
  std::vector<int> nearest(cells, -1);
  // Every cell within half_width_m of a sample (samples about one cell apart) learns its nearest one.
  const size_t stride = std::max<size_t>(1, static_cast<size_t>(std::floor(cell_m / path.step_m())));
  const int reach = static_cast<int>(std::ceil(half_width_m / cell_m));
  for (size_t i = 0; i < samples.size(); i += stride) {
    const Eigen::Vector2d c = (samples[i].xy_m - origin_m_) / cell_m;
    const int ci = static_cast<int>(std::lround(c.x())), ri = static_cast<int>(std::lround(c.y()));
    for (int r = std::max(0, ri - reach); r <= std::min(rows_ - 1, ri + reach); ++r)
      for (int q = std::max(0, ci - reach); q <= std::min(cols_ - 1, ci + reach); ++q) {
        const double dx = (q - c.x()) * cell_m, dy = (r - c.y()) * cell_m;
        const auto d2 = static_cast<float>(dx * dx + dy * dy);
        const size_t cell = static_cast<size_t>(r) * cols_ + q;
        if (d2 < best_m2[cell]) {
          best_m2[cell] = d2;
          nearest[cell] = static_cast<int>(i);
        }
      }
  }
  s_m_.assign(cells, std::numeric_limits<float>::quiet_NaN());
  d_m_ = s_m_;
  const float limit_m2 = static_cast<float>(half_width_m * half_width_m);
  for (size_t cell = 0; cell < cells; ++cell) {
    if (nearest[cell] < 0 || best_m2[cell] > limit_m2) continue;
    const Eigen::Vector2d p = origin_m_ + cell_m * Eigen::Vector2d(static_cast<double>(cell % cols_),
                                                                   static_cast<double>(cell / cols_));
    // The exact foot point on the centre line: Newton's method on (p - c(s)) . tangent(s) = 0.
    double s = samples[static_cast<size_t>(nearest[cell])].s_m;
    for (int iter = 0; iter < 4; ++iter) {
      const RoadSample r = path.at(s);
      const Eigen::Vector2d offset = p - r.xy_m;
      const Eigen::Vector2d tangent(std::cos(r.heading_rad), std::sin(r.heading_rad));
      const double left_m = -offset.dot(rightNormal(r.heading_rad));
      s += offset.dot(tangent) / std::max(0.2, 1.0 - r.curvature_per_m * left_m);
    }
    const RoadSample r = path.at(s);
    s_m_[cell] = static_cast<float>(s);
    d_m_[cell] = static_cast<float>((p - r.xy_m).dot(rightNormal(r.heading_rad)));
  }
}

bool RoadMap::roadCoordinates(const Eigen::Vector2d& xy_m, double* s_m, double* d_m) const {
  const Eigen::Vector2d c = (xy_m - origin_m_) / cell_m_;
  const double fx = std::floor(c.x()), fy = std::floor(c.y());
  const int q = static_cast<int>(fx), r = static_cast<int>(fy);
  if (q < 0 || r < 0 || q + 1 >= cols_ || r + 1 >= rows_) return false;
  const size_t i00 = static_cast<size_t>(r) * cols_ + q, i01 = i00 + 1, i10 = i00 + cols_, i11 = i10 + 1;
  const float s[4] = {s_m_[i00], s_m_[i01], s_m_[i10], s_m_[i11]};
  const float d[4] = {d_m_[i00], d_m_[i01], d_m_[i10], d_m_[i11]};
  float s_lo = s[0], s_hi = s[0];
  for (const float v : s) {
    if (std::isnan(v)) return false;
    s_lo = std::min(s_lo, v);
    s_hi = std::max(s_hi, v);
  }
  if (s_hi - s_lo > 4.0 * cell_m_) return false;
  const double tx = c.x() - fx, ty = c.y() - fy;
  *s_m = (s[0] * (1 - tx) + s[1] * tx) * (1 - ty) + (s[2] * (1 - tx) + s[3] * tx) * ty;
  *d_m = (d[0] * (1 - tx) + d[1] * tx) * (1 - ty) + (d[2] * (1 - tx) + d[3] * tx) * ty;
  return true;
}

}  // namespace oneshot_calib::core
