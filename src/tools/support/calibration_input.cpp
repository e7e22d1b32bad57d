#include "calibration_input.h"

#include <cstdio>
#include <map>

#include "oneshot_calib/detection/detector_options_schema.h"
#include "oneshot_calib/geometry/multi_camera_calibration.h"
#include "oneshot_calib/io/board_catalogue_yaml.h"
#include "oneshot_calib/io/detection_json.h"
#include "oneshot_calib/io/encoded_image.h"
#include "oneshot_calib/io/grey_image.h"
#include "image_sources.h"
#include "stereo_bag.h"

namespace oneshot_calib::tools {
namespace {

/// The boards of one image pair (right empty in mono mode).
core::CalibrationFrame detectFrame(const core::BoardDetector& detector, const cv::Mat& left, const cv::Mat& right) {
  core::CalibrationFrame frame;
  frame.left_size_px = left.size();
  frame.left = detector.detect(left);
  if (!right.empty()) {
    frame.right_size_px = right.size();
    frame.right = detector.detect(right);
  }
  return frame;
}

/// --detections LEFT.json[,RIGHT.json] as one frame.
core::CalibrationFrame detectionsFrame(const std::string& list, bool* stereo) {
  const size_t comma = list.find(',');
  *stereo = comma != std::string::npos;
  const core::ImageDetections left = core::readDetectionsJson(list.substr(0, comma));
  core::CalibrationFrame frame;
  frame.left_size_px = {left.width_px, left.height_px};
  frame.left = left.boards;
  if (*stereo) {
    const core::ImageDetections right = core::readDetectionsJson(list.substr(comma + 1));
    frame.right_size_px = {right.width_px, right.height_px};
    frame.right = right.boards;
  }
  return frame;
}

/// The images of --camera NN=IMAGE by camera number: 00, 01, ... without gaps.
std::vector<std::string> cameraImages(const CommandLine& args) {
  std::map<int, std::string> images;
  for (const std::string& text : args.values("camera")) {
    const size_t equals = text.find('=');
    const std::string number = text.substr(0, equals);
    if (equals == std::string::npos || equals + 1 == text.size() || number.empty() || number.size() > 2 ||
        number.find_first_not_of("0123456789") != std::string::npos)
      throw UsageError("--camera " + text + ": give NN=IMAGE, NN the KITTI camera number (00, 01, 02, 03)");
    if (!images.emplace(std::stoi(number), text.substr(equals + 1)).second)
      throw UsageError("--camera " + number + " given twice");
  }
  std::vector<std::string> ordered;
  for (const auto& [camera, path] : images) {
    if (camera != static_cast<int>(ordered.size()))
      throw UsageError("--camera " + core::kittiCameraNumber(static_cast<int>(ordered.size())) +
                       " is missing: give cameras 00, 01, ... without gaps (00 the reference)");
    ordered.push_back(path);
  }
  return ordered;
}

/// The boards of one image per camera.
core::MultiCameraFrame detectCameras(const core::BoardDetector& detector, const std::vector<std::string>& paths) {
  core::MultiCameraFrame frame;
  for (const std::string& path : paths) {
    const cv::Mat grey = core::toGrey(core::readImageFile(path));
    frame.sizes_px.push_back(grey.size());
    frame.boards.push_back(detector.detect(grey));
  }
  return frame;
}

/// Cameras of a KITTI raw drive (at most KITTI's four).
constexpr int kKittiCameras = 4;

}  // namespace

ToolUsage& addCalibrationInputOptions(ToolUsage& usage) {
  return usage.option("left", "L.png", "left image (alone: the left camera only)")
      .option("right", "R.png", "right image of the pair")
      .repeatable("camera", "NN=IMAGE",
                  "image of KITTI camera NN, 00 the reference, 00, 01, ... without gaps; more than two: one "
                  "N-camera solve (00 and 01 alone: --left, --right)")
      .option("kitti-raw", "DRIVE_DIR",
              "image_00/data/*.png with image_01/data/*.png (and image_02, image_03 when present: four cameras), "
              "paired by index")
      .option("bag", "FILE", "sensor_msgs/Image pairs of the same header stamp, read with the rosbag API")
      .option("left-topic", "T", "left image topic of --bag")
      .option("right-topic", "T", "right image topic of --bag (without it: the left camera only)")
      .option("detections", "LEFT.json[,RIGHT.json]", "detect_boards' JSON of the left (and right) image")
      .option("boards", "FILE.yaml",
              "board catalogue: the square of each board by its grid, for boards of several squares; excludes "
              "--square (docs/calibration.md)")
      .options("detector options", core::DetectorOptions());
}

core::BoardCatalogue readBoardCatalogueOption(const CommandLine& args) {
  if (!args.has("boards")) return {};
  if (args.gives("square_m")) throw UsageError("give --boards or --square (--square_m), not both");
  return core::readBoardCatalogue(args.value("boards"));
}

std::vector<core::CalibrationFrame> readCalibrationFrames(const CommandLine& args, bool* stereo) {
  const int sources =
      args.has("left") + args.has("camera") + args.has("kitti-raw") + args.has("bag") + args.has("detections");
  if (sources != 1) throw UsageError("give exactly one of --left, --camera, --kitti-raw, --bag and --detections");
  if (args.has("right") && !args.has("left")) throw UsageError("--right needs --left");
  if ((args.has("left-topic") || args.has("right-topic")) && !args.has("bag")) {
    throw UsageError("--left-topic and --right-topic need --bag");
  }
  if (args.has("detections")) return {detectionsFrame(args.value("detections"), stereo)};
  core::DetectorOptions detector_options;
  args.apply(&detector_options);
  const core::BoardDetector detector(detector_options);
  std::vector<core::CalibrationFrame> frames;
  if (args.has("left") || args.has("camera")) {
    const std::vector<std::string> paths =
        args.has("camera") ? cameraImages(args)
                           : std::vector<std::string>{args.value("left"), args.valueOr("right", "")};
    if (paths.size() > 2) throw UsageError("more than two --camera: this input takes cameras 00 and 01 only");
    *stereo = paths.size() == 2 && !paths[1].empty();
    const cv::Mat left = core::toGrey(core::readImageFile(paths[0]));
    const cv::Mat right = *stereo ? core::toGrey(core::readImageFile(paths[1])) : cv::Mat();
    frames.push_back(detectFrame(detector, left, right));
  } else if (args.has("kitti-raw")) {
    *stereo = true;
    for (const ImagePairPaths& pair : kittiRawPairs(args.value("kitti-raw"))) {
      frames.push_back(detectFrame(detector, core::toGrey(core::readImageFile(pair.left)),
                                   core::toGrey(core::readImageFile(pair.right))));
    }
  } else {
    *stereo = args.has("right-topic");
    const BagImages images = readBagImages(args.value("bag"), args.value("left-topic"), args.valueOr("right-topic", ""));
    if (images.unpaired > 0) {
      std::fprintf(stderr, "warning: %d bag images have no partner of the same stamp and are skipped\n",
                   images.unpaired);
    }
    for (size_t i = 0; i < images.left.size(); ++i) {
      frames.push_back(detectFrame(detector, images.left[i], *stereo ? images.right[i] : cv::Mat()));
    }
  }
  return frames;
}

std::optional<std::vector<core::MultiCameraFrame>> readMultiCameraFrames(const CommandLine& args) {
  std::vector<std::vector<std::string>> paths;
  if (args.has("camera") && args.values("camera").size() > 2)
    paths.push_back(cameraImages(args));
  else if (args.has("kitti-raw") && !args.has("left") && !args.has("camera"))
    paths = kittiRawFrames(args.value("kitti-raw"), kKittiCameras);
  if (paths.empty() || paths.front().size() <= 2) return std::nullopt;
  if (args.has("left") || args.has("bag") || args.has("detections") || (args.has("camera") && args.has("kitti-raw")))
    throw UsageError("give exactly one of --left, --camera, --kitti-raw, --bag and --detections");
  core::DetectorOptions detector_options;
  args.apply(&detector_options);
  const core::BoardDetector detector(detector_options);
  std::vector<core::MultiCameraFrame> frames;
  for (const std::vector<std::string>& frame : paths) frames.push_back(detectCameras(detector, frame));
  return frames;
}

std::string multiCameraBoardCountLine(const std::vector<core::MultiCameraFrame>& frames) {
  std::vector<size_t> counts(frames.front().boards.size(), 0);
  for (const core::MultiCameraFrame& frame : frames)
    for (size_t k = 0; k < counts.size(); ++k) counts[k] += frame.boards[k].size();
  std::string line = std::to_string(frames.size()) + " frame(s): boards of camera";
  for (size_t k = 0; k < counts.size(); ++k)
    line += (k == 0 ? " " : ", ") + core::kittiCameraNumber(static_cast<int>(k)) + ": " + std::to_string(counts[k]);
  return line + "\n";
}

std::string boardCountLine(const std::vector<core::CalibrationFrame>& frames, bool stereo) {
  size_t left_boards = 0, right_boards = 0;
  for (const core::CalibrationFrame& frame : frames) {
    left_boards += frame.left.size();
    right_boards += frame.right.size();
  }
  std::string line = std::to_string(frames.size()) + " frame(s): " + std::to_string(left_boards) + " left boards";
  if (stereo) line += ", " + std::to_string(right_boards) + " right boards";
  return line + "\n";
}

}  // namespace oneshot_calib::tools
