#pragma once
/// The grid search's inputs as files, for its workers (worker kind "grid",
/// stage_worker.h; docs/refinement.md): a folder with problem/ (the calibration problem,
/// calibration_inputs.h), reference_calib_cam_to_cam.txt (the calibration the tracks
/// were made under; with a command, whose rectified size the candidates take),
/// back_end.yaml (OdometryBackEndOptions), drives.txt (one drive name a line) and per
/// drive NNN (0-based, in that order) drive_NNN_poses.txt (its ground truth, the file's
/// bytes as given) and, for the builtin odometry, drive_NNN.tracks (track_file.h); for
/// `--odometry-command`, odometry_command.txt (the template), command_odometry.yaml
/// (CommandOdometryOptions), drive_NNN_images.txt (one "LEFT<TAB>RIGHT" raw image path
/// pair a line) and work_dir.txt (where CommandOdometry keeps its files; not hashed).
#include <memory>
#include <string>
#include <vector>

#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/geometry/stereo_calibration.h"
#include "oneshot_calib/odometry/odometry_back_end.h"
#include "oneshot_calib/refinement/command_odometry.h"
#include "oneshot_calib/refinement/odometry_candidate_evaluator.h"

namespace oneshot_calib::core {

/// A training drive as files.
struct GridDriveFiles {
  std::string name;
  std::string tracks_path;       ///< a track file (the builtin odometry)
  std::string ground_truth_path; ///< a KITTI pose file
  DriveImagePaths images;        ///< the raw images (an odometry command)
};

struct GridInputs {
  CalibrationProblem problem;
  std::string reference_path;  ///< a KITTI calib_cam_to_cam.txt, copied as it is
  std::vector<GridDriveFiles> drives;
  OdometryBackEndOptions back_end;
  std::string odometry_command;  ///< the template of --odometry-command; empty: builtin
  CommandOdometryOptions command_options;
  std::string work_dir;  ///< the command's folder (rectified images, logs)
};

/// Writes the inputs into `dir` (created); returns the hash of everything written (the
/// cache's inputs key). Throws IoError naming the file that cannot be read or written,
/// InvalidInputError for a drive name with a line break (or an image path with a tab or
/// a line break).
std::string writeGridInputs(const std::string& dir, const GridInputs& inputs);
/// The hash writeGridInputs returned, computed from the folder's files.
std::string gridInputsHash(const std::string& dir);
/// The folder's inputs, the drive files named by their paths in the folder. Throws
/// IoError naming the file when it is missing or malformed.
GridInputs readGridInputs(const std::string& dir);
/// The evaluator of the folder's inputs (its files read: reference, tracks or image
/// lists, ground truth), with TrackOdometry or CommandOdometry. Throws IoError for
/// unreadable files, InvalidInputError for a bad template, and as
/// OdometryCandidateEvaluator.
std::shared_ptr<const OdometryCandidateEvaluator> loadGridEvaluator(const std::string& dir);

}  // namespace oneshot_calib::core
