// Stage 2 of the detector on straight step edges drawn by hand at known sub-pixel
// positions: one edge pixel per row (column) after non-maximum suppression, on the
// edge to a few hundredths of a pixel, classed by direction and polarity, indexed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "oneshot_calib/detection/edge_pixels.h"

namespace oneshot_calib::core {
namespace {

constexpr double kSigmaPx = 0.8;     ///< the detector's default Gaussian
constexpr double kMinGradient = 8.0; ///< the detector's default threshold [grey levels / px]
constexpr double kTolerancePx = 0.02;  ///< measured: 0.007 px at most

/// A straight step edge at `position_px` (a u for a vertical edge, a v for a
/// horizontal one), dark (30) before it and bright (30 + contrast) after it, or the
/// other way round. Each pixel is the mean of 16 sub-samples across the edge of the
/// step blurred by a Gaussian of 0.7 px, as a camera would see it.
cv::Mat stepEdge(cv::Size size, double position_px, bool vertical, bool dark_first, double contrast = 170.0) {
  constexpr int kSubSamples = 16;
  constexpr double kBlurPx = 0.7;
  cv::Mat image(size, CV_8UC1);
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u) {
      const double across = vertical ? u : v;
      double fraction = 0.0;
      for (int k = 0; k < kSubSamples; ++k) {
        const double x = across - 0.5 + (k + 0.5) / kSubSamples;
        fraction += 0.5 * std::erfc(-(x - position_px) / (std::sqrt(2.0) * kBlurPx)) / kSubSamples;
      }
      if (!dark_first) fraction = 1.0 - fraction;
      image.at<unsigned char>(v, u) = cv::saturate_cast<unsigned char>(30.0 + contrast * fraction);
    }
  return image;
}

struct EdgeCase {
  double position_px;
  bool vertical;
  bool dark_first;
  EdgeClass expected;
};

void expectEdgeLocalised(const EdgeCase& e) {
  const cv::Size size(40, 32);
  const EdgePixels edges =
      extractEdgePixels(computeImageGradients(stepEdge(size, e.position_px, e.vertical, e.dark_first), kSigmaPx),
                        kMinGradient);
  const std::string what = std::string(e.vertical ? "vertical" : "horizontal") + " edge at " +
                           std::to_string(e.position_px) + (e.dark_first ? " dark first" : " bright first");
  // One pixel on every row (column) but the image's border rows (columns).
  const int lines = (e.vertical ? size.height : size.width) - 2;
  ASSERT_EQ(static_cast<int>(edges.pixels.size()), lines) << what;
  const int nearest = static_cast<int>(std::lround(e.position_px));
  double max_error_px = 0.0;
  for (const EdgePixel& p : edges.pixels) {
    EXPECT_EQ(p.edge_class, e.expected) << what;
    EXPECT_EQ(e.vertical ? p.x : p.y, nearest) << what;
    const double along = e.vertical ? p.point_px.y : p.point_px.x;
    const double across = e.vertical ? p.point_px.x : p.point_px.y;
    EXPECT_EQ(along, e.vertical ? p.y : p.x) << what << ": the point leaves its pixel's row (column)";
    EXPECT_NEAR(across, e.position_px, kTolerancePx) << what;
    max_error_px = std::max(max_error_px, std::fabs(across - e.position_px));
  }
  std::printf("[ measured ] %s: largest error %.4f px\n", what.c_str(), max_error_px);
}

TEST(EdgePixels, VerticalEdgesLocalisedToHundredthsOfAPixel) {
  for (const double offset : {0.3, 0.0, -0.2, 0.45})
    expectEdgeLocalised({19.5 + offset, true, true, EdgeClass::VPos});
}

TEST(EdgePixels, PolarityAndDirectionGiveTheClass) {
  expectEdgeLocalised({19.8, true, false, EdgeClass::VNeg});
  expectEdgeLocalised({15.8, false, true, EdgeClass::HPos});
  expectEdgeLocalised({15.8, false, false, EdgeClass::HNeg});
}

TEST(EdgePixels, IndexImagePointsAtEachPixel) {
  const EdgePixels edges =
      extractEdgePixels(computeImageGradients(stepEdge({30, 20}, 12.3, true, true), kSigmaPx), kMinGradient);
  ASSERT_EQ(edges.index.size(), cv::Size(30, 20));
  ASSERT_EQ(edges.index.type(), CV_32SC1);
  for (size_t i = 0; i < edges.pixels.size(); ++i)
    EXPECT_EQ(edges.index.at<int>(edges.pixels[i].y, edges.pixels[i].x), static_cast<int>(i));
  EXPECT_EQ(cv::countNonZero(edges.index >= 0), static_cast<int>(edges.pixels.size()));
}

TEST(EdgePixels, FaintEdgesBelowTheThresholdAreIgnored) {
  const ImageGradients faint = computeImageGradients(stepEdge({30, 20}, 12.3, true, true, 10.0), kSigmaPx);
  EXPECT_TRUE(extractEdgePixels(faint, kMinGradient).pixels.empty());
  EXPECT_EQ(extractEdgePixels(faint, 1.0).pixels.size(), 18u);
}

TEST(EdgePixels, BandsOfRowsPlacedInOrderGiveTheWholeImagesPixels) {
  cv::Mat image = stepEdge({50, 41}, 20.4, true, true);
  cv::Mat noise(image.size(), CV_8UC1);
  cv::RNG rng(11);  // fixed seed
  rng.fill(noise, cv::RNG::UNIFORM, 0, 40);
  image += noise;
  const ImageGradients g = computeImageGradients(image, kSigmaPx);
  const EdgePixels whole = extractEdgePixels(g, kMinGradient);
  ASSERT_GT(whole.pixels.size(), 20u);
  constexpr int kBands = 4;
  EdgePixels banded;
  banded.index.create(image.size(), CV_32SC1);
  std::vector<std::vector<EdgePixel>> bands(kBands);
  size_t total = 0;
  std::vector<size_t> offsets;
  for (int k = 0; k < kBands; ++k) {
    extractEdgePixelRows(g, kMinGradient, cv::Range(image.rows * k / kBands, image.rows * (k + 1) / kBands), &bands[k],
                         &banded.index);
    offsets.push_back(total);
    total += bands[k].size();
  }
  banded.pixels.resize(total);
  for (int k = kBands - 1; k >= 0; --k) placeEdgePixelRows(bands[k], offsets[k], &banded);
  ASSERT_EQ(banded.pixels.size(), whole.pixels.size());
  for (size_t i = 0; i < whole.pixels.size(); ++i) {
    EXPECT_EQ(banded.pixels[i].x, whole.pixels[i].x) << i;
    EXPECT_EQ(banded.pixels[i].y, whole.pixels[i].y) << i;
    EXPECT_EQ(banded.pixels[i].point_px, whole.pixels[i].point_px) << i;
  }
  EXPECT_EQ(cv::countNonZero(banded.index != whole.index), 0);
}

}  // namespace
}  // namespace oneshot_calib::core
