// Scene geometry: corner layout, camera transforms and exact projection round trips.
#include <gtest/gtest.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/scene.h"
#include "oneshot_calib/simulation/scene_layout.h"

using namespace oneshot_calib::core;

namespace {

/// Intersects the ray (x, y, 1) with the board's plane, in the camera frame. The
/// plane is spanned by the images of the board's x and y axes (KITTI's R_01 is not
/// exactly orthonormal, so the image of the z axis is not exactly its normal).
Eigen::Vector3d intersectBoardPlane(const Eigen::Isometry3d& T_cam_board, const Eigen::Vector3d& ray) {
  const Eigen::Vector3d n = T_cam_board.linear().col(0).cross(T_cam_board.linear().col(1));
  return ray * (n.dot(T_cam_board.translation()) / n.dot(ray));
}

}  // namespace

TEST(Scene, CornersAreRowMajorFromTheTopLeftInnerCorner) {
  BoardTarget board;
  board.rows = 3;
  board.cols = 4;
  board.square_m = 0.1;
  const std::vector<Eigen::Vector3d> corners = board.cornersBoard();
  ASSERT_EQ(corners.size(), 12u);
  EXPECT_TRUE(corners[0].isApprox(Eigen::Vector3d::Zero()));
  EXPECT_NEAR(corners[1].x(), 0.1, 1e-15);
  EXPECT_NEAR(corners[4].y(), 0.1, 1e-15);
  EXPECT_NEAR(corners[11].x(), 0.3, 1e-15);
  EXPECT_NEAR(corners[11].y(), 0.2, 1e-15);
}

TEST(Scene, OutlineIncludesTheOuterSquaresAndTheMargin) {
  BoardTarget board;
  board.rows = 3;
  board.cols = 4;
  board.square_m = 0.1;
  board.margin_squares = 0.5;
  const std::vector<Eigen::Vector3d> outline = board.outlineBoard(4);
  ASSERT_EQ(outline.size(), 16u);
  EXPECT_NEAR(outline[0].x(), -0.15, 1e-12);  // one outer square plus half a square of margin
  EXPECT_NEAR(outline[0].y(), -0.15, 1e-12);
  EXPECT_NEAR(outline[8].x(), 0.45, 1e-12);  // cols * square + margin
  EXPECT_NEAR(outline[8].y(), 0.35, 1e-12);
}

TEST(Scene, RightCameraUsesKittiConvention) {
  const StereoRig rig = StereoRig::kitti_2011_09_26();
  const Eigen::Vector3d X0(0.3, -0.2, 5.0);
  EXPECT_TRUE((T_cam_cam0(rig, CameraId::kLeft) * X0).isApprox(X0));
  EXPECT_TRUE((T_cam_cam0(rig, CameraId::kRight) * X0).isApprox(rig.R_right_left * X0 + rig.t_right_left_m, 1e-15));
  EXPECT_THROW(T_cam_cam0(rig, static_cast<CameraId>(2)), InvalidInputError);
  EXPECT_THROW(rigCamera(rig, static_cast<CameraId>(-1)), InvalidInputError);
}

TEST(Scene, CornerProjectionRoundTripsToTheBoardPlane) {
  LayoutOptions layout;
  layout.seed = 3;
  const Scene scene = makeKittiLikeScene(layout);
  double worst_m = 0.0;
  int checked = 0;
  for (const BoardTarget& board : scene.boards) {
    for (const CameraId cam : kStereoCameras) {
      const CameraModel& model = rigCamera(scene.rig, cam);
      const Eigen::Isometry3d T = T_cam_board(scene.rig, board, cam);
      const std::vector<ProjectedCorner> projected = projectCorners(scene.rig, board, cam);
      const std::vector<Eigen::Vector3d> corners = board.cornersBoard();
      for (size_t i = 0; i < corners.size(); ++i) {
        ASSERT_TRUE(projected[i].in_image);
        Eigen::Vector3d ray;
        ASSERT_TRUE(model.backProject(projected[i].uv_px, &ray));
        worst_m = std::max(worst_m, (intersectBoardPlane(T, ray) - T * corners[i]).norm());
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 800);
  EXPECT_LT(worst_m, 1e-9);
}

TEST(Scene, PointsBehindOrBeyondTheDistortionFoldAreNotInTheImage) {
  const StereoRig rig = StereoRig::kitti_2011_09_26();
  EXPECT_FALSE(projectPoint(rig.left, {0.0, 0.0, -1.0}).in_image);
  EXPECT_TRUE(projectPoint(rig.left, {0.0, 0.0, 1.0}).in_image);
  // At x/z = 1.5 (56 deg off-axis) KITTI's polynomial has folded back: the point
  // lands inside the image, but that pixel back-projects to another ray.
  const ProjectedCorner folded = projectPoint(rig.left, {1.5, 0.0, 1.0});
  EXPECT_TRUE(rig.left.inImage(folded.uv_px));
  EXPECT_FALSE(folded.in_image);
}

TEST(Scene, MeanSquareSizeOfAFrontoParallelBoard) {
  StereoRig rig;
  rig.left.width_px = rig.right.width_px = 640;
  rig.left.height_px = rig.right.height_px = 480;
  rig.left.fx = rig.left.fy = 500.0;
  rig.left.cx = 320.0;
  rig.left.cy = 240.0;
  rig.right = rig.left;
  BoardTarget board;
  board.square_m = 0.1;
  board.T_cam0_board.translation() = Eigen::Vector3d(-0.2, -0.3, 5.0);
  EXPECT_NEAR(meanSquareSizePx(rig, board, CameraId::kLeft), 10.0, 1e-9);
  cv::Rect2d box;
  ASSERT_TRUE(projectedOutlineBox(rig, board, CameraId::kLeft, &box));
  EXPECT_NEAR(box.width, (board.cols + 3) * 10.0, 1e-9);  // outer squares and 1-square margins
  EXPECT_NEAR(box.height, (board.rows + 3) * 10.0, 1e-9);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
