/// detect_boards IMAGE [--json OUT.json] [--annotated OUT.png] [detector options]
/// detect_boards IMAGE... --json-dir DIR [detector options]
///
/// Detects every checkerboard in an image file and writes the detections as JSON
/// (io/detection_json.h) to OUT.json or, without --json, to stdout; with --json-dir,
/// in each of several images, one JSON per image (DIR/<image name>.json), all with one
/// detector. No ROS master needed. Success also when no board is found (empty list and
/// a warning on stderr); an image that cannot be read is reported and skipped (exit
/// code 2 at the end).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "oneshot_calib/detection/process_malloc_policy.h"
#include "oneshot_calib/io/encoded_image.h"
#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/board_drawing.h"
#include "oneshot_calib/detection/detector_options_schema.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/detection_json.h"
#include "oneshot_calib/io/grey_image.h"
#include "support/command_line.h"
#include "support/image_sources.h"

using namespace oneshot_calib;

namespace {

/// More images than anyone passes on one command line.
constexpr int kMaxImages = 1 << 20;

tools::ToolUsage usage() {
  tools::ToolUsage usage("detect_boards IMAGE [--json OUT.json] [--annotated OUT.png] [detector options]\n"
                         "       detect_boards IMAGE... --json-dir DIR [detector options]",
                         "Detects every checkerboard in IMAGE (any format OpenCV reads; colour is converted to grey, "
                         "16-bit images stay 16-bit)\nand prints the detections as JSON; with --json-dir, in every "
                         "IMAGE with one detector, one JSON per image.");
  usage.positionals(1, kMaxImages)
      .option("json", "OUT.json", "write the JSON to OUT.json instead of stdout")
      .option("annotated", "OUT.png", "write the image with every board's grid, id and size drawn")
      .option("json-dir", "DIR",
              "one JSON per image, DIR/<image name without extension>.json, each with its own detect_ms")
      .options("detector options", core::DetectorOptions());
  return usage;
}

/// Throws UsageError if the images and the output options do not go together.
void checkOutputs(const tools::CommandLine& args) {
  const std::vector<std::string>& images = args.positionals();
  if (!args.has("json-dir")) {
    if (images.size() > 1) throw tools::UsageError("several images need --json-dir");
    return;
  }
  if (args.has("json") || args.has("annotated")) throw tools::UsageError("--json-dir goes without --json and --annotated");
  std::set<std::string> names;
  for (const std::string& image : images) {
    const std::string name = std::filesystem::path(image).stem().string();
    if (!names.insert(name).second)
      throw tools::UsageError("two images named '" + name + "': their JSON files would collide in " +
                              args.value("json-dir"));
  }
}

/// Detects the boards of one image and writes them where the arguments say.
void detectImage(const core::BoardDetector& detector, const std::string& image, const tools::CommandLine& args) {
  const cv::Mat grey = core::toGrey(core::readImageFile(image));
  core::ImageDetections detections;
  detections.image = image;
  detections.width_px = grey.cols;
  detections.height_px = grey.rows;
  const auto start = std::chrono::steady_clock::now();
  detections.boards = detector.detect(grey);
  detections.detect_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  if (args.has("json-dir")) {
    const std::filesystem::path name = std::filesystem::path(image).stem().string() + ".json";
    core::writeDetectionsJson((std::filesystem::path(args.value("json-dir")) / name).string(), detections);
  } else if (args.has("json")) {
    core::writeDetectionsJson(args.value("json"), detections);
  } else {
    std::cout << core::toJson(detections);
  }
  if (args.has("annotated")) tools::writeImageFile(args.value("annotated"), core::drawBoards(grey, detections.boards));
  if (detections.boards.empty()) std::fprintf(stderr, "detect_boards: warning: no board found in '%s'\n", image.c_str());
}

int run(const tools::CommandLine& args) {
  checkOutputs(args);
  core::DetectorOptions options;
  args.apply(&options);
  const core::BoardDetector detector(options);
  const std::vector<std::string>& images = args.positionals();
  if (images.size() == 1) {
    detectImage(detector, images.front(), args);
    return tools::kExitSuccess;
  }
  int status = tools::kExitSuccess;
  for (const std::string& image : images) {
    try {
      detectImage(detector, image, args);
    } catch (const core::IoError& e) {
      std::fprintf(stderr, "detect_boards: error: %s\n", e.what());
      status = tools::kExitUnreadable;
    }
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  core::applyProcessMallocPolicy();  // before the tool starts: detection/process_malloc_policy.h
  return tools::runTool(argc, argv, usage(), run);
}
