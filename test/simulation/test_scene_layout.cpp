// KITTI-like layouts: board sizes, no overlap, square sizes, visibility, determinism.
#include <gtest/gtest.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/scene_layout.h"

using namespace oneshot_calib::core;

namespace {

int countSize(const Scene& scene, int rows, int cols) {
  int n = 0;
  for (const BoardTarget& b : scene.boards) n += (b.rows == rows && b.cols == cols) ? 1 : 0;
  return n;
}

bool allInImage(const Scene& scene, const BoardTarget& board, CameraId camera) {
  for (const ProjectedCorner& c : projectCorners(scene.rig, board, camera))
    if (!c.in_image) return false;
  return true;
}

double centroidU(const Scene& scene, const BoardTarget& board) {
  double sum = 0.0;
  for (const ProjectedCorner& c : projectCorners(scene.rig, board, CameraId::kLeft)) sum += c.uv_px.x();
  return sum / board.cornerCount();
}

}  // namespace

TEST(SceneLayout, KittiLikeBoardsApartInsideBothImagesWithSquaresOf6To20Px) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    LayoutOptions options;
    options.seed = seed;
    const Scene scene = makeKittiLikeScene(options);
    ASSERT_EQ(scene.boards.size(), 12u);
    EXPECT_GE(countSize(scene, 11, 7), 2);
    EXPECT_GE(countSize(scene, 15, 5), 1);
    EXPECT_GE(countSize(scene, 7, 5), 6);
    for (size_t i = 0; i < scene.boards.size(); ++i) {
      const BoardTarget& b = scene.boards[i];
      EXPECT_TRUE(allInImage(scene, b, CameraId::kLeft));
      EXPECT_TRUE(allInImage(scene, b, CameraId::kRight));
      const double square_px = meanSquareSizePx(scene.rig, b, CameraId::kLeft);
      EXPECT_GE(square_px, 6.0);
      EXPECT_LE(square_px, 20.0);
      const double depth_m = (b.T_cam0_board * Eigen::Vector3d(0.5 * (b.cols - 1) * b.square_m,
                                                               0.5 * (b.rows - 1) * b.square_m, 0.0))
                                 .z();
      EXPECT_GE(depth_m, 3.0);
      EXPECT_LE(depth_m, 8.0);
      if (i > 0) {
        EXPECT_LE(centroidU(scene, scene.boards[i - 1]), centroidU(scene, b));
      }
      for (size_t j = 0; j < i; ++j) {
        for (const CameraId cam : kStereoCameras) {
          cv::Rect2d a, c;
          ASSERT_TRUE(projectedOutlineBox(scene.rig, b, cam, &a));
          ASSERT_TRUE(projectedOutlineBox(scene.rig, scene.boards[j], cam, &c));
          EXPECT_EQ((a & c).area(), 0.0) << "boards " << j << " and " << i << " overlap in camera " << cameraName(cam);
        }
      }
    }
  }
}

TEST(SceneLayout, TiltsStayWithinTheirLimits) {
  LayoutOptions options;
  options.max_roll_deg = 0.0;
  options.max_yaw_deg = 0.0;
  options.max_pitch_deg = 0.0;
  const Scene scene = makeKittiLikeScene(options);
  for (const BoardTarget& b : scene.boards) {
    // No tilt: each board faces the camera along the ray to its centre.
    const Eigen::Vector3d centre = b.T_cam0_board * Eigen::Vector3d(0.5 * (b.cols - 1) * b.square_m,
                                                                    0.5 * (b.rows - 1) * b.square_m, 0.0);
    EXPECT_NEAR(b.T_cam0_board.linear().col(2).dot(centre.normalized()), 1.0, 1e-12);
  }
}

TEST(SceneLayout, SameSeedSameSceneOtherSeedOtherScene) {
  LayoutOptions options;
  options.seed = 11;
  const Scene a = makeKittiLikeScene(options);
  const Scene b = makeKittiLikeScene(options);
  options.seed = 12;
  const Scene c = makeKittiLikeScene(options);
  ASSERT_EQ(a.boards.size(), b.boards.size());
  for (size_t i = 0; i < a.boards.size(); ++i) {
    EXPECT_EQ(a.boards[i].rows, b.boards[i].rows);
    EXPECT_EQ(a.boards[i].margin_squares, b.boards[i].margin_squares);
    EXPECT_TRUE(a.boards[i].T_cam0_board.matrix() == b.boards[i].T_cam0_board.matrix());
  }
  EXPECT_FALSE(a.boards[0].T_cam0_board.matrix() == c.boards[0].T_cam0_board.matrix());
}

TEST(SceneLayout, MarginsCanBeSwitchedOff) {
  LayoutOptions options;
  options.margin_squares = 0.0;
  for (const BoardTarget& b : makeKittiLikeScene(options).boards) EXPECT_EQ(b.margin_squares, 0.0);
  options.margin_squares = 1.0;
  options.no_margin_fraction = 0.0;
  for (const BoardTarget& b : makeKittiLikeScene(options).boards) EXPECT_EQ(b.margin_squares, 1.0);
}

TEST(SceneLayout, OnlyTheLeftMostBoardMayLeaveTheRightImage) {
  int scenes_with_a_cut_board = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    LayoutOptions options;
    options.seed = seed;
    options.allow_left_board_outside_right = true;
    const Scene scene = makeKittiLikeScene(options);
    for (size_t i = 1; i < scene.boards.size(); ++i)
      EXPECT_TRUE(allInImage(scene, scene.boards[i], CameraId::kRight)) << "seed " << seed << " board " << i;
    scenes_with_a_cut_board += allInImage(scene, scene.boards[0], CameraId::kRight) ? 0 : 1;
  }
  EXPECT_GT(scenes_with_a_cut_board, 0);
}

TEST(SceneLayout, RejectsBadOptionsAndImpossibleLayouts) {
  LayoutOptions options;
  options.board_count = 0;
  EXPECT_THROW(makeKittiLikeScene(options), InvalidInputError);
  options = LayoutOptions();
  options.min_distance_m = 9.0;
  EXPECT_THROW(makeKittiLikeScene(options), InvalidInputError);
  options = LayoutOptions();
  options.board_count = 300;
  options.attempts_per_board = 50;
  EXPECT_THROW(makeKittiLikeScene(options), InvalidInputError);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
