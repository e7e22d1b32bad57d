// KITTI calib_cam_to_cam.txt reader. A file it accepts must survive the round trip:
// what writeKittiCalibration writes from it, the reader accepts again.
#include <cstdint>
#include <cstdlib>

#include "input_file.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/kitti_calibration.h"

namespace core = oneshot_calib::core;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  core::KittiCalibration calibration;
  try {
    calibration = core::readKittiCalibration(oneshot_calib::fuzz::inputFile("calib.txt", data, size));
  } catch (const core::IoError&) {
    return 0;
  }
  const std::string written = oneshot_calib::fuzz::inputFile("calib_written.txt", nullptr, 0);
  core::writeKittiCalibration(written, calibration);
  core::readKittiCalibration(written);  // throws (and so aborts) if our own output is rejected
  return 0;
}
