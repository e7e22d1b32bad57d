#pragma once
/// KITTI odometry benchmark's calib.txt for the grey cameras: the rectified
/// projection matrices P0 (left) and P1 (right), so odometry code that reads the
/// benchmark's files reads a new calibration directly.
#include <string>

#include "oneshot_calib/geometry/stereo_rectification.h"

namespace oneshot_calib::core {

/// Writes "P0: ..." (P_rect_00) and "P1: ..." (P_rect_01), 12 row-major numbers
/// each as "%.12e", like the benchmark's files. Throws IoError.
void writeKittiOdometryCalibration(const std::string& path, const StereoRectification& rectification);
/// Reads P0 and P1 of a calib.txt (other lines, e.g. P2, P3, Tr, are ignored) into
/// P_rect_00, P_rect_01; the file holds no image size (size_rect_px stays 0x0) and no
/// raw cameras. Throws IoError naming the file and the missing or malformed key.
StereoRectification readKittiOdometryCalibration(const std::string& path);

}  // namespace oneshot_calib::core
