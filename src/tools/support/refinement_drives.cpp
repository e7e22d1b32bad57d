#include "refinement_drives.h"

#include <filesystem>
#include <sstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/odometry/pose_file.h"
#include "kitti_odometry_sequences.h"

namespace fs = std::filesystem;

namespace oneshot_calib::tools {
namespace {

/// Throws IoError unless the ground truth has one pose per frame.
void checkGroundTruth(const DriveSource& drive) {
  if (!fs::exists(drive.ground_truth_path))
    throw core::IoError(drive.ground_truth_path + ": drive " + drive.name + " has no ground truth");
  const size_t poses = core::readPoseFile(drive.ground_truth_path).size();
  if (poses != drive.frames.size())
    throw core::IoError(drive.ground_truth_path + ": " + std::to_string(poses) + " poses for the " +
                        std::to_string(drive.frames.size()) + " frames of drive " + drive.name);
}

std::vector<ImagePairPaths> driveFrames(const fs::path& dir) {
  return numberedFramePairs((dir / "image_00" / "data").string(), (dir / "image_01" / "data").string());
}

DriveSource sequenceDrive(const fs::path& root, const fs::path& gt_dir, const std::string& sequence) {
  const KittiOdometrySequence& s = kittiOdometrySequence(sequence);
  const fs::path raw = root / s.date / (std::string(s.drive) + "_sync");
  std::vector<ImagePairPaths> frames = driveFrames(raw);
  if (static_cast<int>(frames.size()) <= s.last_frame)
    throw core::IoError(raw.string() + ": " + std::to_string(frames.size()) + " frames, sequence " + s.sequence +
                        " needs frames " + std::to_string(s.first_frame) + " to " + std::to_string(s.last_frame));
  DriveSource drive{s.sequence,
                    {frames.begin() + s.first_frame, frames.begin() + s.last_frame + 1},
                    (gt_dir / (std::string(s.sequence) + ".txt")).string()};
  return drive;
}

}  // namespace

ToolUsage& addRefinementDriveOptions(ToolUsage& usage) {
  return usage
      .repeatable("drive", "DIR",
                  "a training drive in the KITTI raw layout (image_00/data, image_01/data) with its ground truth "
                  "DIR/poses.txt, as synth_drive writes it")
      .option("kitti-raw-root", "DIR", "KITTI raw's root (DATE/DATE_drive_NNNN_sync/...), with --sequences")
      .option("sequences", "00,05,...", "KITTI odometry sequences 00-10 of --kitti-raw-root as training drives")
      .option("gt-poses", "DIR", "the odometry ground truth of --sequences: DIR/NN.txt");
}

std::vector<DriveSource> readRefinementDrives(const CommandLine& args) {
  const bool kitti = args.has("kitti-raw-root") || args.has("sequences") || args.has("gt-poses");
  if (kitti == args.has("drive"))
    throw UsageError("give --drive DIR (one or more) or --kitti-raw-root DIR --sequences LIST --gt-poses DIR");
  std::vector<DriveSource> drives;
  if (kitti) {
    std::istringstream list(args.value("sequences"));
    for (std::string sequence; std::getline(list, sequence, ',');)
      drives.push_back(sequenceDrive(args.value("kitti-raw-root"), args.value("gt-poses"), sequence));
  } else {
    for (const std::string& dir : args.values("drive"))
      drives.push_back({fs::path(dir).lexically_normal().filename().string(), driveFrames(dir),
                        (fs::path(dir) / "poses.txt").string()});
  }
  if (drives.empty()) throw UsageError("--sequences names no sequence");
  for (size_t i = 0; i < drives.size(); ++i) {
    for (size_t j = 0; j < i; ++j)
      if (drives[j].name == drives[i].name) drives[i].name += "_" + std::to_string(i);
    checkGroundTruth(drives[i]);
  }
  return drives;
}

}  // namespace oneshot_calib::tools
