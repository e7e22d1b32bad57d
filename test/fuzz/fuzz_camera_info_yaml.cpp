// camera_info YAML reader (camera_calibration_parsers' format), through the YAML guard
// into cv::FileStorage. A file it accepts must survive the round trip through
// writeCameraInfoYaml.
#include <cstdint>

#include "input_file.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/camera_info_yaml.h"

namespace core = oneshot_calib::core;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  core::CameraInfoCalibration info;
  try {
    info = core::readCameraInfoYaml(oneshot_calib::fuzz::inputFile("camera.yaml", data, size));
  } catch (const core::IoError&) {
    return 0;
  }
  const std::string written = oneshot_calib::fuzz::inputFile("camera_written.yaml", nullptr, 0);
  core::writeCameraInfoYaml(written, info);
  core::readCameraInfoYaml(written);  // throws (and so aborts) if our own output is rejected
  return 0;
}
