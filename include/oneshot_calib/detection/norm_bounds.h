#pragma once
/// Comparisons of a 2-D norm with a bound decided without the square root where the
/// squares settle them (stages 3 and 4): the squares, each within a few rounding errors
/// (1e-15 relative) of their exact values, decide whenever they differ by more than
/// 1e-9 relative; only the rest computes std::hypot, and so does a bound whose square
/// is below 1e-280 (where the squares may have lost their precision). The answers are
/// those of the comparisons written with std::hypot, NaN and infinities included.
#include <cmath>

#include <opencv2/core.hpp>

namespace oneshot_calib::core {

/// Whether std::hypot(v.x, v.y) > bound (bound >= 0).
inline bool normExceeds(const cv::Point2d& v, double bound) {
  const double n2 = v.x * v.x + v.y * v.y, limit2 = bound * bound;
  if (!(limit2 > 1e-280)) return std::hypot(v.x, v.y) > bound;
  if (n2 > limit2 * (1.0 + 1e-9)) return true;
  if (n2 < limit2 * (1.0 - 1e-9)) return false;
  return std::hypot(v.x, v.y) > bound;
}

/// Whether c / std::hypot(g.x, g.y) >= bound (c >= 0, bound >= 0): c^2 against
/// bound^2 |g|^2; a zero gradient (0 / 0) is not >= bound.
inline bool ratioToNormAtLeast(double c, const cv::Point2d& g, double bound) {
  const double c2 = c * c, limit2 = bound * bound * (g.x * g.x + g.y * g.y);
  if (!(limit2 > 1e-280)) return c / std::hypot(g.x, g.y) >= bound;
  if (c2 > limit2 * (1.0 + 1e-9)) return true;
  if (c2 < limit2 * (1.0 - 1e-9)) return false;
  return c / std::hypot(g.x, g.y) >= bound;
}

}  // namespace oneshot_calib::core
