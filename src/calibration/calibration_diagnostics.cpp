#include "oneshot_calib/calibration/calibration_diagnostics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace oneshot_calib::core {
namespace {

/// Sum of squared corner distances [px^2] of target i seen by one camera.
double sumSquaredDistances(const CalibrationTarget& target, const PoseBlock& pose,
                           const CalibrationParameters& parameters, CameraId camera) {
  const Board& board = target.observation(camera);
  std::vector<cv::Point2d> projected;
  if (!projectBoardPoints(parameters, pose, camera, observationPoints(target, camera), &projected)) return INFINITY;
  double sum = 0.0;
  for (size_t k = 0; k < projected.size(); ++k) {
    const cv::Point2d d = projected[k] - board.corners_px[k];
    sum += d.dot(d);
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
      const double squared = sumSquaredDistances(target, pose, parameters, camera);
      const Board& board = target.observation(camera);
      const int corners = board.rows * board.cols;
      BoardResidual residual;
      residual.target = static_cast<int>(i);
      residual.frame = target.frame;
      residual.board_id = board.id;
      residual.camera = camera;
      residual.rows = board.rows;
      residual.cols = board.cols;
      residual.row_offset = target.offset(camera).rows;
      residual.col_offset = target.offset(camera).cols;
      residual.square_m = target.square_m;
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
    estimate.square_m = target.square_m;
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
