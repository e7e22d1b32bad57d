#include "oneshot_calib/evaluation/vertical_disparity.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/scene_layout.h"

namespace oneshot_calib::core {
namespace {

StereoCalibration calibrationOf(const StereoRig& rig) {
  StereoCalibration calibration;
  calibration.rig = rig;
  calibration.rectification = computeRectification(rig);
  return calibration;
}

VerticalDisparity measure(const GroundTruth& truth, const StereoCalibration& calibration) {
  return measureVerticalDisparity(truth, RectifiedCamera::fromCalibration(calibration, CameraId::kLeft),
                                  RectifiedCamera::fromCalibration(calibration, CameraId::kRight));
}

TEST(VerticalDisparity, TrueCalibrationAlignsTheRows) {
  const GroundTruth truth = makeGroundTruth(makeKittiLikeScene(), RenderOptions());
  const VerticalDisparity disparity = measure(truth, calibrationOf(truth.scene.rig));
  EXPECT_GT(disparity.corners, 300);
  // Not 0: KITTI's printed R_01 is ~1e-7 from a rotation.
  EXPECT_LT(disparity.max_abs_px, 1e-4);
}

TEST(VerticalDisparity, RightCameraTurnedAboutTheBaselineShiftsTheRows) {
  const GroundTruth truth = makeGroundTruth(makeKittiLikeScene(), RenderOptions());
  StereoRig believed = truth.scene.rig;
  // 0.01 deg about the x axis moves the right image's rows by about fy * 1.75e-4 = 0.17 px.
  const double angle_rad = 0.01 * M_PI / 180.0;
  believed.R_right_left =
      Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitX()).toRotationMatrix() * believed.R_right_left;
  const VerticalDisparity disparity = measure(truth, calibrationOf(believed));
  const double expected_px = believed.left.fy * angle_rad;
  EXPECT_NEAR(std::abs(disparity.mean_px), expected_px, 0.3 * expected_px);
  EXPECT_GE(disparity.max_abs_px, disparity.rms_px);
  EXPECT_GE(disparity.rms_px, std::abs(disparity.mean_px));
}

TEST(VerticalDisparity, RejectsACalibrationOfAnotherImageSize) {
  const GroundTruth truth = makeGroundTruth(makeKittiLikeScene(), RenderOptions());
  StereoRig other = truth.scene.rig;
  other.left.width_px = other.right.width_px = 1242;
  const StereoCalibration calibration = calibrationOf(other);
  EXPECT_THROW(measure(truth, calibration), InvalidInputError);
}

}  // namespace
}  // namespace oneshot_calib::core
