#pragma once
/// Output of StereoCalibrator: the estimated rig, every parameter with its sigma,
/// and the diagnostics.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "oneshot_calib/geometry/camera_id.h"
#include "oneshot_calib/geometry/camera_model.h"

namespace oneshot_calib::core {

/// One reported parameter (calibration_parameters.h lists them).
struct ParameterEstimate {
  std::string group;  ///< "left", "right" or "extrinsics"
  std::string name;   ///< "fx" ... "k3", "tx" ... "rz"
  double value = 0.0;
  /// Standard deviation, scaled by the residual variance (the formal one); 0 when fixed.
  double sigma = 0.0;
  /// Board-level standard deviation (board_jackknife.h); 0 when fixed or not computed
  /// (CalibrationResult::board_sigmas false).
  double board_sigma = 0.0;
  bool fixed = false;
  bool weakly_constrained = false;
  std::string weak_reason;  ///< why it is weakly constrained, empty otherwise

  std::string fullName() const { return group + "." + name; }
  /// The larger of sigma and board_sigma: what the weak flags and a user should go by.
  double reportedSigma() const { return sigma > board_sigma ? sigma : board_sigma; }
};

/// Reprojection error of one board in one camera.
struct BoardResidual {
  int target = 0;         ///< index of the board placement (and its pose)
  int frame = 0;          ///< combined frame
  int board_id = 0;       ///< Board::id in that camera's detection
  CameraId camera = CameraId::kLeft;
  int rows = 0;          ///< the observation's grid
  int cols = 0;
  int row_offset = 0;    ///< where it lies in its board's grid (a paired sub-grid)
  int col_offset = 0;
  double square_m = 0.0;  ///< its board's square [m]
  double rms_px = 0.0;    ///< sqrt(mean squared corner distance) [px]
  bool outlier = false;   ///< RMS far above the camera's median board RMS
};

/// Estimated pose of one board placement, X_0 = R_0b X_b + t_0b.
struct BoardPoseEstimate {
  int target = 0;
  int frame = 0;
  int left_id = -1;   ///< Board::id in the left detection, -1 if unseen
  int right_id = -1;  ///< Board::id in the right detection, -1 if unseen
  int rows = 0;       ///< the board's grid (its fullest observation's)
  int cols = 0;
  double square_m = 0.0;  ///< its square [m]
  Eigen::Matrix3d R_0b = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_0b_m = Eigen::Vector3d::Zero();
};

/// A detected board the catalogue gives no square (CalibrationProblem::boards), left
/// out of the calibration.
struct LeftOutBoard {
  int frame = 0;     ///< combined frame
  CameraId camera = CameraId::kLeft;
  int board_id = 0;  ///< Board::id in that camera's detection
  int rows = 0;
  int cols = 0;
  std::string reason;  ///< "fits no catalogue entry", or the entries it is ambiguous between
};

/// "left board 3 of frame 0 (9x9): fits no catalogue entry".
std::string leftOutText(const LeftOutBoard& board);

/// Shift of every reported parameter when one board placement is left out.
struct BoardInfluence {
  int target = 0;
  bool solved = false;     ///< false when the calibration without it is degenerate
  std::string reason;      ///< why it was not solved
  Eigen::VectorXd shift;   ///< value without the board - value with all boards
};

struct CalibrationResult {
  bool stereo = true;
  /// The square of the most boards (the smallest of several such): KITTI's
  /// corner_dist; each board's own square is in boards and board_poses.
  double square_m = 0.0;
  StereoRig rig;  ///< in mono mode the right camera and pose are left at zero
  /// Reported parameters: left intrinsics, then (stereo) right intrinsics and the
  /// extrinsics tx, ty, tz [m], rx, ry, rz [rad].
  std::vector<ParameterEstimate> parameters;
  Eigen::MatrixXd covariance;   ///< of the reported parameters (zero rows when fixed)
  Eigen::MatrixXd correlation;  ///< of the reported parameters (0 when fixed)
  /// Whether board_covariance and every ParameterEstimate::board_sigma were computed
  /// (option board_sigmas, and enough boards that can be left out).
  bool board_sigmas = false;
  Eigen::MatrixXd board_covariance;  ///< board-level (jackknife) covariance of the reported parameters
  std::vector<std::string> weakly_constrained;  ///< full names, e.g. "left.k3"

  double rms_left_px = 0.0;
  double rms_right_px = 0.0;
  double rms_total_px = 0.0;
  std::vector<BoardResidual> boards;
  std::vector<BoardPoseEstimate> board_poses;
  std::vector<BoardInfluence> leave_one_out;  ///< empty unless requested
  std::vector<LeftOutBoard> left_out_boards;  ///< boards the catalogue gives no square
  std::vector<std::string> warnings;

  /// Sum of squared whitened residuals / (residuals - free parameters).
  double residual_variance = 0.0;
  int num_residuals = 0;
  int num_free_parameters = 0;
  int iterations = 0;
  double solve_time_s = 0.0;  ///< whole calibrate() call [s]

  /// The parameter called full_name ("left.fx"); throws InvalidInputError if none.
  const ParameterEstimate& parameter(const std::string& full_name) const;
  int parameterIndex(const std::string& full_name) const;
};

}  // namespace oneshot_calib::core
