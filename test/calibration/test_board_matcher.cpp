#include <gtest/gtest.h>

#include <algorithm>

#include "oneshot_calib/calibration/board_matcher.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

synthetic::SyntheticSceneOptions noiseFree() {
  synthetic::SyntheticSceneOptions options;
  options.noise_px = 0.0;
  options.jitter = false;
  return options;
}

/// Expects every board seen in both images to be paired with its own partner and
/// every other board to be unpaired.
void expectTruePairs(const synthetic::SyntheticScene& scene, const BoardMatching& matching) {
  size_t expected_pairs = 0;
  for (size_t b = 0; b < scene.boards.size(); ++b) {
    const int l = scene.left_of_board[b], r = scene.right_of_board[b];
    const auto it = std::find_if(matching.pairs.begin(), matching.pairs.end(),
                                 [&](const BoardPair& p) { return p.left == l || p.right == r; });
    if (l >= 0 && r >= 0) {
      ++expected_pairs;
      ASSERT_NE(it, matching.pairs.end()) << "board " << b << " is not paired";
      EXPECT_EQ(it->left, l) << "board " << b;
      EXPECT_EQ(it->right, r) << "board " << b;
      EXPECT_EQ(it->quarter_turns, 0) << "board " << b;
    } else {
      EXPECT_EQ(it, matching.pairs.end()) << "board " << b << " is seen once but paired";
    }
  }
  EXPECT_EQ(matching.pairs.size(), expected_pairs);
  EXPECT_EQ(matching.pairs.size() + matching.unpaired_left.size(), scene.frame.left.size());
  EXPECT_EQ(matching.pairs.size() + matching.unpaired_right.size(), scene.frame.right.size());
}

/// Drops the right board of physical board b and renumbers the scene's indices.
void dropRightBoard(synthetic::SyntheticScene* scene, int b) {
  const int removed = scene->right_of_board[b];
  scene->frame.right.erase(scene->frame.right.begin() + removed);
  for (int& r : scene->right_of_board) r = r == removed ? -1 : (r > removed ? r - 1 : r);
}

}  // namespace

TEST(BoardMatcher, PairsEveryBoardOfTheKittiLikeScene) {
  const synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(1, 0.05);
  ASSERT_EQ(scene.frame.left.size(), 12u);
  ASSERT_EQ(scene.frame.right.size(), 12u);
  expectTruePairs(scene, BoardMatcher().match(scene.frame.left, scene.frame.right));
}

TEST(BoardMatcher, LeftMostBoardOutsideTheRightImageShiftsNoPair) {
  std::vector<synthetic::BoardPlacement> layout = synthetic::kittiLikeLayout();
  layout[0] = {0.09, 0.32, 3.2, 5, 20, 0, 7, 11};  // near and left: leaves the right image
  const StereoRig rig = StereoRig::kitti_2011_09_26();
  const synthetic::SyntheticSceneOptions options = noiseFree();
  const synthetic::SyntheticScene scene = synthetic::renderScene(rig, synthetic::placeBoards(rig, layout, options), options);
  ASSERT_GE(scene.left_of_board[0], 0);
  ASSERT_EQ(scene.right_of_board[0], -1);
  const BoardMatching matching = BoardMatcher().match(scene.frame.left, scene.frame.right);
  expectTruePairs(scene, matching);
  EXPECT_EQ(matching.unpaired_left, std::vector<int>{scene.left_of_board[0]});
}

TEST(BoardMatcher, BoardMissingBesideATwinShiftsNoPair) {
  // Boards 4 and 5 have the same size, height and distance side by side: without
  // board 4's right view, the paper's rule would give board 4 board 5's partner.
  synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(noiseFree());
  dropRightBoard(&scene, 4);
  expectTruePairs(scene, BoardMatcher().match(scene.frame.left, scene.frame.right));
  // The same with the left view missing instead.
  synthetic::SyntheticScene other = synthetic::makeKittiLikeScene(noiseFree());
  other.frame.left.erase(other.frame.left.begin() + other.left_of_board[5]);
  const int removed = other.left_of_board[5];
  for (int& l : other.left_of_board) l = l == removed ? -1 : (l > removed ? l - 1 : l);
  expectTruePairs(other, BoardMatcher().match(other.frame.left, other.frame.right));
}

TEST(BoardMatcher, SymmetricGridStartedAtAnotherCornerIsReindexed) {
  const StereoRig rig = StereoRig::kitti_2011_09_26();
  const std::vector<synthetic::BoardPlacement> layout = {{0.3, 0.5, 5.0, 10, 20, 0, 6, 6},
                                                         {0.5, 0.5, 6.0, -10, -10, 5, 6, 6},
                                                         {0.7, 0.5, 4.5, 5, -25, -5, 6, 6}};
  const synthetic::SyntheticSceneOptions options = noiseFree();
  synthetic::SyntheticScene scene = synthetic::renderScene(rig, synthetic::placeBoards(rig, layout, options), options);
  ASSERT_EQ(scene.frame.right.size(), 3u);
  const std::vector<Board> true_right = scene.frame.right;
  scene.frame.right[0] = rotateGrid(true_right[0], 2);
  scene.frame.right[1] = rotateGrid(true_right[1], 1);
  const BoardMatching matching = BoardMatcher().match(scene.frame.left, scene.frame.right);
  ASSERT_EQ(matching.pairs.size(), 3u);
  for (const BoardPair& pair : matching.pairs) {
    EXPECT_EQ(pair.left, pair.right);
    const Board aligned = rotateGrid(scene.frame.right[pair.right], pair.quarter_turns);
    for (size_t k = 0; k < aligned.corners_px.size(); ++k)
      ASSERT_NEAR(cv::norm(aligned.corners_px[k] - true_right[pair.right].corners_px[k]), 0.0, 1e-9);
  }
}

TEST(BoardMatcher, RejectsPairsWithOtherHeightOrCornerCount) {
  synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(noiseFree());
  const int shifted = scene.right_of_board[7];
  for (cv::Point2d& c : scene.frame.right[shifted].corners_px) c.y -= 60.0;
  const BoardMatching matching = BoardMatcher().match(scene.frame.left, scene.frame.right);
  EXPECT_NE(std::find(matching.unpaired_right.begin(), matching.unpaired_right.end(), shifted),
            matching.unpaired_right.end());
  EXPECT_EQ(matching.pairs.size(), 11u);

  BoardMatcherOptions tight;
  tight.max_vertical_offset_px = 5.0;
  std::vector<Board> left = {scene.frame.left[scene.left_of_board[2]]};
  std::vector<Board> right = {rotateGrid(scene.frame.right[scene.right_of_board[2]], 1)};  // 5x7 against 7x5
  EXPECT_TRUE(BoardMatcher(tight).match(left, right).pairs.empty());
}

TEST(BoardMatcher, PairsAThousandSameSizeBoards) {
  // 40 x 25 boards of one size, each with same-size neighbours within the disparity
  // range; the left-most column partly leaves the right image.
  synthetic::SyntheticSceneOptions options;
  options.seed = 7;
  const synthetic::SyntheticScene scene = synthetic::makeBoardWallScene(40, 25, options);
  ASSERT_EQ(scene.boards.size(), 1000u);
  ASSERT_GT(scene.frame.right.size(), 950u);
  expectTruePairs(scene, BoardMatcher().match(scene.frame.left, scene.frame.right));
}

TEST(BoardMatcher, BoardsOfSeveralSquareSizesShareOneDisparityModel) {
  // Boards of squares 0.05 and 0.12 m at the same depths: their apparent square
  // sizes differ by 2.4 times at the same disparity. With the square of each board
  // the disparity model holds for all of them.
  std::vector<synthetic::BoardPlacement> layout = synthetic::kittiLikeLayout();
  for (size_t b = 0; b < layout.size(); ++b) layout[b].square_m = b % 2 == 0 ? 0.05 : 0.12;
  const StereoRig rig = StereoRig::kitti_2011_09_26();
  const synthetic::SyntheticSceneOptions options = noiseFree();
  const synthetic::SyntheticScene scene = synthetic::renderScene(rig, synthetic::placeBoards(rig, layout, options), options);
  std::vector<double> squares(scene.frame.left.size());
  for (size_t b = 0; b < layout.size(); ++b)
    if (scene.left_of_board[b] >= 0) squares[scene.left_of_board[b]] = layout[b].square_m;
  expectTruePairs(scene, BoardMatcher().match(scene.frame.left, scene.frame.right, squares));
}

TEST(BoardMatcher, RotateGridTurnsTheIndexing) {
  Board board;
  board.rows = 2;
  board.cols = 3;
  for (int i = 0; i < 6; ++i) board.corners_px.emplace_back(i, 10 * i);
  const Board turned = rotateGrid(board, 1);
  EXPECT_EQ(turned.rows, 3);
  EXPECT_EQ(turned.cols, 2);
  EXPECT_EQ(turned.corner(0, 0), board.corner(0, 2));  // top-right becomes top-left
  EXPECT_EQ(turned.corner(0, 1), board.corner(1, 2));
  EXPECT_EQ(rotateGrid(board, 2).corner(0, 0), board.corner(1, 2));
  const Board full = rotateGrid(board, 4);
  EXPECT_EQ(full.corners_px, board.corners_px);
  EXPECT_EQ(rotateGrid(board, -1).corners_px, rotateGrid(board, 3).corners_px);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
