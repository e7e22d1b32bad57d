#include "oneshot_calib/io/kitti_odometry_calibration.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/text_file.h"

namespace oneshot_calib::core {
namespace {

void writeProjection(std::FILE* out, const char* key, const Eigen::Matrix<double, 3, 4>& P) {
  std::fprintf(out, "%s:", key);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) std::fprintf(out, " %.12e", P(r, c));
  }
  std::fprintf(out, "\n");
}

/// The 12 numbers of the line "KEY: ..." of the file's lines.
Eigen::Matrix<double, 3, 4> projection(const std::map<std::string, std::string>& lines, const std::string& key,
                                       const std::string& path) {
  const auto it = lines.find(key);
  if (it == lines.end()) throw IoError(path + ": no " + key + " line");
  std::istringstream in(it->second);
  Eigen::Matrix<double, 3, 4> P;
  for (int i = 0; i < 12; ++i) {
    if (!(in >> P(i / 4, i % 4)) || !std::isfinite(P(i / 4, i % 4))) {
      throw IoError(path + ": " + key + " does not hold 12 numbers");
    }
  }
  std::string extra;
  if (in >> extra) throw IoError(path + ": " + key + " holds more than 12 numbers");
  return P;
}

}  // namespace

StereoRectification readKittiOdometryCalibration(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw IoError(path + ": cannot open");
  std::map<std::string, std::string> lines;
  for (std::string line; std::getline(file, line);) {
    const size_t colon = line.find(':');
    if (colon != std::string::npos) lines[line.substr(0, colon)] = line.substr(colon + 1);
  }
  StereoRectification rectification;
  rectification.size_rect_px = cv::Size(0, 0);
  rectification.P_rect_00 = projection(lines, "P0", path);
  rectification.P_rect_01 = projection(lines, "P1", path);
  return rectification;
}

void writeKittiOdometryCalibration(const std::string& path, const StereoRectification& rectification) {
  writeTextFile(path, [&](std::FILE* out) {
    writeProjection(out, "P0", rectification.P_rect_00);
    writeProjection(out, "P1", rectification.P_rect_01);
  });
}

}  // namespace oneshot_calib::core
