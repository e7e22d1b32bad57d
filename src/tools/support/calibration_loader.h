#pragma once
/// Loading a stereo calibration named on a command line: a KITTI
/// calib_cam_to_cam.txt, or "left.yaml,right.yaml" (camera_calibration_parsers).
#include <string>

#include "oneshot_calib/core/kitti_calibration.h"

namespace oneshot_calib::tools {

/// Throws core::IoError for unreadable files, core::InvalidInputError for a YAML
/// pair that does not form a stereo rig.
core::KittiCalibration loadCalibration(const std::string& spec);

}  // namespace oneshot_calib::tools
