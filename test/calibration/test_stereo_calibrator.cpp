#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

synthetic::SyntheticScene scene(unsigned seed, double noise_px) { return synthetic::makeKittiLikeScene(seed, noise_px); }

Eigen::VectorXd reportedValues(const CalibrationResult& result) {
  Eigen::VectorXd values(result.parameters.size());
  for (size_t i = 0; i < result.parameters.size(); ++i) values[i] = result.parameters[i].value;
  return values;
}

/// Largest |error / sigma| over the reported parameters.
double worstNormalisedError(const CalibrationResult& result, const Eigen::VectorXd& truth) {
  double worst = 0.0;
  for (size_t i = 0; i < result.parameters.size(); ++i)
    worst = std::max(worst, std::abs(result.parameters[i].value - truth[i]) / result.parameters[i].sigma);
  return worst;
}

}  // namespace

TEST(StereoCalibrator, RecoversTheRigExactlyFromNoiseFreeCorners) {
  const synthetic::SyntheticScene s = scene(1, 0.0);
  const CalibrationResult result = StereoCalibrator().calibrate(synthetic::makeProblem(s));
  const Eigen::VectorXd truth = synthetic::reportedTruth(s.rig);
  ASSERT_EQ(result.parameters.size(), 24u);
  for (size_t i = 0; i < result.parameters.size(); ++i) {
    // Relative to the value, or to 1 for the small distortion and pose terms.
    const double scale = std::max(std::abs(truth[i]), 1.0);
    EXPECT_NEAR(result.parameters[i].value, truth[i], 1e-6 * scale) << result.parameters[i].fullName();
  }
  EXPECT_LT(result.rms_total_px, 1e-6);
  EXPECT_EQ(result.board_poses.size(), 12u);
  for (const BoardPoseEstimate& pose : result.board_poses) {
    const int b = static_cast<int>(std::find(s.left_of_board.begin(), s.left_of_board.end(), pose.left_id) -
                                   s.left_of_board.begin());
    ASSERT_LT(b, 12);
    EXPECT_NEAR((pose.t_0b_m - s.boards[b].t_0b_m).norm(), 0.0, 1e-6) << "board " << b;
    EXPECT_NEAR((pose.R_0b - s.boards[b].R_0b).norm(), 0.0, 1e-7) << "board " << b;
  }
}

TEST(StereoCalibrator, NoisyCornersGiveEstimatesWithinAFewSigma) {
  const synthetic::SyntheticScene s = scene(3, 0.05);
  const CalibrationResult result = StereoCalibrator().calibrate(synthetic::makeProblem(s));
  EXPECT_LT(worstNormalisedError(result, synthetic::reportedTruth(s.rig)), 4.0);
  EXPECT_NEAR(result.residual_variance, 1.0, 0.1);  // the covariances given are right
  EXPECT_NEAR(result.rms_left_px, 0.05 * std::sqrt(2.0), 0.01);
  EXPECT_NEAR(result.rms_right_px, 0.05 * std::sqrt(2.0), 0.01);
  EXPECT_EQ(result.boards.size(), 24u);
  EXPECT_TRUE(result.warnings.empty());
  // A single shot leaves the focal lengths only jointly determined.
  EXPECT_TRUE(result.parameter("left.fx").weakly_constrained);
  EXPECT_GT(result.parameter("left.fx").sigma, 0.1);
  EXPECT_LT(result.parameter("left.fx").sigma, 5.0);
  EXPECT_LT(std::abs(result.parameter("extrinsics.tx").value + 0.537), 0.002);
}

TEST(StereoCalibrator, SigmasAreHonestAcrossSeeds) {
  // err / sigma of every parameter over 20 seeds: 95 % within 3, mean square near 1.
  int total = 0, within = 0;
  double sum_squares = 0.0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const synthetic::SyntheticScene s = scene(100 + seed, seed % 2 ? 0.02 : 0.05);
    const CalibrationResult result = StereoCalibrator().calibrate(synthetic::makeProblem(s));
    const Eigen::VectorXd truth = synthetic::reportedTruth(s.rig);
    for (size_t i = 0; i < result.parameters.size(); ++i) {
      const double z = (result.parameters[i].value - truth[i]) / result.parameters[i].sigma;
      ++total;
      within += std::abs(z) <= 3.0;
      sum_squares += z * z;
    }
  }
  EXPECT_GE(within, 0.95 * total);
  EXPECT_GT(sum_squares / total, 0.6);
  EXPECT_LT(sum_squares / total, 1.5);
}

TEST(StereoCalibrator, WeightsCornersByTheirCovariances) {
  // The right image about three times noisier: weighted, the residual variance stays
  // near 1 and the right camera's sigmas grow; unweighted the variance is in px^2.
  synthetic::SyntheticScene s = scene(5, 0.02);
  const CalibrationResult uniform = StereoCalibrator().calibrate(synthetic::makeProblem(s));
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0.0, 0.06);
  for (Board& b : s.frame.right) {
    for (cv::Point2d& c : b.corners_px) c += cv::Point2d(noise(rng), noise(rng));
    const double variance = 0.02 * 0.02 + 0.06 * 0.06;
    b.covariances_px2.assign(b.corners_px.size(), cv::Vec3d(variance, 0.0, variance));
  }
  CalibrationProblem problem = synthetic::makeProblem(s);
  const CalibrationResult weighted = StereoCalibrator().calibrate(problem);
  EXPECT_NEAR(weighted.residual_variance, 1.0, 0.15);
  EXPECT_GT(weighted.parameter("right.k1").sigma, 1.5 * uniform.parameter("right.k1").sigma);
  EXPECT_LT(worstNormalisedError(weighted, synthetic::reportedTruth(s.rig)), 4.0);
  problem.options.use_corner_covariances = false;
  const CalibrationResult unweighted = StereoCalibrator().calibrate(problem);
  EXPECT_LT(unweighted.residual_variance, 0.01);  // squared pixels, not sigmas
}

TEST(StereoCalibrator, CalibratesOneCameraInMonoMode) {
  const synthetic::SyntheticScene s = scene(2, 0.03);
  const CalibrationResult result = StereoCalibrator().calibrate(synthetic::makeProblem(s, false));
  ASSERT_EQ(result.parameters.size(), 9u);
  EXPECT_FALSE(result.stereo);
  EXPECT_LT(worstNormalisedError(result, synthetic::reportedTruth(s.rig, false)), 4.0);
  EXPECT_EQ(result.rig.right.fx, 0.0);
  EXPECT_EQ(result.rms_right_px, 0.0);
  EXPECT_EQ(result.boards.size(), 12u);
  // One camera, one shot: the principal point is poorly known.
  EXPECT_TRUE(result.parameter("left.cx").weakly_constrained);
}

TEST(StereoCalibrator, UsesBoardsSeenByOneCameraOnly) {
  synthetic::SyntheticScene s = scene(4, 0.03);
  const CalibrationResult all = StereoCalibrator().calibrate(synthetic::makeProblem(s));
  // Two boards lose their right view: 10 pairs and 2 left-only boards.
  for (int b : {11, 3}) {
    const int removed = s.right_of_board[b];
    s.frame.right.erase(s.frame.right.begin() + removed);
    for (int& r : s.right_of_board) r = r == removed ? -1 : (r > removed ? r - 1 : r);
  }
  const CalibrationResult some = StereoCalibrator().calibrate(synthetic::makeProblem(s));
  EXPECT_EQ(some.board_poses.size(), 12u);
  EXPECT_EQ(some.boards.size(), 22u);
  int left_only = 0;
  for (const BoardPoseEstimate& p : some.board_poses) left_only += p.left_id >= 0 && p.right_id < 0;
  EXPECT_EQ(left_only, 2);
  EXPECT_LT(worstNormalisedError(some, synthetic::reportedTruth(s.rig)), 4.0);
  EXPECT_GT(some.parameter("right.k1").sigma, all.parameter("right.k1").sigma);
}

TEST(StereoCalibrator, CombinesStaticFramesAndKeepsMovingFramesApart) {
  // Four frames of the same boards with independent noise.
  const synthetic::SyntheticScene base = scene(7, 0.04);
  CalibrationProblem problem = synthetic::makeProblem(base);
  for (unsigned frame = 1; frame < 4; ++frame) {
    synthetic::SyntheticSceneOptions noisy;
    noisy.seed = 1000 + frame;
    noisy.noise_px = 0.04;
    problem.frames.push_back(synthetic::renderScene(base.rig, base.boards, noisy).frame);
  }
  const CalibrationResult single = StereoCalibrator().calibrate(synthetic::makeProblem(base));
  const CalibrationResult combined = StereoCalibrator().calibrate(problem);
  EXPECT_EQ(combined.board_poses.size(), 12u);
  EXPECT_NEAR(combined.parameter("left.fx").sigma / single.parameter("left.fx").sigma, 0.5, 0.1);
  EXPECT_NEAR(combined.residual_variance, 1.0, 0.15);

  problem.options.static_scene_threshold_px = 0.0;  // every frame its own poses
  const CalibrationResult separate = StereoCalibrator().calibrate(problem);
  EXPECT_EQ(separate.board_poses.size(), 48u);
  EXPECT_EQ(separate.num_free_parameters, combined.num_free_parameters + 3 * 12 * 6);
}

TEST(StereoCalibrator, NamesABentBoardAndMeasuresItsInfluence) {
  synthetic::SyntheticScene s = scene(6, 0.03);
  // Bend board 10 in the left image: its middle columns bulge by up to 0.6 px.
  Board& bent = s.frame.left[s.left_of_board[10]];
  for (int r = 0; r < bent.rows; ++r)
    for (int c = 0; c < bent.cols; ++c) {
      const double x = 2.0 * c / (bent.cols - 1) - 1.0;
      bent.corners_px[r * bent.cols + c].x += 0.6 * (1.0 - x * x);
    }
  CalibrationProblem problem = synthetic::makeProblem(s);
  problem.options.leave_one_board_out = true;
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  int outliers = 0;
  for (const BoardResidual& b : result.boards) {
    outliers += b.outlier;
    if (b.outlier) {
      EXPECT_EQ(b.board_id, bent.id);
      EXPECT_EQ(b.camera, CameraId::kLeft);
    }
  }
  EXPECT_EQ(outliers, 1);
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_NE(result.warnings[0].find("board " + std::to_string(bent.id) + " (left camera"), std::string::npos);
  ASSERT_EQ(result.leave_one_out.size(), 12u);
  for (const BoardInfluence& influence : result.leave_one_out) ASSERT_TRUE(influence.solved) << influence.reason;
  // Without the bent board the data are those of the unbent scene without it: both
  // leave-one-out solutions must agree.
  const synthetic::SyntheticScene straight = scene(6, 0.03);
  CalibrationProblem straight_problem = synthetic::makeProblem(straight);
  straight_problem.options.leave_one_board_out = true;
  const CalibrationResult reference = StereoCalibrator().calibrate(straight_problem);
  EXPECT_TRUE(reference.warnings.empty());
  int target = -1;
  for (const BoardPoseEstimate& pose : result.board_poses)
    if (pose.left_id == bent.id) target = pose.target;
  ASSERT_GE(target, 0);
  const Eigen::VectorXd values = reportedValues(result) + result.leave_one_out[target].shift;
  const Eigen::VectorXd straight_values = reportedValues(reference) + reference.leave_one_out[target].shift;
  for (int i = 0; i < values.size(); ++i)
    EXPECT_NEAR(values[i], straight_values[i], 1e-3 * result.parameters[i].sigma) << result.parameters[i].fullName();
  EXPECT_GT(std::abs(result.leave_one_out[target].shift[0]), 0.1 * result.parameters[0].sigma);
}

TEST(StereoCalibrator, RobustLossResistsMisdetectedCorners) {
  // One corner of every left board 9 px off (a corner fitted to the wrong edge).
  synthetic::SyntheticScene s = scene(8, 0.03);
  const CalibrationResult clean = StereoCalibrator().calibrate(synthetic::makeProblem(s));
  for (Board& b : s.frame.left) b.corners_px[b.cols + 1] += cv::Point2d(8.0, -4.0);
  CalibrationProblem problem = synthetic::makeProblem(s);
  const Eigen::VectorXd truth = synthetic::reportedTruth(s.rig);
  // Errors in units of the clean solve's sigmas (the outliers inflate the plain ones).
  const auto worst = [&](const CalibrationResult& result) {
    double w = 0.0;
    for (size_t i = 0; i < result.parameters.size(); ++i)
      w = std::max(w, std::abs(result.parameters[i].value - truth[i]) / clean.parameters[i].sigma);
    return w;
  };
  const CalibrationResult plain = StereoCalibrator().calibrate(problem);
  EXPECT_GT(worst(plain), 10.0);
  EXPECT_GT(plain.residual_variance, 100.0);
  problem.options.robust_loss = RobustLoss::cauchy;
  problem.options.robust_loss_scale = 3.0;
  const CalibrationResult robust = StereoCalibrator().calibrate(problem);
  EXPECT_LT(worst(robust), 4.0);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
