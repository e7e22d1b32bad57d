#pragma once
/// The files of a calibration: calib_cam_to_cam.txt (KITTI), left.yaml and right.yaml
/// (camera_calibration_parsers, what camera_info_manager reads) and report.yaml.
///
/// Stereo: the KITTI file holds both cameras, R_01, T_01 and the rectification for
/// the chosen rectified size; each YAML file holds its camera's raw model, R = R_rect
/// and P = P_rect (P_rect_01's fourth element is -fx * baseline, as in ROS and KITTI).
/// Mono: no KITTI file (its format needs camera 01, which a mono calibration does not
/// have); left.yaml holds R = I and P = [K' | 0], K' the new camera matrix of
/// cv::getOptimalNewCameraMatrix with alpha (as ROS's camera_calibration writes for a
/// monocular camera), the image size being the raw one.
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "oneshot_calib/calibration/calibration_result.h"
#include "oneshot_calib/io/calibration_directory.h"
#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/io/kitti_calibration.h"

namespace oneshot_calib::core {

struct CalibrationOutputOptions {
  /// Rectified image size [px] (KITTI 2011_09_26: 1242x375); stereo only.
  cv::Size size_rect_px{1242, 375};
  /// 0 keeps only valid pixels, 1 the whole raw field of view (cv::stereoRectify's
  /// alpha; cv::getOptimalNewCameraMatrix's in mono mode).
  double alpha = 0.0;
  /// KITTI's calib_time; empty writes the current UTC time as "13-Dec-2026 19:37:07".
  std::string calib_time;
  /// camera_name of the YAML files (letters, digits and '_').
  std::string left_camera_name = "camera_gray_left";
  std::string right_camera_name = "camera_gray_right";
};

/// The content of the files, before writing.
struct CalibrationOutputs {
  std::optional<KittiCalibration> kitti;  ///< stereo only
  CameraInfoCalibration left;
  std::optional<CameraInfoCalibration> right;  ///< stereo only
};

/// The current UTC time in KITTI's calib_time format ("09-Jan-2012 13:57:47").
std::string kittiCalibTimeNow();

/// The outputs of a result; corner_dist is the result's square size. Throws
/// InvalidInputError for an empty rectified size and CalibrationError "calibration
/// rejected, nothing written: ..." for a calibration the project's own readers would
/// reject (checkCalibrationOutputs): such a calibration is never written nor published.
CalibrationOutputs makeCalibrationOutputs(const CalibrationResult& result,
                                          const CalibrationOutputOptions& options = {});

/// Throws CalibrationError naming the camera and the defect if a reader of the files
/// (readKittiCalibration, readCameraInfoYaml) would reject them: a size that is none or
/// too large, focal lengths not positive, non-finite numbers, distortion beyond
/// kMaxDistortionCoefficient, rotations that are none, projections not finite.
void checkCalibrationOutputs(const CalibrationOutputs& outputs);

/// Writes the calibration as the new latest one of DIR (calibration_directory.h):
/// calib_cam_to_cam.txt (stereo only), left.yaml, right.yaml (stereo only) and
/// report.yaml, each reachable as DIR/<name>. Throws IoError naming the folder or file
/// that cannot be written (the previous calibration stays the latest); `hook` is
/// publishCalibration's fault-injection point.
PublishedCalibration writeCalibrationOutputs(const std::string& dir, const CalibrationResult& result,
                                             const CalibrationOutputOptions& options = {},
                                             const CalibrationWriteHook& hook = {});

}  // namespace oneshot_calib::core
