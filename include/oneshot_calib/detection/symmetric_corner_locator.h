#pragma once
/// Stage 6 of the detector for corners whose short edge leaves too few edge points
/// for a line fit (short_side_corners.h): the corner located along its long edge,
/// fitted from that edge's many points, by the point symmetry of the blurred intensity
/// around a checkerboard corner. With p(s) on the long edge and m its normal there,
/// D(s) = I(p(s) + lateral m) - I(p(s) - lateral m) is odd about the corner whatever
/// the angle of the short edge, for any point-symmetric blur; the corner is the zero of
/// D, from a line fitted to D in a window centred on it (iterated until centred).
/// Its variance along the edge comes from that fit's residuals, across the edge from
/// the long edge's offset; both scaled and floored as the refiner's edge offsets are
/// (DetectorOptions::edge_noise_correlation, edge_model_error_px).
#include <opencv2/core.hpp>

#include "oneshot_calib/detection/corner_refiner.h"

namespace oneshot_calib::core {

/// A fitted edge in its local frame: d(s) = a + b s + c s^2 across the edge (along n)
/// at s along it (along t) from origin.
struct LongEdge {
  cv::Point2d origin, t, n;
  double a = 0.0, b = 0.0, c = 0.0;
  double var_a_px2 = 0.0;  ///< variance of the offset a, as the refiner's covariance model gives it
};

class SymmetricCornerLocator {
 public:
  /// `smoothed`: the detector's smoothed image (ImageGradients::smoothed, CV_32FC1).
  SymmetricCornerLocator(const cv::Mat& smoothed, const DetectorOptions& options);

  /// The corner on `edge` within window_px of s = 0, D sampled lateral_px to either
  /// side. False if D has no zero crossing in the window, rises less steeply than
  /// min_gradient there, or a sample falls outside the image.
  bool locate(const LongEdge& edge, double lateral_px, double window_px, RefinedCorner* out) const;

 private:
  /// D(s), NaN where a sample falls outside the image.
  double difference(const LongEdge& edge, double s, double lateral_px) const;
  /// Root of the line fitted to D over [s - kFitHalfWidthPx, s + kFitHalfWidthPx]
  /// and its variance; false if D is too flat there.
  bool fitRoot(const LongEdge& edge, double s, double lateral_px, double* root, double* var_root_px2) const;

  const cv::Mat& smoothed_;
  const DetectorOptions& options_;
};

}  // namespace oneshot_calib::core
