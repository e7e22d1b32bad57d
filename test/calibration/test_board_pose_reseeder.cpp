/// Board pose reseeding, and the one-shot calibrations that depend on it: the real
/// KITTI frame (a board stuck in its mirror pose left 0.16 px RMS) and the rostests'
/// scene with the junction model (a board the solve itself put in its mirror pose).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/calibration/board_pose_reseeder.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/calibration/homography_initializer.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/io/detection_json.h"
#include "oneshot_calib/simulation/scene_layout.h"

namespace oneshot_calib::core {
namespace {

/// One tilted board seen by a known pinhole camera, its pose then mirrored.
TEST(BoardPoseReseeder, ReplacesAMirroredPoseAndKeepsAGoodOne) {
  CameraModel camera;
  camera.width_px = 640;
  camera.height_px = 480;
  camera.fx = camera.fy = 800.0;
  camera.cx = 319.5;
  camera.cy = 239.5;
  const double square_m = 0.05;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Eigen::Vector3d(0.3, 1.0, 0.1).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(-0.1, -0.05, 2.0);
  CalibrationTarget target;
  target.rows = 5;
  target.cols = 7;
  target.square_m = square_m;
  target.left_index = 0;
  target.left.rows = 5;
  target.left.cols = 7;
  for (const cv::Point3d& p : boardPoints(5, 7, square_m)) {
    Eigen::Vector2d uv;
    ASSERT_TRUE(camera.project(R * Eigen::Vector3d(p.x, p.y, p.z) + t, &uv));
    target.left.corners_px.emplace_back(uv.x(), uv.y());
  }
  CalibrationParameters parameters;
  parameters.left = intrinsicBlock(camera);
  // The mirror pose: the board's tilt about the line of sight reversed.
  const Eigen::Matrix3d mirrored = Eigen::AngleAxisd(-0.5, Eigen::Vector3d(0.3, 1.0, 0.1).normalized()).toRotationMatrix();
  parameters.board_poses = {poseBlock(mirrored, t)};
  EXPECT_EQ(reseedBoardPoses({target}, &parameters), 1);
  EXPECT_LT((poseRotation(parameters.board_poses[0]) - R).norm(), 1e-6);
  EXPECT_LT((poseTranslation(parameters.board_poses[0]) - t).norm(), 1e-6);
  EXPECT_EQ(reseedBoardPoses({target}, &parameters), 0);  // already the best
}

TEST(BoardPoseReseeder, KittiGarageFrameMonoCalibrationBelowATenthOfAPixel) {
  const std::string path = std::string(ONESHOT_SHARED_DATA_DIR) + "/kitti_garage_left.png";
  if (!std::ifstream(path).good()) GTEST_SKIP() << path << " is absent (../shared/data not available)";
  const cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
  CalibrationProblem problem;
  problem.stereo = false;
  CalibrationFrame frame;
  frame.left_size_px = image.size();
  frame.left = BoardDetector().detect(image);
  ASSERT_EQ(frame.left.size(), 12u);
  problem.frames.push_back(frame);
  const CalibrationResult result = StereoCalibrator().calibrate(problem);
  std::printf("[ measured ] KITTI garage mono RMS %.4f px, fx %.1f, k1 %.4f\n", result.rms_left_px,
              result.rig.left.fx, result.rig.left.k1);
  EXPECT_LE(result.rms_left_px, 0.10);
  EXPECT_NEAR(result.rig.left.k1, -0.37, 0.05);
  EXPECT_FALSE(result.weakly_constrained.empty());  // one shot leaves some parameters weak
}

/// The rostests' scene (makeKittiLikeScene, seed 1, rendered with 4x4 samples) detected
/// with the junction model on:
///   synth_scene --out S --seed 1 --supersampling 4
///   detect_boards S/left.png --junction_max_square_px 9 --json junction_model_scene_left.json
///   (the same for right.png)
/// The left-only 5x7 board (board 11) has two planar poses close in cost. The weighted
/// solve before the sub-grid pairing put it in its mirror pose (30 % of the cost) and
/// the final solve ended in a second minimum: left cx 675.1 px against 690, RMS 0.055 px,
/// board 11 at 0.14 / 0.19 px; the unweighted solve of the same corners gives cx 688.3.
CalibrationProblem junctionModelScene() {
  CalibrationProblem problem;
  problem.options.square_m = 0.06;
  const ImageDetections left = readDetectionsJson("test/data/junction_model_scene_left.json");
  const ImageDetections right = readDetectionsJson("test/data/junction_model_scene_right.json");
  CalibrationFrame frame;
  frame.left_size_px = cv::Size(left.width_px, left.height_px);
  frame.right_size_px = cv::Size(right.width_px, right.height_px);
  frame.left = left.boards;
  frame.right = right.boards;
  problem.frames.push_back(frame);
  return problem;
}

TEST(BoardPoseReseeder, WeightedSolveOfTheJunctionModelSceneLeavesNoBoardMirrored) {
  const StereoRig truth = makeKittiLikeScene().rig;
  CalibrationProblem problem = junctionModelScene();
  const CalibrationResult weighted = StereoCalibrator().calibrate(problem);
  problem.options.use_corner_covariances = false;
  const CalibrationResult unweighted = StereoCalibrator().calibrate(problem);
  std::printf("[ measured ] left cx %.2f px weighted, %.2f unweighted (truth %.1f); RMS %.4f / %.4f px\n",
              weighted.rig.left.cx, unweighted.rig.left.cx, truth.left.cx, weighted.rms_total_px,
              unweighted.rms_total_px);
  EXPECT_NEAR(weighted.rig.left.cx, truth.left.cx, 3.0);
  EXPECT_NEAR(weighted.rig.right.cx, truth.right.cx, 3.0);
  EXPECT_NEAR(weighted.rig.left.fx, truth.left.fx, 2.0);
  // The weighting moves the estimate within its sigma, not to another minimum.
  EXPECT_NEAR(weighted.rig.left.cx, unweighted.rig.left.cx, 1.0);
  EXPECT_LT(weighted.rms_total_px, 0.035);
  for (const BoardResidual& board : weighted.boards) EXPECT_FALSE(board.outlier) << "board " << board.board_id;
}

}  // namespace
}  // namespace oneshot_calib::core
