#pragma once
/// Stage 8 of the detector: corners that disagree with their own grid.
///
/// Along a row or a column of a board the corners follow a smooth curve (the
/// projection of a straight line through the lens). Each corner is predicted from
/// its neighbours in its row and in its column by Lagrange interpolation (two
/// neighbours on each side) or, at the border, quadratic extrapolation (three on
/// one side); the two predictions are combined by their variances. A corner whose
/// measured position is more than `outlier_sigma` standard deviations and more
/// than `min_outlier_px` away from the prediction (or grossly off: more than
/// `gross_error_px` and `outlier_sigma` prediction sigmas) is replaced by it, with
/// the prediction's covariance, worst corner first. Then corners measured much less
/// precisely than predicted are fused with their prediction.
#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::core {

/// Options of the grid-consistency stage (DetectorOptions::grid_consistency; units in
/// the names or comments).
struct GridConsistencyOptions {
  double outlier_sigma = 5.0;    ///< test threshold [standard deviations]
  double min_outlier_px = 0.1;   ///< smallest deviation treated as an outlier [px]
  /// A deviation above this and outlier_sigma times the prediction's own sigma is a
  /// gross error, whatever the corner's variance says [px].
  double gross_error_px = 0.5;
  double max_replaced_fraction = 0.1;  ///< at most this share of a board's corners is replaced
  /// A corner whose variance exceeds this many times its prediction's is fused
  /// with the prediction (inverse-variance weights).
  double weak_variance_ratio = 4.0;
};

/// Returns the number of corners replaced.
int repairGridOutliers(Board* board, const GridConsistencyOptions& options);

}  // namespace oneshot_calib::core
