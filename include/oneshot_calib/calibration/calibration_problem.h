#pragma once
/// Input of a stereo (or mono) calibration: frames of detected boards and options.
///
/// Model (docs/calibration.md): per camera fx, fy, cx, cy, k1, k2, p1, p2, k3
/// (camera_model.h); the right camera's pose X_right = R_right_left X_left +
/// t_right_left with t_right_left written as baseline_m * direction; one pose per
/// physical board placement mapping board points (col * square_m, row * square_m, 0)
/// into the left camera frame, square_m the board's own (a catalogue of boards gives
/// a scene of several square sizes).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board.h"
#include "oneshot_calib/calibration/board_catalogue.h"
#include "oneshot_calib/calibration/board_matcher.h"

namespace oneshot_calib::core {

/// The intrinsic parameters of one camera, in the order of its parameter block.
enum class Intrinsic { fx = 0, fy, cx, cy, k1, k2, p1, p2, k3 };
constexpr int kNumIntrinsics = 9;
/// "fx", "fy", ..., "k3".
const char* intrinsicName(Intrinsic parameter);
/// The Intrinsic called name ("fx" ... "k3"); throws InvalidInputError otherwise.
Intrinsic intrinsicFromName(const std::string& name);

/// Intrinsic parameters of one camera held fixed, each at its given value.
struct CameraFixes {
  std::array<std::optional<double>, kNumIntrinsics> values;

  CameraFixes& fix(Intrinsic parameter, double value);
  bool isFixed(Intrinsic parameter) const { return values[static_cast<int>(parameter)].has_value(); }
  double value(Intrinsic parameter) const { return *values[static_cast<int>(parameter)]; }
  int count() const;
};

/// The right camera's pose, held fixed as a whole.
struct FixedRightPose {
  Eigen::Matrix3d R_right_left = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_right_left_m = Eigen::Vector3d::Zero();
};

/// Cameras whose intrinsics FixedParameters holds: KITTI's 00-03.
constexpr int kMaxFixedCameras = 4;

/// Parameters held fixed during the solve (e.g. by the grid-search refinement).
struct FixedParameters {
  CameraFixes left;
  CameraFixes right;
  /// KITTI's colour cameras 02 and 03: the multi-camera calibration only (the stereo
  /// calibration refuses them, InvalidInputError).
  std::array<CameraFixes, 2> colour;
  /// Camera k's fixes (KITTI's number: left, right, colour[0], colour[1]); throws
  /// InvalidInputError for k outside [0, kMaxFixedCameras).
  CameraFixes& camera(int k);
  const CameraFixes& camera(int k) const;
  /// The baseline |t_right_left| held at this value [m]; the direction of t_right_left stays free.
  std::optional<double> baseline_m;
  /// The whole right pose held at this value (takes precedence over baseline_m).
  std::optional<FixedRightPose> right_pose;
};

enum class RobustLoss { none, huber, cauchy };

/// Options of StereoCalibrator; units in the names.
struct CalibrationOptions {
  /// Checkerboard square size [m] (KITTI's corner_dist) of every board, unless
  /// CalibrationProblem::boards gives the squares.
  double square_m = 0.0995;
  /// Initial focal length of both cameras [px]; 0 estimates it from the board
  /// homographies with the principal point at the image centre.
  double initial_focal_px = 0.0;
  FixedParameters fixed;
  /// Robust loss on each corner's whitened residual, and its scale [sigma].
  RobustLoss robust_loss = RobustLoss::none;
  double robust_loss_scale = 3.0;
  /// Weight each corner by the inverse of the detector's 2x2 covariance; when off (or
  /// when a board carries no covariances) every corner has a 1 px^2 covariance.
  bool use_corner_covariances = true;
  /// Frames whose corners all move less than this between them show a static scene
  /// and are averaged per board; 0 gives every frame's boards their own poses [px].
  double static_scene_threshold_px = 0.5;
  BoardMatcherOptions matching;

  /// Levenberg-Marquardt iterations at most.
  int max_iterations = 200;
  /// Threads Ceres may use.
  int num_threads = 1;

  /// Degenerate geometry: every board tilted less than this from fronto-parallel
  /// (angle between board normal and optical axis) leaves the focal length
  /// unobservable [deg].
  double min_board_tilt_deg = 3.0;
  /// All boards of a camera in one plane: normals within this angle [deg] and plane
  /// offsets within this fraction of the mean board distance.
  double coplanar_angle_deg = 2.0;
  double coplanar_offset_ratio = 0.01;

  /// A free parameter is weakly constrained when sigma / |value| exceeds
  /// max_relative_sigma, when its correlation with another reported parameter exceeds
  /// max_correlation, or when the sigma of a parameter the refinement grid-searches
  /// exceeds its limit: fx, fy [px], cx, cy [px], tx, ty, tz [m].
  double max_relative_sigma = 0.1;
  double max_correlation = 0.95;
  double max_sigma_focal_px = 0.5;
  double max_sigma_principal_px = 0.75;
  double max_sigma_translation_m = 0.0005;
  /// A board whose RMS exceeds this multiple of its camera's median board RMS (and
  /// outlier_min_rms_px) is named as an outlier.
  double outlier_rms_ratio = 3.0;
  double outlier_min_rms_px = 0.05;
  /// Re-solve once without each board and report every parameter's shift.
  bool leave_one_board_out = false;
  /// Board-level sigmas next to the formal ones: the delete-one-board jackknife over
  /// those re-solves (board_jackknife.h); the weak flags go by the larger sigma.
  bool board_sigmas = true;
};

/// The boards detected in one left/right image pair.
struct CalibrationFrame {
  cv::Size left_size_px;
  cv::Size right_size_px;  ///< unused in mono mode
  std::vector<Board> left;
  std::vector<Board> right;  ///< empty in mono mode
  /// Pairs of left and right boards; computed with options.matching when absent.
  std::optional<BoardMatching> matching;
};

struct CalibrationProblem {
  /// False calibrates the left camera alone (right boards must then be empty).
  bool stereo = true;
  std::vector<CalibrationFrame> frames;
  CalibrationOptions options;
  /// The boards' squares by grid size; empty: options.square_m for every board. A
  /// board it gives no square is left out (CalibrationResult::left_out_boards).
  BoardCatalogue boards;
};

}  // namespace oneshot_calib::core
