// Ground-truth file: exact write/read round trip and errors that name the file.
#include <gtest/gtest.h>

#include <fstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/simulation/scene_layout.h"

using namespace oneshot_calib::core;

namespace {

void expectSameCamera(const CameraModel& a, const CameraModel& b) {
  EXPECT_EQ(a.width_px, b.width_px);
  EXPECT_EQ(a.height_px, b.height_px);
  EXPECT_TRUE(a.K() == b.K());
  EXPECT_TRUE(a.D() == b.D());
}

}  // namespace

TEST(GroundTruth, CornersAreTheSceneProjections) {
  const Scene scene = makeKittiLikeScene();
  const GroundTruth truth = makeGroundTruth(scene, RenderOptions());
  ASSERT_EQ(truth.corners.size(), scene.boards.size());
  int corners = 0;
  for (size_t b = 0; b < scene.boards.size(); ++b) {
    corners += scene.boards[b].cornerCount();
    const std::vector<ProjectedCorner> right = projectCorners(scene.rig, scene.boards[b], CameraId::kRight);
    ASSERT_EQ(truth.corners[b][cameraIndex(CameraId::kRight)].size(), right.size());
    EXPECT_EQ(truth.corners[b][cameraIndex(CameraId::kRight)][0].uv_px, right[0].uv_px);
  }
  EXPECT_EQ(truth.cornersInImage(CameraId::kLeft), corners);
  EXPECT_EQ(truth.cornersInImage(CameraId::kRight), corners);
}

TEST(GroundTruth, TrueBoardsInImageKeepOnlyWholeBoardsWithTheirSceneIndex) {
  LayoutOptions layout;
  layout.allow_left_board_outside_right = true;
  Scene scene = makeKittiLikeScene(layout);
  // Push board 0 (left-most) out of the left image, partly or wholly.
  scene.boards[0].T_cam0_board.translation().x() -= 3.0;
  const GroundTruth truth = makeGroundTruth(scene, RenderOptions());
  const std::vector<Board> left = trueBoardsInImage(truth, CameraId::kLeft);
  ASSERT_EQ(left.size(), scene.boards.size() - 1);
  for (const Board& b : left) {
    ASSERT_GT(b.id, 0);
    EXPECT_EQ(b.rows, scene.boards[b.id].rows);
    EXPECT_EQ(b.cols, scene.boards[b.id].cols);
    ASSERT_EQ(b.corners_px.size(), static_cast<size_t>(b.rows * b.cols));
    EXPECT_EQ(b.corners_px[0].x, truth.corners[b.id][cameraIndex(CameraId::kLeft)][0].uv_px.x());
  }
}

TEST(GroundTruth, WriteReadRoundTripIsExact) {
  LayoutOptions layout;
  layout.seed = 7;
  layout.allow_left_board_outside_right = true;
  const Scene scene = makeKittiLikeScene(layout);
  RenderOptions render;
  render.seed = 18446744073709551557ull;  // beyond 32 bits
  render.gain = 1.6;
  render.background.clutter = false;
  GroundTruth truth = makeGroundTruth(scene, render);
  truth.corners[0][cameraIndex(CameraId::kRight)][0].in_image = false;  // flags survive both ways

  const std::string path = testing::TempDir() + "ground_truth_round_trip.yaml";
  writeGroundTruth(path, truth);
  const GroundTruth read = readGroundTruth(path);

  expectSameCamera(read.scene.rig.left, truth.scene.rig.left);
  expectSameCamera(read.scene.rig.right, truth.scene.rig.right);
  EXPECT_TRUE(read.scene.rig.R_right_left == truth.scene.rig.R_right_left);
  EXPECT_TRUE(read.scene.rig.t_right_left_m == truth.scene.rig.t_right_left_m);
  EXPECT_EQ(read.render.seed, render.seed);
  EXPECT_EQ(read.render.gain, render.gain);
  EXPECT_EQ(read.render.supersampling, render.supersampling);
  EXPECT_EQ(read.render.blur_sigma_px, render.blur_sigma_px);
  EXPECT_EQ(read.render.background.clutter, false);
  EXPECT_EQ(read.render.background.distance_m, render.background.distance_m);
  ASSERT_EQ(read.scene.boards.size(), truth.scene.boards.size());
  for (size_t b = 0; b < truth.scene.boards.size(); ++b) {
    const BoardTarget& x = truth.scene.boards[b];
    const BoardTarget& y = read.scene.boards[b];
    EXPECT_EQ(y.rows, x.rows);
    EXPECT_EQ(y.cols, x.cols);
    EXPECT_EQ(y.square_m, x.square_m);
    EXPECT_EQ(y.margin_squares, x.margin_squares);
    EXPECT_TRUE(y.T_cam0_board.matrix() == x.T_cam0_board.matrix());
    for (int cam = 0; cam < 2; ++cam) {
      ASSERT_EQ(read.corners[b][cam].size(), truth.corners[b][cam].size());
      for (size_t i = 0; i < truth.corners[b][cam].size(); ++i) {
        EXPECT_EQ(read.corners[b][cam][i].uv_px, truth.corners[b][cam][i].uv_px);
        EXPECT_EQ(read.corners[b][cam][i].in_image, truth.corners[b][cam][i].in_image);
      }
    }
  }
}

TEST(GroundTruth, ErrorsNameTheFile) {
  const std::string missing = testing::TempDir() + "no_such_ground_truth.yaml";
  try {
    readGroundTruth(missing);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
  const std::string truncated = testing::TempDir() + "truncated_ground_truth.yaml";
  std::ofstream(truncated) << "%YAML:1.0\n---\nformat: \"oneshot_calib synthetic scene ground truth\"\nversion: 1\n";
  try {
    readGroundTruth(truncated);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(truncated), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("rig"), std::string::npos);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
