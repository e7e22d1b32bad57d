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

namespace fs = std::filesystem;

namespace oneshot_calib::core {
namespace {

constexpr const char* kProblemDir = "problem";
constexpr const char* kReferenceFile = "reference_calib_cam_to_cam.txt";
constexpr const char* kBackEndFile = "back_end.yaml";
constexpr const char* kDrivesFile = "drives.txt";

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

}  // namespace

std::string writeGridInputs(const std::string& dir, const GridInputs& inputs) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) throw IoError(dir + ": cannot create directory");
  writeCalibrationInputs((fs::path(dir) / kProblemDir).string(), inputs.problem);
  copyFile(inputs.reference_path, (fs::path(dir) / kReferenceFile).string());
  std::string yaml;
  forEachOption(inputs.back_end, [&](const OptionSpec& spec, const auto& field) {
    yaml += std::string(spec.name) + ": \"" + optionValueText(spec, field) + "\"\n";
  });
  writeTextFile((fs::path(dir) / kBackEndFile).string(), yaml);
  std::string names;
  for (size_t i = 0; i < inputs.drives.size(); ++i) {
    const GridDriveFiles& drive = inputs.drives[i];
    if (drive.name.empty() || drive.name.find_first_of("\r\n") != std::string::npos)
      throw InvalidInputError("drive name '" + drive.name + "' is empty or holds a line break");
    names += drive.name + "\n";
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
  const size_t drives = driveNames(dir).size();
  for (size_t i = 0; i < drives; ++i) {
    all += contentHash(readTextFile(drivePath(dir, i, ".tracks")));
    all += contentHash(readTextFile(drivePath(dir, i, "_poses.txt")));
  }
  return contentHash(all);
}

GridInputs readGridInputs(const std::string& dir) {
  GridInputs inputs;
  inputs.problem = readCalibrationInputs((fs::path(dir) / kProblemDir).string());
  inputs.reference_path = (fs::path(dir) / kReferenceFile).string();
  const std::string back_end = (fs::path(dir) / kBackEndFile).string();
  try {
    setOptions(inputs.back_end, readOptionFile(back_end));
  } catch (const InvalidInputError& e) {
    throw IoError(back_end + ": " + e.what());
  }
  const std::vector<std::string> names = driveNames(dir);
  for (size_t i = 0; i < names.size(); ++i)
    inputs.drives.push_back({names[i], drivePath(dir, i, ".tracks"), drivePath(dir, i, "_poses.txt")});
  return inputs;
}

std::shared_ptr<const OdometryCandidateEvaluator> loadGridEvaluator(const std::string& dir) {
  const GridInputs inputs = readGridInputs(dir);
  std::vector<RefinementDrive> drives;
  for (const GridDriveFiles& files : inputs.drives)
    drives.push_back({files.name, readTrackFile(files.tracks_path), readPoseFile(files.ground_truth_path)});
  return std::make_shared<const OdometryCandidateEvaluator>(
      inputs.problem, readKittiCalibration(inputs.reference_path).stereo, std::move(drives), inputs.back_end);
}

}  // namespace oneshot_calib::core
