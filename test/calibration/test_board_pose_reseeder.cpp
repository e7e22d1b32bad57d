/// Board pose reseeding, and the one-shot mono calibration of the real KITTI frame
/// that depends on it (a board stuck in its mirror pose left 0.16 px RMS).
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

}  // namespace
}  // namespace oneshot_calib::core
