#pragma once
/// Calibrations shared by the rectification tests.
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/geometry/stereo_calibration.h"

namespace oneshot_calib::core::test {

/// KITTI's 2011_09_26 grey rig, R_right_left made exactly orthonormal (the printed digits
/// leave it ~1e-7 off).
inline StereoRig kittiRig() {
  StereoRig rig = StereoRig::kitti_2011_09_26();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(rig.R_right_left, Eigen::ComputeFullU | Eigen::ComputeFullV);
  rig.R_right_left = svd.matrixU() * svd.matrixV().transpose();
  return rig;
}

/// That rig with our own rectification at KITTI's 1242x375.
inline StereoCalibration kittiRigCalibration() {
  StereoCalibration calibration;
  calibration.rig = kittiRig();
  calibration.rectification = computeRectification(calibration.rig);
  return calibration;
}

/// kittiRigCalibration as the content of a calib_cam_to_cam.txt.
inline KittiCalibration kittiRigCalibrationFile() {
  KittiCalibration file;
  file.calib_time = "09-Jan-2012 13:57:47";
  file.stereo = kittiRigCalibration();
  return file;
}

/// The same rig as another calibration would see it: other intrinsics, a slightly
/// turned right camera, a longer baseline.
inline StereoCalibration perturbedKittiCalibration() {
  StereoCalibration calibration = kittiRigCalibration();
  StereoRig& rig = calibration.rig;
  rig.left.fx += 4.0;
  rig.left.cx -= 3.0;
  rig.left.k1 += 0.01;
  rig.right.fy -= 2.0;
  rig.right.cy += 2.5;
  rig.right.p2 += 5e-4;
  rig.R_right_left =
      Eigen::AngleAxisd(0.004, Eigen::Vector3d(0.2, 1.0, -0.3).normalized()).toRotationMatrix() * rig.R_right_left;
  rig.t_right_left_m.x() -= 0.004;
  calibration.rectification = computeRectification(rig);
  return calibration;
}

/// A per-process file name in gtest's temporary folder.
inline std::string temporaryPath(const std::string& name) {
  return testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name;
}

inline std::string sharedKittiCalibrationPath() {
  return std::string(ONESHOT_SHARED_DATA_DIR) + "/kitti_2011_09_26_calib_cam_to_cam.txt";
}

}  // namespace oneshot_calib::core::test
