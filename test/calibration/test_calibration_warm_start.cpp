// StereoCalibrator::calibrateFrom: the warm start the refinement steps through
// neighbouring grid points with.
#include <gtest/gtest.h>

#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

CalibrationProblem noisyProblem() { return synthetic::makeProblem(synthetic::makeKittiLikeScene(5, 0.03)); }

}  // namespace

TEST(CalibrationWarmStart, FromTheSolutionStaysAtTheSolution) {
  const CalibrationProblem problem = noisyProblem();
  const CalibrationResult cold = StereoCalibrator().calibrate(problem);
  const CalibrationResult warm = StereoCalibrator().calibrateFrom(problem, cold);
  ASSERT_EQ(warm.parameters.size(), cold.parameters.size());
  for (size_t i = 0; i < cold.parameters.size(); ++i)
    EXPECT_NEAR(warm.parameters[i].value, cold.parameters[i].value, 1e-6 * (1.0 + std::abs(cold.parameters[i].value)))
        << cold.parameters[i].fullName();
  EXPECT_NEAR(warm.rms_total_px, cold.rms_total_px, 1e-9);
  EXPECT_LE(warm.iterations, 3);
}

TEST(CalibrationWarmStart, FromANeighbourWithAFixedValueMatchesTheColdSolve) {
  CalibrationProblem problem = noisyProblem();
  const CalibrationResult free = StereoCalibrator().calibrate(problem);
  problem.options.fixed.left.fix(Intrinsic::fx, free.parameter("left.fx").value + 5.0);
  problem.options.fixed.baseline_m = free.rig.t_right_left_m.norm() + 0.003;
  const CalibrationResult cold = StereoCalibrator().calibrate(problem);
  const CalibrationResult warm = StereoCalibrator().calibrateFrom(problem, free);
  EXPECT_DOUBLE_EQ(warm.parameter("left.fx").value, free.parameter("left.fx").value + 5.0);
  EXPECT_NEAR(warm.rig.t_right_left_m.norm(), *problem.options.fixed.baseline_m, 1e-12);
  for (size_t i = 0; i < cold.parameters.size(); ++i)
    EXPECT_NEAR(warm.parameters[i].value, cold.parameters[i].value,
                std::max(1e-5 * (1.0 + std::abs(cold.parameters[i].value)), 1e-3 * cold.parameters[i].sigma))
        << cold.parameters[i].fullName();
  EXPECT_LT(warm.solve_time_s, cold.solve_time_s);
}

TEST(CalibrationWarmStart, AStartOfAnotherProblemIsRefused) {
  const CalibrationProblem problem = noisyProblem();
  CalibrationResult start = StereoCalibrator().calibrate(problem);
  start.board_poses.pop_back();
  EXPECT_THROW(StereoCalibrator().calibrateFrom(problem, start), InvalidInputError);
  CalibrationProblem mono = synthetic::makeProblem(synthetic::makeKittiLikeScene(5, 0.03), false);
  EXPECT_THROW(StereoCalibrator().calibrateFrom(mono, StereoCalibrator().calibrate(problem)), InvalidInputError);
}
