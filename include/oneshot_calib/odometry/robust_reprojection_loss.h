#pragma once
/// The robust loss of the odometry's refinements (the frame-to-frame motion,
/// motion_estimator.h, and the sliding window, sliding_window_refiner.h): Huber within
/// huber_px, then Tukey's biweight over the Huber cost, saturating where the
/// reprojection error reaches outlier_px, so every observation's weight falls smoothly
/// to 0 there (a small change of the input moves the estimate a little instead of
/// moving an observation across an inlier threshold).
#include <algorithm>
#include <cmath>

#include <ceres/loss_function.h>

namespace oneshot_calib::core {

class RobustReprojectionLoss {
 public:
  RobustReprojectionLoss(double huber_px, double outlier_px)
      : huber_(huber_px),
        tukey_(tukeyScale(huber_px, std::max(outlier_px, huber_px))),
        composed_(&tukey_, ceres::DO_NOT_TAKE_OWNERSHIP, &huber_, ceres::DO_NOT_TAKE_OWNERSHIP) {}
  RobustReprojectionLoss(const RobustReprojectionLoss&) = delete;
  RobustReprojectionLoss& operator=(const RobustReprojectionLoss&) = delete;

  /// For Problem::AddResidualBlock of a problem that does not take ownership of losses.
  ceres::LossFunction* get() { return &composed_; }

 private:
  /// Tukey's scale c at which the Huber cost of an error of outlier_px saturates:
  /// Huber's cost of e > huber_px is 2 huber_px e - huber_px^2 (in Ceres' rho(s), s = e^2).
  static double tukeyScale(double huber_px, double outlier_px) {
    return std::sqrt(2.0 * huber_px * outlier_px - huber_px * huber_px);
  }

  ceres::HuberLoss huber_;
  ceres::TukeyLoss tukey_;
  ceres::ComposedLoss composed_;
};

}  // namespace oneshot_calib::core
