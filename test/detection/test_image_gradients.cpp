// Stage 1 of the detector on hand-made images: the Sobel gradient of a linear ramp is
// its slope (in grey levels per pixel, signs along +u and +v), the input depths are
// scaled as documented, and unsupported images are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "oneshot_calib/detection/image_gradients.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

constexpr double kSigmaPx = 0.8;
/// Pixels this close to the border see the replicated border, not the ramp.
constexpr int kBorderPx = 3;

/// I(u, v) = offset + slope_u u + slope_v v as CV_32FC1.
cv::Mat linearRamp(cv::Size size, double offset, double slope_u, double slope_v) {
  cv::Mat ramp(size, CV_32FC1);
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u) ramp.at<float>(v, u) = static_cast<float>(offset + slope_u * u + slope_v * v);
  return ramp;
}

/// Largest |value - expected| over the pixels at least kBorderPx from the border.
double maxInteriorDeviation(const cv::Mat& m, double expected) {
  double worst = 0.0;
  for (int v = kBorderPx; v < m.rows - kBorderPx; ++v)
    for (int u = kBorderPx; u < m.cols - kBorderPx; ++u)
      worst = std::max(worst, std::fabs(m.at<float>(v, u) - expected));
  return worst;
}

TEST(ImageGradients, SobelOfALinearRampIsItsSlope) {
  const cv::Mat ramp = linearRamp({40, 30}, 20.0, 2.5, -1.5);
  const ImageGradients g = computeImageGradients(ramp, kSigmaPx);
  ASSERT_EQ(g.gx.size(), ramp.size());
  ASSERT_EQ(g.gx.type(), CV_32FC1);
  EXPECT_LT(maxInteriorDeviation(g.gx, 2.5), 1e-4);
  EXPECT_LT(maxInteriorDeviation(g.gy, -1.5), 1e-4);
  EXPECT_LT(maxInteriorDeviation(g.magnitude, std::hypot(2.5, -1.5)), 1e-4);
  // The Gaussian leaves a linear ramp as it is.
  EXPECT_LT(cv::norm(g.smoothed(cv::Rect(kBorderPx, kBorderPx, 34, 24)), ramp(cv::Rect(kBorderPx, kBorderPx, 34, 24)),
                     cv::NORM_INF),
            1e-3);
}

TEST(ImageGradients, ConstantImageHasNoGradient) {
  const ImageGradients g = computeImageGradients(cv::Mat(20, 20, CV_8UC1, cv::Scalar(120)), kSigmaPx);
  EXPECT_EQ(cv::norm(g.magnitude, cv::NORM_INF), 0.0);
  EXPECT_NEAR(cv::norm(g.smoothed, cv::NORM_INF), 120.0, 1e-4);
}

TEST(ImageGradients, DepthsGiveTheSameGreyLevels) {
  cv::Mat ramp8;
  linearRamp({32, 24}, 10.0, 3.0, 2.0).convertTo(ramp8, CV_8U);
  cv::Mat ramp16, ramp32;
  ramp8.convertTo(ramp16, CV_16U, 256.0);
  ramp8.convertTo(ramp32, CV_32F);
  const ImageGradients g8 = computeImageGradients(ramp8, kSigmaPx);
  for (const cv::Mat& other : {ramp16, ramp32}) {
    const ImageGradients g = computeImageGradients(other, kSigmaPx);
    EXPECT_LT(cv::norm(g.gx, g8.gx, cv::NORM_INF), 1e-4);
    EXPECT_LT(cv::norm(g.gy, g8.gy, cv::NORM_INF), 1e-4);
    EXPECT_LT(cv::norm(g.smoothed, g8.smoothed, cv::NORM_INF), 1e-3);
  }
  EXPECT_LT(maxInteriorDeviation(g8.gx, 3.0), 1e-4);
}

TEST(ImageGradients, RefusesImagesItCannotRead) {
  EXPECT_THROW(computeImageGradients(cv::Mat(), kSigmaPx), InvalidInputError);
  EXPECT_THROW(computeImageGradients(cv::Mat(10, 10, CV_8UC3, cv::Scalar(1, 2, 3)), kSigmaPx), InvalidInputError);
  EXPECT_THROW(computeImageGradients(cv::Mat(10, 10, CV_64FC1, cv::Scalar(1)), kSigmaPx), InvalidInputError);
}

/// Rows [k rows / bands, (k + 1) rows / bands) of band k.
cv::Range bandRows(int rows, int k, int bands) { return cv::Range(rows * k / bands, rows * (k + 1) / bands); }

TEST(ImageGradients, BandsOfRowsGiveTheWholeImagesBitForBit) {
  cv::Mat noise(61, 47, CV_8UC1);
  cv::RNG rng(7);  // fixed seed
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  const ImageGradients whole = computeImageGradients(noise, kSigmaPx);
  for (const int bands : {2, 3, 7}) {
    ImageGradients banded;
    for (cv::Mat* image : {&banded.smoothed, &banded.gx, &banded.gy, &banded.magnitude}) image->create(noise.size(), CV_32F);
    for (const GradientStep step : {GradientStep::Convert, GradientStep::Smooth, GradientStep::Differentiate})
      for (int k = bands - 1; k >= 0; --k)  // any order of the bands within a step
        computeImageGradientRows(noise, kSigmaPx, step, bandRows(noise.rows, k, bands), &banded);
    const std::pair<const cv::Mat*, const cv::Mat*> pairs[] = {{&whole.smoothed, &banded.smoothed},
                                                               {&whole.gx, &banded.gx},
                                                               {&whole.gy, &banded.gy},
                                                               {&whole.magnitude, &banded.magnitude}};
    for (const auto& [a, b] : pairs)
      EXPECT_EQ(std::memcmp(a->data, b->data, a->total() * a->elemSize()), 0) << bands << " bands";
  }
}

TEST(ImageGradients, CheckGreyImageNamesWhatIsWrong) {
  EXPECT_NO_THROW(checkGreyImage(cv::Mat(4, 4, CV_16UC1, cv::Scalar(1))));
  EXPECT_THROW(checkGreyImage(cv::Mat()), InvalidInputError);
  EXPECT_THROW(checkGreyImage(cv::Mat(4, 4, CV_8UC3)), InvalidInputError);
  EXPECT_THROW(checkGreyImage(cv::Mat(4, 4, CV_64FC1)), InvalidInputError);
}

}  // namespace
}  // namespace oneshot_calib::core
