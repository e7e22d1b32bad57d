// Stage 5 of the detector on hand-made corner graphs: integer grid coordinates,
// rejection of contradictory components, reduction to the largest full rectangle.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "oneshot_calib/detection/grid_assembler.h"

namespace oneshot_calib::core {
namespace {

/// A rows x cols graph of linked corners, row-major indices, alternating parity.
std::vector<CornerCandidate> linkedGrid(int rows, int cols, int first_index = 0) {
  std::vector<CornerCandidate> corners(static_cast<size_t>(rows * cols));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      CornerCandidate& k = corners[static_cast<size_t>(r * cols + c)];
      k.position_px = cv::Point2d(10.0 * c, 10.0 * r);
      k.positive = (r + c) % 2 == 0;
      if (c + 1 < cols) k.right_neighbour = first_index + r * cols + c + 1;
      if (r + 1 < rows) k.down_neighbour = first_index + (r + 1) * cols + c;
    }
  }
  return corners;
}

std::vector<int> range(int first, int count) {
  std::vector<int> v(static_cast<size_t>(count));
  std::iota(v.begin(), v.end(), first);
  return v;
}

TEST(GridAssembler, FullGridInRowMajorOrder) {
  const std::vector<CornerGrid> grids = assembleGrids(linkedGrid(4, 5), 3, 3);
  ASSERT_EQ(grids.size(), 1u);
  EXPECT_EQ(grids[0].rows, 4);
  EXPECT_EQ(grids[0].cols, 5);
  EXPECT_EQ(grids[0].corners, range(0, 20));
}

TEST(GridAssembler, OrderFollowsTheLinksNotTheListOrder) {
  const std::vector<CornerCandidate> grid = linkedGrid(3, 4);
  // List the corners in reverse and renumber the links accordingly.
  const int n = static_cast<int>(grid.size());
  std::vector<CornerCandidate> reversed(grid.rbegin(), grid.rend());
  for (CornerCandidate& k : reversed) {
    if (k.right_neighbour >= 0) k.right_neighbour = n - 1 - k.right_neighbour;
    if (k.down_neighbour >= 0) k.down_neighbour = n - 1 - k.down_neighbour;
  }
  const std::vector<CornerGrid> grids = assembleGrids(reversed, 3, 3);
  ASSERT_EQ(grids.size(), 1u);
  std::vector<int> expected = range(0, n);
  std::reverse(expected.begin(), expected.end());
  EXPECT_EQ(grids[0].corners, expected);
}

TEST(GridAssembler, IncompleteGridReducedToLargestFullRectangle) {
  std::vector<CornerCandidate> corners = linkedGrid(4, 5);
  corners[0].right_neighbour = corners[0].down_neighbour = -1;  // corner (0, 0) lost
  const std::vector<CornerGrid> grids = assembleGrids(corners, 3, 3);
  ASSERT_EQ(grids.size(), 1u);
  EXPECT_EQ(grids[0].rows, 4);  // 4x4 (columns 1..4) beats 3x5 (rows 1..3)
  EXPECT_EQ(grids[0].cols, 4);
  std::vector<int> expected;
  for (int r = 0; r < 4; ++r)
    for (int c = 1; c < 5; ++c) expected.push_back(r * 5 + c);
  EXPECT_EQ(grids[0].corners, expected);
}

TEST(GridAssembler, WrongParityRejectsTheComponent) {
  std::vector<CornerCandidate> corners = linkedGrid(4, 5);
  corners[7].positive = !corners[7].positive;
  EXPECT_TRUE(assembleGrids(corners, 3, 3).empty());
}

TEST(GridAssembler, TwoCornersOnOneCellRejectTheComponent) {
  std::vector<CornerCandidate> corners = linkedGrid(4, 5);
  CornerCandidate extra;  // claims cell (1, 1), which corner 6 holds
  extra.right_neighbour = 7;
  extra.positive = corners[6].positive;
  corners.push_back(extra);
  EXPECT_TRUE(assembleGrids(corners, 3, 3).empty());
}

TEST(GridAssembler, CornerOnTwoCellsRejectsTheComponent) {
  std::vector<CornerCandidate> corners = linkedGrid(4, 5);
  corners[19].right_neighbour = 15;  // the grid's last corner wraps around to row 3's first
  EXPECT_TRUE(assembleGrids(corners, 3, 3).empty());
}

TEST(GridAssembler, SmallGridsDroppedSeparateGridsKept) {
  std::vector<CornerCandidate> corners = linkedGrid(2, 6);
  for (const CornerCandidate& k : linkedGrid(3, 3, 12)) corners.push_back(k);
  for (const CornerCandidate& k : linkedGrid(5, 4, 21)) corners.push_back(k);
  const std::vector<CornerGrid> grids = assembleGrids(corners, 3, 3);
  ASSERT_EQ(grids.size(), 2u);
  EXPECT_EQ(grids[0].corners, range(12, 9));
  EXPECT_EQ(grids[1].rows, 5);
  EXPECT_EQ(grids[1].cols, 4);
  EXPECT_EQ(grids[1].corners, range(21, 20));
  EXPECT_EQ(assembleGrids(corners, 4, 3).size(), 1u);
  EXPECT_EQ(assembleGrids(corners, 2, 2).size(), 3u);
}

}  // namespace
}  // namespace oneshot_calib::core
