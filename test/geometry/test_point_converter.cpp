#include "oneshot_calib/geometry/point_converter.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "oneshot_calib/errors.h"
#include "support/rectification_fixtures.h"

namespace oneshot_calib::core {
namespace {

bool insideSize(const Eigen::Vector2d& uv, const cv::Size& size) {
  return uv.x() >= -0.5 && uv.y() >= -0.5 && uv.x() <= size.width - 0.5 && uv.y() <= size.height - 0.5;
}

TEST(PointConverter, RoundTripsAreExactInsideTheImage) {
  const StereoCalibration a = test::kittiRigCalibration();
  const StereoCalibration b = test::perturbedKittiCalibration();
  for (const CameraId side : kStereoCameras) {
    const PointConverter converter(RectifiedCamera::fromCalibration(a, side),
                                   RectifiedCamera::fromCalibration(b, side));
    const cv::Size rect_size = a.rectification.size_rect_px;
    const cv::Size raw_size(1392, 512);
    double worst = 0.0;
    int count = 0;
    const PixelSpace spaces[] = {PixelSpace::kRaw, PixelSpace::kRectifiedA, PixelSpace::kRectifiedB};
    for (const PixelSpace from : spaces) {
      const cv::Size size = from == PixelSpace::kRaw ? raw_size : rect_size;
      for (const PixelSpace via : spaces) {
        for (double v = -0.5; v <= size.height - 0.5; v += size.height / 23.0) {
          for (double u = -0.5; u <= size.width - 0.5; u += size.width / 41.0) {
            Eigen::Vector2d there, back;
            ASSERT_TRUE(converter.convert({u, v}, from, via, &there));
            if (!insideSize(there, via == PixelSpace::kRaw ? raw_size : rect_size)) continue;
            ASSERT_TRUE(converter.convert(there, via, from, &back));
            worst = std::max(worst, (back - Eigen::Vector2d(u, v)).norm());
            ++count;
          }
        }
      }
    }
    EXPECT_GT(count, 5000);
    EXPECT_LT(worst, 1e-6) << cameraName(side);
  }
}

TEST(PointConverter, RoundTripsAreExactWithKittisOwnFile) {
  // KITTI's printed rotations are 1e-7 off orthonormal; the round trip must not care.
  const std::string path = test::sharedKittiCalibrationPath();
  if (!std::ifstream(path)) GTEST_SKIP() << "shared data absent: " << path;
  const StereoCalibration kitti = readKittiCalibration(path).stereo;
  for (const CameraId side : kStereoCameras) {
    const PointConverter converter(RectifiedCamera::fromCalibration(kitti, side));
    double worst = 0.0;
    for (double v = 0.0; v < 375.0; v += 9.7) {
      for (double u = 0.0; u < 1242.0; u += 13.3) {
        Eigen::Vector2d raw, back;
        ASSERT_TRUE(converter.convert({u, v}, PixelSpace::kRectifiedA, PixelSpace::kRaw, &raw));
        ASSERT_TRUE(converter.convert(raw, PixelSpace::kRaw, PixelSpace::kRectifiedA, &back));
        worst = std::max(worst, (back - Eigen::Vector2d(u, v)).norm());
      }
    }
    EXPECT_LT(worst, 1e-6) << cameraName(side);
  }
}

TEST(PointConverter, RejectsPointsBeyondTheFoldOfTheDistortion) {
  // KITTI's barrel distortion folds back beyond ~1.2 normalised radius: a raw pixel
  // far outside the image has a spurious undistorted root on the image's far side.
  const StereoCalibration calibration = test::kittiRigCalibration();
  const PointConverter converter(RectifiedCamera::fromCalibration(calibration, CameraId::kLeft));
  Eigen::Vector2d out;
  EXPECT_FALSE(converter.convert({-500.0, -500.0}, PixelSpace::kRaw, PixelSpace::kRectifiedA, &out));
  EXPECT_FALSE(converter.convert({-3000.0, -1500.0}, PixelSpace::kRectifiedA, PixelSpace::kRaw, &out));
  EXPECT_TRUE(converter.convert({-20.0, -20.0}, PixelSpace::kRaw, PixelSpace::kRectifiedA, &out));
}

TEST(PointConverter, RectifiedRowsOfTrueStereoPointsAlign) {
  const StereoCalibration calibration = test::kittiRigCalibration();
  const StereoRig& rig = calibration.rig;
  const PointConverter left(RectifiedCamera::fromCalibration(calibration, CameraId::kLeft));
  const PointConverter right(RectifiedCamera::fromCalibration(calibration, CameraId::kRight));
  const StereoRectification& rect = calibration.rectification;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> lateral(-0.6, 0.6), depth(4.0, 40.0);
  int seen = 0;
  for (int i = 0; i < 500; ++i) {
    const double z = depth(rng);
    const Eigen::Vector3d X_0(lateral(rng) * z, 0.3 * lateral(rng) * z, z);
    Eigen::Vector2d raw_left, raw_right, rect_left, rect_right;
    if (!rig.left.project(X_0, &raw_left) ||
        !rig.right.project(rig.R_right_left * X_0 + rig.t_right_left_m, &raw_right))
      continue;
    if (!rig.left.inImage(raw_left) || !rig.right.inImage(raw_right)) continue;
    ASSERT_TRUE(left.convert(raw_left, PixelSpace::kRaw, PixelSpace::kRectifiedA, &rect_left));
    ASSERT_TRUE(right.convert(raw_right, PixelSpace::kRaw, PixelSpace::kRectifiedA, &rect_right));
    EXPECT_NEAR(rect_left.y(), rect_right.y(), 1e-9);
    // The disparity is fx * baseline / depth in the rectified left frame.
    const double z_rect = (rect.R_rect_00 * X_0).z();
    EXPECT_NEAR(rect_left.x() - rect_right.x(), rect.P_rect_00(0, 0) * rect.baseline_m() / z_rect, 1e-8);
    ++seen;
  }
  EXPECT_GT(seen, 200);
}

TEST(PointConverter, RectifiedToRawAgreesWithOpenCvsMaps) {
  const RectifiedCamera camera = RectifiedCamera::fromCalibration(test::kittiRigCalibration(), CameraId::kRight);
  cv::Mat map_x, map_y;
  camera.rectifiedToRawMaps(&map_x, &map_y);
  double worst = 0.0;
  for (int row = 0; row < map_x.rows; row += 17) {
    for (int col = 0; col < map_x.cols; col += 13) {
      Eigen::Vector2d raw;
      ASSERT_TRUE(camera.rectifiedToRaw({col, row}, &raw));
      worst = std::max(worst, (raw - Eigen::Vector2d(map_x.at<float>(row, col), map_y.at<float>(row, col))).norm());
    }
  }
  EXPECT_LT(worst, 1e-3);  // float maps
}

TEST(PointConverter, RejectsCalibrationsOfDifferentCameras) {
  StereoCalibration b = test::kittiRigCalibration();
  b.rig.left.width_px = 1242;
  EXPECT_THROW(PointConverter(RectifiedCamera::fromCalibration(test::kittiRigCalibration(), CameraId::kLeft),
                              RectifiedCamera::fromCalibration(b, CameraId::kLeft)),
               InvalidInputError);
}

}  // namespace
}  // namespace oneshot_calib::core
