// rostest of stereo_odometry_node: rectified pairs of a textured plane 8 m ahead, the
// rig moving 0.1 m to the right a frame (as test/tools/test_stereo_odometry_cli.cpp),
// with their camera_info; the path has one pose per pair and ends at the truth, the
// odometry and tf name ~odom_frame and the left camera's frame.
#include <gtest/gtest.h>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include "odometry_topics.h"
#include "spin_until.h"
#include "support/textured_images.h"

namespace oneshot_calib {
namespace {

constexpr int kFrames = 8;
constexpr double kFx = 500.0, kBaseline = 0.5, kDepth = 8.0, kStep = 0.1;

sensor_msgs::CameraInfo rectInfo(const std::string& frame_id, double tx) {
  sensor_msgs::CameraInfo info;
  info.header.frame_id = frame_id;
  info.width = 640;
  info.height = 240;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {kFx, 0, 320, 0, kFx, 120, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {kFx, 0, 320, tx, 0, kFx, 120, 0, 0, 0, 1, 0};
  return info;
}

TEST(StereoOdometryNode, PathFollowsTheKnownMotion) {
  ros::NodeHandle nh;
  testing_support::OdometryListener out(nh);
  testing_support::StereoPublishers pub(nh, "left/rect/image", "right/rect/image", "left/rect/camera_info",
                                        "right/rect/camera_info");
  ASSERT_TRUE(testing_support::spinUntil([&] { return pub.connected() && out.path_sub.getNumPublishers() > 0; },
                                         20.0));
  pub.left_info.publish(rectInfo("left_camera", 0.0));
  pub.right_info.publish(rectInfo("right_camera", -kFx * kBaseline));
  ros::WallDuration(0.5).sleep();

  const cv::Mat world = test::texture(cv::Size(800, 300), 11);
  const cv::Rect view(80, 30, 640, 240);
  for (int k = 0; k < kFrames; ++k) {
    const double du = -kFx * kStep * k / kDepth, disparity = kFx * kBaseline / kDepth;
    std_msgs::Header header;
    header.stamp = ros::Time(1000.0 + 0.1 * k);
    header.frame_id = "left_camera";
    pub.left.publish(
        cv_bridge::CvImage(header, sensor_msgs::image_encodings::MONO8, test::shifted(world, du, 0.0)(view).clone())
            .toImageMsg());
    header.frame_id = "right_camera";
    pub.right.publish(cv_bridge::CvImage(header, sensor_msgs::image_encodings::MONO8,
                                         test::shifted(world, du - disparity, 0.0)(view).clone())
                          .toImageMsg());
    ASSERT_TRUE(testing_support::spinUntil(
        [&] { return out.path && out.path->poses.size() == static_cast<size_t>(k + 1); }, 10.0))
        << "no path with " << k + 1 << " poses";
  }
  ASSERT_EQ(out.path->poses.size(), static_cast<size_t>(kFrames));
  EXPECT_EQ(out.path->header.frame_id, "odom");
  EXPECT_EQ(out.path->poses.back().header.stamp, ros::Time(1000.0 + 0.1 * (kFrames - 1)));
  const geometry_msgs::Point end = out.path->poses.back().pose.position;
  EXPECT_NEAR(end.x, kStep * (kFrames - 1), 0.02);
  EXPECT_NEAR(end.y, 0.0, 0.02);
  EXPECT_NEAR(end.z, 0.0, 0.02);
  ASSERT_TRUE(testing_support::spinUntil(
      [&] { return out.odometry && out.odometry->header.stamp == out.path->poses.back().header.stamp; }, 5.0));
  EXPECT_EQ(out.odometry->header.frame_id, "odom");
  EXPECT_EQ(out.odometry->child_frame_id, "left_camera");
  EXPECT_NEAR(out.odometry->pose.pose.position.x, end.x, 1e-9);
}

}  // namespace
}  // namespace oneshot_calib

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "stereo_odometry_test");
  return RUN_ALL_TESTS();
}
