#pragma once
/// Test helper: which calibration an output folder shows at its fixed paths
/// (DIR/calib_cam_to_cam.txt, DIR/left.yaml, DIR/right.yaml, DIR/report.yaml), each file
/// read by the project's own readers and all of them required to be of one set.
/// A set is told by its tag: KITTI calib_time "0<tag>-Jan-2020 00:00:00", camera names
/// "left_<tag>", "right_<tag>" (writeTaggedOptions); all files must give the same left fx.
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/calibration_outputs.h"
#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/io/kitti_calibration.h"

namespace oneshot_calib::test {

/// Output options that tag a set with the digit `tag` (1..9).
inline core::CalibrationOutputOptions taggedOutputOptions(int tag) {
  core::CalibrationOutputOptions options;
  options.calib_time = "0" + std::to_string(tag) + "-Jan-2020 00:00:00";
  options.left_camera_name = "left_" + std::to_string(tag);
  options.right_camera_name = "right_" + std::to_string(tag);
  return options;
}

/// The tag of the stereo set DIR shows, or -1 with *why saying what is missing or mixed.
inline int shownCalibrationTag(const std::filesystem::path& dir, std::string* why) {
  try {
    const core::KittiCalibration kitti = core::readKittiCalibration((dir / "calib_cam_to_cam.txt").string());
    const core::CameraInfoCalibration left = core::readCameraInfoYaml((dir / "left.yaml").string());
    const core::CameraInfoCalibration right = core::readCameraInfoYaml((dir / "right.yaml").string());
    const cv::FileStorage report((dir / "report.yaml").string(), cv::FileStorage::READ);
    if (!report.isOpened()) throw core::IoError("report.yaml cannot be read");
    const double report_fx = report["parameters"]["left"]["fx"]["value"];
    const int tag = kitti.calib_time.size() > 2 ? kitti.calib_time[1] - '0' : -1;
    const double fx = kitti.stereo.rig.left.fx;
    const bool same = left.camera_name == "left_" + std::to_string(tag) &&
                      right.camera_name == "right_" + std::to_string(tag) &&
                      std::abs(left.model.fx - fx) < 1e-6 * fx && std::abs(report_fx - fx) < 1e-6 * fx;
    if (!same) {
      *why = "files of different sets: " + kitti.calib_time + ", " + left.camera_name + ", " + right.camera_name +
             ", fx " + std::to_string(fx) + " " + std::to_string(left.model.fx) + " " + std::to_string(report_fx);
      return -1;
    }
    return tag;
  } catch (const std::exception& e) {
    *why = e.what();
    return -1;
  }
}

}  // namespace oneshot_calib::test
