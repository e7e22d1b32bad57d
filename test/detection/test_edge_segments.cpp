// Stage 3 of the detector on a drawn checkerboard: one segment per square side, on
// the side's line, of the side's length less what the corners blur, classed by the
// side's direction and polarity, and none besides the board's outline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/detector_stages.h"
#include "support/drawn_checkerboard.h"

namespace oneshot_calib::core::test {
namespace {

constexpr int kRows = 3, kCols = 4, kSquarePx = 16;
const cv::Point kOrigin(20, 20);

oneshot_calib::test::DrawnCheckerboard drawnBoard() {
  return oneshot_calib::test::drawCheckerboard({120, 110}, kOrigin, kRows, kCols, kSquarePx, 0.7);
}

/// A square side on a line through inner corners: between two inner corners, or
/// between an inner corner and the board's outline.
struct Side {
  bool horizontal;
  double line_px;             ///< v of a horizontal side, u of a vertical one
  double from_px, to_px;      ///< its span along the line
  EdgeClass expected;
};

/// Square (i, j) of the drawn board is dark when i + j is even. A horizontal side on
/// the line of inner-corner row r, in square column j, has square (r, j) above it; a
/// vertical side on the line of inner-corner column c, in square row i, has square
/// (i, c) left of it. A dark square before the side makes it positive.
std::vector<Side> interiorSides() {
  const double u0 = kOrigin.x - 0.5, v0 = kOrigin.y - 0.5;
  std::vector<Side> sides;
  for (int r = 0; r < kRows; ++r)
    for (int j = 0; j <= kCols; ++j)
      sides.push_back({true, v0 + (r + 1) * kSquarePx, u0 + j * kSquarePx, u0 + (j + 1) * kSquarePx,
                       (r + j) % 2 == 0 ? EdgeClass::HPos : EdgeClass::HNeg});
  for (int c = 0; c < kCols; ++c)
    for (int i = 0; i <= kRows; ++i)
      sides.push_back({false, u0 + (c + 1) * kSquarePx, v0 + i * kSquarePx, v0 + (i + 1) * kSquarePx,
                       (i + c) % 2 == 0 ? EdgeClass::VPos : EdgeClass::VNeg});
  return sides;
}

/// Sides of dark squares on the board's outline: top and bottom square rows, left and
/// right square columns, each dark square's outer side once.
int outlineSideCount() {
  int count = 0;
  for (int j = 0; j <= kCols; ++j) count += ((0 + j) % 2 == 0) + ((kRows + j) % 2 == 0);
  for (int i = 0; i <= kRows; ++i) count += ((i + 0) % 2 == 0) + ((i + kCols) % 2 == 0);
  return count;
}

bool onSide(const EdgeSegment& s, const Side& side) {
  if (isHorizontal(s.edge_class) != side.horizontal) return false;
  const double across = side.horizontal ? s.centroid_px.y : s.centroid_px.x;
  const double along = side.horizontal ? s.centroid_px.x : s.centroid_px.y;
  return std::fabs(across - side.line_px) < 0.5 && along > side.from_px && along < side.to_px;
}

TEST(EdgeSegments, OneSegmentPerSquareSide) {
  const DetectorStages stages(drawnBoard().image);
  const std::vector<Side> sides = interiorSides();
  double min_length_px = 1e9, max_length_px = 0.0, max_off_line_px = 0.0;
  for (const Side& side : sides) {
    const std::string what = std::string(side.horizontal ? "H side at " : "V side at ") +
                             std::to_string(side.line_px) + " from " + std::to_string(side.from_px);
    std::vector<const EdgeSegment*> on;
    for (const EdgeSegment& s : stages.segments)
      if (onSide(s, side)) on.push_back(&s);
    ASSERT_EQ(on.size(), 1u) << what;
    const EdgeSegment& s = *on[0];
    EXPECT_EQ(s.edge_class, side.expected) << what;
    const double off_line_px = std::fabs((side.horizontal ? s.centroid_px.y : s.centroid_px.x) - side.line_px);
    EXPECT_LT(off_line_px, 0.02) << what;
    max_off_line_px = std::max(max_off_line_px, off_line_px);
    min_length_px = std::min(min_length_px, s.length_px);
    max_length_px = std::max(max_length_px, s.length_px);
    // Shorter than the side by the blurred X-junction (or L) at each end: the
    // pixels within 1.5 px of it are not local maxima of the gradient.
    EXPECT_NEAR(s.length_px, kSquarePx - 3.0, 0.5) << what;
    EXPECT_NEAR(cv::norm(s.end_px - s.start_px), s.length_px, 1e-9) << what;
    const cv::Point2d along = side.horizontal ? cv::Point2d(1, 0) : cv::Point2d(0, 1);
    EXPECT_GT(s.direction.dot(along), 0.9999) << what << ": direction " << s.direction;
    for (int i : s.pixels) EXPECT_EQ(stages.edges.pixels[i].edge_class, s.edge_class) << what;
  }
  std::printf("[ measured ] %zu segments; sides of %d px: lengths %.2f to %.2f px, centroids at most %.4f px off\n",
              stages.segments.size(), kSquarePx, min_length_px, max_length_px, max_off_line_px);
  EXPECT_EQ(stages.segments.size(), sides.size() + outlineSideCount());
}

TEST(EdgeSegments, SegmentsShorterThanTheMinimumAreDropped) {
  const DetectorStages stages(drawnBoard().image);
  EXPECT_TRUE(groupEdgeSegments(stages.edges, 2.0 * kSquarePx).empty());
  EXPECT_EQ(groupEdgeSegments(stages.edges, 1.5).size(), stages.segments.size());
}

TEST(EdgeSegments, BandsOfRowsOnSeveralThreadsGiveTheSameSegments) {
  // Board edges cross the bands' borders (rows 55 and 36, 73 for two and three bands).
  const DetectorStages stages(drawnBoard().image);
  DetectorThreadPool pool;
  for (const int threads : {2, 3, 7}) {
    EdgeSegmentBuffers buffers;
    std::vector<EdgeSegment> segments;
    groupEdgeSegments(stages.edges, stages.options.min_segment_length_px, &buffers, &segments, &pool, threads);
    ASSERT_EQ(segments.size(), stages.segments.size()) << threads << " threads";
    for (size_t k = 0; k < segments.size(); ++k) {
      EXPECT_EQ(segments[k].pixels, stages.segments[k].pixels) << threads << " threads, segment " << k;
      EXPECT_EQ(segments[k].start_px, stages.segments[k].start_px) << threads << " threads, segment " << k;
      EXPECT_EQ(segments[k].end_px, stages.segments[k].end_px) << threads << " threads, segment " << k;
    }
  }
}

}  // namespace
}  // namespace oneshot_calib::core::test
