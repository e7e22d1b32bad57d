#include "oneshot_calib/io/stereo_calibration_file.h"

#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

StereoCalibration readStereoCalibration(const std::string& spec) {
  const size_t comma = spec.find(',');
  if (comma == std::string::npos) return readKittiCalibration(spec).stereo;
  const std::string left = spec.substr(0, comma), right = spec.substr(comma + 1);
  if (left.empty() || right.empty() || right.find(',') != std::string::npos) {
    throw IoError("'" + spec + "': expected LEFT.yaml,RIGHT.yaml");
  }
  const CameraInfoCalibration left_info = readCameraInfoYaml(left);
  return stereoFromCameraInfos(left_info, readCameraInfoYaml(right));
}

}  // namespace oneshot_calib::core
