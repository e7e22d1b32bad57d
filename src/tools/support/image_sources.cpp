#include "image_sources.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/geometry/multi_camera_calibration.h"

namespace fs = std::filesystem;

namespace oneshot_calib::tools {
void makeDirectories(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) throw core::IoError(dir + ": cannot create directory");
}

void writeImageFile(const std::string& path, const cv::Mat& image) {
  bool written = false;
  try {
    written = cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) throw core::IoError(path + ": cannot write image");
}

std::vector<std::string> pngNames(const std::string& dir) {
  if (!fs::is_directory(dir)) throw core::IoError(dir + ": no such directory");
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".png") names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) throw core::IoError(dir + ": no .png images");
  return names;
}

namespace {

std::vector<ImagePairPaths> pairByIndex(const fs::path& left_dir, const std::vector<std::string>& left,
                                        const fs::path& right_dir, const std::vector<std::string>& right) {
  std::vector<ImagePairPaths> pairs;
  for (size_t i = 0; i < left.size(); ++i) {
    pairs.push_back({(left_dir / left[i]).string(), (right_dir / right[i]).string()});
  }
  return pairs;
}

}  // namespace

std::vector<std::vector<std::string>> kittiRawFrames(const std::string& drive_dir, int max_cameras) {
  std::vector<std::vector<std::string>> frames;
  for (int k = 0; k < max_cameras; ++k) {
    const std::string folder = "image_" + core::kittiCameraNumber(k);
    const fs::path dir = fs::path(drive_dir) / folder / "data";
    if (k >= 2 && !fs::is_directory(dir)) break;
    const std::vector<std::string> names = pngNames(dir.string());
    if (k > 0 && names.size() != frames.size()) {
      throw core::IoError(drive_dir + ": image_00/data holds " + std::to_string(frames.size()) + " images, " + folder +
                          "/data " + std::to_string(names.size()));
    }
    frames.resize(names.size());
    for (size_t i = 0; i < names.size(); ++i) frames[i].push_back((dir / names[i]).string());
  }
  return frames;
}

std::vector<ImagePairPaths> kittiRawPairs(const std::string& drive_dir) {
  std::vector<ImagePairPaths> pairs;
  for (const std::vector<std::string>& frame : kittiRawFrames(drive_dir, 2)) pairs.push_back({frame[0], frame[1]});
  return pairs;
}

std::vector<ImagePairPaths> numberedFramePairs(const std::string& left_dir, const std::string& right_dir) {
  const std::vector<std::string> left = pngNames(left_dir);
  const std::vector<std::string> right = pngNames(right_dir);
  if (left.size() != right.size()) {
    throw core::IoError(left_dir + " holds " + std::to_string(left.size()) + " images, " + right_dir + " " +
                        std::to_string(right.size()));
  }
  long previous = -1;
  for (size_t i = 0; i < left.size(); ++i) {
    if (left[i] != right[i]) throw core::IoError(right_dir + ": no " + left[i] + " to pair with " + left_dir + "'s");
    const std::string stem = fs::path(left[i]).stem().string();
    if (stem.empty() || stem.find_first_not_of("0123456789") != std::string::npos) {
      throw core::IoError(left_dir + "/" + left[i] + ": not a frame number");
    }
    const long number = std::stol(stem);
    if (previous >= 0 && number != previous + 1) {
      throw core::IoError(left_dir + ": " + left[i] + " follows " + left[i - 1] + ", a gap in the frame numbers");
    }
    previous = number;
  }
  return pairByIndex(left_dir, left, right_dir, right);
}

}  // namespace oneshot_calib::tools
