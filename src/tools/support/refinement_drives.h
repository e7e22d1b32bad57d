#pragma once
/// The training drives of refine_calibration: --drive DIR (repeatable; KITTI raw
/// layout, image_00/data and image_01/data, ground truth DIR/poses.txt) or
/// --kitti-raw-root DIR --sequences 00,05 --gt-poses DIR (the devkit's raw drive and
/// frames of each sequence, kitti_odometry_sequences.h; ground truth GT/NN.txt).
#include <string>
#include <vector>

#include "command_line.h"
#include "image_sources.h"

namespace oneshot_calib::tools {

struct DriveSource {
  std::string name;                  ///< the sequence ("05") or the folder's name
  std::vector<ImagePairPaths> frames;
  std::string ground_truth_path;     ///< KITTI pose file, one pose per frame
};

/// Adds --drive, --kitti-raw-root, --sequences and --gt-poses.
ToolUsage& addRefinementDriveOptions(ToolUsage& usage);

/// The drives named. Throws UsageError unless exactly one form is given (or for a
/// sequence without ground truth), core::IoError naming the file for a missing ground
/// truth, missing frames or a ground truth with another number of poses than frames.
std::vector<DriveSource> readRefinementDrives(const CommandLine& args);

}  // namespace oneshot_calib::tools
