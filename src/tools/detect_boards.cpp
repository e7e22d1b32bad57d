/// detect_boards IMAGE [--json OUT.json] [--annotated OUT.png] [detector options]
///
/// Detects every checkerboard in an image file and writes the detections as JSON
/// (io/detection_json.h) to OUT.json or, without --json, to stdout. No ROS master
/// needed. Success also when no board is found (empty list and a warning on stderr).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>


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

tools::ToolUsage usage() {
  tools::ToolUsage usage("detect_boards IMAGE [--json OUT.json] [--annotated OUT.png] [detector options]",
                         "Detects every checkerboard in IMAGE (any format OpenCV reads; colour is converted to grey, "
                         "16-bit images stay 16-bit)\nand prints the detections as JSON.");
  usage.positionals(1, 1)
      .option("json", "OUT.json", "write the JSON to OUT.json instead of stdout")
      .option("annotated", "OUT.png", "write the image with every board's grid, id and size drawn")
      .options("detector options", core::DetectorOptions());
  return usage;
}

int run(const tools::CommandLine& args) {
  core::DetectorOptions options;
  args.apply(&options);
  const core::BoardDetector detector(options);
  const std::string& image = args.positionals().front();
  const cv::Mat grey = core::toGrey(tools::readImageFile(image));

  core::ImageDetections detections;
  detections.image = image;
  detections.width_px = grey.cols;
  detections.height_px = grey.rows;
  const auto start = std::chrono::steady_clock::now();
  detections.boards = detector.detect(grey);
  detections.detect_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  if (args.has("json")) {
    core::writeDetectionsJson(args.value("json"), detections);
  } else {
    std::cout << core::toJson(detections);
  }
  if (args.has("annotated")) tools::writeImageFile(args.value("annotated"), core::drawBoards(grey, detections.boards));
  if (detections.boards.empty()) std::fprintf(stderr, "detect_boards: warning: no board found in '%s'\n", image.c_str());
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
