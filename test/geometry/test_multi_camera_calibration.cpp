#include "oneshot_calib/geometry/multi_camera_calibration.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// Pixel of a rectified camera k for a point of camera 0's frame, two ways: KITTI's
/// devkit (P_rect_0k R_rect_00 X_0) and camera k's own rectifying rotation
/// (K_rect R_rect_0k X_k).
TEST(MultiCameraRectification, EveryCameraOnOneRectifiedPlane) {
  const MultiCameraRig rig = MultiCameraRig::kitti_2011_09_26();
  const MultiCameraRectification rect = computeMultiCameraRectification(rig);
  ASSERT_EQ(rect.P_rect.size(), 4u);
  const Eigen::Matrix3d K_rect = rect.P_rect[0].leftCols<3>();
  const Eigen::Vector3d X_0(1.3, -0.4, 6.0);
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE("camera " + kittiCameraNumber(k));
    EXPECT_LT((rect.P_rect[k].leftCols<3>() - K_rect).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::Vector3d X_rect = rect.R_rect[0] * X_0;
    const Eigen::Vector3d devkit = rect.P_rect[k] * X_rect.homogeneous();
    const Eigen::Vector3d X_k = rig.R_cam_cam0[k] * X_0 + rig.t_cam_cam0_m[k];
    const Eigen::Vector3d own = K_rect * rect.R_rect[k] * X_k;
    // KITTI's rotations have 7 digits: orthonormal to about 1e-7.
    EXPECT_LT((devkit.hnormalized() - own.hnormalized()).norm(), 1e-4);
    // Every rectified camera has rectified camera 0's orientation.
    EXPECT_LT((rect.R_rect[k] * rig.R_cam_cam0[k] - rect.R_rect[0]).cwiseAbs().maxCoeff(), 1e-6);
  }
  // The grey pair's P_rect_01 as the stereo rectification writes it: (-fx b, 0, 0).
  EXPECT_LT(rect.P_rect[1](0, 3), -380.0);
  EXPECT_EQ(rect.P_rect[1](1, 3), 0.0);
  // Camera 02 left of 00 (positive offset), 03 right of it.
  EXPECT_GT(rect.P_rect[2](0, 3), 30.0);
  EXPECT_LT(rect.P_rect[3](0, 3), -300.0);
  const StereoRectification pair = rect.pair(2);
  EXPECT_EQ(pair.P_rect_01, rect.P_rect[2]);
  EXPECT_THROW(rect.pair(4), InvalidInputError);
  EXPECT_THROW(rig.pair(0), InvalidInputError);
}

}  // namespace
}  // namespace oneshot_calib::core
