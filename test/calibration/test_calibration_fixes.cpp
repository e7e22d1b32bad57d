#include <gtest/gtest.h>

#include <cmath>

#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

CalibrationProblem noisyProblem(unsigned seed = 11) {
  return synthetic::makeProblem(synthetic::makeKittiLikeScene(seed, 0.03));
}

}  // namespace

TEST(CalibrationFixes, FixedIntrinsicsKeepTheirValuesExactly) {
  CalibrationProblem problem = noisyProblem();
  const CalibrationResult free = StereoCalibrator().calibrate(problem);
  // The refinement's grid search: fx, cx, cy of the left camera held off the estimate.
  problem.options.fixed.left.fix(Intrinsic::fx, 975.0).fix(Intrinsic::cx, 695.5).fix(Intrinsic::cy, 240.25);
  problem.options.fixed.right.fix(Intrinsic::k3, 0.0);
  const CalibrationResult fixed = StereoCalibrator().calibrate(problem);
  EXPECT_EQ(fixed.parameter("left.fx").value, 975.0);
  EXPECT_EQ(fixed.parameter("left.cx").value, 695.5);
  EXPECT_EQ(fixed.parameter("left.cy").value, 240.25);
  EXPECT_EQ(fixed.parameter("right.k3").value, 0.0);
  EXPECT_EQ(fixed.rig.left.fx, 975.0);
  for (const char* name : {"left.fx", "left.cx", "left.cy", "right.k3"}) {
    EXPECT_TRUE(fixed.parameter(name).fixed) << name;
    EXPECT_EQ(fixed.parameter(name).sigma, 0.0) << name;
    EXPECT_FALSE(fixed.parameter(name).weakly_constrained) << name;
  }
  // The free parameters follow: fy tracks the lower fx, the fit gets worse.
  EXPECT_FALSE(fixed.parameter("left.fy").fixed);
  EXPECT_LT(fixed.parameter("left.fy").value, free.parameter("left.fy").value - 2.0);
  EXPECT_GT(fixed.rms_total_px, free.rms_total_px);
  EXPECT_EQ(fixed.num_free_parameters, free.num_free_parameters - 4);
}

TEST(CalibrationFixes, FixedBaselineKeepsTheLengthAndFreesTheDirection) {
  CalibrationProblem problem = noisyProblem();
  problem.options.fixed.baseline_m = 0.54;
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  EXPECT_NEAR(result.rig.t_right_left_m.norm(), 0.54, 1e-12);
  const Eigen::Vector3d truth = StereoRig::kitti_2011_09_26().t_right_left_m;
  EXPECT_GT(result.rig.t_right_left_m.normalized().dot(truth.normalized()), std::cos(0.01));
  // The sigma of t_right_left lies across the direction only.
  const int tx = result.parameterIndex("extrinsics.tx");
  const Eigen::Matrix3d cov_T = result.covariance.block<3, 3>(tx, tx);
  const Eigen::Vector3d d = result.rig.t_right_left_m.normalized();
  EXPECT_LT(d.dot(cov_T * d), 1e-6 * cov_T.trace());
  EXPECT_GT(result.parameter("extrinsics.ty").sigma, 0.0);
}

TEST(CalibrationFixes, FixedRightPoseKeepsItExactly) {
  CalibrationProblem problem = noisyProblem();
  FixedRightPose pose;
  pose.R_right_left = Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.0, 1.0, 0.2).normalized()).toRotationMatrix();
  pose.t_right_left_m = Eigen::Vector3d(-0.5, 0.0, 0.01);
  problem.options.fixed.right_pose = pose;
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  EXPECT_NEAR((result.rig.R_right_left - pose.R_right_left).norm(), 0.0, 1e-14);
  EXPECT_NEAR((result.rig.t_right_left_m - pose.t_right_left_m).norm(), 0.0, 1e-14);
  for (const char* name : {"tx", "ty", "tz", "rx", "ry", "rz"}) {
    EXPECT_TRUE(result.parameter(std::string("extrinsics.") + name).fixed);
    EXPECT_EQ(result.parameter(std::string("extrinsics.") + name).sigma, 0.0);
  }
  EXPECT_GT(result.rms_right_px, 5.0 * 0.03 * std::sqrt(2.0));  // a wrong pose fits the right image badly
}

TEST(CalibrationFixes, FixedTruthDistortionGivesTheSameAnswerWithinSigma) {
  CalibrationProblem problem = noisyProblem(12);
  const StereoRig truth = StereoRig::kitti_2011_09_26();
  const double D[5] = {truth.left.k1, truth.left.k2, truth.left.p1, truth.left.p2, truth.left.k3};
  for (int i = 0; i < 5; ++i) problem.options.fixed.left.fix(static_cast<Intrinsic>(4 + i), D[i]);
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  EXPECT_EQ(result.rig.left.k2, truth.left.k2);
  EXPECT_LT(std::abs(result.parameter("left.fx").value - truth.left.fx), 4.0 * result.parameter("left.fx").sigma);
  EXPECT_LT(std::abs(result.parameter("left.cx").value - truth.left.cx), 4.0 * result.parameter("left.cx").sigma);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
