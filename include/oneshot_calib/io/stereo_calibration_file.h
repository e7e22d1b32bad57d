#pragma once
/// A stereo calibration named by one string, as tools and node parameters take it:
/// a KITTI calib_cam_to_cam.txt, or "left.yaml,right.yaml" (camera_calibration_parsers).
#include <string>

#include "oneshot_calib/geometry/stereo_calibration.h"

namespace oneshot_calib::core {

/// Throws IoError for unreadable files, InvalidInputError for a YAML pair that
/// does not form a stereo rig.
StereoCalibration readStereoCalibration(const std::string& spec);

}  // namespace oneshot_calib::core
