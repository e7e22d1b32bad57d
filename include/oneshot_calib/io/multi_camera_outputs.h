#pragma once
/// The files of an N-camera calibration (KITTI's four cameras), in the output folder
/// layout of calibration_directory.h:
///
///   calib_cam_to_cam.txt   every camera 00..N-1 (S, K, D, R, T, S_rect, R_rect, P_rect),
///                          rectified to one common plane (MultiCameraRectification)
///   camera_00.yaml ...     camera_info per camera: raw model, R = R_rect_0k, P = P_rect_0k
///   report_01.yaml ...     the report of pair (00, 0k) from the joint solve
///                          (calibration_report.h: parameters of 00 as left, 0k as right)
#include <string>
#include <vector>

#include "oneshot_calib/calibration/multi_camera_result.h"
#include "oneshot_calib/io/calibration_directory.h"
#include "oneshot_calib/io/calibration_outputs.h"
#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/io/kitti_calibration.h"

namespace oneshot_calib::core {

struct MultiCameraOutputs {
  KittiCameras kitti;
  std::vector<CameraInfoCalibration> cameras;  ///< camera k's camera_info
};

/// camera_info names: options.left_camera_name and right_camera_name for 00 and 01,
/// camera_color_left and camera_color_right (kitti2bag's) for 02 and 03, camera_NN beyond.
std::string multiCameraName(int camera, const CalibrationOutputOptions& options);

/// The outputs of a result (options.size_rect_px and alpha for the rectification of
/// cameras 00 and 01, which every camera shares). Throws as makeCalibrationOutputs:
/// a calibration the readers would reject is neither written nor published.
MultiCameraOutputs makeMultiCameraOutputs(const MultiCameraResult& result, const CalibrationOutputOptions& options = {});

/// Writes the files above as the new latest calibration of dir; throws IoError as
/// writeCalibrationOutputs.
PublishedCalibration writeMultiCameraOutputs(const std::string& dir, const MultiCameraResult& result,
                                             const CalibrationOutputOptions& options = {},
                                             const CalibrationWriteHook& hook = {});

}  // namespace oneshot_calib::core
