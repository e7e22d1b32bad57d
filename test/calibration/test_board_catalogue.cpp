#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "oneshot_calib/calibration/board_catalogue.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

/// Errors of fx0, cx0, cy0 [px] and the baseline [mm] of a calibration against the truth.
struct RigErrors {
  double fx_px, cx_px, cy_px, baseline_mm;
};

RigErrors rigErrors(const CalibrationResult& result, const StereoRig& truth) {
  return {result.rig.left.fx - truth.left.fx, result.rig.left.cx - truth.left.cx, result.rig.left.cy - truth.left.cy,
          1e3 * (result.rig.t_right_left_m.norm() - truth.t_right_left_m.norm())};
}

CalibrationProblem mixedProblem(const synthetic::SyntheticScene& scene) {
  CalibrationProblem problem = synthetic::makeProblem(scene);
  problem.boards = synthetic::mixedSquareCatalogue();
  return problem;
}

std::string messageOf(const std::vector<BoardCatalogueEntry>& entries) {
  try {
    BoardCatalogue catalogue(entries);
  } catch (const InvalidInputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BoardCatalogue, MatchesAGridInEitherOrientation) {
  const BoardCatalogue catalogue({{7, 11, 0.0995}, {5, 13, 0.05}});
  EXPECT_EQ(catalogue.assign(7, 11).kind, BoardAssignment::Kind::kEntry);
  EXPECT_DOUBLE_EQ(catalogue.assign(11, 7).square_m, 0.0995);
  EXPECT_DOUBLE_EQ(catalogue.assign(13, 5).square_m, 0.05);
  const BoardAssignment none = catalogue.assign(9, 9);
  EXPECT_EQ(none.kind, BoardAssignment::Kind::kNone);
  EXPECT_TRUE(none.containing.empty());
  EXPECT_EQ(none.square_m, 0.0);
}

TEST(BoardCatalogue, GivesASubGridTheSquareOfTheEntriesItFits) {
  const BoardCatalogue catalogue({{7, 11, 0.0995}, {5, 13, 0.05}, {7, 7, 0.0995}});
  // 7x10 fits inside 7x11 only; 10x7 is the same grid turned.
  for (const auto& [rows, cols] : {std::pair{7, 10}, std::pair{10, 7}}) {
    const BoardAssignment a = catalogue.assign(rows, cols);
    EXPECT_EQ(a.kind, BoardAssignment::Kind::kSubGrid) << rows << "x" << cols;
    EXPECT_DOUBLE_EQ(a.square_m, 0.0995);
    EXPECT_EQ(a.containing, std::vector<int>{0});
  }
  // 6x6 fits inside 7x11 and 7x7, both of 0.0995 m (and not 5x13: 6 > 5).
  const BoardAssignment both = catalogue.assign(6, 6);
  EXPECT_EQ(both.kind, BoardAssignment::Kind::kSubGrid);
  EXPECT_DOUBLE_EQ(both.square_m, 0.0995);
  EXPECT_EQ(both.containing, (std::vector<int>{0, 2}));
  // 5x11 fits inside 7x11 (0.0995) and 5x13 (0.05): ambiguous, no square.
  const BoardAssignment ambiguous = catalogue.assign(5, 11);
  EXPECT_EQ(ambiguous.kind, BoardAssignment::Kind::kNone);
  EXPECT_EQ(ambiguous.containing, (std::vector<int>{0, 1}));
}

TEST(BoardCatalogue, RejectsBadEntriesNamingThem) {
  EXPECT_NE(messageOf({{7, 11, 0.1}, {11, 7, 0.05}}).find("entry 1 {rows: 11, cols: 7, square_m: 0.05} has the grid of "
                                                           "entry 0 {rows: 7, cols: 11, square_m: 0.1}"),
            std::string::npos);
  EXPECT_NE(messageOf({{7, 11, 0.1}, {7, 11, 0.1}}).find("entry 1"), std::string::npos);
  EXPECT_NE(messageOf({{7, 11, 0.0}}).find("entry 0 {rows: 7, cols: 11, square_m: 0}: square_m"), std::string::npos);
  EXPECT_NE(messageOf({{7, 11, -0.1}}).find("square_m must be finite and positive"), std::string::npos);
  EXPECT_NE(messageOf({{7, 11, std::nan("")}}).find("square_m must be finite"), std::string::npos);
  EXPECT_NE(messageOf({{7, 11, 0.1}, {1, 5, 0.1}}).find("entry 1 {rows: 1, cols: 5"), std::string::npos);
  EXPECT_EQ(messageOf({{7, 11, 0.1}, {5, 7, 0.1}}), "");
}

TEST(BoardCatalogue, MostCommonSquareIsTheSmallestOfTheMostFrequent) {
  EXPECT_DOUBLE_EQ(mostCommonSquare({0.05, 0.12, 0.05, 0.08}), 0.05);
  EXPECT_DOUBLE_EQ(mostCommonSquare({0.12, 0.08, 0.12, 0.08}), 0.08);
  EXPECT_DOUBLE_EQ(mostCommonSquare({}), 0.0);
}

TEST(MixedSquares, CalibrateAsAccuratelyAsOneSquare) {
  // Seeds 31-40 (no other test or tuning uses them), 0.03 px noise: the RMS errors of
  // the mixed scene (squares 0.05, 0.08, 0.12 m) stay within those of the one-square
  // scene (0.06 m) plus a margin; the same mixed corners calibrated with one square
  // give a baseline far off (the test could fail).
  double single2[4] = {0, 0, 0, 0}, mixed2[4] = {0, 0, 0, 0}, wrong_baseline2 = 0.0;
  const int seeds = 10;
  for (unsigned seed = 31; seed < 31 + seeds; ++seed) {
    synthetic::SyntheticSceneOptions options;
    options.seed = seed;
    const synthetic::SyntheticScene single = synthetic::makeKittiLikeScene(options);
    const synthetic::SyntheticScene mixed = synthetic::makeMixedSquareScene(options);
    const RigErrors s = rigErrors(StereoCalibrator().calibrate(synthetic::makeProblem(single)), single.rig);
    const CalibrationResult result = StereoCalibrator().calibrate(mixedProblem(mixed));
    const RigErrors m = rigErrors(result, mixed.rig);
    EXPECT_TRUE(result.left_out_boards.empty());
    EXPECT_DOUBLE_EQ(result.square_m, 0.05);  // eight 7x5 / 5x7 boards
    CalibrationProblem one_square = synthetic::makeProblem(mixed);
    one_square.options.square_m = 0.08;
    wrong_baseline2 += std::pow(rigErrors(StereoCalibrator().calibrate(one_square), mixed.rig).baseline_mm, 2);
    const double sv[4] = {s.fx_px, s.cx_px, s.cy_px, s.baseline_mm}, mv[4] = {m.fx_px, m.cx_px, m.cy_px, m.baseline_mm};
    for (int k = 0; k < 4; ++k) {
      single2[k] += sv[k] * sv[k];
      mixed2[k] += mv[k] * mv[k];
    }
  }
  const char* names[4] = {"fx0 [px]", "cx0 [px]", "cy0 [px]", "baseline [mm]"};
  const double margin[4] = {0.5, 0.5, 0.5, 0.1};
  for (int k = 0; k < 4; ++k) {
    const double single_rms = std::sqrt(single2[k] / seeds), mixed_rms = std::sqrt(mixed2[k] / seeds);
    std::printf("[ measured ] RMS error %s: one square %.3f, mixed squares %.3f\n", names[k], single_rms, mixed_rms);
    EXPECT_LE(mixed_rms, 1.5 * single_rms + margin[k]) << names[k];
  }
  // With one square the disparity model pairs the boards of one square only (the
  // 0.05 m ones) and the baseline comes out scaled by 0.08 / 0.05.
  const double wrong_baseline_rms = std::sqrt(wrong_baseline2 / seeds);
  std::printf("[ measured ] RMS baseline error of the mixed scene with one square 0.08 m: %.1f mm\n",
              wrong_baseline_rms);
  EXPECT_GT(wrong_baseline_rms, 50.0);
}

TEST(MixedSquares, EachBoardCarriesItsSquareAndUnknownGridsAreLeftOut) {
  const synthetic::SyntheticScene scene = synthetic::makeMixedSquareScene();
  CalibrationProblem problem = synthetic::makeProblem(scene);
  problem.boards = BoardCatalogue({{7, 11, 0.12}, {7, 5, 0.05}});  // no 15x5: fits none
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  int left_out = 0;
  for (const LeftOutBoard& b : result.left_out_boards) {
    EXPECT_EQ(b.rows * b.cols, 75);
    EXPECT_EQ(b.reason, "fits no catalogue entry");
    ++left_out;
  }
  EXPECT_EQ(left_out, 2);  // the 15x5 board in each camera
  for (const BoardResidual& b : result.boards) {
    EXPECT_DOUBLE_EQ(b.square_m, b.rows * b.cols == 77 ? 0.12 : 0.05);
    EXPECT_LT(b.rms_px, 0.1);
  }
  for (const BoardPoseEstimate& pose : result.board_poses) EXPECT_GT(pose.square_m, 0.0);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
