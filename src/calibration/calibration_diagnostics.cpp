#include "oneshot_calib/calibration/calibration_diagnostics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "oneshot_calib/calibration/homography_initializer.h"
#include "oneshot_calib/calibration/reprojection_error.h"

namespace oneshot_calib::core {
namespace {

/// Sum of squared corner distances [px^2] of target i seen by one camera.
double sumSquaredDistances(const CalibrationTarget& target, const PoseBlock& pose,
                           const CalibrationParameters& parameters, CameraId camera, double square_m) {
  const bool right = camera == CameraId::kRight;
  const Board& board = right ? target.right : target.left;
  const IntrinsicBlock& intrinsics = right ? parameters.right : parameters.left;
  const Eigen::Matrix3d R_right_left = parameters.R_right_left();
  const Eigen::Vector3d t_right_left_m = parameters.t_right_left_m();
  const std::vector<cv::Point3d> points = boardPoints(target.rows, target.cols, square_m);
  double sum = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    Eigen::Vector3d X;
    boardToLeftCamera(pose.data(), Eigen::Vector3d(points[k].x, points[k].y, points[k].z), X.data());
    if (right) X = R_right_left * X + t_right_left_m;
    double uv[2];
    if (!projectWithIntrinsics(intrinsics.data(), X.data(), uv)) return INFINITY;
    sum += std::pow(uv[0] - board.corners_px[k].x, 2) + std::pow(uv[1] - board.corners_px[k].y, 2);
  }
  return sum;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

void flagOutliers(const CalibrationOptions& options, CalibrationResult* result) {
  for (const CameraId camera : kStereoCameras) {
    std::vector<double> rms;
    for (const BoardResidual& b : result->boards)
      if (b.camera == camera) rms.push_back(b.rms_px);
    const double typical = median(rms);
    for (BoardResidual& b : result->boards) {
      if (b.camera != camera || b.rms_px <= options.outlier_rms_ratio * typical || b.rms_px <= options.outlier_min_rms_px)
        continue;
      b.outlier = true;
      char text[256];
      std::snprintf(text, sizeof(text),
                    "board %d (%s camera, frame %d, %dx%d) has an RMS of %.3f px, %.1f times the median %.3f px: "
                    "bent, misdetected or moved?",
                    b.board_id, cameraName(camera), b.frame, b.rows, b.cols, b.rms_px, b.rms_px / typical, typical);
      result->warnings.push_back(text);
    }
  }
}

}  // namespace

void fillResidualDiagnostics(const std::vector<CalibrationTarget>& targets, const CalibrationParameters& parameters,
                             const CalibrationProblem& problem, CalibrationResult* result) {
  double sum[2] = {0.0, 0.0};
  int count[2] = {0, 0};
  result->boards.clear();
  result->board_poses.clear();
  for (size_t i = 0; i < targets.size(); ++i) {
    const CalibrationTarget& target = targets[i];
    const PoseBlock& pose = parameters.board_poses[i];
    for (const CameraId camera : kStereoCameras) {
      if (camera == CameraId::kRight && !problem.stereo) continue;
      const bool right = camera == CameraId::kRight;
      if (!(right ? target.seenRight() : target.seenLeft())) continue;
      const double squared = sumSquaredDistances(target, pose, parameters, camera, problem.options.square_m);
      const int corners = target.rows * target.cols;
      BoardResidual residual;
      residual.target = static_cast<int>(i);
      residual.frame = target.frame;
      residual.board_id = right ? target.right.id : target.left.id;
      residual.camera = camera;
      residual.rows = target.rows;
      residual.cols = target.cols;
      residual.rms_px = std::sqrt(squared / corners);
      result->boards.push_back(residual);
      sum[cameraIndex(camera)] += squared;
      count[cameraIndex(camera)] += corners;
    }
    BoardPoseEstimate estimate;
    estimate.target = static_cast<int>(i);
    estimate.frame = target.frame;
    estimate.left_id = target.seenLeft() ? target.left.id : -1;
    estimate.right_id = target.seenRight() ? target.right.id : -1;
    estimate.rows = target.rows;
    estimate.cols = target.cols;
    estimate.R_0b = poseRotation(pose);
    estimate.t_0b_m = poseTranslation(pose);
    result->board_poses.push_back(estimate);
  }
  result->rms_left_px = count[0] > 0 ? std::sqrt(sum[0] / count[0]) : 0.0;
  result->rms_right_px = count[1] > 0 ? std::sqrt(sum[1] / count[1]) : 0.0;
  result->rms_total_px = std::sqrt((sum[0] + sum[1]) / std::max(1, count[0] + count[1]));
  flagOutliers(problem.options, result);
}

}  // namespace oneshot_calib::core
