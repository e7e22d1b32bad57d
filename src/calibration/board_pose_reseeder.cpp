#include "oneshot_calib/calibration/board_pose_reseeder.h"

#include <algorithm>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

namespace oneshot_calib::core {
namespace {

/// A replacement must lower the board's reprojection RMS by this factor.
constexpr double kMinImprovement = 0.8;

struct CameraPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< board -> camera
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

double reprojectionRms(const std::vector<cv::Point3d>& object, const std::vector<cv::Point2d>& image,
                       const cv::Matx33d& K, const cv::Matx<double, 1, 5>& D, const cv::Vec3d& rvec,
                       const cv::Vec3d& tvec) {
  std::vector<cv::Point2d> projected;
  cv::projectPoints(object, rvec, tvec, K, D, projected);
  double sum = 0.0;
  for (size_t i = 0; i < image.size(); ++i) {
    const cv::Point2d d = projected[i] - image[i];
    sum += d.dot(d);
  }
  return std::sqrt(sum / static_cast<double>(image.size()));
}

cv::Vec3d toRvec(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  const Eigen::Vector3d v = aa.angle() * aa.axis();
  return {v.x(), v.y(), v.z()};
}

Eigen::Matrix3d fromRvec(const cv::Vec3d& rvec) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = R(r, c);
  return out;
}

/// The best of the current pose and both refined IPPE solutions; true if replaced.
bool bestPose(const CalibrationTarget& target, CameraId side, const IntrinsicBlock& intrinsics, CameraPose* pose) {
  const Board& board = target.observation(side);
  const std::vector<cv::Point3d> object = observationPoints(target, side);
  const CameraModel camera = cameraFromBlock(intrinsics, cv::Size());
  const cv::Matx33d K = camera.K();
  const cv::Matx<double, 1, 5> D = camera.D();
  const cv::Vec3d rvec0 = toRvec(pose->R), tvec0(pose->t.x(), pose->t.y(), pose->t.z());
  const double current = reprojectionRms(object, board.corners_px, K, D, rvec0, tvec0);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::solvePnPGeneric(object, board.corners_px, K, D, rvecs, tvecs, false, cv::SOLVEPNP_IPPE);
  double best = current;
  cv::Vec3d best_r = rvec0, best_t = tvec0;
  for (size_t k = 0; k < rvecs.size(); ++k) {
    cv::Vec3d r(rvecs[k]), t(tvecs[k]);
    cv::solvePnPRefineLM(object, board.corners_px, K, D, r, t);
    const double rms = reprojectionRms(object, board.corners_px, K, D, r, t);
    if (t[2] > 0.0 && rms < best) {
      best = rms;
      best_r = r;
      best_t = t;
    }
  }
  if (!(best < kMinImprovement * current)) return false;
  pose->R = fromRvec(best_r);
  pose->t = {best_t[0], best_t[1], best_t[2]};
  return true;
}

/// *to = from without moving *to's blocks in memory (a BundleAdjustment points into them).
void assignInPlace(const CalibrationParameters& from, CalibrationParameters* to) {
  to->left = from.left;
  to->right = from.right;
  to->rotation_right_left = from.rotation_right_left;
  to->direction_right_left = from.direction_right_left;
  to->baseline_m = from.baseline_m;
  std::copy(from.board_poses.begin(), from.board_poses.end(), to->board_poses.begin());
}

}  // namespace

int reseedBoardPoses(const std::vector<CalibrationTarget>& targets, CalibrationParameters* parameters) {
  const Eigen::Matrix3d R_right_left = parameters->R_right_left();
  const Eigen::Vector3d t_right_left_m = parameters->t_right_left_m();
  int replaced = 0;
  for (size_t i = 0; i < targets.size(); ++i) {
    const CalibrationTarget& target = targets[i];
    PoseBlock& block = parameters->board_poses[i];
    CameraPose pose{poseRotation(block), poseTranslation(block)};  // in the left camera
    if (target.seenLeft()) {
      if (!bestPose(target, CameraId::kLeft, parameters->left, &pose)) continue;
      block = poseBlock(pose.R, pose.t);
    } else if (target.seenRight()) {
      CameraPose right{R_right_left * pose.R, R_right_left * pose.t + t_right_left_m};
      if (!bestPose(target, CameraId::kRight, parameters->right, &right)) continue;
      block = poseBlock(R_right_left.transpose() * right.R, R_right_left.transpose() * (right.t - t_right_left_m));
    } else {
      continue;
    }
    ++replaced;
  }
  return replaced;
}

CalibrationSolveSummary solveWithReseededPoses(BundleAdjustment* adjustment,
                                               const std::vector<CalibrationTarget>& targets,
                                               CalibrationParameters* parameters) {
  const CalibrationSolveSummary first = adjustment->solve();
  const CalibrationParameters solved = *parameters;
  const double solved_cost = adjustment->sumSquaredResiduals();
  if (reseedBoardPoses(targets, parameters) == 0) return first;
  CalibrationSolveSummary second = adjustment->solve();
  if (adjustment->sumSquaredResiduals() < solved_cost) {
    second.iterations += first.iterations;
    return second;
  }
  assignInPlace(solved, parameters);
  return first;
}

}  // namespace oneshot_calib::core
