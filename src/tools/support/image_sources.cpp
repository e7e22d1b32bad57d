#include "image_sources.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "oneshot_calib/errors.h"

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

std::vector<ImagePairPaths> kittiRawPairs(const std::string& drive_dir) {
  const fs::path left_dir = fs::path(drive_dir) / "image_00" / "data";
  const fs::path right_dir = fs::path(drive_dir) / "image_01" / "data";
  const std::vector<std::string> left = pngNames(left_dir.string());
  const std::vector<std::string> right = pngNames(right_dir.string());
  if (left.size() != right.size()) {
    throw core::IoError(drive_dir + ": image_00/data holds " + std::to_string(left.size()) + " images, image_01/data " +
                        std::to_string(right.size()));
  }
  return pairByIndex(left_dir, left, right_dir, right);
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
