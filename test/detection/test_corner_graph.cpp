// Stage 4 of the detector on a drawn checkerboard: one X-junction per inner corner
// and none elsewhere, each with its four segments and its sign, linked to its right
// and down neighbours; three-segment corners where a side is lost; dropped corners
// unlinked.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/detector_stages.h"
#include "support/drawn_checkerboard.h"

namespace oneshot_calib::core::test {
namespace {

constexpr int kRows = 4, kCols = 5;

struct DrawnStages {
  oneshot_calib::test::DrawnCheckerboard board =
      oneshot_calib::test::drawCheckerboard({150, 130}, {20, 20}, kRows, kCols, 18, 0.7);
  DetectorStages stages{board.image};
};

/// For each true inner corner (row-major) the candidate within 0.5 px of it; -1 if
/// none, -2 if several.
std::vector<int> candidateOfCorner(const std::vector<CornerCandidate>& candidates, const Board& truth) {
  std::vector<int> of(truth.corners_px.size(), -1);
  for (size_t k = 0; k < truth.corners_px.size(); ++k)
    for (size_t i = 0; i < candidates.size(); ++i)
      if (cv::norm(candidates[i].position_px - truth.corners_px[k]) < 0.5)
        of[k] = of[k] == -1 ? static_cast<int>(i) : -2;
  return of;
}

bool allFound(const std::vector<int>& of) {
  return std::all_of(of.begin(), of.end(), [](int i) { return i >= 0; });
}

std::string cornerName(int r, int c) { return "corner (" + std::to_string(r) + ", " + std::to_string(c) + ")"; }

TEST(CornerGraph, OneFourSegmentJunctionPerInnerCorner) {
  const DrawnStages d;
  const std::vector<CornerCandidate>& candidates = d.stages.candidates;
  ASSERT_EQ(candidates.size(), static_cast<size_t>(kRows * kCols));
  const std::vector<int> of = candidateOfCorner(candidates, d.board.truth);
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      const int i = of[r * kCols + c];
      ASSERT_GE(i, 0) << cornerName(r, c) << (i == -2 ? ": several candidates" : ": no candidate");
      const CornerCandidate& k = candidates[i];
      // The top-left square is dark, so the top-left quadrant of corner (r, c) is dark when r + c is even.
      EXPECT_EQ(k.positive, (r + c) % 2 == 0) << cornerName(r, c);
      for (int s : {k.left, k.right, k.up, k.down}) ASSERT_GE(s, 0) << cornerName(r, c) << " misses a segment";
      const std::vector<EdgeSegment>& seg = d.stages.segments;
      EXPECT_TRUE(isHorizontal(seg[k.left].edge_class) && isHorizontal(seg[k.right].edge_class)) << cornerName(r, c);
      EXPECT_FALSE(isHorizontal(seg[k.up].edge_class) || isHorizontal(seg[k.down].edge_class)) << cornerName(r, c);
      EXPECT_EQ(isPositive(seg[k.left].edge_class), k.positive) << cornerName(r, c);
      EXPECT_EQ(isPositive(seg[k.up].edge_class), k.positive) << cornerName(r, c);
      EXPECT_NE(isPositive(seg[k.right].edge_class), k.positive) << cornerName(r, c);
      EXPECT_NE(isPositive(seg[k.down].edge_class), k.positive) << cornerName(r, c);
      EXPECT_LT(seg[k.left].centroid_px.x, k.position_px.x) << cornerName(r, c);
      EXPECT_LT(seg[k.up].centroid_px.y, k.position_px.y) << cornerName(r, c);
    }
}

TEST(CornerGraph, LinksFollowTheGrid) {
  DrawnStages d;
  std::vector<CornerCandidate>& candidates = d.stages.candidates;
  linkCornerCandidates(&candidates, std::vector<bool>(candidates.size(), false), d.stages.segments.size());
  const std::vector<int> of = candidateOfCorner(candidates, d.board.truth);
  ASSERT_TRUE(allFound(of));
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      const CornerCandidate& k = candidates[of[r * kCols + c]];
      EXPECT_EQ(k.right_neighbour, c + 1 < kCols ? of[r * kCols + c + 1] : -1) << cornerName(r, c);
      EXPECT_EQ(k.down_neighbour, r + 1 < kRows ? of[(r + 1) * kCols + c] : -1) << cornerName(r, c);
      // Neighbours share the segment between them.
      if (k.right_neighbour >= 0) {
        EXPECT_EQ(k.right, candidates[k.right_neighbour].left) << cornerName(r, c);
      }
      if (k.down_neighbour >= 0) {
        EXPECT_EQ(k.down, candidates[k.down_neighbour].up) << cornerName(r, c);
      }
    }
}

TEST(CornerGraph, DroppedCornersAreNotLinked) {
  DrawnStages d;
  std::vector<CornerCandidate>& candidates = d.stages.candidates;
  const std::vector<int> of = candidateOfCorner(candidates, d.board.truth);
  ASSERT_TRUE(allFound(of));
  std::vector<bool> dropped(candidates.size(), false);
  dropped[of[1 * kCols + 1]] = true;
  linkCornerCandidates(&candidates, dropped, d.stages.segments.size());
  EXPECT_EQ(candidates[of[1 * kCols + 0]].right_neighbour, -1);
  EXPECT_EQ(candidates[of[0 * kCols + 1]].down_neighbour, -1);
  EXPECT_EQ(candidates[of[1 * kCols + 1]].right_neighbour, -1);
  EXPECT_EQ(candidates[of[1 * kCols + 1]].down_neighbour, -1);
  EXPECT_EQ(candidates[of[1 * kCols + 2]].right_neighbour, of[1 * kCols + 3]);
}

TEST(CornerGraph, LostSideLeavesThreeSegmentCorners) {
  const DrawnStages d;
  const std::vector<int> of = candidateOfCorner(d.stages.candidates, d.board.truth);
  ASSERT_TRUE(allFound(of));
  // The vertical side between corners (1, 2) and (2, 2) is lost: both corners keep
  // their other three segments.
  const int lost = d.stages.candidates[of[1 * kCols + 2]].down;
  std::vector<EdgeSegment> segments = d.stages.segments;
  segments.erase(segments.begin() + lost);
  const std::vector<CornerCandidate> candidates = findCornerCandidates(segments, d.stages.options);
  ASSERT_EQ(candidates.size(), static_cast<size_t>(kRows * kCols));
  const std::vector<int> after = candidateOfCorner(candidates, d.board.truth);
  for (int k = 0; k < kRows * kCols; ++k) {
    ASSERT_GE(after[k], 0) << cornerName(k / kCols, k % kCols);
    const CornerCandidate& c = candidates[after[k]];
    const int missing = (c.left < 0) + (c.right < 0) + (c.up < 0) + (c.down < 0);
    const bool next_to_lost = k == 1 * kCols + 2 || k == 2 * kCols + 2;
    EXPECT_EQ(missing, next_to_lost ? 1 : 0) << cornerName(k / kCols, k % kCols);
  }
  EXPECT_LT(candidates[after[1 * kCols + 2]].down, 0);
  EXPECT_LT(candidates[after[2 * kCols + 2]].up, 0);
}

}  // namespace
}  // namespace oneshot_calib::core::test
