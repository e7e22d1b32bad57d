#include "oneshot_calib/refinement/calibration_inputs.h"

#include <cstdio>
#include <filesystem>
#include <map>

#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/detection_json.h"
#include "oneshot_calib/io/text_file.h"
#include "oneshot_calib/refinement/candidate_cache.h"

namespace fs = std::filesystem;

namespace oneshot_calib::core {
namespace {

constexpr const char* kProblemFile = "problem.yaml";

std::string detectionsName(size_t frame, const char* camera) {
  char name[64];
  std::snprintf(name, sizeof(name), "frame_%03zu_%s.json", frame, camera);
  return name;
}

/// The files of the folder in the order the hash reads them.
std::vector<std::string> inputFiles(const std::string& dir, size_t frames, bool stereo) {
  std::vector<std::string> files = {(fs::path(dir) / kProblemFile).string()};
  for (size_t i = 0; i < frames; ++i) {
    files.push_back((fs::path(dir) / detectionsName(i, "left")).string());
    if (stereo) files.push_back((fs::path(dir) / detectionsName(i, "right")).string());
  }
  return files;
}

ImageDetections detections(const std::string& name, const cv::Size& size, const std::vector<Board>& boards) {
  ImageDetections d;
  d.image = name;
  d.width_px = size.width;
  d.height_px = size.height;
  d.boards = boards;
  return d;
}

std::string hashOf(const std::vector<std::string>& files) {
  std::string all;
  for (const std::string& file : files) all += contentHash(readTextFile(file));
  return contentHash(all);
}

}  // namespace

std::string writeCalibrationInputs(const std::string& dir, const CalibrationProblem& problem) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) throw IoError(dir + ": cannot create directory");
  std::string yaml = "stereo: " + optionText(problem.stereo) + "\nframes: " + std::to_string(problem.frames.size()) +
                     "\n";
  forEachOption(problem.options, [&](const OptionSpec& spec, const auto& field) {
    yaml += std::string(spec.name) + ": \"" + optionValueText(spec, field) + "\"\n";
  });
  writeTextFile((fs::path(dir) / kProblemFile).string(), yaml);
  for (size_t i = 0; i < problem.frames.size(); ++i) {
    const CalibrationFrame& frame = problem.frames[i];
    writeDetectionsJson((fs::path(dir) / detectionsName(i, "left")).string(),
                        detections(detectionsName(i, "left"), frame.left_size_px, frame.left));
    if (problem.stereo)
      writeDetectionsJson((fs::path(dir) / detectionsName(i, "right")).string(),
                          detections(detectionsName(i, "right"), frame.right_size_px, frame.right));
  }
  return hashOf(inputFiles(dir, problem.frames.size(), problem.stereo));
}

std::string calibrationInputsHash(const std::string& dir) {
  const CalibrationProblem problem = readCalibrationInputs(dir);
  return hashOf(inputFiles(dir, problem.frames.size(), problem.stereo));
}

CalibrationProblem readCalibrationInputs(const std::string& dir) {
  const std::string path = (fs::path(dir) / kProblemFile).string();
  std::map<std::string, std::string> values = readOptionFile(path);
  CalibrationProblem problem;
  int frames = 0;
  if (!parseOptionText(values["stereo"], &problem.stereo) || !parseOptionText(values["frames"], &frames) ||
      frames < 1)
    throw IoError(path + ": needs stereo: true|false and frames: N (at least 1)");
  try {
    setOptions(problem.options, values);
  } catch (const InvalidInputError& e) {
    throw IoError(path + ": " + e.what());
  }
  for (int i = 0; i < frames; ++i) {
    CalibrationFrame frame;
    const ImageDetections left = readDetectionsJson((fs::path(dir) / detectionsName(i, "left")).string());
    frame.left_size_px = {left.width_px, left.height_px};
    frame.left = left.boards;
    if (problem.stereo) {
      const ImageDetections right = readDetectionsJson((fs::path(dir) / detectionsName(i, "right")).string());
      frame.right_size_px = {right.width_px, right.height_px};
      frame.right = right.boards;
    }
    problem.frames.push_back(frame);
  }
  return problem;
}

}  // namespace oneshot_calib::core
