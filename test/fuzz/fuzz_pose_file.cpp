// KITTI odometry pose file reader; accepted poses must survive writePoseFile.
#include <cstdint>
#include <cstdlib>

#include "input_file.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/odometry/pose_file.h"

namespace core = oneshot_calib::core;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  core::PoseSequence poses;
  try {
    poses = core::readPoseFile(oneshot_calib::fuzz::inputFile("poses.txt", data, size));
  } catch (const core::IoError&) {
    return 0;
  }
  const std::string written = oneshot_calib::fuzz::inputFile("poses_written.txt", nullptr, 0);
  core::writePoseFile(written, poses);
  if (core::readPoseFile(written).size() != poses.size()) std::abort();
  return 0;
}
