#include "oneshot_calib/geometry/stereo_rectification.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>
#include <fstream>
#include <random>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/geometry/rectified_camera.h"
#include "support/rectification_fixtures.h"

namespace oneshot_calib::core {
namespace {

struct AlignmentErrors {
  double row_px = 0.0;     ///< largest |v_left - v_right|
  double devkit_px = 0.0;  ///< largest |u_right - u_right_devkit|
};

/// Random points 3..60 m ahead projected by both rectified cameras, the right one
/// through its own frame (K_rect R_rect_01 X_1) and in KITTI's devkit form
/// (P_rect_01 R_rect_00 X_0).
AlignmentErrors alignmentErrors(const StereoRig& rig, const StereoRectification& rect) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> lateral(-1.0, 1.0), depth(3.0, 60.0);
  const Eigen::Matrix3d K_left = rect.P_rect_00.leftCols<3>();
  const Eigen::Matrix3d K_right = rect.P_rect_01.leftCols<3>();
  AlignmentErrors worst;
  for (int i = 0; i < 200; ++i) {
    const double z = depth(rng);
    const Eigen::Vector3d X_0(lateral(rng) * z, 0.3 * lateral(rng) * z, z);
    const Eigen::Vector3d X_1 = rig.R_right_left * X_0 + rig.t_right_left_m;
    const Eigen::Vector3d left = K_left * (rect.R_rect_00 * X_0);
    const Eigen::Vector3d right = K_right * (rect.R_rect_01 * X_1);
    const Eigen::Vector3d right_devkit = rect.P_rect_01 * (rect.R_rect_00 * X_0).homogeneous();
    worst.devkit_px = std::max(worst.devkit_px, std::abs(right.x() / right.z() - right_devkit.x() / right_devkit.z()));
    worst.row_px = std::max(worst.row_px, std::abs(left.y() / left.z() - right.y() / right.z()));
  }
  return worst;
}

TEST(StereoRectification, RowsAlignForTheKittiRig) {
  const StereoRig rig = test::kittiRig();
  const StereoRectification rect = computeRectification(rig);
  EXPECT_EQ(rect.size_rect_px, cv::Size(1242, 375));
  const AlignmentErrors errors = alignmentErrors(rig, rect);
  EXPECT_LT(errors.row_px, 1e-9);
  EXPECT_LT(errors.devkit_px, 1e-9);
  EXPECT_NEAR(rect.baseline_m(), rig.t_right_left_m.norm(), 1e-9);
  EXPECT_DOUBLE_EQ(rect.P_rect_00(0, 0), rect.P_rect_01(0, 0));
  EXPECT_DOUBLE_EQ(rect.P_rect_00(1, 2), rect.P_rect_01(1, 2));
  EXPECT_DOUBLE_EQ(rect.P_rect_00(0, 2), rect.P_rect_01(0, 2));
  EXPECT_EQ(rect.P_rect_00.col(3), Eigen::Vector3d::Zero());
  EXPECT_LT((rect.R_rect_01 * rect.R_rect_01.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  // alpha 0 crops to valid pixels: every rectified corner has a raw source.
  const RectifiedCamera left(rig.left, rect.R_rect_00, rect.P_rect_00, rect.size_rect_px);
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1241, 374)}) {
    Eigen::Vector2d raw;
    ASSERT_TRUE(left.rectifiedToRaw(corner, &raw));
    EXPECT_TRUE(rig.left.inImage(raw)) << raw.transpose();
  }
}

TEST(StereoRectification, KittisOwnRectificationAlignsTheSameWay) {
  const std::string path = test::sharedKittiCalibrationPath();
  if (!std::ifstream(path)) GTEST_SKIP() << "shared data absent: " << path;
  const StereoCalibration kitti = readKittiCalibration(path).stereo;
  // KITTI's 7 printed digits limit its own consistency to ~1e-5 px in v, ~5e-3 px in u.
  const AlignmentErrors kitti_errors = alignmentErrors(kitti.rig, kitti.rectification);
  EXPECT_LT(kitti_errors.row_px, 1e-4);
  EXPECT_LT(kitti_errors.devkit_px, 1e-2);
  EXPECT_LT((kitti.rig.R_right_left - test::kittiRig().R_right_left).cwiseAbs().maxCoeff(), 1e-15);
  const StereoRectification ours = computeRectification(kitti.rig);
  const AlignmentErrors our_errors = alignmentErrors(kitti.rig, ours);
  EXPECT_LT(our_errors.row_px, 1e-9);
  EXPECT_LT(our_errors.devkit_px, 1e-9);
  std::printf("row misalignment: KITTI's matrices %.2e px, ours %.2e px\n", kitti_errors.row_px, our_errors.row_px);
  EXPECT_NEAR(ours.baseline_m(), kitti.rectification.baseline_m(), 1e-3);
  // Same rectified orientation up to a rotation about the baseline (which KITTI and
  // OpenCV choose differently): both rectified x axes are the baseline direction.
  const Eigen::Vector3d x_kitti = kitti.rectification.R_rect_00.row(0).transpose();
  const Eigen::Vector3d x_ours = ours.R_rect_00.row(0).transpose();
  EXPECT_GT(x_kitti.dot(x_ours), 1.0 - 1e-6);
}

TEST(StereoRectification, RejectsUnusableRigs) {
  StereoRig rig = StereoRig::kitti_2011_09_26();
  rig.right.width_px = 1000;
  EXPECT_THROW(computeRectification(rig), InvalidInputError);
  rig = StereoRig::kitti_2011_09_26();
  rig.t_right_left_m = -rig.t_right_left_m;
  EXPECT_THROW(computeRectification(rig), InvalidInputError);
  rig = StereoRig::kitti_2011_09_26();
  EXPECT_THROW(computeRectification(rig, {cv::Size(0, 375), 0.0}), InvalidInputError);
}

}  // namespace
}  // namespace oneshot_calib::core
