#include "oneshot_calib/refinement/rectified_drive_cache.h"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/geometry/stereo_rectifier.h"
#include "oneshot_calib/io/encoded_image.h"
#include "oneshot_calib/refinement/candidate_cache.h"
#include "oneshot_calib/refinement/complete_folder.h"

namespace fs = std::filesystem;

namespace oneshot_calib::core {
namespace {

void appendNumbers(std::string* text, std::initializer_list<double> numbers) {
  char number[32];
  for (const double value : numbers) {
    std::snprintf(number, sizeof(number), "%.17g ", value);
    *text += number;
  }
}

void appendCamera(std::string* text, const CameraModel& c) {
  appendNumbers(text, {double(c.width_px), double(c.height_px), c.fx, c.fy, c.cx, c.cy, c.k1, c.k2, c.p1, c.p2, c.k3});
}

template <typename Matrix>
void appendMatrix(std::string* text, const Matrix& m) {
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c) appendNumbers(text, {m(r, c)});
}

void writeImage(const std::string& path, const cv::Mat& image) {
  bool written = false;
  try {
    // Fast PNG compression: the images are written once per candidate and drive.
    written = cv::imwrite(path, image, {cv::IMWRITE_PNG_COMPRESSION, 1});
  } catch (const cv::Exception&) {
  }
  if (!written) throw IoError(path + ": cannot write image");
}

}  // namespace

std::string calibrationHash(const StereoCalibration& calibration) {
  std::string text;
  appendCamera(&text, calibration.rig.left);
  appendCamera(&text, calibration.rig.right);
  appendMatrix(&text, calibration.rig.R_right_left);
  appendMatrix(&text, calibration.rig.t_right_left_m);
  const StereoRectification& r = calibration.rectification;
  appendNumbers(&text, {double(r.size_rect_px.width), double(r.size_rect_px.height)});
  appendMatrix(&text, r.R_rect_00);
  appendMatrix(&text, r.R_rect_01);
  appendMatrix(&text, r.P_rect_00);
  appendMatrix(&text, r.P_rect_01);
  return contentHash(text);
}

std::string RectifiedDriveCache::folder(const StereoCalibration& calibration, const DriveImagePaths& drive) const {
  if (drive.left.empty() || drive.left.size() != drive.right.size())
    throw InvalidInputError("a drive to rectify needs as many right images as left ones, at least one (" +
                            std::to_string(drive.left.size()) + " left, " + std::to_string(drive.right.size()) +
                            " right)");
  std::string key = calibrationHash(calibration);
  for (size_t i = 0; i < drive.left.size(); ++i) key += drive.left[i] + "\n" + drive.right[i] + "\n";
  return completeFolder((fs::path(dir_) / contentHash(key)).string(), [&](const std::string& temporary) {
    const StereoRectifier rectifier(calibration);
    cv::Mat left_rect, right_rect;
    for (const char* camera : {"image_0", "image_1"}) {
      std::error_code error;
      fs::create_directories(fs::path(temporary) / camera, error);
      if (error) throw IoError((fs::path(temporary) / camera).string() + ": cannot create directory");
    }
    for (size_t i = 0; i < drive.left.size(); ++i) {
      rectifier.rectify(readImageFile(drive.left[i]), readImageFile(drive.right[i]), &left_rect, &right_rect);
      char name[32];
      std::snprintf(name, sizeof(name), "%06zu.png", i);
      writeImage((fs::path(temporary) / "image_0" / name).string(), left_rect);
      writeImage((fs::path(temporary) / "image_1" / name).string(), right_rect);
    }
  });
}

}  // namespace oneshot_calib::core
