#pragma once
/// The KITTI odometry devkit's table of which raw drive and frames each odometry
/// sequence 00-10 is made of (the devkit's readme), for refine_calibration's
/// --kitti-raw-root form.
#include <string>

namespace oneshot_calib::tools {

struct KittiOdometrySequence {
  const char* sequence;  ///< "00" ... "10"
  const char* date;      ///< "2011_10_03"
  const char* drive;     ///< "2011_10_03_drive_0027"
  int first_frame;       ///< raw frame of the sequence's frame 0
  int last_frame;        ///< raw frame of its last frame (inclusive)
};

/// The sequence "00" ... "10" (also "0" ... "10"); throws UsageError naming the sequence
/// for any other, which has no public ground truth.
const KittiOdometrySequence& kittiOdometrySequence(const std::string& sequence);

}  // namespace oneshot_calib::tools
