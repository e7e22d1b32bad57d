#pragma once
/// A drive's raw images rectified with a candidate's calibration, for an external
/// odometry program (`--odometry-command`, docs/refinement.md): produced on demand into
/// DIR/KEY/image_0/%06d.png and image_1/%06d.png (KITTI odometry's names; KEY the hash of
/// the calibration and of the drive's image paths), written into a temporary folder and
/// renamed when complete, so that a folder that exists is complete (a killed run leaves
/// no partial folder that is trusted) and every later use reads it.
#include <string>
#include <vector>

#include "oneshot_calib/geometry/stereo_calibration.h"

namespace oneshot_calib::core {

/// The raw images of a drive, one pair a frame.
struct DriveImagePaths {
  std::vector<std::string> left, right;
};

/// The hash of every number of a calibration (rig and rectification): the key of its
/// rectified images and of its files.
std::string calibrationHash(const StereoCalibration& calibration);

class RectifiedDriveCache {
 public:
  /// Folders under dir (created on first use).
  explicit RectifiedDriveCache(std::string dir) : dir_(std::move(dir)) {}

  /// The folder holding image_0/ and image_1/ of the drive rectified with `calibration`,
  /// rectified now unless already there. Throws IoError naming an image that cannot be
  /// read or written, InvalidInputError for a drive without frames or with a left and a
  /// right list of different lengths, or images of another size than the calibration's.
  std::string folder(const StereoCalibration& calibration, const DriveImagePaths& drive) const;

 private:
  std::string dir_;
};

}  // namespace oneshot_calib::core
