#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "oneshot_calib/calibration/board_matcher.h"
#include "oneshot_calib/calibration/bundle_adjustment.h"
#include "oneshot_calib/calibration/mono_consistency_check.h"
#include "oneshot_calib/calibration/pair_repairer.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"
#include "support/sub_grid_cut.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

/// One camera's view of a layout board cut to a sub-grid, then re-indexed by turns.
struct Cut {
  int board;  ///< index in kittiLikeLayout()
  CameraId camera;
  int r0, c0, rows, cols;
  int turns;
};

void applyCut(synthetic::SyntheticScene* scene, const Cut& cut) {
  std::vector<Board>& boards = cut.camera == CameraId::kLeft ? scene->frame.left : scene->frame.right;
  const int index = (cut.camera == CameraId::kLeft ? scene->left_of_board : scene->right_of_board)[cut.board];
  ASSERT_GE(index, 0);
  boards[index] = rotateGrid(test::cropBoard(boards[index], cut.r0, cut.c0, cut.rows, cut.cols), cut.turns);
}

/// Drops one camera's view of a layout board (ids of the others stay).
void dropView(synthetic::SyntheticScene* scene, int board, CameraId camera) {
  std::vector<Board>& boards = camera == CameraId::kLeft ? scene->frame.left : scene->frame.right;
  std::vector<int>& of_board = camera == CameraId::kLeft ? scene->left_of_board : scene->right_of_board;
  const int removed = of_board[board];
  boards.erase(boards.begin() + removed);
  for (int& i : of_board) i = i == removed ? -1 : (i > removed ? i - 1 : i);
}

const BoardPoseEstimate* poseWith(const CalibrationResult& result, int left_id, int right_id) {
  const auto it = std::find_if(result.board_poses.begin(), result.board_poses.end(), [&](const BoardPoseEstimate& p) {
    return (left_id < 0 || p.left_id == left_id) && (right_id < 0 || p.right_id == right_id);
  });
  return it == result.board_poses.end() ? nullptr : &*it;
}

const BoardResidual* residualOf(const CalibrationResult& result, CameraId camera, int id) {
  for (const BoardResidual& b : result.boards)
    if (b.camera == camera && b.board_id == id) return &b;
  return nullptr;
}

}  // namespace

TEST(SubGridPairer, PairsCutViewsAtTheirOffsetAndTurn) {
  synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(3, 0.03);
  const std::vector<Cut> cuts = {
      {2, CameraId::kRight, 0, 1, 7, 4, 0},    // 7x5 -> 7x4, one column off the left
      {11, CameraId::kRight, 3, 0, 12, 5, 0},  // 15x5 -> 12x5, three rows off the top
      {0, CameraId::kLeft, 1, 2, 5, 9, 2},     // 7x11 -> 5x9, started at the other corner
      {8, CameraId::kRight, 1, 0, 6, 5, 1},    // 7x5 -> 6x5, a quarter turn
      {9, CameraId::kRight, 2, 1, 4, 3, 3},    // 7x5 -> 4x3 inside, three quarter turns
  };
  for (const Cut& cut : cuts) applyCut(&scene, cut);
  const CalibrationResult result = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
  for (const Cut& cut : cuts) {
    const int left_id = scene.frame.left[scene.left_of_board[cut.board]].id;
    const int right_id = scene.frame.right[scene.right_of_board[cut.board]].id;
    const BoardPoseEstimate* pose = poseWith(result, left_id, right_id);
    ASSERT_NE(pose, nullptr) << "board " << cut.board << " is not paired";
    const Board& full = cut.camera == CameraId::kLeft ? scene.frame.right[scene.right_of_board[cut.board]]
                                                      : scene.frame.left[scene.left_of_board[cut.board]];
    EXPECT_EQ(pose->rows, full.rows) << "board " << cut.board;
    EXPECT_EQ(pose->cols, full.cols) << "board " << cut.board;
    const BoardResidual* cut_view = residualOf(result, cut.camera, cut.camera == CameraId::kLeft ? left_id : right_id);
    ASSERT_NE(cut_view, nullptr);
    EXPECT_EQ(cut_view->row_offset, cut.r0) << "board " << cut.board;
    EXPECT_EQ(cut_view->col_offset, cut.c0) << "board " << cut.board;
    EXPECT_EQ(cut_view->rows * cut_view->cols, cut.rows * cut.cols);
    EXPECT_LT(cut_view->rms_px, 0.1) << "board " << cut.board;
  }
  EXPECT_LT(result.rms_total_px, 0.05);
}

TEST(SubGridPairer, ACutViewBesideATwinPairsWithItsOwnBoardOnly) {
  // Boards 4 and 5 are 7x5 side by side at the same depth. Board 4's right view is
  // cut to 7x4 and board 5's right view is missing: left 4 and left 5 are both
  // fuller views seen once, of the same size; only left 4 is where the cut view is.
  synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(4, 0.03);
  applyCut(&scene, {4, CameraId::kRight, 0, 0, 7, 4, 0});
  dropView(&scene, 5, CameraId::kRight);
  const int left4 = scene.frame.left[scene.left_of_board[4]].id, left5 = scene.frame.left[scene.left_of_board[5]].id;
  const int right4 = scene.frame.right[scene.right_of_board[4]].id;
  const CalibrationResult paired = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
  EXPECT_NE(poseWith(paired, left4, right4), nullptr);
  const BoardPoseEstimate* twin = poseWith(paired, left5, -1);
  ASSERT_NE(twin, nullptr);
  EXPECT_EQ(twin->right_id, -1);

  // Without board 4's left view the twin is the only fuller view left: no pair.
  dropView(&scene, 4, CameraId::kLeft);
  const CalibrationResult alone = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
  const BoardPoseEstimate* cut = poseWith(alone, -1, right4);
  ASSERT_NE(cut, nullptr);
  EXPECT_EQ(cut->left_id, -1);
  EXPECT_EQ(poseWith(alone, left5, -1)->right_id, -1);
}

TEST(SubGridPairer, ASubGridOfACatalogueEntryGetsItsSquareAndIsPaired) {
  // Mixed squares; board 11's (15x5, 0.08 m) right view cut to 12x5, a grid of no
  // entry but inside the 15x5 entry only.
  synthetic::SyntheticSceneOptions options;
  options.seed = 5;
  synthetic::SyntheticScene scene = synthetic::makeMixedSquareScene(options);
  applyCut(&scene, {11, CameraId::kRight, 2, 0, 12, 5, 0});
  CalibrationProblem problem = synthetic::makeProblem(scene);
  problem.boards = synthetic::mixedSquareCatalogue();
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  EXPECT_TRUE(result.left_out_boards.empty());
  const int right_id = scene.frame.right[scene.right_of_board[11]].id;
  const BoardResidual* cut = residualOf(result, CameraId::kRight, right_id);
  ASSERT_NE(cut, nullptr);
  EXPECT_DOUBLE_EQ(cut->square_m, 0.08);
  EXPECT_EQ(cut->row_offset, 2);
  EXPECT_NE(poseWith(result, scene.frame.left[scene.left_of_board[11]].id, right_id), nullptr);
}

/// The matching of a scene's boards by their layout index, but for the boards `left_out`.
BoardMatching trueMatchingWithout(const synthetic::SyntheticScene& scene, const std::vector<int>& left_out) {
  BoardMatching matching;
  for (size_t b = 0; b < scene.boards.size(); ++b) {
    if (std::find(left_out.begin(), left_out.end(), static_cast<int>(b)) != left_out.end()) continue;
    if (scene.left_of_board[b] >= 0 && scene.right_of_board[b] >= 0)
      matching.pairs.push_back({scene.left_of_board[b], scene.right_of_board[b], 0});
  }
  return matching;
}

TEST(SubGridPairer, PairsSameSizeViewsTheMatcherLeftUnpaired) {
  // The matching misses boards 4 and 5 (7x5 twins side by side at one depth) and board
  // 0 (7x11): each is paired with its own other view by the solved rig's prediction.
  synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(3, 0.03);
  CalibrationProblem problem = synthetic::makeProblem(scene);
  const std::vector<int> missed = {0, 4, 5};
  problem.frames.front().matching = trueMatchingWithout(scene, missed);
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  for (int b : missed) {
    const int left_id = scene.frame.left[scene.left_of_board[b]].id;
    const int right_id = scene.frame.right[scene.right_of_board[b]].id;
    EXPECT_NE(poseWith(result, left_id, right_id), nullptr) << "board " << b << " is not paired";
  }
  int both = 0;
  for (size_t b = 0; b < scene.boards.size(); ++b) both += scene.left_of_board[b] >= 0 && scene.right_of_board[b] >= 0;
  EXPECT_EQ(result.board_poses.size(), scene.frame.left.size() + scene.frame.right.size() - both);
  EXPECT_LT(result.rms_total_px, 0.05);
}

TEST(SubGridPairer, LeavesSameSizeViewsOfAGuessedSquareUnpaired) {
  // Board 11 (15x5, 0.08 m) cut to 12x5 in both cameras: a grid of no entry, its square
  // a guess from the entry it fits inside; unmatched, it is not paired at the same size.
  synthetic::SyntheticSceneOptions options;
  options.seed = 5;
  synthetic::SyntheticScene scene = synthetic::makeMixedSquareScene(options);
  applyCut(&scene, {11, CameraId::kLeft, 2, 0, 12, 5, 0});
  applyCut(&scene, {11, CameraId::kRight, 2, 0, 12, 5, 0});
  CalibrationProblem problem = synthetic::makeProblem(scene);
  problem.boards = synthetic::mixedSquareCatalogue();
  problem.frames.front().matching = trueMatchingWithout(scene, {11});
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  const int left_id = scene.frame.left[scene.left_of_board[11]].id;
  const int right_id = scene.frame.right[scene.right_of_board[11]].id;
  EXPECT_EQ(poseWith(result, left_id, right_id), nullptr);
  EXPECT_NE(poseWith(result, left_id, -1), nullptr);
  EXPECT_NE(poseWith(result, -1, right_id), nullptr);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

static bool hasWarning(const CalibrationResult& result, const std::string& text) {
  return std::any_of(result.warnings.begin(), result.warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

/// Cuts layout board `board` to two views of the same size, the left one at (r0, c0)
/// and the right one at (r0 + dr, c0 + dc) of the true grid; asserts that the matcher
/// pairs them (at grid offset 0: every corner with its neighbour). Returns the views'
/// ids (left, right).
/// `right_turns`: the right view's corners re-indexed by that many quarter turns.
std::pair<int, int> cutApart(synthetic::SyntheticScene* scene, int board, int rows, int cols, int dr, int dc,
                             int right_turns = 0) {
  applyCut(scene, {board, CameraId::kLeft, 0, 0, rows, cols, 0});
  applyCut(scene, {board, CameraId::kRight, dr, dc, rows, cols, right_turns});
  const int left_id = scene->frame.left[scene->left_of_board[board]].id;
  const int right_id = scene->frame.right[scene->right_of_board[board]].id;
  const BoardMatching matching = BoardMatcher().match(scene->frame.left, scene->frame.right);
  EXPECT_TRUE(std::any_of(matching.pairs.begin(), matching.pairs.end(), [&](const BoardPair& p) {
    return scene->frame.left[p.left].id == left_id && scene->frame.right[p.right].id == right_id;
  })) << "the matcher did not pair the two views of board " << board << ": no test";
  return {left_id, right_id};
}

/// The pair is one placement again, the right view at (dr, dc) from the left one.
void expectRePaired(const CalibrationResult& result, std::pair<int, int> ids, int dr, int dc) {
  EXPECT_TRUE(hasWarning(result, "left board " + std::to_string(ids.first) + " and right board " +
                                     std::to_string(ids.second)))
      << (result.warnings.empty() ? "no warning" : result.warnings.front());
  EXPECT_TRUE(hasWarning(result, "grid offset (rows, columns) of (" + std::to_string(dr) + ", " + std::to_string(dc)));
  const BoardPoseEstimate* pose = poseWith(result, ids.first, ids.second);
  ASSERT_NE(pose, nullptr) << "not re-paired";
  const BoardResidual* left = residualOf(result, CameraId::kLeft, ids.first);
  const BoardResidual* right = residualOf(result, CameraId::kRight, ids.second);
  ASSERT_TRUE(left && right);
  EXPECT_EQ(right->row_offset - left->row_offset, dr);
  EXPECT_EQ(right->col_offset - left->col_offset, dc);
  EXPECT_EQ(pose->rows, left->rows + std::abs(dr));
  EXPECT_EQ(pose->cols, left->cols + std::abs(dc));
  EXPECT_LT(right->rms_px, 0.1);
}

void expectLikeClean(const CalibrationResult& repaired, const CalibrationResult& clean) {
  EXPECT_LT(repaired.rms_total_px, 1.5 * clean.rms_total_px);
  EXPECT_NEAR(repaired.rig.left.fx, clean.rig.left.fx, 1.0);
  EXPECT_NEAR(repaired.rig.left.cx, clean.rig.left.cx, 1.0);
  EXPECT_NEAR(repaired.rig.t_right_left_m.norm(), clean.rig.t_right_left_m.norm(), 5e-4);
}

TEST(SubGridPairer, SameSizeViewsOfDifferentPartsOfABoardAreRePairedAtTheirOffset) {
  // Board 8 (7x5) found as 6x5 in both cameras, rows 0-5 on the left and rows 1-6 on
  // the right (as blurred seed 29 gives, docs/benchmarks.md): the matcher pairs the two
  // 6x5 views, every corner of the pair with its neighbour. The stereo solve then fits
  // far worse than each camera alone; the calibrator finds the pair, places the right
  // view on the left one's board through the rig solved without the pair and re-pairs
  // them one row apart, and says so.
  synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(3, 0.03);
  const CalibrationResult clean = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
  EXPECT_FALSE(hasWarning(clean, "show different corners"));
  EXPECT_FALSE(hasWarning(clean, "paired with the wrong corners"));
  const std::pair<int, int> ids = cutApart(&scene, 8, 6, 5, 1, 0);
  const CalibrationResult repaired = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
  expectRePaired(repaired, ids, 1, 0);
  EXPECT_EQ(repaired.board_poses.size(), clean.board_poses.size());
  expectLikeClean(repaired, clean);
  // A warm start from the repaired result (the refinement's) has its placements.
  const CalibrationResult warm = StereoCalibrator().calibrateFrom(synthetic::makeProblem(scene), repaired);
  EXPECT_NE(poseWith(warm, ids.first, ids.second), nullptr);
  EXPECT_NEAR(warm.rig.left.fx, repaired.rig.left.fx, 1e-3);
  EXPECT_NEAR(warm.rms_total_px, repaired.rms_total_px, 1e-6);
}

TEST(SubGridPairer, AMispairedViewIndexedFromTheOtherCornerIsRePaired) {
  // As above, the right view's corners indexed from the opposite corner (a half turn,
  // which a 6x5 grid allows): whichever turn the matcher pairs it at, the repair
  // places it at its true corners.
  synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(3, 0.03);
  const CalibrationResult clean = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
  const std::pair<int, int> ids = cutApart(&scene, 8, 6, 5, 1, 0, 2);
  const CalibrationResult repaired = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
  EXPECT_TRUE(hasWarning(repaired, "re-paired")) << (repaired.warnings.empty() ? "no warning" : repaired.warnings.front());
  const BoardPoseEstimate* pose = poseWith(repaired, ids.first, ids.second);
  ASSERT_NE(pose, nullptr) << "not re-paired";
  EXPECT_EQ(pose->rows * pose->cols, 7 * 5);
  const BoardResidual* right = residualOf(repaired, CameraId::kRight, ids.second);
  ASSERT_NE(right, nullptr);
  EXPECT_LT(right->rms_px, 0.1);
  expectLikeClean(repaired, clean);
}

TEST(SubGridPairer, TwoMispairedBoardsAreBothRePaired) {
  // Board 8 as above, and board 9 (7x5) as 7x4 in both cameras, columns 0-3 on the
  // left and 1-4 on the right: two pairs at offset 0, the greedy repair takes them in
  // two rounds.
  synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(3, 0.03);
  const CalibrationResult clean = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
  const std::pair<int, int> rows_apart = cutApart(&scene, 8, 6, 5, 1, 0);
  const std::pair<int, int> cols_apart = cutApart(&scene, 9, 7, 4, 0, 1);
  const CalibrationResult repaired = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
  expectRePaired(repaired, rows_apart, 1, 0);
  expectRePaired(repaired, cols_apart, 0, 1);
  EXPECT_EQ(repaired.board_poses.size(), clean.board_poses.size());
  expectLikeClean(repaired, clean);
}

TEST(SubGridPairer, TheRepairStaysWithinItsBoundOfSolves) {
  // The two pairs above through the repairer itself: two steps, both re-paired, at
  // most kMaxRepairedPairs x (pairs + 1) solves; an unflagged start is not touched.
  synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(3, 0.03);
  const CalibrationProblem clean_problem = synthetic::makeProblem(scene);
  cutApart(&scene, 8, 6, 5, 1, 0);
  cutApart(&scene, 9, 7, 4, 0, 1);
  for (const bool cut : {false, true}) {
    const CalibrationProblem problem = cut ? synthetic::makeProblem(scene) : clean_problem;
    CalibrationStart start = startCalibration(problem);
    BundleAdjustment(start.targets, problem.options, true, start.weighted, &start.parameters).solve();
    const double rms_px = cornerRmsPx(start.targets, start.parameters, problem);
    const std::optional<double> mono_rms_px = largerMonoRmsPx(problem);
    ASSERT_TRUE(mono_rms_px);
    const std::optional<PairRepair> repair = repairMispairedPairs(start.targets, rms_px, *mono_rms_px, problem);
    if (!cut) {
      EXPECT_FALSE(repair) << "a clean start repaired";
      continue;
    }
    ASSERT_TRUE(repair);
    int pairs = 0;
    for (const CalibrationTarget& t : start.targets) pairs += t.seenLeft() && t.seenRight();
    std::printf("stereo RMS %.3f px, mono %.3f px, repaired %.3f px; %d pairs, %d solves\n", rms_px, *mono_rms_px,
                repair->rms_px, pairs, repair->solves);
    EXPECT_TRUE(repair->fits);
    ASSERT_EQ(repair->steps.size(), 2u);
    for (const RepairStep& step : repair->steps) EXPECT_TRUE(step.re_paired) << "board " << step.left_id;
    EXPECT_LE(repair->solves, kMaxRepairedPairs * (pairs + 1));
    EXPECT_EQ(repair->targets.size(), start.targets.size());
  }
}
