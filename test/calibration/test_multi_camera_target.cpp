#include "oneshot_calib/calibration/multi_camera_target.h"

#include <gtest/gtest.h>

#include "oneshot_calib/calibration/board_matcher.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

constexpr double kSquare_m = 0.1;

/// A rows x cols grid of corners at distinct pixels.
Board grid(int rows, int cols, double u0_px) {
  Board board;
  board.rows = rows;
  board.cols = cols;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) board.corners_px.emplace_back(u0_px + 10.0 * c + 0.3 * r, 50.0 + 10.0 * r);
  return board;
}

CalibrationTarget target(const Board& left, GridOffset left_offset, const Board& right) {
  CalibrationTarget t;
  t.square_m = kSquare_m;
  t.rows = std::max(left.rows, right.rows);
  t.cols = std::max(left.cols, right.cols);
  t.left_index = 0;
  t.left = left;
  t.left_offset = left_offset;
  t.right_index = 0;
  t.right = right;
  return t;
}

Eigen::Vector3d point(const cv::Point3d& p) { return {p.x, p.y, p.z}; }

TEST(MultiCameraTarget, CameraZerosViewsAcrossPairsGiveOnePlacementInOneBoardFrame) {
  const Board camera0 = grid(3, 4, 100.0);
  // Pair (0, 1) takes camera 0's view as it is; pair (0, 2) turned it by a half turn and
  // shifted it by one row (a sub-grid of camera 2's fuller 4x4 view).
  const CalibrationTarget pair1 = target(camera0, {}, grid(3, 4, 60.0));
  const CalibrationTarget pair2 = target(rotateGrid(camera0, 2), {1, 0}, grid(4, 4, 80.0));
  CalibrationParameters parameters1, parameters2;
  parameters1.board_poses = {poseBlock(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.2, -0.1, 5.0))};
  parameters2.board_poses = {poseBlock(Eigen::Matrix3d::Identity(), Eigen::Vector3d(9.0, 9.0, 9.0))};
  const MultiCameraTargets merged = mergePairTargets({{pair1}, {pair2}}, {parameters1, parameters2});

  ASSERT_EQ(merged.targets.size(), 1u);
  ASSERT_EQ(merged.targets.front().observations.size(), 3u);  // cameras 0, 1, 2
  EXPECT_EQ(merged.targets.front().observations[2].camera, 2);
  // The placement's pose is pair (0, 1)'s.
  EXPECT_EQ(merged.poses.front(), parameters1.board_poses.front());
  // Pair (0, 2)'s board frame mapped into the placement's: each of its camera-0 corners
  // lands on the placement's point of the same corner.
  const PairTargetLink& link = merged.links[1].front();
  EXPECT_EQ(link.target, 0);
  const std::vector<cv::Point3d> pair_points = observationPoints(pair2, CameraId::kLeft);
  const MultiCameraObservation& view0 = merged.targets.front().observations.front();
  for (size_t i = 0; i < pair_points.size(); ++i) {
    size_t j = 0;
    while (view0.board.corners_px[j] != pair2.left.corners_px[i]) ++j;
    EXPECT_LT((link.T_target_pair * point(pair_points[i]) - point(view0.points_m[j])).norm(), 1e-12) << i;
  }
  // Camera 2's points went through the same map: its first corner, pair point (0, 0),
  // is the placement's point of the pair's board origin.
  EXPECT_LT((point(merged.targets.front().observations[2].points_m.front()) - link.T_target_pair.translation()).norm(),
            1e-12);
  // The pair's pose of its own board frame puts its points where the placement puts them.
  const PoseBlock pair_pose = pairTargetPose(merged.poses.front(), link);
  for (size_t i = 0; i < pair_points.size(); ++i) {
    const Eigen::Vector3d via_pair = poseRotation(pair_pose) * point(pair_points[i]) + poseTranslation(pair_pose);
    const Eigen::Vector3d via_target = poseRotation(merged.poses.front()) * (link.T_target_pair * point(pair_points[i])) +
                                       poseTranslation(merged.poses.front());
    EXPECT_LT((via_pair - via_target).norm(), 1e-12) << i;
  }
}

TEST(MultiCameraTarget, BoardsCameraZeroDoesNotSeeArePlacementsOfTheirOwn) {
  CalibrationTarget only_right;
  only_right.square_m = kSquare_m;
  only_right.right_index = 3;
  only_right.right = grid(3, 4, 500.0);
  const CalibrationTarget both = target(grid(3, 4, 100.0), {}, grid(3, 4, 60.0));
  CalibrationParameters parameters;
  parameters.board_poses.resize(2);
  const MultiCameraTargets merged = mergePairTargets({{both, only_right}, {both, only_right}}, {parameters, parameters});
  // One placement for the board camera 0 sees, one per pair for the others.
  ASSERT_EQ(merged.targets.size(), 3u);
  EXPECT_EQ(merged.targets[0].observations.size(), 3u);
  EXPECT_EQ(merged.targets[1].observations.size(), 1u);
  EXPECT_EQ(merged.targets[1].observations.front().camera, 1);
  EXPECT_EQ(merged.targets[2].observations.front().camera, 2);
}

TEST(MultiCameraTarget, ACameraZeroViewOfOtherCornersIsAnError) {
  const CalibrationTarget pair1 = target(grid(3, 4, 100.0), {}, grid(3, 4, 60.0));
  const CalibrationTarget pair2 = target(grid(3, 4, 101.0), {}, grid(3, 4, 60.0));
  CalibrationParameters parameters;
  parameters.board_poses.resize(1);
  EXPECT_THROW(mergePairTargets({{pair1}, {pair2}}, {parameters, parameters}), CalibrationError);
}

}  // namespace
}  // namespace oneshot_calib::core
