// rostest of the odometry chain of launch/drive_odometry.launch on a rendered drive: the
// test renders a short drive with its bag (synth_drive --bag: raw pairs and camera_info),
// publishes the bag's messages on kitti2bag's raw topics one frame at a time (the next
// once the odometry has the previous, so that a loaded machine drops nothing), through
// stereo_rectifier_node (calibration from the camera_info) into stereo_odometry_node, and
// compares the published path with the drive's poses.txt.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include <Eigen/Geometry>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "odometry_topics.h"
#include "oneshot_calib/odometry/pose_file.h"
#include "spin_until.h"
#include "support/temp_dir.h"

namespace oneshot_calib {
namespace {

constexpr int kFrames = 30;
constexpr double kPeriodS = 0.1;
constexpr double kFirstStampS = 1316995200.0;  // synth_drive's first stamp (tools::kSyntheticFirstStampSec)

/// The bag's messages of one frame.
struct BagFrame {
  sensor_msgs::CameraInfoConstPtr left_info, right_info;
  sensor_msgs::ImageConstPtr left, right;
};

std::vector<BagFrame> readFrames(const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::map<ros::Time, BagFrame> frames;
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    if (const auto info = m.instantiate<sensor_msgs::CameraInfo>()) {
      (m.getTopic().find("left") != std::string::npos ? frames[info->header.stamp].left_info
                                                      : frames[info->header.stamp].right_info) = info;
    } else if (const auto image = m.instantiate<sensor_msgs::Image>()) {
      (m.getTopic().find("left") != std::string::npos ? frames[image->header.stamp].left
                                                      : frames[image->header.stamp].right) = image;
    }
  }
  std::vector<BagFrame> result;
  for (const auto& [stamp, frame] : frames) result.push_back(frame);
  return result;
}

Eigen::Matrix4d poseMatrix(const geometry_msgs::Pose& pose) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 3>(0, 0) =
      Eigen::Quaterniond(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z)
          .toRotationMatrix();
  T.block<3, 1>(0, 3) = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return T;
}

int frameOf(const ros::Time& stamp) { return static_cast<int>(std::lround((stamp.toSec() - kFirstStampS) / kPeriodS)); }

class DriveOdometry : public test::TempDirTest {};

TEST_F(DriveOdometry, PathOfTheRectifiedRenderedDriveFollowsTheTruth) {
  const std::string drive = (dir_ / "drive").string();
  const std::string command = std::string(ONESHOT_TOOL_DIR) + "/synth_drive --out " + drive + " --frames " +
                              std::to_string(kFrames) + " --length-m 60 --supersampling 1 --bag > " +
                              (dir_ / "synth_drive.log").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::vector<BagFrame> frames = readFrames(drive + "/drive.bag");
  ASSERT_EQ(frames.size(), static_cast<size_t>(kFrames));
  for (const BagFrame& f : frames) ASSERT_TRUE(f.left_info && f.right_info && f.left && f.right);
  const core::PoseSequence truth = core::readPoseFile(drive + "/poses.txt");
  ASSERT_EQ(truth.size(), static_cast<size_t>(kFrames));

  ros::NodeHandle nh;
  testing_support::OdometryListener out(nh);
  testing_support::StereoPublishers pub(nh, "/kitti/camera_gray_left/image_raw", "/kitti/camera_gray_right/image_raw",
                                        "/kitti/camera_gray_left/camera_info", "/kitti/camera_gray_right/camera_info");
  // The rectifier subscribes to the raw images once the odometry subscribes to its output.
  ASSERT_TRUE(testing_support::spinUntil([&] { return pub.connected() && out.path_sub.getNumPublishers() > 0; },
                                         60.0));
  // The calibration first, so that the rectifier has it for the first pair.
  pub.left_info.publish(frames[0].left_info);
  pub.right_info.publish(frames[0].right_info);
  ros::WallDuration(1.0).sleep();

  const auto hasFrame = [&](int k) {
    return out.path && !out.path->poses.empty() && frameOf(out.path->poses.back().header.stamp) == k;
  };
  for (int k = 0; k < kFrames; ++k) {
    pub.left_info.publish(frames[k].left_info);
    pub.right_info.publish(frames[k].right_info);
    pub.left.publish(frames[k].left);
    pub.right.publish(frames[k].right);
    // The first pair reaches the odometry before the rectifier's camera_info; it waits.
    ASSERT_TRUE(testing_support::spinUntil([&] { return hasFrame(k); }, 60.0)) << "no pose of frame " << k;
  }
  const nav_msgs::Path& path = *out.path;
  ASSERT_EQ(path.poses.size(), static_cast<size_t>(kFrames));
  EXPECT_EQ(path.header.frame_id, "odom");
  ASSERT_TRUE(testing_support::spinUntil(
      [&] { return out.odometry && out.odometry->header.stamp == path.poses.back().header.stamp; }, 5.0));
  EXPECT_EQ(out.odometry->header.frame_id, "odom");
  EXPECT_EQ(out.odometry->child_frame_id, "camera_gray_left");

  // The path's poses against the truth (relative to the path's first frame, which is 0).
  const int first = frameOf(path.poses.front().header.stamp);
  ASSERT_EQ(first, 0);
  EXPECT_LT((poseMatrix(path.poses.front().pose) - Eigen::Matrix4d::Identity()).norm(), 1e-9);
  double length_m = 0.0, worst_m = 0.0;
  int previous = first;
  for (const geometry_msgs::PoseStamped& pose : path.poses) {
    const int k = frameOf(pose.header.stamp);
    ASSERT_GE(k, previous);
    ASSERT_LT(k, kFrames);
    length_m += (truth[k].block<3, 1>(0, 3) - truth[previous].block<3, 1>(0, 3)).norm();
    previous = k;
    const Eigen::Matrix4d expected = truth[first].inverse() * truth[k];
    worst_m = std::max(worst_m, (poseMatrix(pose.pose).block<3, 1>(0, 3) - expected.block<3, 1>(0, 3)).norm());
  }
  const Eigen::Matrix4d error = poseMatrix(path.poses.back().pose).inverse() * truth[first].inverse() * truth[previous];
  const double end_percent = 100.0 * error.block<3, 1>(0, 3).norm() / length_m;
  const double end_deg = Eigen::AngleAxisd(Eigen::Matrix3d(error.block<3, 3>(0, 0))).angle() * 180.0 / M_PI;
  std::printf("path: frames %d..%d (%zu poses), %.1f m, end point %.3f %% and %.3f deg off, worst position %.3f m\n",
              first, previous, path.poses.size(), length_m, end_percent, end_deg, worst_m);
  // Measured (seed 1, frames 0..29, 40.6 m): end point 0.107 % and 0.046 deg, worst position
  // 0.045 m; the bounds leave a margin for changes to the odometry's accuracy.
  EXPECT_GT(length_m, 25.0);
  EXPECT_LT(end_percent, 1.0);
  EXPECT_LT(end_deg, 0.3);
  EXPECT_LT(worst_m, 0.3);
}

}  // namespace
}  // namespace oneshot_calib

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "drive_odometry_test");
  return RUN_ALL_TESTS();
}
