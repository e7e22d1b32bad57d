#include "oneshot_calib/calibration/calibration_checks.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Dense>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/geometry/camera_id.h"

namespace oneshot_calib::core {
namespace {

std::string sizeText(const cv::Size& size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

std::string number(double value, const char* format = "%.3g") {
  char text[32];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

void requireFinitePositive(double value, const std::string& what) {
  if (!std::isfinite(value) || value <= 0.0) throw InvalidInputError(what + " must be positive, got " + number(value));
}

void validateOptions(const CalibrationOptions& options) {
  requireFinitePositive(options.square_m, "square_m");
  requireFinitePositive(options.robust_loss_scale, "robust_loss_scale");
  if (!std::isfinite(options.initial_focal_px) || options.initial_focal_px < 0.0)
    throw InvalidInputError("initial_focal_px must be 0 (estimate) or positive");
  if (options.max_iterations < 1 || options.num_threads < 1)
    throw InvalidInputError("max_iterations and num_threads must be at least 1");
  for (const CameraFixes* fixes : {&options.fixed.left, &options.fixed.right})
    for (const auto& value : fixes->values)
      if (value && !std::isfinite(*value)) throw InvalidInputError("a fixed intrinsic value is not finite");
  for (const CameraFixes& fixes : options.fixed.colour)
    if (fixes.count() > 0)
      throw InvalidInputError("fixed parameters of camera 02 or 03 (e.g. fx2) need the multi-camera calibration "
                              "(calibrate --camera 02=...)");
  if (options.fixed.baseline_m) requireFinitePositive(*options.fixed.baseline_m, "the fixed baseline");
  if (options.fixed.right_pose) {
    const Eigen::Matrix3d& R = options.fixed.right_pose->R_right_left;
    if (!R.allFinite() || (R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0)
      throw InvalidInputError("the fixed R_right_left is not a rotation matrix");
    requireFinitePositive(options.fixed.right_pose->t_right_left_m.norm(), "the fixed |t_right_left|");
  }
}

void validateBoard(const Board& board, const cv::Size& image_size, const std::string& where) {
  const size_t n = static_cast<size_t>(board.rows) * static_cast<size_t>(std::max(board.cols, 0));
  if (board.rows < 2 || board.cols < 2 || board.corners_px.size() != n)
    throw InvalidInputError(where + " has " + std::to_string(board.corners_px.size()) + " corners for a " +
                            std::to_string(board.rows) + "x" + std::to_string(board.cols) + " grid");
  if (!board.covariances_px2.empty() && board.covariances_px2.size() != n)
    throw InvalidInputError(where + " has " + std::to_string(board.covariances_px2.size()) + " covariances for " +
                            std::to_string(n) + " corners");
  for (const cv::Vec3d& s : board.covariances_px2)
    if (!(s[0] > 0.0 && s[2] > 0.0 && s[0] * s[2] - s[1] * s[1] > 0.0))
      throw InvalidInputError(where + " has a corner covariance that is not positive definite");
  for (const cv::Point2d& c : board.corners_px) {
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) throw InvalidInputError(where + " has a non-finite corner");
    if (c.x < -0.5 || c.y < -0.5 || c.x > image_size.width - 0.5 || c.y > image_size.height - 0.5)
      throw CalibrationError("mismatched image sizes: " + where + " has a corner at (" + number(c.x, "%.1f") + ", " +
                             number(c.y, "%.1f") + "), outside its " + sizeText(image_size) + " image");
  }
}

void validateCamera(const CalibrationProblem& problem, CameraId id) {
  const bool right = id == CameraId::kRight;
  const char* camera = cameraName(id);
  const cv::Size& first = right ? problem.frames.front().right_size_px : problem.frames.front().left_size_px;
  for (size_t f = 0; f < problem.frames.size(); ++f) {
    const CalibrationFrame& frame = problem.frames[f];
    const cv::Size& size = right ? frame.right_size_px : frame.left_size_px;
    if (size.width <= 0 || size.height <= 0)
      throw CalibrationError("frame " + std::to_string(f) + ": the " + camera + " image size " + sizeText(size) +
                             " is not positive");
    if (size != first)
      throw CalibrationError("mismatched image sizes: frame " + std::to_string(f) + "'s " + camera + " image is " +
                             sizeText(size) + ", frame 0's is " + sizeText(first));
    const std::vector<Board>& boards = right ? frame.right : frame.left;
    for (size_t b = 0; b < boards.size(); ++b)
      validateBoard(boards[b], size,
                    "board " + std::to_string(boards[b].id) + " of frame " + std::to_string(f) + " (" + camera + ")");
  }
}

/// Board normal and centre in a camera frame.
struct BoardPlane {
  Eigen::Vector3d normal;
  Eigen::Vector3d centre_m;
};

void checkCameraGeometry(const std::vector<BoardPlane>& planes, const CameraFixes& fixes, const CalibrationOptions& options,
                         const char* camera) {
  double max_tilt_deg = 0.0;
  for (const BoardPlane& p : planes)
    max_tilt_deg = std::max(max_tilt_deg, std::acos(std::min(1.0, std::abs(p.normal.z()))) * 180.0 / M_PI);
  if (max_tilt_deg < options.min_board_tilt_deg && !(fixes.isFixed(Intrinsic::fx) && fixes.isFixed(Intrinsic::fy)))
    throw CalibrationError(std::string("all boards of the ") + camera + " camera are fronto-parallel (largest tilt " +
                           number(max_tilt_deg) + " deg, less than " + number(options.min_board_tilt_deg) +
                           " deg): the focal length is not observable; tilt some boards or fix fx and fy");
  const Eigen::Vector3d reference = planes.front().normal;
  Eigen::Vector3d mean_normal = Eigen::Vector3d::Zero();
  for (const BoardPlane& p : planes) mean_normal += p.normal.dot(reference) >= 0.0 ? p.normal : Eigen::Vector3d(-p.normal);
  mean_normal.normalize();
  double max_angle_deg = 0.0, mean_depth = 0.0, min_offset = INFINITY, max_offset = -INFINITY;
  for (const BoardPlane& p : planes) {
    max_angle_deg = std::max(max_angle_deg, std::acos(std::min(1.0, std::abs(p.normal.dot(mean_normal)))) * 180.0 / M_PI);
    mean_depth += p.centre_m.norm() / planes.size();
    min_offset = std::min(min_offset, mean_normal.dot(p.centre_m));
    max_offset = std::max(max_offset, mean_normal.dot(p.centre_m));
  }
  int free_projection = 0;
  for (Intrinsic p : {Intrinsic::fx, Intrinsic::fy, Intrinsic::cx, Intrinsic::cy}) free_projection += !fixes.isFixed(p);
  if (max_angle_deg < options.coplanar_angle_deg && max_offset - min_offset < options.coplanar_offset_ratio * mean_depth &&
      free_projection > 2)
    throw CalibrationError(std::string("all boards of the ") + camera +
                           " camera lie in one plane: fx, fy, cx and cy are not all observable from one plane; place "
                           "boards at different angles or fix at least two of them");
}

}  // namespace

void validateCalibrationProblem(const CalibrationProblem& problem) {
  validateOptions(problem.options);
  if (problem.frames.empty()) throw CalibrationError("no frames were given");
  validateCamera(problem, CameraId::kLeft);
  if (problem.stereo) {
    validateCamera(problem, CameraId::kRight);
  } else {
    for (const CalibrationFrame& frame : problem.frames)
      if (!frame.right.empty()) throw InvalidInputError("a mono calibration was given right boards");
  }
}

void checkTargetCounts(const std::vector<CalibrationTarget>& targets, const CalibrationProblem& problem) {
  int left = 0, right = 0, both = 0;
  for (const CalibrationTarget& t : targets) {
    left += t.seenLeft();
    right += t.seenRight();
    both += t.seenLeft() && t.seenRight();
  }
  const auto require = [](int count, const char* camera) {
    if (count == 0) throw CalibrationError(std::string("the ") + camera + " camera has no boards");
    if (count < 2)
      throw CalibrationError(std::string("fewer than two boards: the ") + camera +
                             " camera sees only 1 board; a calibration needs at least two");
  };
  require(left, cameraName(CameraId::kLeft));
  if (!problem.stereo) return;
  require(right, cameraName(CameraId::kRight));
  if (both == 0 && !problem.options.fixed.right_pose)
    throw CalibrationError("no board is seen by both cameras: the right camera's pose cannot be found");
}

void checkBoardGeometry(const std::vector<CalibrationTarget>& targets, const CalibrationParameters& parameters,
                        const CalibrationProblem& problem) {
  const Eigen::Matrix3d R_right_left = parameters.R_right_left();
  const Eigen::Vector3d t_right_left_m = parameters.t_right_left_m();
  std::vector<BoardPlane> left, right;
  for (size_t i = 0; i < targets.size(); ++i) {
    const Eigen::Matrix3d R = poseRotation(parameters.board_poses[i]);
    const double half = 0.5 * targets[i].square_m;
    const Eigen::Vector3d centre = R * Eigen::Vector3d(half * (targets[i].cols - 1), half * (targets[i].rows - 1), 0.0) +
                                   poseTranslation(parameters.board_poses[i]);
    if (targets[i].seenLeft()) left.push_back({R.col(2), centre});
    if (problem.stereo && targets[i].seenRight())
      right.push_back({R_right_left * R.col(2), R_right_left * centre + t_right_left_m});
  }
  checkCameraGeometry(left, problem.options.fixed.left, problem.options, cameraName(CameraId::kLeft));
  if (problem.stereo) checkCameraGeometry(right, problem.options.fixed.right, problem.options, cameraName(CameraId::kRight));
}

}  // namespace oneshot_calib::core
