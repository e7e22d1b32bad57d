#include "calibration_loader.h"

#include "oneshot_calib/core/camera_info_yaml.h"
#include "oneshot_calib/core/errors.h"

namespace oneshot_calib::tools {

core::KittiCalibration loadCalibration(const std::string& spec) {
  const size_t comma = spec.find(',');
  if (comma == std::string::npos) return core::readKittiCalibration(spec);
  const std::string left = spec.substr(0, comma), right = spec.substr(comma + 1);
  if (left.empty() || right.empty() || right.find(',') != std::string::npos) {
    throw core::IoError("'" + spec + "': expected LEFT.yaml,RIGHT.yaml");
  }
  const core::CameraInfoCalibration left_info = core::readCameraInfoYaml(left);
  return core::kittiFromCameraInfos(left_info, core::readCameraInfoYaml(right));
}

}  // namespace oneshot_calib::tools
