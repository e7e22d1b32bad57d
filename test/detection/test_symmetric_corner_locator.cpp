// SymmetricCornerLocator: the corner along a long edge from the intensity's point
// symmetry, on analytic blurred corners with a slanted short edge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/symmetric_corner_locator.h"

namespace oneshot_calib::core {
namespace {

constexpr double kCornerU = 20.3, kCornerV = 18.6;

/// A blurred checkerboard corner at (kCornerU, kCornerV): a vertical long edge, a short
/// edge of slope `slope` (dv / du), edge width sigma_px; point-symmetric about the corner.
/// With `short_edge` false, the vertical edge alone.
cv::Mat corner(double slope, double sigma_px, bool short_edge) {
  cv::Mat image(40, 40, CV_32FC1);
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.cols; ++u) {
      const double x = u - kCornerU, y = v - kCornerV - slope * x;
      const double across_short = short_edge ? std::tanh(y / sigma_px) : 1.0;
      image.at<float>(v, u) = static_cast<float>(128.0 + 100.0 * std::tanh(x / sigma_px) * across_short);
    }
  return image;
}

/// The long edge u = kCornerU in the refiner's frame (n = (-t.y, t.x)), its origin
/// `start_px` along it from the corner.
LongEdge verticalEdge(double start_px) {
  LongEdge edge;
  edge.origin = {kCornerU, kCornerV + start_px};
  edge.t = {0.0, 1.0};
  edge.n = {-1.0, 0.0};
  edge.var_a_px2 = 1e-4;
  return edge;
}

TEST(SymmetricCornerLocator, FindsTheCornerWhateverTheShortEdgesSlope) {
  const DetectorOptions options;
  for (const double slope : {0.0, 0.3, -0.5}) {
    for (const double start_px : {-1.2, 0.0, 0.9}) {
      const cv::Mat image = corner(slope, 1.2, true);
      const SymmetricCornerLocator locator(image, options);
      RefinedCorner out;
      ASSERT_TRUE(locator.locate(verticalEdge(start_px), 1.6, 3.0, &out)) << "slope " << slope << " start " << start_px;
      const double error_px = std::hypot(out.position_px.x - kCornerU, out.position_px.y - kCornerV);
      std::printf("[ measured ] slope %.1f, start %+.1f px: error %.4f px, sigma along %.4f px\n", slope, start_px,
                  error_px, std::sqrt(out.covariance_px2[2]));
      EXPECT_LT(error_px, 0.015);
      EXPECT_GT(out.covariance_px2[2], 0.0);
      EXPECT_NEAR(out.covariance_px2[0], 1e-4, 1e-9);  // across the vertical edge: the edge's offset variance
    }
  }
}

TEST(SymmetricCornerLocator, RejectsAStraightEdgeWithoutCorner) {
  const cv::Mat image = corner(0.0, 1.2, false);
  const SymmetricCornerLocator locator(image, DetectorOptions());
  RefinedCorner out;
  EXPECT_FALSE(locator.locate(verticalEdge(0.0), 1.6, 3.0, &out));
}

TEST(SymmetricCornerLocator, RejectsSamplesOutsideTheImage) {
  const cv::Mat image = corner(0.0, 1.2, true);
  const SymmetricCornerLocator locator(image, DetectorOptions());
  LongEdge edge = verticalEdge(0.0);
  edge.origin = {1.0, kCornerV};
  RefinedCorner out;
  EXPECT_FALSE(locator.locate(edge, 1.6, 3.0, &out));
}

}  // namespace
}  // namespace oneshot_calib::core
