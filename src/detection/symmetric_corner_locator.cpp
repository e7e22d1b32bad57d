#include "oneshot_calib/detection/symmetric_corner_locator.h"

#include <cmath>
#include <limits>

namespace oneshot_calib::core {
namespace {

constexpr double kStepPx = 0.25;         ///< spacing of D's samples along the edge [px]
constexpr double kFitHalfWidthPx = 1.0;  ///< half-width of the line fit around the zero [px]
constexpr int kMaxIterations = 4;        ///< re-centrings of the fit
constexpr double kConvergedPx = 1e-3;

/// Bilinear interpolation of a CV_32FC1 image at (u, v); NaN outside. cvFloor is
/// std::floor for coordinates within int's range and outside the image beyond it.
double bilinear(const cv::Mat& image, const cv::Point2d& p) {
  const int x = cvFloor(p.x), y = cvFloor(p.y);
  if (x < 0 || y < 0 || x + 1 >= image.cols || y + 1 >= image.rows) return std::numeric_limits<double>::quiet_NaN();
  const double fx = p.x - x, fy = p.y - y;
  const float* r0 = image.ptr<float>(y) + x;
  const float* r1 = image.ptr<float>(y + 1) + x;
  return (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
}

cv::Point2d pointAt(const LongEdge& e, double s) { return e.origin + s * e.t + (e.a + e.b * s + e.c * s * s) * e.n; }

/// Unit normal of the edge curve at s.
cv::Point2d normalAt(const LongEdge& e, double s) {
  const cv::Point2d m = e.n - (e.b + 2.0 * e.c * s) * e.t;
  return m * (1.0 / std::hypot(m.x, m.y));
}

}  // namespace

SymmetricCornerLocator::SymmetricCornerLocator(const cv::Mat& smoothed, const DetectorOptions& options)
    : smoothed_(smoothed), options_(options) {}

double SymmetricCornerLocator::difference(const LongEdge& edge, double s, double lateral_px) const {
  const cv::Point2d p = pointAt(edge, s), m = lateral_px * normalAt(edge, s);
  return bilinear(smoothed_, p + m) - bilinear(smoothed_, p - m);
}

bool SymmetricCornerLocator::fitRoot(const LongEdge& edge, double s, double lateral_px, double* root,
                                     double* var_root_px2) const {
  const int half = static_cast<int>(std::lround(kFitHalfWidthPx / kStepPx));
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  const int n = 2 * half + 1;
  for (int k = -half; k <= half; ++k) {
    const double x = k * kStepPx, y = difference(edge, s + x, lateral_px);
    if (!std::isfinite(y)) return false;
    sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y;
  }
  // Samples symmetric about s: sx = 0, so the intercept and the slope are independent.
  const double slope = sxy / sxx, intercept = sy / n;
  if (std::fabs(slope) < options_.min_gradient) return false;
  const double rss = std::max(0.0, syy - n * intercept * intercept - slope * slope * sxx);
  *root = s - intercept / slope;
  *var_root_px2 = rss / (n - 2) / n / (slope * slope);
  return true;
}

bool SymmetricCornerLocator::locate(const LongEdge& edge, double lateral_px, double window_px,
                                    RefinedCorner* out) const {
  // The zero crossing of D nearest to s = 0 on the coarse samples.
  const int steps = static_cast<int>(std::ceil(window_px / kStepPx));
  double s = std::numeric_limits<double>::quiet_NaN();
  double previous = difference(edge, -steps * kStepPx, lateral_px);
  for (int k = -steps + 1; k <= steps; ++k) {
    const double x = k * kStepPx, value = difference(edge, x, lateral_px);
    if (!std::isfinite(value) || !std::isfinite(previous)) return false;
    if ((value > 0.0) != (previous > 0.0)) {
      const double crossing = x - kStepPx * value / (value - previous);
      if (!std::isfinite(s) || std::fabs(crossing) < std::fabs(s)) s = crossing;
    }
    previous = value;
  }
  if (!std::isfinite(s)) return false;
  double var_s_px2 = 0.0;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    double root = 0.0;
    if (!fitRoot(edge, s, lateral_px, &root, &var_s_px2)) return false;
    const double moved = root - s;
    s = root;
    if (std::fabs(moved) < kConvergedPx) break;
  }
  if (std::fabs(s) > window_px) return false;
  const double model2 = options_.edge_model_error_px * options_.edge_model_error_px;
  const double var_along = options_.edge_noise_correlation * var_s_px2 + model2;
  const cv::Point2d m = normalAt(edge, s), t(m.y, -m.x);
  out->position_px = pointAt(edge, s);
  out->covariance_px2 = {edge.var_a_px2 * m.x * m.x + var_along * t.x * t.x,
                         edge.var_a_px2 * m.x * m.y + var_along * t.x * t.y,
                         edge.var_a_px2 * m.y * m.y + var_along * t.y * t.y};
  return true;
}

}  // namespace oneshot_calib::core
