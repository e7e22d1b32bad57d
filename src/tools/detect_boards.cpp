/// detect_boards IMAGE [--json OUT.json] [--annotated OUT.png]
///
/// Detects every checkerboard in an image file and writes the detections as JSON
/// (core/detection_json.h) to OUT.json or, without --json, to stdout. No ROS master
/// needed. Exit codes: 0 success (also when no board is found: empty list and a
/// warning on stderr), 1 bad arguments or an output that cannot be written,
/// 2 an input image that cannot be read.
#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/board_drawing.h"
#include "oneshot_calib/io/detection_json.h"
#include "oneshot_calib/errors.h"

namespace core = oneshot_calib::core;

namespace {

constexpr const char* kUsage =
    "usage: detect_boards IMAGE [--json OUT.json] [--annotated OUT.png]\n"
    "  Detects every checkerboard in IMAGE (any format OpenCV reads; colour is converted\n"
    "  to grey, 16-bit images stay 16-bit) and prints the detections as JSON.\n"
    "  --json OUT.json       write the JSON to OUT.json instead of stdout\n"
    "  --annotated OUT.png   write the image with every board's grid, id and size drawn\n"
    "exit codes: 0 ok (also when no board is found), 1 bad arguments or unwritable output,\n"
    "            2 unreadable input image\n";

struct Arguments {
  std::string image;
  std::string json;
  std::string annotated;
};

/// False (after printing why) if the command line is not valid.
bool parseArguments(int argc, char** argv, Arguments* args) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--json" || arg == "--annotated") {
      if (i + 1 >= argc) {
        std::cerr << "detect_boards: " << arg << " needs a file name\n";
        return false;
      }
      (arg == "--json" ? args->json : args->annotated) = argv[++i];
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "detect_boards: unknown option " << arg << "\n";
      return false;
    } else if (args->image.empty()) {
      args->image = arg;
    } else {
      std::cerr << "detect_boards: only one image, got '" << args->image << "' and '" << arg << "'\n";
      return false;
    }
  }
  if (args->image.empty()) std::cerr << "detect_boards: no image given\n";
  return !args->image.empty();
}

/// The image as grey (CV_8UC1, or CV_16UC1 for 16-bit files); empty if unreadable,
/// with the reason in *why.
cv::Mat readGrey(const std::string& path, std::string* why) {
  if (!std::ifstream(path)) {
    *why = "no such file or not readable";
    return cv::Mat();
  }
  cv::Mat grey;
  try {
    grey = cv::imread(path, cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
  } catch (const cv::Exception&) {
    grey.release();
  }
  if (grey.empty()) *why = "not an image OpenCV can decode";
  return grey;
}

void writeAnnotated(const std::string& path, const cv::Mat& grey, const std::vector<core::Board>& boards) {
  bool written = false;
  try {
    written = cv::imwrite(path, core::drawBoards(grey, boards));
  } catch (const cv::Exception& e) {
    throw core::IoError("cannot write annotated image '" + path + "': " + e.msg);
  }
  if (!written) throw core::IoError("cannot write annotated image '" + path + "'");
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  if (!parseArguments(argc, argv, &args)) {
    std::cerr << kUsage;
    return 1;
  }
  std::string why;
  const cv::Mat grey = readGrey(args.image, &why);
  if (grey.empty()) {
    std::cerr << "detect_boards: cannot read image '" << args.image << "': " << why << "\n";
    return 2;
  }

  core::ImageDetections detections;
  detections.image = args.image;
  detections.width_px = grey.cols;
  detections.height_px = grey.rows;
  try {
    const core::BoardDetector detector;
    const auto start = std::chrono::steady_clock::now();
    detections.boards = detector.detect(grey);
    detections.detect_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    if (args.json.empty()) {
      std::cout << core::toJson(detections);
    } else {
      core::writeDetectionsJson(args.json, detections);
    }
    if (!args.annotated.empty()) writeAnnotated(args.annotated, grey, detections.boards);
  } catch (const core::Error& e) {
    std::cerr << "detect_boards: " << e.what() << "\n";
    return 1;
  } catch (const cv::Exception& e) {
    std::cerr << "detect_boards: " << args.image << ": " << e.what() << "\n";
    return 1;
  }
  if (detections.boards.empty()) std::cerr << "detect_boards: warning: no board found in '" << args.image << "'\n";
  return 0;
}
