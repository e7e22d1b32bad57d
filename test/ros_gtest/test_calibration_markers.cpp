// The calibrator node's markers (calibration_markers.h) of a four-camera solve on
// synthetic corners: one board marker per placement in camera 00's frame, and for each
// of cameras 00-03, in its own tf frame (the node's default frame ids), its frustum, its
// name and one line of sight per board it sees, ending on that board's marker; the
// stereo result's markers name the left and right cameras.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "oneshot_calib/calibration/multi_camera_calibrator.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/ros/calibration_markers.h"
#include "support/four_camera_scene.h"

namespace oneshot_calib {
namespace {

const std::vector<std::string> kNames = {"cam_00", "cam_01", "cam_02", "cam_03"};
const std::vector<std::string> kFrames = {"camera_gray_left", "camera_gray_right", "camera_color_left",
                                          "camera_color_right"};

Eigen::Vector3d point(const geometry_msgs::Point& p) { return {p.x, p.y, p.z}; }

const visualization_msgs::Marker* find(const visualization_msgs::MarkerArray& array, const std::string& ns, int id) {
  for (const visualization_msgs::Marker& m : array.markers)
    if (m.ns == ns && m.id == id && m.action == visualization_msgs::Marker::ADD) return &m;
  return nullptr;
}

TEST(CalibrationMarkers, EveryCameraOfAFourCameraSolveHasItsFrustumAndItsBoardsInItsFrame) {
  const core::MultiCameraRig truth = core::MultiCameraRig::kitti_2011_09_26();
  core::MultiCameraProblem problem = test::fourCameraProblem(truth, 2, 0.03);
  problem.options.board_sigmas = false;
  const core::MultiCameraResult result = core::MultiCameraCalibrator().calibrate(problem);
  const ros::Time stamp(1316995200, 0);
  const visualization_msgs::MarkerArray array =
      calibrationMarkers(markedBoards(result), result.rig, kNames, kFrames, stamp);

  ASSERT_FALSE(array.markers.empty());
  EXPECT_EQ(array.markers.front().action, visualization_msgs::Marker::DELETEALL);
  // One board marker per placement of the joint solve, in camera 00's frame.
  std::vector<Eigen::Vector3d> board_centres;
  for (const visualization_msgs::Marker& m : array.markers) {
    if (m.ns != "boards") continue;
    EXPECT_EQ(m.header.frame_id, kFrames[0]);
    EXPECT_EQ(m.header.stamp, stamp);
    EXPECT_GT(m.pose.position.z, 2.0);  // boards at 3 to 8 m
    EXPECT_LT(m.pose.position.z, 9.0);
    board_centres.push_back(point(m.pose.position));
  }
  EXPECT_EQ(static_cast<int>(board_centres.size()), result.num_targets);

  for (int k = 0; k < 4; ++k) {
    const visualization_msgs::Marker* frustum = find(array, kNames[k], 0);
    const visualization_msgs::Marker* label = find(array, kNames[k], 1);
    const visualization_msgs::Marker* sight = find(array, kNames[k], 2);
    ASSERT_NE(frustum, nullptr) << kNames[k];
    ASSERT_NE(label, nullptr) << kNames[k];
    ASSERT_NE(sight, nullptr) << kNames[k];
    for (const visualization_msgs::Marker* m : {frustum, label, sight}) {
      EXPECT_EQ(m->header.frame_id, kFrames[k]) << kNames[k];
      EXPECT_EQ(m->header.stamp, stamp);
    }
    EXPECT_EQ(label->text, kNames[k]);
    // Four rays from the centre and the far rectangle, at kFrustumDepthM ahead.
    ASSERT_EQ(frustum->type, visualization_msgs::Marker::LINE_LIST);
    ASSERT_EQ(frustum->points.size(), 16u);
    for (size_t i = 0; i < 16; i += 4) {
      EXPECT_EQ(point(frustum->points[i]).norm(), 0.0);
      EXPECT_DOUBLE_EQ(frustum->points[i + 1].z, kFrustumDepthM);
    }
    // The image's left edge to the left of the optical axis, its right edge to the right.
    EXPECT_LT(frustum->points[1].x, 0.0);
    EXPECT_GT(frustum->points[5].x, 0.0);
    // One line of sight per board camera k sees, each ending (in camera 00's frame) on
    // a board marker.
    ASSERT_EQ(sight->points.size(), 2 * problem.frames.front().boards[k].size()) << kNames[k];
    for (size_t i = 0; i < sight->points.size(); i += 2) {
      EXPECT_EQ(point(sight->points[i]).norm(), 0.0);
      const Eigen::Vector3d end_0 =
          result.rig.R_cam_cam0[k].transpose() * (point(sight->points[i + 1]) - result.rig.t_cam_cam0_m[k]);
      double nearest_m = 1e9;
      for (const Eigen::Vector3d& centre : board_centres) nearest_m = std::min(nearest_m, (centre - end_0).norm());
      EXPECT_LT(nearest_m, 1e-6) << kNames[k] << " line " << i / 2;
    }
  }
}

TEST(CalibrationMarkers, AStereoResultMarksTheLeftAndRightCameras) {
  const core::MultiCameraRig truth = core::MultiCameraRig::kitti_2011_09_26();
  core::MultiCameraProblem four = test::fourCameraProblem(truth, 3, 0.03);
  four.options.board_sigmas = false;
  const core::CalibrationResult result = core::StereoCalibrator().calibrate(core::pairProblem(four, 1));
  const visualization_msgs::MarkerArray array = calibrationMarkers(
      markedBoards(result), core::MultiCameraRig::fromStereo(result.rig), {"left", "right"},
      {"camera_gray_left", "camera_gray_right"}, ros::Time(1, 0));
  int boards = 0;
  for (const visualization_msgs::Marker& m : array.markers) boards += m.ns == "boards";
  EXPECT_EQ(boards, static_cast<int>(result.board_poses.size()));
  for (const std::string& name : {"left", "right"}) {
    const visualization_msgs::Marker* frustum = find(array, name, 0);
    ASSERT_NE(frustum, nullptr) << name;
    EXPECT_EQ(frustum->header.frame_id, name == "left" ? "camera_gray_left" : "camera_gray_right");
    const visualization_msgs::Marker* sight = find(array, name, 2);
    ASSERT_NE(sight, nullptr) << name;
    EXPECT_EQ(sight->points.size(), 2 * (name == "left" ? four.frames.front().boards[0].size()
                                                         : four.frames.front().boards[1].size()));
  }
}

}  // namespace
}  // namespace oneshot_calib
