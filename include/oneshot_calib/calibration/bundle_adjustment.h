#pragma once
/// The Ceres problem of the calibration: one residual per corner and camera
/// (reprojection_error.h), parameter blocks per camera intrinsics (9), the right
/// pose (angle-axis of R_right_left, unit direction of t_right_left on a sphere manifold, baseline
/// length) and one 6-DoF pose per board placement. Fixed intrinsics are held by a
/// SubsetManifold, a fixed baseline or right pose by constant blocks.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/calibration_target.h"

namespace ceres {
class LossFunction;
class Problem;
namespace internal {
class ResidualBlock;
}
using ResidualBlockId = internal::ResidualBlock*;
}

namespace oneshot_calib::core {

/// Whitening matrix W of a corner covariance (sxx, sxy, syy) [px^2]: W^T W = inverse
/// covariance. Throws InvalidInputError if the covariance is not positive definite.
Eigen::Matrix2d whiteningMatrix(const cv::Vec3d& covariance_px2);
/// The whitening of corner k of a board: whiteningMatrix of its covariance when
/// weighted, else the identity (1 px^2).
Eigen::Matrix2d cornerWhitening(const Board& board, size_t k, bool weighted);

struct CalibrationSolveSummary {
  int iterations = 0;
  bool converged = false;  ///< false when stopped by the iteration limit
};

// The pieces of a calibration's Ceres problem, shared by BundleAdjustment (two cameras)
// and MultiCameraAdjustment (N cameras).

/// The robust loss of options.robust_loss (nullptr for none); the caller owns it.
ceres::LossFunction* makeRobustLoss(const CalibrationOptions& options);
/// Holds an intrinsic block's fixed entries (a SubsetManifold; constant when all are
/// fixed); nothing when the block is not in the problem.
void holdFixedIntrinsics(ceres::Problem* problem, double* block, const CameraFixes& fixes);
/// Where a corner's residual block comes from: its camera ("left", "right", "camera 02"),
/// board (the detection's id and inner-corner columns) and corner index.
struct ResidualOrigin {
  ceres::ResidualBlockId block = nullptr;
  std::string camera;
  int board_id = 0;
  int board_cols = 1;
  int corner = 0;
};

/// Levenberg-Marquardt, the board pose blocks eliminated first (Schur). Throws
/// CalibrationError when the solver fails or ends in an unusable state; when a
/// corner's residual cannot be evaluated at the start (its point behind the camera,
/// or a value not finite), the error names the first such corner by its origin.
CalibrationSolveSummary solveCalibrationProblem(ceres::Problem* problem, const std::vector<double*>& board_blocks,
                                                const CalibrationOptions& options,
                                                const std::vector<ResidualOrigin>& origins);
/// Covariance (unscaled, ambient coordinates) of the blocks, in their order. Throws
/// CalibrationError when a block has no observation or the Jacobian is rank-deficient.
Eigen::MatrixXd covarianceOfBlocks(ceres::Problem* problem, const std::vector<const double*>& blocks,
                                   int num_threads);
/// Sum of the squared whitened residuals of the problem (robustified when a loss is set).
double sumSquaredResiduals(ceres::Problem* problem);
/// Dimension of the tangent space of the problem's non-constant parameter blocks.
int numFreeParameters(ceres::Problem* problem);
/// Sum of squared whitened residuals / (residuals - free parameters); throws
/// CalibrationError when there are no more residuals than free parameters.
double residualVariance(double sum_squared_residuals, int num_residuals, int num_free_parameters);

class BundleAdjustment {
 public:
  /// Builds the problem over every target but excluded_target (-1: none); the
  /// parameters are optimised in place and must outlive this object.
  /// weight_by_covariances whitens each corner by its covariance (else 1 px^2).
  BundleAdjustment(const std::vector<CalibrationTarget>& targets, const CalibrationOptions& options, bool stereo,
                   bool weight_by_covariances, CalibrationParameters* parameters, int excluded_target = -1);
  ~BundleAdjustment();
  BundleAdjustment(const BundleAdjustment&) = delete;
  BundleAdjustment& operator=(const BundleAdjustment&) = delete;

  using SolveSummary = CalibrationSolveSummary;
  /// Levenberg-Marquardt. Throws CalibrationError when the solver fails or ends in
  /// an unusable state.
  SolveSummary solve();

  /// Covariance (unscaled, ambient coordinates) of the blocks left intrinsics (9),
  /// and in stereo mode right intrinsics (9), rotation_right_left (3), direction_right_left (3),
  /// baseline (1). Throws CalibrationError when the Jacobian is rank-deficient.
  Eigen::MatrixXd blockCovariance() const;

  int numResiduals() const;
  /// Dimension of the tangent space of all non-constant parameter blocks.
  int numFreeParameters() const;
  /// Sum of the squared whitened residuals (robustified when a loss is set).
  double sumSquaredResiduals() const;

 private:
  /// Manifolds and constant blocks for the fixed parameters.
  void configureParameterBlocks();

  const CalibrationOptions& options_;
  bool stereo_;
  CalibrationParameters* parameters_;
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<double*> board_blocks_;
  std::vector<ResidualOrigin> origins_;  ///< one per residual block, to name a failing corner
};

}  // namespace oneshot_calib::core
