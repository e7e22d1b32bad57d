#pragma once
/// The Ceres problem of an N-camera calibration: one residual per corner and camera,
/// the stereo model's functors (reprojection_error.h: camera 0's corners through
/// LeftReprojectionError, camera k's through RightReprojectionError with camera k's
/// pose blocks), camera k's direction on a sphere manifold, the solver and covariance
/// of bundle_adjustment.h. Fixed intrinsics of every camera (FixedParameters::camera),
/// camera 01's fixed baseline or pose.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "oneshot_calib/calibration/bundle_adjustment.h"
#include "oneshot_calib/calibration/multi_camera_parameters.h"

namespace oneshot_calib::core {

class MultiCameraAdjustment {
 public:
  /// The parameters are optimised in place and must outlive this object;
  /// weight_by_covariances whitens each corner by its covariance (else 1 px^2);
  /// left_out_target >= 0 leaves that target's corners out (its pose stays as it is).
  MultiCameraAdjustment(const std::vector<MultiCameraTarget>& targets, const CalibrationOptions& options,
                        bool weight_by_covariances, MultiCameraParameters* parameters, int left_out_target = -1);
  ~MultiCameraAdjustment();
  MultiCameraAdjustment(const MultiCameraAdjustment&) = delete;
  MultiCameraAdjustment& operator=(const MultiCameraAdjustment&) = delete;

  /// Levenberg-Marquardt; throws CalibrationError as BundleAdjustment::solve.
  CalibrationSolveSummary solve();
  /// Covariance (unscaled, ambient coordinates) of the blocks of cameras 0 and k in
  /// BundleAdjustment::blockCovariance's order: intrinsics of 0 (9) and k (9), camera
  /// k's rotation (3), direction (3), baseline (1). Throws CalibrationError when the
  /// Jacobian is rank-deficient.
  Eigen::MatrixXd pairCovariance(int k) const;

  int numResiduals() const;
  int numFreeParameters() const;
  double sumSquaredResiduals() const;

 private:
  const CalibrationOptions& options_;
  MultiCameraParameters* parameters_;
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<double*> board_blocks_;
  std::vector<ResidualOrigin> origins_;  ///< one per residual block, to name a failing corner
};

}  // namespace oneshot_calib::core
