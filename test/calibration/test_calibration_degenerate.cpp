#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

synthetic::SyntheticScene kittiScene() { return synthetic::makeKittiLikeScene(1, 0.03); }

/// The scene of a layout through the KITTI rig; every board must be seen twice.
synthetic::SyntheticScene sceneOf(const std::vector<synthetic::SyntheticBoard>& boards) {
  synthetic::SyntheticSceneOptions options;
  options.noise_px = 0.03;
  const synthetic::SyntheticScene scene = synthetic::renderScene(StereoRig::kitti_2011_09_26(), boards, options);
  EXPECT_EQ(scene.frame.left.size(), boards.size());
  EXPECT_EQ(scene.frame.right.size(), boards.size());
  return scene;
}

template <typename Error>
void expectError(const CalibrationProblem& problem, const std::string& message) {
  try {
    StereoCalibrator().calibrate(problem);
    ADD_FAILURE() << "no error; expected one containing '" << message << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << "message: " << e.what();
  }
}

/// Boards turned by R_0b with their top-left corners at the given points [m].
std::vector<synthetic::SyntheticBoard> boardsAt(const Eigen::Matrix3d& R_0b, const std::vector<Eigen::Vector3d>& origins) {
  std::vector<synthetic::SyntheticBoard> boards;
  for (const Eigen::Vector3d& t : origins) {
    synthetic::SyntheticBoard b;
    b.R_0b = R_0b;
    b.t_0b_m = t;
    boards.push_back(b);
  }
  return boards;
}

}  // namespace

TEST(CalibrationDegenerate, FewerThanTwoBoards) {
  synthetic::SyntheticScene scene = kittiScene();
  scene.frame.left = {scene.frame.left[scene.left_of_board[4]]};
  scene.frame.right = {scene.frame.right[scene.right_of_board[4]]};
  expectError<CalibrationError>(synthetic::makeProblem(scene), "fewer than two boards: the left camera sees only 1 board");
  expectError<CalibrationError>(synthetic::makeProblem(scene, false), "fewer than two boards");
}

TEST(CalibrationDegenerate, ACameraWithoutBoards) {
  synthetic::SyntheticScene scene = kittiScene();
  scene.frame.right.clear();
  expectError<CalibrationError>(synthetic::makeProblem(scene), "the right camera has no boards");
  scene = kittiScene();
  scene.frame.left.clear();
  expectError<CalibrationError>(synthetic::makeProblem(scene), "the left camera has no boards");
}

TEST(CalibrationDegenerate, NoBoardSeenByBothCameras) {
  // The left image keeps boards 0-5, the right one boards 6-11.
  synthetic::SyntheticScene scene = kittiScene();
  std::vector<Board> left, right;
  for (int b = 0; b < 6; ++b) {
    left.push_back(scene.frame.left[scene.left_of_board[b]]);
    right.push_back(scene.frame.right[scene.right_of_board[b + 6]]);
  }
  scene.frame.left = left;
  scene.frame.right = right;
  CalibrationProblem problem = synthetic::makeProblem(scene);
  expectError<CalibrationError>(problem, "no board is seen by both cameras");
  // With the right pose given, each camera calibrates from its own boards.
  problem.options.fixed.right_pose = FixedRightPose{scene.rig.R_right_left, scene.rig.t_right_left_m};
  EXPECT_NO_THROW(StereoCalibrator().calibrate(problem));
}

TEST(CalibrationDegenerate, AllBoardsFrontoParallel) {
  std::vector<Eigen::Vector3d> origins;
  for (int i = 0; i < 6; ++i) origins.emplace_back(-2.0 + 0.7 * i, -0.4 + 0.15 * (i % 3), 4.5 + 0.6 * i);
  const synthetic::SyntheticScene scene = sceneOf(boardsAt(Eigen::Matrix3d::Identity(), origins));
  CalibrationProblem problem = synthetic::makeProblem(scene);
  expectError<CalibrationError>(problem, "fronto-parallel");  // no focal estimate
  problem.options.initial_focal_px = 1000.0;
  expectError<CalibrationError>(problem, "all boards of the left camera are fronto-parallel");
}

TEST(CalibrationDegenerate, NearlyFrontoParallelBoardsUnderLensDistortion) {
  // Boards tilted by a few degrees through KITTI's lens (k1 about -0.37): the closed-form
  // focal length from the homographies (zero distortion) is no estimate here, and the
  // start falls back to the focal length that reprojects the boards best.
  std::vector<synthetic::SyntheticBoard> boards;
  for (int i = 0; i < 8; ++i) {
    synthetic::SyntheticBoard b;
    const double tilt = (i % 2 == 0 ? 1.0 : -1.0) * (2.0 + 0.5 * i) * M_PI / 180.0;
    b.R_0b = Eigen::AngleAxisd(tilt, (i % 3 == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()))
                 .toRotationMatrix();
    b.t_0b_m = Eigen::Vector3d(-2.6 + 0.7 * i, -0.9 + 0.5 * (i % 3), 4.5 + 0.3 * (i % 4));
    boards.push_back(b);
  }
  const synthetic::SyntheticScene scene = sceneOf(boards);
  // Before: "left camera: the focal length cannot be estimated from the board homographies".
  const CalibrationResult result = StereoCalibrator().calibrate(synthetic::makeProblem(scene));
  // The focal length is weak here (and flagged); it covers the truth within its reported sigma.
  const double left_sigma = result.parameter("left.fx").reportedSigma();
  const double right_sigma = result.parameter("right.fx").reportedSigma();
  EXPECT_NEAR(result.rig.left.fx, scene.rig.left.fx, 3.0 * left_sigma);
  EXPECT_NEAR(result.rig.right.fx, scene.rig.right.fx, 3.0 * right_sigma);
  EXPECT_TRUE(result.parameter("left.fx").weakly_constrained);
  EXPECT_NEAR(result.rig.left.cx, scene.rig.left.cx, 3.0 * result.parameter("left.cx").reportedSigma());
}

TEST(CalibrationDegenerate, AllBoardsInOnePlane) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Vector3d centre(-0.2, -0.2, 6.0);
  std::vector<Eigen::Vector3d> origins;
  for (int i = 0; i < 6; ++i) origins.push_back(centre + R * Eigen::Vector3d(-2.0 + 0.8 * i, 0.5 * (i % 2) - 0.3, 0.0));
  const synthetic::SyntheticScene scene = sceneOf(boardsAt(R, origins));
  CalibrationProblem problem = synthetic::makeProblem(scene);
  expectError<CalibrationError>(problem, "lie in one plane");
  // With the principal points fixed the plane determines the focal lengths.
  for (CameraFixes* fixes : {&problem.options.fixed.left, &problem.options.fixed.right})
    fixes->fix(Intrinsic::cx, 690.0).fix(Intrinsic::cy, 240.0);
  EXPECT_NO_THROW(StereoCalibrator().calibrate(problem));
}

TEST(CalibrationDegenerate, MismatchedImageSizes) {
  const synthetic::SyntheticScene scene = kittiScene();
  CalibrationProblem problem = synthetic::makeProblem(scene);
  problem.frames.push_back(problem.frames.front());
  problem.frames[1].right_size_px = cv::Size(1242, 375);
  expectError<CalibrationError>(problem, "mismatched image sizes: frame 1's right image is 1242x375");
  problem.frames.resize(1);
  problem.frames[0].left_size_px = cv::Size(1242, 375);
  expectError<CalibrationError>(problem, "mismatched image sizes");
  expectError<CalibrationError>(problem, "outside its 1242x375 image");
}

TEST(CalibrationDegenerate, MalformedInput) {
  const synthetic::SyntheticScene scene = kittiScene();
  CalibrationProblem problem = synthetic::makeProblem(scene);
  problem.frames[0].left[3].corners_px.pop_back();
  expectError<InvalidInputError>(problem, "corners for a 7x5 grid");
  problem = synthetic::makeProblem(scene);
  problem.options.square_m = -0.1;
  expectError<InvalidInputError>(problem, "square_m must be positive");
  problem = synthetic::makeProblem(scene);
  problem.stereo = false;
  expectError<InvalidInputError>(problem, "mono calibration was given right boards");
  problem.frames.clear();
  expectError<CalibrationError>(problem, "no frames");
  problem = synthetic::makeProblem(scene);
  problem.frames[0].left[0].covariances_px2[0] = cv::Vec3d(1.0, 2.0, 1.0);
  expectError<InvalidInputError>(problem, "not positive definite");
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
