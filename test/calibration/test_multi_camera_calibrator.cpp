#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "oneshot_calib/calibration/multi_camera_calibrator.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

/// KITTI's four cameras looking at the KITTI-like layout (placed for the grey pair),
/// corners with seeded noise; the boards of each camera as synthetic_stereo_scene
/// projects them (a board leaving camera 2 or 3 is not seen by it). Camera 0's corners
/// are those of the pair (00, 01) scene; each other camera's noise has its own seed.
MultiCameraProblem fourCameraProblem(const MultiCameraRig& rig, unsigned seed, double noise_px) {
  synthetic::SyntheticSceneOptions options;
  options.seed = seed;
  options.noise_px = noise_px;
  const std::vector<synthetic::SyntheticBoard> boards =
      synthetic::placeBoards(rig.pair(1), synthetic::kittiLikeLayout(), options);
  MultiCameraProblem problem;
  problem.options.square_m = options.square_m;
  MultiCameraFrame frame;
  for (int k = 1; k < rig.size(); ++k) {
    synthetic::SyntheticSceneOptions pair_options = options;
    pair_options.seed = seed * 10 + k;
    const synthetic::SyntheticScene scene = synthetic::renderScene(rig.pair(k), boards, pair_options);
    if (k == 1) {
      frame.sizes_px.push_back(scene.frame.left_size_px);
      frame.boards.push_back(scene.frame.left);
    }
    frame.sizes_px.push_back(scene.frame.right_size_px);
    frame.boards.push_back(scene.frame.right);
  }
  problem.frames.push_back(frame);
  return problem;
}

/// Estimate - truth of a named parameter of pair k's result.
double error(const MultiCameraResult& result, const MultiCameraRig& truth, int k, const std::string& name) {
  const Eigen::VectorXd values = synthetic::reportedTruth(truth.pair(k));
  const CalibrationResult& pair = result.pairs[k - 1];
  const int i = pair.parameterIndex(name);
  return pair.parameters[i].value - values[i];
}

}  // namespace

TEST(MultiCameraCalibrator, TwoCamerasGiveTheStereoCalibration) {
  const MultiCameraRig rig = MultiCameraRig::fromStereo(StereoRig::kitti_2011_09_26());
  const MultiCameraProblem problem = fourCameraProblem(rig, 3, 0.03);
  const MultiCameraResult multi = MultiCameraCalibrator().calibrate(problem);
  const CalibrationResult stereo = StereoCalibrator().calibrate(pairProblem(problem, 1));
  ASSERT_EQ(multi.pairs.size(), 1u);
  const CalibrationResult& pair = multi.pairs.front();
  ASSERT_EQ(pair.parameters.size(), stereo.parameters.size());
  for (size_t i = 0; i < stereo.parameters.size(); ++i) {
    const double scale = std::max(std::abs(stereo.parameters[i].value), 1.0);
    EXPECT_NEAR(pair.parameters[i].value, stereo.parameters[i].value, 1e-6 * scale) << stereo.parameters[i].fullName();
    EXPECT_NEAR(pair.parameters[i].sigma, stereo.parameters[i].sigma, 1e-3 * stereo.parameters[i].sigma + 1e-12)
        << stereo.parameters[i].fullName();
  }
  EXPECT_NEAR(pair.rms_left_px, stereo.rms_left_px, 1e-9);
  EXPECT_NEAR(pair.rms_right_px, stereo.rms_right_px, 1e-9);
  EXPECT_EQ(multi.num_targets, static_cast<int>(stereo.board_poses.size()));
}

TEST(MultiCameraCalibrator, RecoversFourCamerasFromNoisyCorners) {
  const MultiCameraRig truth = MultiCameraRig::kitti_2011_09_26();
  for (const unsigned seed : {1u, 2u}) {
    const MultiCameraProblem problem = fourCameraProblem(truth, seed, 0.03);
    const MultiCameraResult result = MultiCameraCalibrator().calibrate(problem);
    ASSERT_EQ(result.pairs.size(), 3u);
    ASSERT_EQ(result.rig.size(), 4);
    ASSERT_EQ(result.rms_px.size(), 4u);
    // One pose per board camera 0 sees: far fewer than one per view.
    size_t views = 0;
    for (const std::vector<Board>& boards : problem.frames.front().boards) views += boards.size();
    EXPECT_LT(result.num_targets, static_cast<int>(views) / 2) << "seed " << seed;
    for (double rms : result.rms_px) EXPECT_NEAR(rms, 0.03 * std::sqrt(2.0), 0.015) << "seed " << seed;
    for (int k = 1; k < 4; ++k) {
      // One shot at 0.03 px noise: sigma(fx) about 0.9 px, sigma(cx) about 1.5 px.
      for (const char* name : {"left.fx", "left.cx", "left.cy", "right.fx", "right.fy", "right.cx", "right.cy"})
        EXPECT_LT(std::abs(error(result, truth, k, name)), 4.5) << "seed " << seed << " camera " << k << " " << name;
      // The baseline |t| within 1 mm.
      const double baseline_m = result.rig.t_cam_cam0_m[k].norm();
      EXPECT_NEAR(baseline_m, truth.t_cam_cam0_m[k].norm(), 0.001) << "seed " << seed << " camera " << k;
      // Sigmas as the stereo calibrator reports them: every error within 4 of them.
      const Eigen::VectorXd values = synthetic::reportedTruth(truth.pair(k));
      for (size_t i = 0; i < result.pairs[k - 1].parameters.size(); ++i) {
        const ParameterEstimate& p = result.pairs[k - 1].parameters[i];
        EXPECT_LT(std::abs(p.value - values[i]), 4.0 * p.sigma) << "seed " << seed << " camera " << k << " "
                                                                 << p.fullName();
      }
    }
    // Camera 0 is the same camera in every pair.
    for (int k = 2; k < 4; ++k)
      EXPECT_DOUBLE_EQ(result.pairs[k - 1].parameter("left.fx").value, result.pairs[0].parameter("left.fx").value);
  }
}

TEST(MultiCameraCalibrator, RefusesWhatItCannotSolve) {
  const MultiCameraRig truth = MultiCameraRig::kitti_2011_09_26();
  MultiCameraProblem problem = fourCameraProblem(truth, 1, 0.03);
  MultiCameraProblem fixed = problem;
  fixed.options.fixed.left.fix(Intrinsic::fx, 980.0);
  EXPECT_THROW(MultiCameraCalibrator().calibrate(fixed), InvalidInputError);
  MultiCameraProblem one_camera = problem;
  one_camera.frames.front().sizes_px.resize(1);
  one_camera.frames.front().boards.resize(1);
  EXPECT_THROW(MultiCameraCalibrator().calibrate(one_camera), InvalidInputError);
  // Camera 03 without boards: the error names the pair.
  MultiCameraProblem blind = problem;
  blind.frames.front().boards[3].clear();
  try {
    MultiCameraCalibrator().calibrate(blind);
    FAIL() << "no error";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("cameras 00 and 03"), std::string::npos) << e.what();
  }
}
