#include "oneshot_calib/refinement/command_odometry.h"

#include <cstdio>
#include <filesystem>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/calibration_outputs.h"
#include "oneshot_calib/io/kitti_odometry_calibration.h"
#include "oneshot_calib/io/text_file.h"
#include "oneshot_calib/refinement/complete_folder.h"
#include "oneshot_calib/refinement/process_runner.h"

namespace fs = std::filesystem;

namespace oneshot_calib::core {
namespace {

constexpr int kAttempts = 2;  ///< a failed run is retried once

std::string exitText(const ProcessOutput& output, double timeout_s) {
  char text[96];
  if (output.timed_out)
    std::snprintf(text, sizeof(text), "timed out after %g s (odometry_timeout_s), killed", timeout_s);
  else if (output.signal != 0)
    std::snprintf(text, sizeof(text), "killed by signal %d", output.signal);
  else
    std::snprintf(text, sizeof(text), "exit status %d", output.exit_code);
  return text;
}

/// Why the run's poses cannot be used ("" when they can; *poses set then).
std::string readPoses(const std::string& path, size_t frames, PoseSequence* poses) {
  if (!fs::exists(path)) return "wrote no poses to " + path;
  try {
    *poses = readPoseFile(path);
  } catch (const IoError& e) {
    return std::string("invalid poses: ") + e.what();
  }
  if (poses->size() != frames)
    return path + ": " + std::to_string(poses->size()) + " poses for " + std::to_string(frames) + " frames";
  return "";
}

}  // namespace

CommandOdometry::CommandOdometry(OdometryCommand command, std::vector<CommandDrive> drives, std::string work_dir,
                                 CommandOdometryOptions options)
    : command_(std::move(command)),
      drives_(std::move(drives)),
      work_dir_(std::move(work_dir)),
      options_(options),
      images_((fs::path(work_dir_) / "rectified").string()) {
  for (const CommandDrive& drive : drives_)
    if (drive.images.left.empty() || drive.images.left.size() != drive.images.right.size())
      throw InvalidInputError("drive " + drive.name + ": " + std::to_string(drive.images.left.size()) + " left and " +
                              std::to_string(drive.images.right.size()) + " right images");
}

std::string CommandOdometry::candidateFolder(const std::string& key, const StereoCalibration& calibration,
                                             const CalibrationResult& solution) const {
  const fs::path parent = fs::path(work_dir_) / "candidates";
  std::error_code error;
  fs::create_directories(parent, error);
  if (error) throw IoError(parent.string() + ": cannot create directory");
  return completeFolder((parent / key).string(), [&](const std::string& temporary) {
    writeKittiOdometryCalibration((fs::path(temporary) / "calib.txt").string(), calibration.rectification);
    CalibrationOutputOptions outputs;
    outputs.size_rect_px = calibration.rectification.size_rect_px;
    outputs.calib_time = "01-Jan-2000 00:00:00";
    writeCalibrationOutputs((fs::path(temporary) / "calib").string(), solution, outputs);
  });
}

PoseSequence CommandOdometry::poses(size_t index, const StereoCalibration& calibration,
                                    const CalibrationResult& solution) const {
  const CommandDrive& drive = drives_.at(index);
  const std::string key = calibrationHash(calibration);
  const fs::path candidate = candidateFolder(key, calibration, solution);
  const fs::path images = images_.folder(calibration, drive.images);
  const fs::path runs = fs::path(work_dir_) / "runs" / key;
  std::error_code error;
  fs::create_directories(runs, error);
  if (error) throw IoError(runs.string() + ": cannot create directory");
  char stem[32];
  std::snprintf(stem, sizeof(stem), "drive_%03zu", index);
  const std::string poses_path = (runs / (std::string(stem) + "_poses.txt")).string();
  const std::string line = command_.expand({{"calib_txt", (candidate / "calib.txt").string()},
                                            {"calib_dir", (candidate / "calib").string()},
                                            {"left_dir", (images / "image_0").string()},
                                            {"right_dir", (images / "image_1").string()},
                                            {"sequence", drive.name},
                                            {"poses_out", poses_path}});
  std::string failure;
  for (int attempt = 1; attempt <= kAttempts; ++attempt) {
    fs::remove(poses_path, error);
    const std::string log = (runs / (std::string(stem) + "_attempt" + std::to_string(attempt) + ".log")).string();
    const ProcessOutput output = runProcess({"/bin/sh", "-c", line}, options_.odometry_timeout_s);
    const std::string status = exitText(output, options_.odometry_timeout_s);
    writeTextFile(log, "command: " + line + "\n" + status + "\n--- stdout\n" + output.out + "\n--- stderr\n" +
                           output.err + "\n");
    PoseSequence poses;
    const bool exited = !output.timed_out && output.signal == 0 && output.exit_code == 0;
    const std::string reason = exited ? readPoses(poses_path, frameCount(index), &poses) : status;
    if (reason.empty()) return poses;
    failure = reason + " (" + status + ", log " + log + ")";
  }
  throw ExecutionError("drive " + drive.name + ": the odometry command failed " + std::to_string(kAttempts) +
                       " times, the last: " + failure);
}

}  // namespace oneshot_calib::core
