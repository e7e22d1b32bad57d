#pragma once
/// `--odometry-command TEMPLATE` (docs/refinement.md): for each drive an external
/// odometry program (ORB-SLAM2, VISO2, SOFT2 style) run through /bin/sh with the
/// template's placeholders replaced: {calib_txt} (KITTI odometry calib.txt, P0 and P1 of
/// the candidate), {calib_dir} (the candidate's calibration in every format of
/// calibrate), {left_dir} {right_dir} (the drive's images rectified with the candidate,
/// RectifiedDriveCache), {sequence} (the drive's name), {poses_out} (the KITTI pose file
/// the program must write). A run that exits non-zero, is killed, outlasts
/// odometry_timeout_s or writes no or invalid poses is retried once; its stdout and stderr
/// go to a log file per attempt.
#include <string>
#include <vector>

#include "oneshot_calib/refinement/candidate_odometry.h"
#include "oneshot_calib/refinement/odometry_command.h"
#include "oneshot_calib/refinement/rectified_drive_cache.h"

namespace oneshot_calib::core {

struct CommandOdometryOptions {
  /// Time one run of the odometry command may take before it is killed [s].
  double odometry_timeout_s = 3600.0;
};

/// A drive of the external odometry: its name and raw images.
struct CommandDrive {
  std::string name;
  DriveImagePaths images;
};

class CommandOdometry : public CandidateOdometry {
 public:
  /// Files go under work_dir: rectified/ (images), candidates/KEY/ (calib.txt, calib/),
  /// runs/KEY/ (poses and logs; KEY the calibration's hash). Throws InvalidInputError for
  /// a drive without images or with unequal left and right lists.
  CommandOdometry(OdometryCommand command, std::vector<CommandDrive> drives, std::string work_dir,
                  CommandOdometryOptions options = {});

  size_t driveCount() const override { return drives_.size(); }
  size_t frameCount(size_t drive) const override { return drives_.at(drive).images.left.size(); }
  /// Throws ExecutionError naming the drive, the reason of the last attempt, its exit
  /// status and its log when both attempts failed.
  PoseSequence poses(size_t drive, const StereoCalibration& calibration,
                     const CalibrationResult& solution) const override;

 private:
  /// candidates/KEY/ with calib.txt and calib/ (made now unless there).
  std::string candidateFolder(const std::string& key, const StereoCalibration& calibration,
                              const CalibrationResult& solution) const;

  OdometryCommand command_;
  std::vector<CommandDrive> drives_;
  std::string work_dir_;
  CommandOdometryOptions options_;
  RectifiedDriveCache images_;
};

}  // namespace oneshot_calib::core
