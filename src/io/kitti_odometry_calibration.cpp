#include "oneshot_calib/io/kitti_odometry_calibration.h"

#include <cstdio>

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

}  // namespace

void writeKittiOdometryCalibration(const std::string& path, const StereoRectification& rectification) {
  writeTextFile(path, [&](std::FILE* out) {
    writeProjection(out, "P0", rectification.P_rect_00);
    writeProjection(out, "P1", rectification.P_rect_01);
  });
}

}  // namespace oneshot_calib::core
