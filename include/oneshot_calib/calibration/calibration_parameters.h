#pragma once
/// The parameter blocks of the calibration model, as the solver optimises them.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/geometry/camera_id.h"
#include "oneshot_calib/geometry/camera_model.h"

namespace oneshot_calib::core {

/// Intrinsic block: fx, fy, cx, cy, k1, k2, p1, p2, k3 (Intrinsic's order).
using IntrinsicBlock = std::array<double, kNumIntrinsics>;
/// Board pose block: angle-axis (3) then translation [m], mapping board points into
/// the left camera frame: X_0 = R_0b X_b + t_0b.
using PoseBlock = std::array<double, 6>;

IntrinsicBlock intrinsicBlock(const CameraModel& camera);
/// The camera of the given size with the block's intrinsics.
CameraModel cameraFromBlock(const IntrinsicBlock& block, const cv::Size& size_px);

struct CalibrationParameters {
  IntrinsicBlock left{};
  IntrinsicBlock right{};
  std::array<double, 3> rotation_right_left{};   ///< R_right_left as angle-axis [rad]
  std::array<double, 3> direction_right_left{};  ///< t_right_left / |t_right_left| (unit vector)
  std::array<double, 1> baseline_m{};            ///< |t_right_left| [m]
  std::vector<PoseBlock> board_poses;    ///< one per CalibrationTarget

  Eigen::Matrix3d R_right_left() const;
  Eigen::Vector3d t_right_left_m() const;
  void setRightPose(const Eigen::Matrix3d& R_right_left, const Eigen::Vector3d& t_right_left_m);
  /// The rig with these parameters and the given image sizes.
  StereoRig rig(const cv::Size& left_size_px, const cv::Size& right_size_px) const;
};

/// Projects board points [m] of a board at `pose` into one camera (the right one
/// through R_right_left, t_right_left); false (and nothing more) if a point does
/// not project.
bool projectBoardPoints(const CalibrationParameters& parameters, const PoseBlock& pose, CameraId camera,
                        const std::vector<cv::Point3d>& points_m, std::vector<cv::Point2d>* uv_px);

/// Board pose as rotation and translation, X_0 = R_0b X_b + t_0b.
Eigen::Matrix3d poseRotation(const PoseBlock& pose);
Eigen::Vector3d poseTranslation(const PoseBlock& pose);
PoseBlock poseBlock(const Eigen::Matrix3d& R_0b, const Eigen::Vector3d& t_0b_m);

/// The parameters reported with a sigma: 9 intrinsics of the left camera, in stereo
/// mode 9 of the right and the extrinsics tx, ty, tz [m] (t_right_left) and rx, ry, rz [rad]
/// (R_right_left as rotation vector).
inline int reportedParameterCount(bool stereo) { return stereo ? 2 * kNumIntrinsics + 6 : kNumIntrinsics; }
/// Group of each reported parameter: "left", "right" or "extrinsics".
std::vector<std::string> reportedParameterGroups(bool stereo);
/// Name of each reported parameter within its group: "fx" ... "k3", "tx" ... "rz".
std::vector<std::string> reportedParameterNames(bool stereo);
/// Values of the reported parameters, in that order.
Eigen::VectorXd reportedValues(const CalibrationParameters& parameters, bool stereo);

}  // namespace oneshot_calib::core
