#pragma once
/// camera_calibration_parsers' YAML files (left.yaml, right.yaml; what
/// camera_info_manager reads): image size, camera name, K, plumb_bob distortion,
/// rectification matrix R and projection matrix P. Plain text, no ROS headers.
#include <Eigen/Core>
#include <string>

#include "oneshot_calib/geometry/camera_model.h"
#include "oneshot_calib/geometry/stereo_calibration.h"
#include "oneshot_calib/geometry/rectified_camera.h"
#include "oneshot_calib/geometry/camera_id.h"

namespace oneshot_calib::core {

/// The calibration content of a sensor_msgs/CameraInfo.
struct CameraInfoCalibration {
  std::string camera_name;  ///< letters, digits and '_' (camera_info_manager's rule)
  CameraModel model;        ///< image_width, image_height, camera_matrix, distortion_coefficients
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();          ///< rectification_matrix (R_rect)
  Eigen::Matrix<double, 3, 4> P = Eigen::Matrix<double, 3, 4>::Zero();  ///< projection_matrix (P_rect)
};

/// Writes the file with full precision ("%.12g"). Throws IoError.
void writeCameraInfoYaml(const std::string& path, const CameraInfoCalibration& info);
/// Reads a file written by us or by camera_calibration_parsers (plumb_bob, five
/// coefficients). Throws IoError naming the file and the missing or malformed key.
CameraInfoCalibration readCameraInfoYaml(const std::string& path);

/// One camera of a stereo calibration: raw model, R_rect_0x, P_rect_0x.
CameraInfoCalibration cameraInfoFromStereo(const StereoCalibration& calibration, CameraId side,
                                           const std::string& camera_name);
/// The camera_info of the rectified image: S_rect, K = P_rect's 3x3 block, zero
/// distortion, R = I, P = P_rect (as image_proc's rectified output implies).
CameraInfoCalibration rectifiedCameraInfo(const RectifiedCamera& camera, const std::string& camera_name);
CameraInfoCalibration rectifiedCameraInfo(const StereoCalibration& calibration, CameraId side,
                                          const std::string& camera_name);
/// The camera a camera_info describes; its rectified size is its image size (ROS).
RectifiedCamera rectifiedCamera(const CameraInfoCalibration& info);
/// The stereo calibration of a left and right camera_info pair (ROS convention:
/// both P project points of the left rectified frame): R_right_left = R_r^T R_l,
/// t_right_left = R_r^T (K_r^-1 P_r[:,3] - K_l^-1 P_l[:,3]), rectified size = raw size.
/// Throws InvalidInputError if the two image sizes differ.
StereoCalibration stereoFromCameraInfos(const CameraInfoCalibration& left, const CameraInfoCalibration& right);

}  // namespace oneshot_calib::core
