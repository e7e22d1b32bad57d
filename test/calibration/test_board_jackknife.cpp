#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "oneshot_calib/calibration/board_jackknife.h"
#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_summary.h"
#include "oneshot_calib/calibration/parameter_uncertainty.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

BoardInfluence influence(std::initializer_list<double> shift) {
  BoardInfluence i;
  i.solved = true;
  i.shift = Eigen::Map<const Eigen::VectorXd>(shift.begin(), static_cast<Eigen::Index>(shift.size()));
  return i;
}

BoardInfluence unsolved() {
  BoardInfluence i;
  i.reason = "degenerate";
  i.shift = Eigen::VectorXd::Constant(2, std::numeric_limits<double>::quiet_NaN());
  return i;
}

/// Adds to every board in both cameras its own whole-board warp: an affine map of the
/// board's grid coordinates (in [-1, 1]) with coefficients of sigma warp_px, the error
/// a homography absorbs and independent corner noise does not mimic.
void warpBoards(synthetic::SyntheticScene* scene, unsigned seed, double warp_px) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> coefficient(0.0, warp_px);
  for (std::vector<Board>* boards : {&scene->frame.left, &scene->frame.right}) {
    for (Board& b : *boards) {
      double a[6];
      for (double& value : a) value = coefficient(rng);
      for (int r = 0; r < b.rows; ++r) {
        for (int c = 0; c < b.cols; ++c) {
          const double x = 2.0 * c / (b.cols - 1) - 1.0, y = 2.0 * r / (b.rows - 1) - 1.0;
          cv::Point2d& corner = b.corners_px[r * b.cols + c];
          corner.x += a[0] + a[1] * x + a[2] * y;
          corner.y += a[3] + a[4] * x + a[5] * y;
        }
      }
    }
  }
}

}  // namespace

TEST(BoardJackknife, IsTheJackknifeCovarianceOfTheSolvedShifts) {
  // Shifts of (a, b): mean (1, 0); centred (0, 1), (-1, -1), (1, 0); sum of outer
  // products [[2, 1], [1, 2]], times (n - 1) / n = 2 / 3.
  const BoardCovariance board = boardJackknife({influence({1.0, 1.0}), unsolved(), influence({0.0, -1.0}),
                                                influence({2.0, 0.0})});
  EXPECT_EQ(board.boards, 3);
  EXPECT_EQ(board.unsolved, 1);
  ASSERT_EQ(board.covariance.rows(), 2);
  EXPECT_NEAR(board.covariance(0, 0), 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(board.covariance(0, 1), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(board.covariance(1, 0), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(board.covariance(1, 1), 4.0 / 3.0, 1e-12);
}

TEST(BoardJackknife, TooFewSolvedRemovalsOrMixedLengthsAreErrors) {
  try {
    boardJackknife({influence({1.0}), influence({2.0}), unsolved()});
    FAIL() << "no error";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("only 2 of 3 boards"), std::string::npos) << e.what();
  }
  EXPECT_THROW(boardJackknife({influence({1.0}), influence({2.0, 1.0}), influence({3.0})}), InvalidInputError);
}

TEST(BoardJackknife, WeakFlagsGoByTheLargerSigma) {
  CalibrationProblem problem = synthetic::makeProblem(synthetic::makeKittiLikeScene(2, 0.01));
  problem.options.max_sigma_focal_px = 1e6;  // no parameter is weak by its formal sigma alone
  problem.options.max_sigma_principal_px = 1e6;
  problem.options.max_sigma_translation_m = 1e3;
  problem.options.max_relative_sigma = 1e6;
  problem.options.max_correlation = 1.0;
  CalibrationResult result = StereoCalibrator().calibrate(problem);
  ASSERT_TRUE(result.board_sigmas);
  EXPECT_TRUE(result.weakly_constrained.empty());
  BoardCovariance board;
  board.covariance = 4.0 * result.covariance;
  const int fx = result.parameterIndex("left.fx");
  board.covariance(fx, fx) = 1e14;  // board sigma 1e7 px
  fillBoardSigmas(board, problem, &result);
  EXPECT_NEAR(result.parameters[fx].board_sigma, 1e7, 1.0);
  EXPECT_NEAR(result.parameter("left.cx").board_sigma, 2.0 * result.parameter("left.cx").sigma, 1e-9);
  ASSERT_EQ(result.weakly_constrained, std::vector<std::string>{"left.fx"});
  EXPECT_EQ(result.parameters[fx].weak_reason, "sigma 1e+07 exceeds 1e+06");
  const std::string summary = calibrationSummary(result);
  EXPECT_NE(summary.find("board +- 1e+07"), std::string::npos) << summary;
  board.covariance.resize(3, 3);
  EXPECT_THROW(fillBoardSigmas(board, problem, &result), InvalidInputError);
}

TEST(BoardJackknife, BoardSigmasCoverTheTruthWhenCornerErrorsAreCorrelatedWithinBoards) {
  // Seeds 1-6; every board warped (0.03 px coefficients) on top of 0.02 px white noise,
  // the solver given the white noise's covariance: the formal sigmas see only the white
  // part, the board-level ones the warp as well.
  int formal_within = 0, reported_within = 0, count = 0;
  double sum_board_over_formal = 0.0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(seed, 0.02);
    warpBoards(&scene, 100 + seed, 0.03);
    const CalibrationResult result = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
    ASSERT_TRUE(result.board_sigmas) << "seed " << seed;
    const Eigen::VectorXd truth = synthetic::reportedTruth(scene.rig);
    for (size_t i = 0; i < result.parameters.size(); ++i) {
      const ParameterEstimate& p = result.parameters[i];
      const double error = std::abs(p.value - truth[static_cast<int>(i)]);
      formal_within += error <= 3.0 * p.sigma;
      reported_within += error <= 3.0 * p.reportedSigma();
      sum_board_over_formal += p.board_sigma / p.sigma;
      ++count;
    }
  }
  std::printf("[ measured ] within 3 sigma: formal %d, reported %d of %d; mean board / formal sigma %.2f\n",
              formal_within, reported_within, count, sum_board_over_formal / count);
  EXPECT_GE(reported_within, 0.95 * count) << reported_within << " of " << count;
  EXPECT_LT(formal_within, 0.9 * count) << formal_within << " of " << count;  // the case the board sigmas are for
  EXPECT_GT(sum_board_over_formal / count, 1.5);
}

TEST(BoardJackknife, BoardsThatCannotBeLeftOutAreNamedInAWarning) {
  // The right camera sees two boards (its intrinsics fixed at the truth): without
  // either of them it has fewer than two.
  synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(4, 0.03);
  scene.frame.right.resize(2);
  CalibrationProblem problem = synthetic::makeProblem(scene);
  const IntrinsicBlock right = intrinsicBlock(scene.rig.right);
  for (int i = 0; i < kNumIntrinsics; ++i) problem.options.fixed.right.fix(static_cast<Intrinsic>(i), right[i]);
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  ASSERT_TRUE(result.board_sigmas);
  const std::string expected = "board-level sigmas from " + std::to_string(result.board_poses.size() - 2) + " of " +
                               std::to_string(result.board_poses.size()) +
                               " boards: 2 cannot be left out without a degenerate problem";
  EXPECT_NE(std::find(result.warnings.begin(), result.warnings.end(), expected), result.warnings.end())
      << (result.warnings.empty() ? "no warning" : result.warnings.front());
}
