#include "oneshot_calib/calibration/calibration_parameters.h"

#include <ceres/rotation.h>

#include "oneshot_calib/calibration/reprojection_error.h"

namespace oneshot_calib::core {
namespace {

Eigen::Matrix3d angleAxisToMatrix(const double* angle_axis) {
  Eigen::Matrix3d R;
  ceres::AngleAxisToRotationMatrix(angle_axis, ceres::ColumnMajorAdapter3x3(R.data()));
  return R;
}

Eigen::Vector3d matrixToAngleAxis(const Eigen::Matrix3d& R) {
  Eigen::Vector3d angle_axis;
  ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(R.data()), angle_axis.data());
  return angle_axis;
}

}  // namespace

IntrinsicBlock intrinsicBlock(const CameraModel& camera) {
  return {camera.fx, camera.fy, camera.cx, camera.cy, camera.k1, camera.k2, camera.p1, camera.p2, camera.k3};
}

CameraModel cameraFromBlock(const IntrinsicBlock& block, const cv::Size& size_px) {
  CameraModel camera;
  camera.width_px = size_px.width;
  camera.height_px = size_px.height;
  camera.fx = block[0];
  camera.fy = block[1];
  camera.cx = block[2];
  camera.cy = block[3];
  camera.setD({block[4], block[5], block[6], block[7], block[8]});
  return camera;
}

Eigen::Matrix3d CalibrationParameters::R_right_left() const { return angleAxisToMatrix(rotation_right_left.data()); }

Eigen::Vector3d CalibrationParameters::t_right_left_m() const {
  return baseline_m[0] * Eigen::Vector3d(direction_right_left[0], direction_right_left[1], direction_right_left[2]);
}

void CalibrationParameters::setRightPose(const Eigen::Matrix3d& R, const Eigen::Vector3d& T_m) {
  const Eigen::Vector3d angle_axis = matrixToAngleAxis(R);
  const double length = T_m.norm();
  const Eigen::Vector3d direction = length > 0.0 ? Eigen::Vector3d(T_m / length) : Eigen::Vector3d(-1.0, 0.0, 0.0);
  for (int i = 0; i < 3; ++i) {
    rotation_right_left[i] = angle_axis[i];
    direction_right_left[i] = direction[i];
  }
  baseline_m[0] = length;
}

StereoRig CalibrationParameters::rig(const cv::Size& left_size_px, const cv::Size& right_size_px) const {
  StereoRig rig;
  rig.left = cameraFromBlock(left, left_size_px);
  rig.right = cameraFromBlock(right, right_size_px);
  rig.R_right_left = R_right_left();
  rig.t_right_left_m = t_right_left_m();
  return rig;
}

Eigen::Matrix3d poseRotation(const PoseBlock& pose) { return angleAxisToMatrix(pose.data()); }

Eigen::Vector3d poseTranslation(const PoseBlock& pose) { return {pose[3], pose[4], pose[5]}; }

PoseBlock poseBlock(const Eigen::Matrix3d& R_0b, const Eigen::Vector3d& t_0b_m) {
  const Eigen::Vector3d angle_axis = matrixToAngleAxis(R_0b);
  return {angle_axis[0], angle_axis[1], angle_axis[2], t_0b_m[0], t_0b_m[1], t_0b_m[2]};
}

std::vector<std::string> reportedParameterGroups(bool stereo) {
  std::vector<std::string> groups(kNumIntrinsics, "left");
  if (!stereo) return groups;
  groups.insert(groups.end(), kNumIntrinsics, "right");
  groups.insert(groups.end(), 6, "extrinsics");
  return groups;
}

std::vector<std::string> reportedParameterNames(bool stereo) {
  std::vector<std::string> names;
  for (int camera = 0; camera < (stereo ? 2 : 1); ++camera)
    for (int i = 0; i < kNumIntrinsics; ++i) names.push_back(intrinsicName(static_cast<Intrinsic>(i)));
  if (stereo) names.insert(names.end(), {"tx", "ty", "tz", "rx", "ry", "rz"});
  return names;
}

Eigen::VectorXd reportedValues(const CalibrationParameters& parameters, bool stereo) {
  Eigen::VectorXd values(reportedParameterCount(stereo));
  for (int i = 0; i < kNumIntrinsics; ++i) values[i] = parameters.left[i];
  if (!stereo) return values;
  for (int i = 0; i < kNumIntrinsics; ++i) values[kNumIntrinsics + i] = parameters.right[i];
  const Eigen::Vector3d T = parameters.t_right_left_m();
  for (int i = 0; i < 3; ++i) {
    values[2 * kNumIntrinsics + i] = T[i];
    values[2 * kNumIntrinsics + 3 + i] = parameters.rotation_right_left[i];
  }
  return values;
}

bool projectBoardPoints(const CalibrationParameters& parameters, const PoseBlock& pose, CameraId camera,
                        const std::vector<cv::Point3d>& points_m, std::vector<cv::Point2d>* uv_px) {
  const bool right = camera == CameraId::kRight;
  const IntrinsicBlock& intrinsics = right ? parameters.right : parameters.left;
  const Eigen::Matrix3d R_right_left = parameters.R_right_left();
  const Eigen::Vector3d t_right_left_m = parameters.t_right_left_m();
  uv_px->clear();
  for (const cv::Point3d& p : points_m) {
    Eigen::Vector3d X;
    boardToLeftCamera(pose.data(), Eigen::Vector3d(p.x, p.y, p.z), X.data());
    if (right) X = R_right_left * X + t_right_left_m;
    double uv[2];
    if (!projectWithIntrinsics(intrinsics.data(), X.data(), uv)) return false;
    uv_px->emplace_back(uv[0], uv[1]);
  }
  return true;
}

}  // namespace oneshot_calib::core
