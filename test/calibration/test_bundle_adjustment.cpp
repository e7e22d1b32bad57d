#include <gtest/gtest.h>

#include <limits>
#include <string>

#include <Eigen/Dense>

#include "oneshot_calib/calibration/bundle_adjustment.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/homography_initializer.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

TEST(BundleAdjustment, WhiteningInvertsTheCovariance) {
  const cv::Vec3d covariance(0.004, -0.0015, 0.0025);
  const Eigen::Matrix2d W = whiteningMatrix(covariance);
  Eigen::Matrix2d S;
  S << covariance[0], covariance[1], covariance[1], covariance[2];
  EXPECT_NEAR((W.transpose() * W - S.inverse()).norm(), 0.0, 1e-9 * S.inverse().norm());
  EXPECT_THROW(whiteningMatrix(cv::Vec3d(1.0, 2.0, 1.0)), InvalidInputError);
  EXPECT_THROW(whiteningMatrix(cv::Vec3d(0.0, 0.0, 1.0)), InvalidInputError);
}

namespace {

/// Mono problem of five fronto-parallel boards: focal length, distortion and board
/// distances trade exactly (f -> a f, t_z -> a t_z, k1 -> a^2 k1, ...).
CalibrationProblem frontoParallelProblem(double noise_px) {
  std::vector<synthetic::SyntheticBoard> boards(5);
  for (int i = 0; i < 5; ++i) boards[i].t_0b_m = Eigen::Vector3d(-1.5 + 0.7 * i, -0.2, 4.0 + 0.8 * i);
  synthetic::SyntheticSceneOptions options;
  options.noise_px = noise_px;
  const synthetic::SyntheticScene scene = synthetic::renderScene(StereoRig::kitti_2011_09_26(), boards, options);
  CalibrationProblem problem = synthetic::makeProblem(scene, false);
  problem.options.initial_focal_px = 1000.0;
  return problem;
}

/// Initialises and solves; returns the unscaled block covariance.
Eigen::MatrixXd solvedCovariance(const CalibrationProblem& problem, int expected_free) {
  const std::vector<CalibrationTarget> targets = buildCalibrationTargets(problem);
  CalibrationParameters parameters =
      HomographyInitializer(problem.options).initialize(targets, problem.frames[0].left_size_px, {}, false);
  BundleAdjustment adjustment(targets, problem.options, false, true, &parameters);
  adjustment.solve();
  EXPECT_EQ(adjustment.numFreeParameters(), expected_free);
  EXPECT_EQ(adjustment.numResiduals(), 5 * 35 * 2);
  return adjustment.blockCovariance();
}

}  // namespace

TEST(BundleAdjustment, RankDeficientProblemHasNoCovariance) {
  try {
    solvedCovariance(frontoParallelProblem(0.0), 9 + 5 * 6);
    ADD_FAILURE() << "a covariance for a rank-deficient problem";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("rank-deficient"), std::string::npos) << e.what();
  }
  // Noise tilts the solved boards a little: full rank, but an honest, huge sigma.
  const Eigen::MatrixXd covariance = solvedCovariance(frontoParallelProblem(0.03), 9 + 5 * 6);
  EXPECT_GT(std::sqrt(covariance(0, 0)), 100.0);  // sigma of fx [px], corners whitened
  // Fixing the focal lengths removes the degeneracy.
  CalibrationProblem fixed = frontoParallelProblem(0.0);
  fixed.options.fixed.left.fix(Intrinsic::fx, 984.2439).fix(Intrinsic::fy, 980.8141);
  EXPECT_NO_THROW(solvedCovariance(fixed, 7 + 5 * 6));
}

TEST(BundleAdjustment, ACornerThatCannotBeEvaluatedIsNamed) {
  // A start with one board behind the camera: its corners' residuals cannot be
  // evaluated, and the error names the first of them (before: Ceres' "Residual and
  // Jacobian evaluation failed" and nothing else).
  const CalibrationProblem problem = frontoParallelProblem(0.03);
  const std::vector<CalibrationTarget> targets = buildCalibrationTargets(problem);
  CalibrationParameters parameters =
      HomographyInitializer(problem.options).initialize(targets, problem.frames[0].left_size_px, {}, false);
  parameters.board_poses[2][5] = -parameters.board_poses[2][5];
  BundleAdjustment adjustment(targets, problem.options, false, true, &parameters);
  try {
    adjustment.solve();
    ADD_FAILURE() << "a solve from a board behind the camera";
  } catch (const CalibrationError& e) {
    const std::string expected = "35 corner residuals cannot be evaluated at the solver's start (the corner's point is "
                                 "behind the camera, or a value is not finite), the first: corner 0 (row 0, col 0) of "
                                 "board " + std::to_string(targets[2].left.id) + " in the left camera";
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  // A corner whose observation is not finite is named the same way.
  std::vector<CalibrationTarget> broken = targets;
  broken[3].left.corners_px[8].x = std::numeric_limits<double>::quiet_NaN();
  CalibrationParameters start =
      HomographyInitializer(problem.options).initialize(targets, problem.frames[0].left_size_px, {}, false);
  BundleAdjustment nan_adjustment(broken, problem.options, false, true, &start);
  try {
    nan_adjustment.solve();
    ADD_FAILURE() << "a solve with a corner at NaN";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("1 corner residuals cannot be evaluated"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("corner 8 (row 1, col 3) of board " + std::to_string(broken[3].left.id)),
              std::string::npos)
        << e.what();
  }
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
