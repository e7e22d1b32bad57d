#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "oneshot_calib/calibration/multi_camera_calibrator.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"
#include "support/four_camera_scene.h"
#include "support/sub_grid_cut.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;
using oneshot_calib::test::FourCameraScene;
using oneshot_calib::test::fourCameraProblem;
using oneshot_calib::test::fourCameraScene;

namespace {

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
    // The board-level sigmas: the same leave-one-board-out re-solves, by the joint problem.
    EXPECT_NEAR(pair.parameters[i].board_sigma, stereo.parameters[i].board_sigma,
                1e-2 * stereo.parameters[i].board_sigma + 1e-12)
        << stereo.parameters[i].fullName();
  }
  EXPECT_NEAR(pair.rms_left_px, stereo.rms_left_px, 1e-9);
  EXPECT_NEAR(pair.rms_right_px, stereo.rms_right_px, 1e-9);
  EXPECT_EQ(multi.num_targets, static_cast<int>(stereo.board_poses.size()));
  ASSERT_TRUE(stereo.board_sigmas);
  EXPECT_TRUE(pair.board_sigmas);
}

/// The board-level (jackknife) sigmas of the colour cameras 02 and 03 cover the truth:
/// over seeds 11-13 (never used elsewhere in this file) at least 90 % of their
/// parameters' errors are within 3 board sigmas (the target: 95 % within 3).
TEST(MultiCameraCalibrator, BoardSigmasOfTheColourCamerasCoverTheTruth) {
  const MultiCameraRig truth = MultiCameraRig::kitti_2011_09_26();
  int covered = 0, total = 0;
  for (unsigned seed = 11; seed <= 13; ++seed) {
    const MultiCameraResult result = MultiCameraCalibrator().calibrate(fourCameraProblem(truth, seed, 0.03));
    for (const std::string& warning : result.warnings)
      EXPECT_EQ(warning.find("board-level"), std::string::npos) << "seed " << seed << ": " << warning;
    for (int k = 2; k < 4; ++k) {
      const CalibrationResult& pair = result.pairs[k - 1];
      ASSERT_TRUE(pair.board_sigmas) << "seed " << seed << " camera " << k;
      const Eigen::VectorXd values = synthetic::reportedTruth(truth.pair(k));
      for (size_t i = 0; i < pair.parameters.size(); ++i) {
        const ParameterEstimate& p = pair.parameters[i];
        if (p.fullName().rfind("left.", 0) == 0) continue;  // camera 00's, the same in every pair
        EXPECT_GT(p.board_sigma, 0.0) << p.fullName();
        covered += std::abs(p.value - values[i]) <= 3.0 * p.board_sigma;
        ++total;
      }
    }
  }
  std::printf("colour cameras: %d of %d errors within 3 board sigmas\n", covered, total);
  EXPECT_GE(covered, 0.9 * total) << covered << " of " << total << " within 3 board sigmas";
}

/// leave_one_board_out with four cameras: each pair reports one re-solve per target of
/// its own (the placement it went to left out), most of them solved.
TEST(MultiCameraCalibrator, LeavesEachBoardOutForEveryPair) {
  const MultiCameraRig truth = MultiCameraRig::kitti_2011_09_26();
  MultiCameraProblem problem = fourCameraProblem(truth, 4, 0.03);
  problem.options.leave_one_board_out = true;
  problem.options.board_sigmas = false;
  const MultiCameraResult result = MultiCameraCalibrator().calibrate(problem);
  for (int k = 1; k < 4; ++k) {
    const CalibrationResult& pair = result.pairs[k - 1];
    EXPECT_FALSE(pair.board_sigmas);
    ASSERT_EQ(pair.leave_one_out.size(), pair.board_poses.size()) << "camera " << k;
    int solved = 0;
    for (size_t j = 0; j < pair.leave_one_out.size(); ++j) {
      const BoardInfluence& influence = pair.leave_one_out[j];
      EXPECT_EQ(influence.target, static_cast<int>(j));
      if (!influence.solved) continue;
      ++solved;
      ASSERT_EQ(influence.shift.size(), static_cast<Eigen::Index>(pair.parameters.size()));
      // One board of about ten moves fx by a fraction of a px, not by tens.
      EXPECT_LT(std::abs(influence.shift[pair.parameterIndex("right.fx")]), 10.0) << "camera " << k;
    }
    EXPECT_GE(solved, static_cast<int>(pair.leave_one_out.size()) - 2) << "camera " << k;
  }
}

TEST(MultiCameraCalibrator, RecoversFourCamerasFromNoisyCorners) {
  const MultiCameraRig truth = MultiCameraRig::kitti_2011_09_26();
  for (const unsigned seed : {1u, 2u}) {
    MultiCameraProblem problem = fourCameraProblem(truth, seed, 0.03);
    problem.options.board_sigmas = false;  // formal sigmas below; the board-level ones have a test of their own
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

/// One camera's view of a layout board cut to a sub-grid (test_sub_grid_pairer's cuts).
struct Cut {
  int board;   ///< index in kittiLikeLayout()
  int camera;  ///< 0-3
  int r0, c0, rows, cols;
  int turns;
};

const BoardResidual* residualOf(const CalibrationResult& pair, CameraId camera, int id) {
  for (const BoardResidual& b : pair.boards)
    if (b.camera == camera && b.board_id == id) return &b;
  return nullptr;
}

/// Boards that one camera sees cut to sub-grids (camera 0's own, a grey and a colour
/// camera's, one turned): each pair (00, 0k) with a cut view pairs it with the other
/// camera's fuller view at the cut's index offset, into the one placement of that
/// board, and the solve keeps its accuracy. A sub-grid left unpaired, paired with a
/// neighbour or at a wrong offset fails the offsets, the placement count or the RMS.
TEST(MultiCameraCalibrator, PairsSubGridsWithFullerViewsAtTheirOffset) {
  const MultiCameraRig truth = MultiCameraRig::kitti_2011_09_26();
  FourCameraScene scene = fourCameraScene(truth, 6, 0.03);
  scene.problem.options.board_sigmas = false;
  const MultiCameraResult uncut = MultiCameraCalibrator().calibrate(scene.problem);
  const std::vector<Cut> cuts = {
      {11, 3, 3, 0, 12, 5, 0},  // camera 03: 15x5 -> 12x5, three rows off the top
      {2, 0, 0, 1, 7, 4, 0},    // camera 00: 7x5 -> 7x4, one column off (every pair pairs it)
      {8, 2, 1, 0, 6, 5, 1},    // camera 02: 7x5 -> 6x5, a quarter turn
      {0, 1, 1, 2, 5, 9, 2},    // camera 01: 7x11 -> 5x9, started at the other corner
  };
  std::vector<Board>& boards_00 = scene.problem.frames.front().boards[0];
  for (const Cut& cut : cuts) {
    const int index = scene.of_board[cut.camera][cut.board];
    ASSERT_GE(index, 0) << "camera " << cut.camera << " does not see board " << cut.board;
    ASSERT_GE(scene.of_board[0][cut.board], 0) << "camera 00 does not see board " << cut.board;
    Board& view = scene.problem.frames.front().boards[cut.camera][index];
    view = rotateGrid(test::cropBoard(view, cut.r0, cut.c0, cut.rows, cut.cols), cut.turns);
  }
  const MultiCameraResult result = MultiCameraCalibrator().calibrate(scene.problem);
  EXPECT_EQ(result.num_targets, uncut.num_targets);
  for (const Cut& cut : cuts) {
    const int id_00 = boards_00[scene.of_board[0][cut.board]].id;
    for (int k = 1; k < 4; ++k) {
      if (cut.camera != 0 && cut.camera != k) continue;
      const int index_k = scene.of_board[k][cut.board];
      if (index_k < 0) continue;
      const int id_k = scene.problem.frames.front().boards[k][index_k].id;
      const CalibrationResult& pair = result.pairs[k - 1];
      const auto pose = std::find_if(pair.board_poses.begin(), pair.board_poses.end(), [&](const BoardPoseEstimate& p) {
        return p.left_id == id_00 && p.right_id == id_k;
      });
      ASSERT_NE(pose, pair.board_poses.end()) << "board " << cut.board << " unpaired in pair 00-0" << k;
      const CameraId side = cut.camera == 0 ? CameraId::kLeft : CameraId::kRight;
      const BoardResidual* view = residualOf(pair, side, cut.camera == 0 ? id_00 : id_k);
      ASSERT_NE(view, nullptr);
      EXPECT_EQ(view->row_offset, cut.r0) << "board " << cut.board << " pair 00-0" << k;
      EXPECT_EQ(view->col_offset, cut.c0) << "board " << cut.board << " pair 00-0" << k;
      EXPECT_EQ(pose->rows * pose->cols, synthetic::kittiLikeLayout()[cut.board].rows *
                                             synthetic::kittiLikeLayout()[cut.board].cols);
      EXPECT_LT(view->rms_px, 0.1) << "board " << cut.board << " pair 00-0" << k;
    }
  }
  // Every other board camera 0 and camera k both see is paired too.
  for (int k = 1; k < 4; ++k) {
    const CalibrationResult& pair = result.pairs[k - 1];
    for (size_t b = 0; b < scene.of_board[0].size(); ++b) {
      if (scene.of_board[0][b] < 0 || scene.of_board[k][b] < 0) continue;
      const int id_00 = boards_00[scene.of_board[0][b]].id;
      const int id_k = scene.problem.frames.front().boards[k][scene.of_board[k][b]].id;
      EXPECT_TRUE(std::any_of(pair.board_poses.begin(), pair.board_poses.end(), [&](const BoardPoseEstimate& p) {
        return p.left_id == id_00 && p.right_id == id_k;
      })) << "board " << b << " unpaired in pair 00-0" << k;
    }
  }
  for (double rms : result.rms_px) EXPECT_NEAR(rms, 0.03 * std::sqrt(2.0), 0.015);
  for (int k = 1; k < 4; ++k) {
    for (const char* name : {"left.fx", "left.cx", "left.cy", "right.fx", "right.fy", "right.cx", "right.cy"})
      EXPECT_LT(std::abs(error(result, truth, k, name)), 4.5) << "camera " << k << " " << name;
    EXPECT_NEAR(result.rig.t_cam_cam0_m[k].norm(), truth.t_cam_cam0_m[k].norm(), 0.001) << "camera " << k;
  }
}

/// Board 8 (7x5) found as 6x5 by cameras 00 and 01, rows 0-5 in camera 00 and rows
/// 1-6 in camera 01 (blurred seed 29's mispairing, docs/benchmarks.md): the matcher
/// pairs the two views at offset 0 in pair (00, 01); the calibrator re-pairs them one
/// row apart (pair_repairer.h) and the joint solve keeps the uncut scene's accuracy.
/// Cameras 02 and 03 see the whole board: camera 00's 6x5 view is a sub-grid there.
TEST(MultiCameraCalibrator, RePairsViewsOfDifferentPartsOfABoard) {
  const MultiCameraRig truth = MultiCameraRig::kitti_2011_09_26();
  FourCameraScene scene = fourCameraScene(truth, 6, 0.03);
  scene.problem.options.board_sigmas = false;
  const MultiCameraResult uncut = MultiCameraCalibrator().calibrate(scene.problem);
  for (const std::string& warning : uncut.warnings)
    EXPECT_EQ(warning.find("different corners"), std::string::npos) << warning;
  const std::vector<Cut> cuts = {{8, 0, 0, 0, 6, 5, 0}, {8, 1, 1, 0, 6, 5, 0}};
  for (const Cut& cut : cuts) {
    const int index = scene.of_board[cut.camera][cut.board];
    ASSERT_GE(index, 0) << "camera " << cut.camera << " does not see board " << cut.board;
    Board& view = scene.problem.frames.front().boards[cut.camera][index];
    view = test::cropBoard(view, cut.r0, cut.c0, cut.rows, cut.cols);
  }
  const MultiCameraResult result = MultiCameraCalibrator().calibrate(scene.problem);
  const int id_00 = scene.problem.frames.front().boards[0][scene.of_board[0][8]].id;
  const int id_01 = scene.problem.frames.front().boards[1][scene.of_board[1][8]].id;
  EXPECT_TRUE(std::any_of(result.warnings.begin(), result.warnings.end(), [&](const std::string& w) {
    return w.find("cameras 00 and 01: left board " + std::to_string(id_00) + " and right board " +
                  std::to_string(id_01)) != std::string::npos &&
           w.find("re-paired") != std::string::npos;
  })) << (result.warnings.empty() ? "no warning" : result.warnings.front());
  EXPECT_EQ(result.num_targets, uncut.num_targets);
  const CalibrationResult& grey = result.pairs[0];
  const BoardResidual* left = residualOf(grey, CameraId::kLeft, id_00);
  const BoardResidual* right = residualOf(grey, CameraId::kRight, id_01);
  ASSERT_TRUE(left && right);
  EXPECT_EQ(right->row_offset - left->row_offset, 1);
  EXPECT_LT(right->rms_px, 0.1);
  for (double rms : result.rms_px) EXPECT_NEAR(rms, 0.03 * std::sqrt(2.0), 0.015);
  for (int k = 1; k < 4; ++k) {
    for (const char* name : {"left.fx", "left.cx", "right.fx", "right.cx"})
      EXPECT_NEAR(error(result, truth, k, name), error(uncut, truth, k, name), 1.0) << "camera " << k << " " << name;
    EXPECT_NEAR(result.rig.t_cam_cam0_m[k].norm(), uncut.rig.t_cam_cam0_m[k].norm(), 5e-4) << "camera " << k;
  }
}

TEST(MultiCameraCalibrator, RefusesWhatItCannotSolve) {
  const MultiCameraRig truth = MultiCameraRig::kitti_2011_09_26();
  MultiCameraProblem problem = fourCameraProblem(truth, 1, 0.03);
  // A fixed parameter of camera 03 in a rig of three.
  MultiCameraProblem three = problem;
  three.frames.front().sizes_px.resize(3);
  three.frames.front().boards.resize(3);
  three.options.fixed.camera(3).fix(Intrinsic::fx, 960.0);
  EXPECT_THROW(MultiCameraCalibrator().calibrate(three), InvalidInputError);
  // Camera 02's fixes are not the stereo calibration's.
  CalibrationProblem stereo = pairProblem(problem, 1);
  stereo.options.fixed.camera(2).fix(Intrinsic::fx, 960.0);
  EXPECT_THROW(StereoCalibrator().calibrate(stereo), InvalidInputError);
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

/// Camera 02's fx held at a value 1 px off the truth: the value exactly, no sigma; the
/// other cameras' fx stay free (camera 03's within the free solve's bounds), and camera
/// 01's fixed baseline (2 mm off) is held for camera 01 alone.
TEST(MultiCameraCalibrator, HoldsFixedParametersOfACameraTwo) {
  const MultiCameraRig truth = MultiCameraRig::kitti_2011_09_26();
  MultiCameraProblem problem = fourCameraProblem(truth, 5, 0.03);
  const double fx2 = truth.cameras[2].fx + 1.0;
  const double baseline_m = truth.t_cam_cam0_m[1].norm() + 0.002;
  problem.options.fixed.camera(2).fix(Intrinsic::fx, fx2);
  problem.options.fixed.baseline_m = baseline_m;
  problem.options.board_sigmas = false;
  const MultiCameraResult result = MultiCameraCalibrator().calibrate(problem);
  const ParameterEstimate& held = result.pairs[1].parameter("right.fx");
  EXPECT_EQ(held.value, fx2);
  EXPECT_TRUE(held.fixed);
  EXPECT_EQ(held.sigma, 0.0);
  EXPECT_EQ(result.rig.cameras[2].fx, fx2);
  EXPECT_NEAR(result.rig.t_cam_cam0_m[1].norm(), baseline_m, 1e-12);
  // Camera 03's baseline (0.48 m, 01's 0.54 m) free: near its own truth.
  EXPECT_NEAR(result.rig.t_cam_cam0_m[3].norm(), truth.t_cam_cam0_m[3].norm(), 0.002);
  EXPECT_FALSE(result.pairs[2].parameter("right.fx").fixed);
  EXPECT_LT(std::abs(error(result, truth, 3, "right.fx")), 4.5);
  EXPECT_NE(result.rig.cameras[3].fx, fx2);
}
