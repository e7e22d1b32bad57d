/// detect_boards IMAGE [--json OUT.json] [--annotated OUT.png] [--num-threads N]
/// detect_boards IMAGE... --json-dir DIR [--num-threads N]
///
/// Detects every checkerboard in an image file and writes the detections as JSON
/// (core/detection_json.h) to OUT.json or, without --json, to stdout; with --json-dir,
/// in each of several images, one JSON per image (DIR/<image name>.json), all with
/// one detector. No ROS master needed. Exit codes: 0 success (also when no board is
/// found: empty list and a warning on stderr), 1 bad arguments or an output that
/// cannot be written, 2 an input image that cannot be read (the other images are
/// still processed).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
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
    "usage: detect_boards IMAGE [--json OUT.json] [--annotated OUT.png] [--num-threads N]\n"
    "       detect_boards IMAGE... --json-dir DIR [--num-threads N]\n"
    "  Detects every checkerboard in IMAGE (any format OpenCV reads; colour is converted\n"
    "  to grey, 16-bit images stay 16-bit) and prints the detections as JSON.\n"
    "  --json OUT.json       write the JSON to OUT.json instead of stdout\n"
    "  --annotated OUT.png   write the image with every board's grid, id and size drawn\n"
    "  --json-dir DIR        one JSON per image, DIR/<image name without extension>.json,\n"
    "                        each with its own detect_ms (one detector for all images)\n"
    "  --num-threads N       threads refining corners (default 0: one per core)\n"
    "exit codes: 0 ok (also when no board is found), 1 bad arguments or unwritable output,\n"
    "            2 unreadable input image\n";

struct Arguments {
  std::vector<std::string> images;
  std::string json;
  std::string annotated;
  std::string json_dir;
  int num_threads = 0;
};

/// False (after printing why) if the command line is not valid.
bool parseArguments(int argc, char** argv, Arguments* args) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--json" || arg == "--annotated" || arg == "--json-dir" || arg == "--num-threads") {
      if (i + 1 >= argc) {
        std::cerr << "detect_boards: " << arg << " needs a value\n";
        return false;
      }
      const std::string value = argv[++i];
      if (arg == "--num-threads") {
        try {
          size_t used = 0;
          args->num_threads = std::stoi(value, &used);
          if (used != value.size() || args->num_threads < 0) throw std::invalid_argument(value);
        } catch (const std::exception&) {
          std::cerr << "detect_boards: --num-threads needs a number >= 0, got '" << value << "'\n";
          return false;
        }
      } else {
        (arg == "--json" ? args->json : arg == "--annotated" ? args->annotated : args->json_dir) = value;
      }
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "detect_boards: unknown option " << arg << "\n";
      return false;
    } else {
      args->images.push_back(arg);
    }
  }
  if (args->images.empty()) {
    std::cerr << "detect_boards: no image given\n";
    return false;
  }
  if (!args->json_dir.empty() && (!args->json.empty() || !args->annotated.empty())) {
    std::cerr << "detect_boards: --json-dir goes without --json and --annotated\n";
    return false;
  }
  if (args->json_dir.empty() && args->images.size() > 1) {
    std::cerr << "detect_boards: several images need --json-dir, got '" << args->images[0] << "' and '"
              << args->images[1] << "'\n";
    return false;
  }
  std::set<std::string> names;
  for (const std::string& image : args->images) {
    if (!args->json_dir.empty() && !names.insert(std::filesystem::path(image).stem().string()).second) {
      std::cerr << "detect_boards: two images named '" << std::filesystem::path(image).stem().string()
                << "': their JSON files would collide in " << args->json_dir << "\n";
      return false;
    }
  }
  return true;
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

/// Detects the boards of one image and writes them where the arguments say; 2 if the
/// image cannot be read, 1 if an output cannot be written, else 0.
int detectImage(const core::BoardDetector& detector, const std::string& image, const Arguments& args) {
  std::string why;
  const cv::Mat grey = readGrey(image, &why);
  if (grey.empty()) {
    std::cerr << "detect_boards: cannot read image '" << image << "': " << why << "\n";
    return 2;
  }
  core::ImageDetections detections;
  detections.image = image;
  detections.width_px = grey.cols;
  detections.height_px = grey.rows;
  try {
    const auto start = std::chrono::steady_clock::now();
    detections.boards = detector.detect(grey);
    detections.detect_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!args.json_dir.empty()) {
      const std::filesystem::path name = std::filesystem::path(image).stem().string() + ".json";
      core::writeDetectionsJson((std::filesystem::path(args.json_dir) / name).string(), detections);
    } else if (args.json.empty()) {
      std::cout << core::toJson(detections);
    } else {
      core::writeDetectionsJson(args.json, detections);
    }
    if (!args.annotated.empty()) writeAnnotated(args.annotated, grey, detections.boards);
  } catch (const core::Error& e) {
    std::cerr << "detect_boards: " << e.what() << "\n";
    return 1;
  } catch (const cv::Exception& e) {
    std::cerr << "detect_boards: " << image << ": " << e.what() << "\n";
    return 1;
  }
  if (detections.boards.empty()) std::cerr << "detect_boards: warning: no board found in '" << image << "'\n";
  return 0;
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
  core::DetectorOptions options;
  options.num_threads = args.num_threads;
  const core::BoardDetector detector(options);
  int status = 0;
  for (const std::string& image : args.images) {
    const int result = detectImage(detector, image, args);
    if (result == 1) return 1;
    status = std::max(status, result);
  }
  return status;
}
