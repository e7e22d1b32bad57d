#pragma once
/// KITTI's calib_cam_to_cam.txt: reader and writer (the exact keys and number
/// format of KITTI's own files, so KITTI tools read ours).
#include <string>

#include "oneshot_calib/geometry/multi_camera_calibration.h"
#include "oneshot_calib/geometry/stereo_calibration.h"

namespace oneshot_calib::core {

/// The content of a calib_cam_to_cam.txt: its header and the grey stereo pair
/// (cameras 00 and 01).
struct KittiCalibration {
  std::string calib_time;          ///< e.g. "09-Jan-2012 13:57:47"
  double corner_dist_m = 0.0995;   ///< checkerboard square size [m]
  /// rig: S_xx, K_xx, D_xx; R_01, T_01 (R_00 = I, T_00 = 0) as R_right_left, t_right_left_m;
  /// rectification: S_rect_xx, R_rect_xx, P_rect_xx
  StereoCalibration stereo;
};

/// Reads cameras 00 and 01 of a KITTI calib_cam_to_cam.txt (others are ignored).
/// Throws IoError naming the file and the missing or malformed key.
KittiCalibration readKittiCalibration(const std::string& path);
/// Writes calib_time, corner_dist, then S, K, D, R, T, S_rect, R_rect, P_rect for
/// 00 and 01, numbers as "%e" like KITTI. Throws IoError.
void writeKittiCalibration(const std::string& path, const KittiCalibration& calibration);

/// The content of a calib_cam_to_cam.txt with all its cameras (KITTI's 00-03):
/// R_0k, T_0k as R_cam_cam0[k], t_cam_cam0_m[k]; S_rect_0k, R_rect_0k, P_rect_0k.
struct KittiCameras {
  std::string calib_time;
  double corner_dist_m = 0.0995;
  MultiCameraCalibration cameras;
};

/// Reads cameras 00, 01, ... of a calib_cam_to_cam.txt: every camera whose S_xx key
/// is present, in order, at least 00 and 01. Throws IoError as readKittiCalibration,
/// and naming the camera whose S_rect differs from S_rect_00.
KittiCameras readKittiCameras(const std::string& path);
/// Writes calib_time, corner_dist, then S, K, D, R, T, S_rect, R_rect, P_rect of
/// every camera (writeKittiCalibration is its two-camera case). Throws IoError.
void writeKittiCameras(const std::string& path, const KittiCameras& calibration);

}  // namespace oneshot_calib::core
