#include "oneshot_calib/detection/grid_consistency.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>

namespace oneshot_calib::core {
namespace {

struct Prediction {
  cv::Point2d position_px;
  double variance_px2 = 0.0;  ///< isotropic variance of the prediction
  bool valid = false;
};

/// Mean of a corner's covariance eigenvalues [px^2].
double isotropicVariance(const cv::Vec3d& c) { return 0.5 * (c[0] + c[2]); }

/// Predicts element i of a line of n corners (accessor at(k)) from its neighbours.
template <typename At, typename Var>
Prediction predictAlongLine(int i, int n, At at, Var var) {
  std::array<int, 4> offsets{};
  int count = 0;
  const auto use = [&](std::initializer_list<int> ks) {
    for (int k : ks) offsets[count++] = k;
  };
  if (i >= 2 && i + 2 < n) {
    use({-2, -1, 1, 2});
  } else if (i + 3 < n && i < 1) {
    use({1, 2, 3});
  } else if (i >= 3 && i + 1 >= n) {
    use({-3, -2, -1});
  } else if (i >= 1 && i + 2 < n) {
    use({-1, 1, 2});
  } else if (i >= 2 && i + 1 < n) {
    use({-2, -1, 1});
  } else {
    return {};
  }
  Prediction p;
  p.position_px = {0, 0};
  for (int a = 0; a < count; ++a) {
    const int k = offsets[a];
    double weight = 1.0;  // Lagrange basis polynomial of node k evaluated at 0
    for (int b = 0; b < count; ++b)
      if (offsets[b] != k) weight *= (0.0 - offsets[b]) / static_cast<double>(k - offsets[b]);
    p.position_px += weight * at(i + k);
    p.variance_px2 += weight * weight * var(i + k);
  }
  p.valid = true;
  return p;
}

Prediction predictCorner(const Board& b, int r, int c) {
  const Prediction row = predictAlongLine(
      c, b.cols, [&](int k) { return b.corner(r, k); },
      [&](int k) { return isotropicVariance(b.covariances_px2[r * b.cols + k]); });
  const Prediction col = predictAlongLine(
      r, b.rows, [&](int k) { return b.corner(k, c); },
      [&](int k) { return isotropicVariance(b.covariances_px2[k * b.cols + c]); });
  if (!row.valid || !col.valid) return row.valid ? row : col;
  const double wr = 1.0 / row.variance_px2, wc = 1.0 / col.variance_px2;
  Prediction p;
  p.position_px = (wr * row.position_px + wc * col.position_px) * (1.0 / (wr + wc));
  p.variance_px2 = 1.0 / (wr + wc);
  p.valid = true;
  return p;
}

/// Corners measured much less precisely than their neighbours predict them are
/// combined with the prediction by inverse-variance weighting (predictions from
/// the unchanged neighbours).
void fuseWeakCorners(Board* board, const GridConsistencyOptions& options) {
  const Board measured = *board;
  for (int r = 0; r < board->rows; ++r)
    for (int c = 0; c < board->cols; ++c) {
      const int i = r * board->cols + c;
      const Prediction p = predictCorner(measured, r, c);
      const double var_m = isotropicVariance(measured.covariances_px2[i]);
      if (!p.valid || var_m < options.weak_variance_ratio * p.variance_px2) continue;
      const double wm = 1.0 / var_m, wp = 1.0 / p.variance_px2;
      board->corners_px[i] = (wm * measured.corners_px[i] + wp * p.position_px) * (1.0 / (wm + wp));
      const double v = 1.0 / (wm + wp);
      board->covariances_px2[i] = {v, 0.0, v};
    }
}

}  // namespace

int repairGridOutliers(Board* board, const GridConsistencyOptions& options) {
  const int max_replaced =
      std::max(1, static_cast<int>(std::lround(options.max_replaced_fraction * board->corners_px.size())));
  int replaced = 0;
  while (replaced < max_replaced) {
    int worst = -1;
    double worst_score = options.outlier_sigma;
    Prediction worst_prediction;
    for (int r = 0; r < board->rows; ++r)
      for (int c = 0; c < board->cols; ++c) {
        const int i = r * board->cols + c;
        const Prediction p = predictCorner(*board, r, c);
        if (!p.valid) continue;
        const cv::Point2d d = board->corners_px[i] - p.position_px;
        const double distance = std::hypot(d.x, d.y);
        if (distance < options.min_outlier_px) continue;
        const double sigma_prediction = std::sqrt(p.variance_px2);
        const double sigma = std::sqrt(p.variance_px2 + isotropicVariance(board->covariances_px2[i]));
        // An outlier by the joint test, or a gross error that the corner's own
        // (underestimated) variance would hide.
        const bool gross = distance > options.gross_error_px && distance > options.outlier_sigma * sigma_prediction;
        const double score = gross ? distance / sigma_prediction : distance / sigma;
        if (score > worst_score) {
          worst_score = score;
          worst = i;
          worst_prediction = p;
        }
      }
    if (worst < 0) break;
    board->corners_px[worst] = worst_prediction.position_px;
    board->covariances_px2[worst] = {worst_prediction.variance_px2, 0.0, worst_prediction.variance_px2};
    ++replaced;
  }
  fuseWeakCorners(board, options);
  return replaced;
}

}  // namespace oneshot_calib::core
