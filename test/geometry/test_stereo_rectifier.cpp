#include "oneshot_calib/geometry/stereo_rectifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "oneshot_calib/errors.h"
#include "support/rectification_fixtures.h"

namespace oneshot_calib::core {
namespace {

/// Blurred random pattern: smooth at the scale of a pixel, like a defocused scene.
cv::Mat smoothRandomImage(const cv::Size& size, double blur_sigma_px, int type, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat noise(size, CV_32FC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, cv::Size(), blur_sigma_px);
  cv::normalize(smooth, smooth, 10.0, 245.0, cv::NORM_MINMAX);
  cv::Mat image;
  smooth.convertTo(image, type);
  return image;
}

/// A rig without distortion and without rotation: rectification is the identity.
StereoCalibration identityCalibration() {
  StereoCalibration calibration;
  for (CameraModel* camera : {&calibration.rig.left, &calibration.rig.right}) {
    camera->width_px = 640;
    camera->height_px = 360;
    camera->fx = camera->fy = 500.0;
    camera->cx = 319.5;
    camera->cy = 179.5;
  }
  calibration.rig.t_right_left_m = {-0.5, 0.0, 0.0};
  calibration.rectification = computeRectification(calibration.rig, {cv::Size(640, 360), 0.0});
  return calibration;
}

TEST(StereoRectifier, ZeroDistortionAndIdentityRotationKeepTheImage) {
  const StereoCalibration calibration = identityCalibration();
  const StereoRectification& rect = calibration.rectification;
  EXPECT_LT((rect.R_rect_00 - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_LT((rect.R_rect_01 - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  Eigen::Matrix3d K;
  cv::cv2eigen(calibration.rig.left.K(), K);
  EXPECT_LT((rect.P_rect_00.leftCols<3>() - K).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(rect.P_rect_01(0, 3), -500.0 * 0.5, 1e-9);

  const cv::Mat left = smoothRandomImage({640, 360}, 1.0, CV_8UC1, 1);
  const cv::Mat right = smoothRandomImage({640, 360}, 1.0, CV_8UC1, 2);
  cv::Mat left_rect, right_rect;
  StereoRectifier(calibration).rectify(left, right, &left_rect, &right_rect);
  EXPECT_EQ(cv::norm(left_rect, left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(right_rect, right, cv::NORM_INF), 0.0);
}

TEST(StereoRectifier, ShiftedPrincipalPointAndSmallerSizeCrop) {
  StereoCalibration calibration = identityCalibration();
  const cv::Rect crop(37, 21, 500, 300);
  StereoRectification& rect = calibration.rectification;
  rect.size_rect_px = crop.size();
  for (Eigen::Matrix<double, 3, 4>* P : {&rect.P_rect_00, &rect.P_rect_01}) {
    (*P)(0, 2) -= crop.x;
    (*P)(1, 2) -= crop.y;
  }
  const cv::Mat image = smoothRandomImage({640, 360}, 1.0, CV_8UC1, 3);
  for (const int interpolation : {cv::INTER_NEAREST, cv::INTER_LINEAR, cv::INTER_CUBIC}) {
    const StereoRectifier rectifier(calibration, RectifierOptions{interpolation, 0.0});
    const cv::Mat rectified = rectifier.camera(CameraId::kRight).rectify(image);
    ASSERT_EQ(rectified.size(), crop.size());
    EXPECT_EQ(cv::norm(rectified, image(crop), cv::NORM_INF), 0.0) << "interpolation " << interpolation;
  }
}

TEST(StereoRectifier, KeepsTypeAndRejectsWrongSizes) {
  const StereoCalibration calibration = test::kittiRigCalibration();
  const StereoRectifier rectifier(calibration);
  const cv::Size raw(1392, 512);
  for (const int type : {CV_8UC1, CV_8UC3, CV_16UC1, CV_32FC1}) {
    cv::Mat left_rect, right_rect;
    rectifier.rectify(cv::Mat(raw, type, cv::Scalar::all(100)), cv::Mat(raw, type, cv::Scalar::all(100)), &left_rect,
                      &right_rect);
    EXPECT_EQ(left_rect.type(), type);
    EXPECT_EQ(right_rect.size(), cv::Size(1242, 375));
    // alpha 0: every output pixel has a source, none shows the border value.
    double min_value = 0.0;
    cv::minMaxLoc(right_rect.reshape(1), &min_value);
    EXPECT_EQ(min_value, 100.0);
  }
  cv::Mat left_rect, right_rect;
  try {
    rectifier.rectify(cv::Mat(raw, CV_8UC1), cv::Mat(cv::Size(1242, 375), CV_8UC1), &left_rect, &right_rect);
    ADD_FAILURE() << "no error for a wrong size";
  } catch (const InvalidInputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("right"), std::string::npos) << message;
    EXPECT_NE(message.find("1242x375"), std::string::npos) << message;
    EXPECT_NE(message.find("1392x512"), std::string::npos) << message;
  }
}

/// RMS of a - b over the B-rectified pixels whose source in A's rectified image
/// lies at least 4 px inside it (away from edges).
double rmsAwayFromEdges(const cv::Mat& a, const cv::Mat& b, const RectifiedCamera& camera_a,
                        const RectifiedCamera& camera_b) {
  double sum2 = 0.0;
  int count = 0;
  for (int row = 0; row < a.rows; ++row) {
    for (int col = 0; col < a.cols; ++col) {
      Eigen::Vector2d uv_raw, uv_a;
      if (!camera_b.rectifiedToRaw({col, row}, &uv_raw) || !camera_a.rawToRectified(uv_raw, &uv_a)) continue;
      const cv::Size size_a = camera_a.rectifiedSize();
      if (uv_a.x() < 4 || uv_a.y() < 4 || uv_a.x() > size_a.width - 5 || uv_a.y() > size_a.height - 5) continue;
      const double d = a.at<float>(row, col) - b.at<float>(row, col);
      sum2 += d * d;
      ++count;
    }
  }
  EXPECT_GT(count, static_cast<int>(a.total() / 2));
  return std::sqrt(sum2 / std::max(count, 1));
}

struct ReRectificationCase {
  int interpolation;
  double blur_sigma_px;  ///< the raw image's smoothness
};

TEST(StereoRectifier, ReRectificationEqualsDirectRectification) {
  const StereoCalibration a = test::kittiRigCalibration();
  const StereoCalibration b = test::perturbedKittiCalibration();
  // The second resampling's interpolation error dominates (the maps agree to
  // 1e-4 px): bilinear needs a smoother image than Lanczos for the same RMS.
  for (const ReRectificationCase c : {ReRectificationCase{cv::INTER_LINEAR, 6.0}, {cv::INTER_LANCZOS4, 3.0}}) {
    const RectifierOptions options{c.interpolation, 0.0};
    const StereoRectifier raw_to_a(a, options), raw_to_b(b, options), a_to_b(a, b, options);
    for (const CameraId side : kStereoCameras) {
      const uint64_t seed = side == CameraId::kLeft ? 11 : 12;
      const cv::Mat raw = smoothRandomImage({1392, 512}, c.blur_sigma_px, CV_32FC1, seed);
      const cv::Mat rect_a = raw_to_a.camera(side).rectify(raw);
      const cv::Mat direct = raw_to_b.camera(side).rectify(raw);
      const cv::Mat composed = a_to_b.camera(side).rectify(rect_a);
      ASSERT_EQ(composed.size(), direct.size());
      const double rms = rmsAwayFromEdges(composed, direct, RectifiedCamera::fromCalibration(a, side),
                                          RectifiedCamera::fromCalibration(b, side));
      std::printf("%s, interpolation %d, blur %.0f px: re-rectified vs direct %.3f grey levels RMS\n",
                  cameraName(side), c.interpolation, c.blur_sigma_px, rms);
      EXPECT_LT(rms, 0.2);
    }
  }
}

TEST(StereoRectifier, ReRectificationMapsRawCoordinatesLikeTheDirectMap) {
  // Images whose values are the raw pixel coordinates: bilinear interpolation
  // reproduces such ramps, so only the maps' geometry shows.
  const StereoCalibration a = test::kittiRigCalibration();
  const StereoCalibration b = test::perturbedKittiCalibration();
  const StereoRectifier raw_to_a(a), raw_to_b(b), a_to_b(a, b);
  cv::Mat ramp_u(512, 1392, CV_32FC1), ramp_v(512, 1392, CV_32FC1);
  ramp_u.forEach<float>([](float& value, const int* position) { value = static_cast<float>(position[1]); });
  ramp_v.forEach<float>([](float& value, const int* position) { value = static_cast<float>(position[0]); });
  for (const CameraId side : kStereoCameras) {
    const RectifiedCamera camera_a = RectifiedCamera::fromCalibration(a, side);
    const RectifiedCamera camera_b = RectifiedCamera::fromCalibration(b, side);
    for (const cv::Mat& ramp : {ramp_u, ramp_v}) {
      const cv::Mat composed = a_to_b.camera(side).rectify(raw_to_a.camera(side).rectify(ramp));
      const cv::Mat direct = raw_to_b.camera(side).rectify(ramp);
      // Two 1/32 px fixed-point positions against one.
      EXPECT_LT(rmsAwayFromEdges(composed, direct, camera_a, camera_b), 0.02);
    }
  }
}

TEST(StereoRectifier, ReRectifyingWithTheSameCalibrationKeepsTheImage) {
  const StereoCalibration a = test::kittiRigCalibration();
  const cv::Mat raw = smoothRandomImage({1392, 512}, 2.0, CV_32FC1, 5);
  const cv::Mat rect_a = StereoRectifier(a).camera(CameraId::kLeft).rectify(raw);
  const cv::Mat same = StereoRectifier(a, a).camera(CameraId::kLeft).rectify(rect_a);
  EXPECT_LT(cv::norm(same, rect_a, cv::NORM_INF), 1e-3);
}

}  // namespace
}  // namespace oneshot_calib::core

namespace oneshot_calib::core {

// max_image_pixels bounds the raw and the rectified image before any map is allocated
// (a camera_info of 65535 x 65535 would ask for tens of GB of maps).
TEST(StereoRectifier, ImagesAboveMaxImagePixelsAreRejectedBeforeTheMaps) {
  const StereoCalibration calibration = identityCalibration();  // 640 x 360
  RectifierOptions options;
  EXPECT_NO_THROW(StereoRectifier(calibration, options));
  options.max_image_pixels = 640.0 * 360.0 - 1.0;
  try {
    StereoRectifier rectifier(calibration, options);
    FAIL() << "built";
  } catch (const InvalidInputError& e) {
    EXPECT_EQ(std::string(e.what()), "raw image 640x360 has more than max_image_pixels = 230399 pixels");
  }
  StereoCalibration large_rect = calibration;
  large_rect.rectification.size_rect_px = {1280, 720};
  options.max_image_pixels = 640.0 * 360.0;
  EXPECT_THROW(StereoRectifier(large_rect, options), InvalidInputError);
  EXPECT_THROW(StereoRectifier(calibration, large_rect, options), InvalidInputError);
}

}  // namespace oneshot_calib::core
