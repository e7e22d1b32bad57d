#include "oneshot_calib/refinement/grid_inputs.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/io/text_file.h"
#include "oneshot_calib/odometry/pose_file.h"
#include "oneshot_calib/odometry/track_file.h"
#include "oneshot_calib/odometry/odometry_options_schema.h"
#include "oneshot_calib/refinement/calibration_inputs.h"
#include "oneshot_calib/refinement/candidate_cache.h"
#include "oneshot_calib/refinement/command_odometry_options_schema.h"
#include "oneshot_calib/refinement/track_odometry.h"

namespace fs = std::filesystem;

namespace oneshot_calib::core {
namespace {

constexpr const char* kProblemDir = "problem";
constexpr const char* kReferenceFile = "reference_calib_cam_to_cam.txt";
constexpr const char* kBackEndFile = "back_end.yaml";
constexpr const char* kDrivesFile = "drives.txt";
constexpr const char* kCommandFile = "odometry_command.txt";
constexpr const char* kCommandOptionsFile = "command_odometry.yaml";
constexpr const char* kWorkDirFile = "work_dir.txt";

std::string drivePath(const std::string& dir, size_t index, const char* suffix) {
  char name[64];
  std::snprintf(name, sizeof(name), "drive_%03zu%s", index, suffix);
  return (fs::path(dir) / name).string();
}

std::vector<std::string> driveNames(const std::string& dir) {
  std::istringstream lines(readTextFile((fs::path(dir) / kDrivesFile).string()));
  std::vector<std::string> names;
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) names.push_back(line);
  if (names.empty()) throw IoError((fs::path(dir) / kDrivesFile).string() + ": names no drive");
  return names;
}

void copyFile(const std::string& from, const std::string& to) { writeTextFile(to, readTextFile(from)); }

bool hasCommand(const std::string& dir) { return fs::exists(fs::path(dir) / kCommandFile); }

template <typename Options>
std::string optionsYaml(Options options) {
  std::string yaml;
  forEachOption(options, [&](const OptionSpec& spec, const auto& field) {
    yaml += std::string(spec.name) + ": \"" + optionValueText(spec, field) + "\"\n";
  });
  return yaml;
}

template <typename Options>
void readOptions(const std::string& path, Options* options) {
  try {
    setOptions(*options, readOptionFile(path));
  } catch (const InvalidInputError& e) {
    throw IoError(path + ": " + e.what());
  }
}

std::string imagesText(const DriveImagePaths& images) {
  std::string text;
  for (size_t i = 0; i < images.left.size() && i < images.right.size(); ++i) {
    for (const std::string* path : {&images.left[i], &images.right[i]})
      if (path->find_first_of("\t\r\n") != std::string::npos)
        throw InvalidInputError("image path '" + *path + "' holds a tab or a line break");
    text += images.left[i] + "\t" + images.right[i] + "\n";
  }
  return text;
}

DriveImagePaths readImages(const std::string& path) {
  std::istringstream lines(readTextFile(path));
  DriveImagePaths images;
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) throw IoError(path + ":" + std::to_string(number) + ": no LEFT<TAB>RIGHT pair");
    images.left.push_back(line.substr(0, tab));
    images.right.push_back(line.substr(tab + 1));
  }
  return images;
}

}  // namespace

std::string writeGridInputs(const std::string& dir, const GridInputs& inputs) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) throw IoError(dir + ": cannot create directory");
  writeCalibrationInputs((fs::path(dir) / kProblemDir).string(), inputs.problem);
  copyFile(inputs.reference_path, (fs::path(dir) / kReferenceFile).string());
  writeTextFile((fs::path(dir) / kBackEndFile).string(), optionsYaml(inputs.back_end));
  const bool command = !inputs.odometry_command.empty();
  if (command) {
    writeTextFile((fs::path(dir) / kCommandFile).string(), inputs.odometry_command);
    writeTextFile((fs::path(dir) / kCommandOptionsFile).string(), optionsYaml(inputs.command_options));
    writeTextFile((fs::path(dir) / kWorkDirFile).string(), inputs.work_dir);
  }
  std::string names;
  for (size_t i = 0; i < inputs.drives.size(); ++i) {
    const GridDriveFiles& drive = inputs.drives[i];
    if (drive.name.empty() || drive.name.find_first_of("\r\n") != std::string::npos)
      throw InvalidInputError("drive name '" + drive.name + "' is empty or holds a line break");
    names += drive.name + "\n";
    if (command)
      writeTextFile(drivePath(dir, i, "_images.txt"), imagesText(drive.images));
    else
      copyFile(drive.tracks_path, drivePath(dir, i, ".tracks"));
    copyFile(drive.ground_truth_path, drivePath(dir, i, "_poses.txt"));
  }
  writeTextFile((fs::path(dir) / kDrivesFile).string(), names);
  return gridInputsHash(dir);
}

std::string gridInputsHash(const std::string& dir) {
  std::string all = calibrationInputsHash((fs::path(dir) / kProblemDir).string());
  for (const char* file : {kReferenceFile, kBackEndFile, kDrivesFile})
    all += contentHash(readTextFile((fs::path(dir) / file).string()));
  // The odometry's mode is part of the key: a builtin result is never one of a command.
  const bool command = hasCommand(dir);
  all += command ? "command " : "builtin ";
  if (command)
    for (const char* file : {kCommandFile, kCommandOptionsFile})
      all += contentHash(readTextFile((fs::path(dir) / file).string()));
  const size_t drives = driveNames(dir).size();
  for (size_t i = 0; i < drives; ++i) {
    all += contentHash(readTextFile(drivePath(dir, i, command ? "_images.txt" : ".tracks")));
    all += contentHash(readTextFile(drivePath(dir, i, "_poses.txt")));
  }
  return contentHash(all);
}

GridInputs readGridInputs(const std::string& dir) {
  GridInputs inputs;
  inputs.problem = readCalibrationInputs((fs::path(dir) / kProblemDir).string());
  inputs.reference_path = (fs::path(dir) / kReferenceFile).string();
  readOptions((fs::path(dir) / kBackEndFile).string(), &inputs.back_end);
  const bool command = hasCommand(dir);
  if (command) {
    inputs.odometry_command = readTextFile((fs::path(dir) / kCommandFile).string());
    readOptions((fs::path(dir) / kCommandOptionsFile).string(), &inputs.command_options);
    inputs.work_dir = readTextFile((fs::path(dir) / kWorkDirFile).string());
  }
  const std::vector<std::string> names = driveNames(dir);
  for (size_t i = 0; i < names.size(); ++i) {
    GridDriveFiles drive{names[i], command ? "" : drivePath(dir, i, ".tracks"), drivePath(dir, i, "_poses.txt"), {}};
    if (command) drive.images = readImages(drivePath(dir, i, "_images.txt"));
    inputs.drives.push_back(drive);
  }
  return inputs;
}

std::shared_ptr<const OdometryCandidateEvaluator> loadGridEvaluator(const std::string& dir) {
  const GridInputs inputs = readGridInputs(dir);
  const StereoCalibration reference = readKittiCalibration(inputs.reference_path).stereo;
  std::vector<RefinementDrive> drives;
  std::vector<TrackSet> tracks;
  std::vector<CommandDrive> command_drives;
  for (const GridDriveFiles& files : inputs.drives) {
    drives.push_back({files.name, readPoseFile(files.ground_truth_path)});
    if (inputs.odometry_command.empty())
      tracks.push_back(readTrackFile(files.tracks_path));
    else
      command_drives.push_back({files.name, files.images});
  }
  std::shared_ptr<const CandidateOdometry> odometry;
  if (inputs.odometry_command.empty())
    odometry = std::make_shared<const TrackOdometry>(reference, std::move(tracks), inputs.back_end);
  else
    odometry = std::make_shared<const CommandOdometry>(OdometryCommand(inputs.odometry_command),
                                                       std::move(command_drives), inputs.work_dir,
                                                       inputs.command_options);
  return std::make_shared<const OdometryCandidateEvaluator>(inputs.problem, reference, std::move(drives),
                                                            std::move(odometry));
}

}  // namespace oneshot_calib::core
