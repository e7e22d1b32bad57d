// rostest of kitti_calibration.launch (two board detectors + the stereo calibrator,
// nodelets in one manager): a rendered synthetic stereo scene published once on the
// kitti topics gives latched camera_info close to the true rig, the static tf between
// the camera frames, the board markers, the output files, the calibration committed
// to the (fake) drivers' set_camera_info and a working ~calibrate service. A second
// calibrator (namespace bounded, a node) pairs by approximate time and keeps at most
// ~max_frames frames.
#include <gtest/gtest.h>

#include <cv_bridge/cv_bridge.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/SetCameraInfo.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <filesystem>
#include <map>
#include <vector>
#include <string>

#include "oneshot_calib/BoardDetections.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "oneshot_calib/simulation/scene_renderer.h"
#include "spin_until.h"

namespace fs = std::filesystem;

namespace oneshot_calib {
namespace {

using testing_support::spinUntil;

sensor_msgs::ImagePtr imageMessage(const cv::Mat& image, const char* frame_id, const ros::Time& stamp) {
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = frame_id;
  return cv_bridge::CvImage(header, "mono8", image).toImageMsg();
}

TEST(StereoCalibratorNode, CalibratesARenderedSceneFromTheDetectorsBoards) {
  ros::NodeHandle nh;
  const std::string output_dir = ros::NodeHandle("~").param<std::string>("output_dir", "");
  ASSERT_FALSE(output_dir.empty());
  fs::remove_all(output_dir);

  const core::Scene scene = core::makeKittiLikeScene();  // square 0.06 m, seed 1
  core::RenderOptions render;
  render.supersampling = 4;
  const cv::Mat left = core::renderView(scene, core::CameraId::kLeft, render);
  const cv::Mat right = core::renderView(scene, core::CameraId::kRight, render);

  sensor_msgs::CameraInfoConstPtr left_info, right_info;
  visualization_msgs::MarkerArrayConstPtr markers;
  const ros::Subscriber left_info_sub = nh.subscribe<sensor_msgs::CameraInfo>(
      "left/camera_info", 1, [&](const sensor_msgs::CameraInfoConstPtr& msg) { left_info = msg; });
  const ros::Subscriber right_info_sub = nh.subscribe<sensor_msgs::CameraInfo>(
      "right/camera_info", 1, [&](const sensor_msgs::CameraInfoConstPtr& msg) { right_info = msg; });
  const ros::Subscriber markers_sub = nh.subscribe<visualization_msgs::MarkerArray>(
      "board_markers", 1, [&](const visualization_msgs::MarkerArrayConstPtr& msg) { markers = msg; });
  // The drivers' set_camera_info (~commit_to_driver is set in the .test file).
  std::map<std::string, sensor_msgs::CameraInfo> committed;
  std::vector<ros::ServiceServer> drivers;
  for (const std::string camera : {"left", "right"}) {
    drivers.push_back(nh.advertiseService<sensor_msgs::SetCameraInfo::Request, sensor_msgs::SetCameraInfo::Response>(
        camera + "/set_camera_info",
        [&committed, camera](sensor_msgs::SetCameraInfo::Request& request, sensor_msgs::SetCameraInfo::Response& response) {
          committed[camera] = request.camera_info;
          response.success = true;
          return true;
        }));
  }
  ros::Publisher left_pub = nh.advertise<sensor_msgs::Image>("/kitti/camera_gray_left/image_raw", 1);
  ros::Publisher right_pub = nh.advertise<sensor_msgs::Image>("/kitti/camera_gray_right/image_raw", 1);
  ASSERT_TRUE(spinUntil([&] { return left_pub.getNumSubscribers() > 0 && right_pub.getNumSubscribers() > 0; }, 30.0))
      << "the detectors did not subscribe";
  const ros::Time stamp(1316995200, 0);
  left_pub.publish(imageMessage(left, "camera_gray_left", stamp));
  right_pub.publish(imageMessage(right, "camera_gray_right", stamp));

  ASSERT_TRUE(spinUntil([&] { return left_info && right_info && markers; }, 120.0)) << "no calibration published";
  EXPECT_EQ(left_info->header.frame_id, "camera_gray_left");
  EXPECT_EQ(right_info->header.frame_id, "camera_gray_right");
  EXPECT_EQ(left_info->header.stamp, stamp);
  // One shot leaves fx, cx, cy weak (sigma 1-1.3 px here): a few px, not a fraction.
  EXPECT_NEAR(left_info->K[0], scene.rig.left.fx, 4.0);
  EXPECT_NEAR(right_info->K[0], scene.rig.right.fx, 4.0);
  EXPECT_NEAR(left_info->K[2], scene.rig.left.cx, 8.0);
  EXPECT_NEAR(left_info->K[5], scene.rig.left.cy, 8.0);
  const double baseline_m = -right_info->P[3] / right_info->P[0];
  EXPECT_NEAR(baseline_m, scene.rig.t_right_left_m.norm(), 0.01);
  EXPECT_EQ(right_info->P[7], 0.0);

  tf2_ros::Buffer buffer;
  const tf2_ros::TransformListener listener(buffer);
  std::string error;
  ASSERT_TRUE(buffer.canTransform("camera_gray_left", "camera_gray_right", ros::Time(0), ros::Duration(10.0), &error))
      << error;
  const geometry_msgs::TransformStamped right_in_left =
      buffer.lookupTransform("camera_gray_left", "camera_gray_right", ros::Time(0));
  // The right camera sits at +baseline on the left camera's x axis.
  EXPECT_NEAR(right_in_left.transform.translation.x, scene.rig.t_right_left_m.norm(), 0.01);
  EXPECT_NEAR(right_in_left.transform.translation.y, 0.0, 0.02);

  // One marker per board placement: a board the matcher leaves unpaired has a pose
  // for each camera's view.
  int board_markers = 0;
  for (const visualization_msgs::Marker& m : markers->markers) {
    if (m.ns != "boards") continue;
    ++board_markers;
    EXPECT_EQ(m.header.frame_id, "camera_gray_left");
    EXPECT_GT(m.pose.position.z, 2.0);  // boards at 3 to 8 m
    EXPECT_LT(m.pose.position.z, 9.0);
  }
  EXPECT_GE(board_markers, static_cast<int>(scene.boards.size()));
  EXPECT_LE(board_markers, 2 * static_cast<int>(scene.boards.size()));

  ASSERT_TRUE(spinUntil([&] { return committed.size() == 2; }, 20.0)) << "set_camera_info not called for both cameras";
  EXPECT_EQ(committed["left"].K, left_info->K);
  EXPECT_EQ(committed["left"].P, left_info->P);
  EXPECT_EQ(committed["right"].P, right_info->P);
  EXPECT_EQ(committed["right"].header.frame_id, "camera_gray_right");

  for (const char* name : {"calib_cam_to_cam.txt", "left.yaml", "right.yaml", "report.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::path(output_dir) / name)) << name;
  }

  ros::ServiceClient calibrate = nh.serviceClient<std_srvs::Trigger>("/stereo_calibrator/calibrate");
  ASSERT_TRUE(calibrate.waitForExistence(ros::Duration(10.0)));
  std_srvs::Trigger trigger;
  ASSERT_TRUE(calibrate.call(trigger));
  EXPECT_TRUE(trigger.response.success) << trigger.response.message;
  // Answered at once: the solve is started, or queued when the automatic solve's worker
  // has not yet returned from committing to the drivers (the test sees the commits
  // before the worker is free); the message has the last solve's outcome.
  const std::string& answer = trigger.response.message;
  EXPECT_TRUE(answer.find("solve of 1 frame(s) started") != std::string::npos ||
              answer.find("solve of 1 frame(s) queued behind the running one") != std::string::npos)
      << answer;
  EXPECT_NE(trigger.response.message.find("rms"), std::string::npos) << trigger.response.message;
  fs::remove_all(output_dir);
}


/// Empty boards messages (1392x512 images) on `prefix`left/boards and right/boards,
/// and every warning on /rosout.
class BoardsPublisher {
 public:
  explicit BoardsPublisher(const std::string& prefix) {
    log_sub_ = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 100, [this](const rosgraph_msgs::LogConstPtr& msg) {
      if (msg->level == rosgraph_msgs::Log::WARN) warnings_.push_back(msg->msg);
    });
    left = nh_.advertise<BoardDetections>(prefix + "left/boards", 30);
    right = nh_.advertise<BoardDetections>(prefix + "right/boards", 30);
    detections.image_width = 1392;
    detections.image_height = 512;
  }
  bool connected() const { return left.getNumSubscribers() > 0 && right.getNumSubscribers() > 0; }
  bool warned(const std::string& text) const {
    for (const std::string& w : warnings_)
      if (w.find(text) != std::string::npos) return true;
    return false;
  }

  BoardDetections detections;
  ros::Publisher left;
  ros::Publisher right;

 private:
  ros::NodeHandle nh_;
  ros::Subscriber log_sub_;
  std::vector<std::string> warnings_;
};

/// The mono calibrator (namespace mono, ~mono) solves the left camera alone from the
/// left detector's boards of the scene the first test published: its left camera_info
/// is near the truth and it publishes nothing for a right camera.
TEST(StereoCalibratorNode, MonoCalibratesTheLeftCameraAlone) {
  ros::NodeHandle nh;
  const core::Scene scene = core::makeKittiLikeScene();
  sensor_msgs::CameraInfoConstPtr left_info;
  const ros::Subscriber sub = nh.subscribe<sensor_msgs::CameraInfo>(
      "/mono/left/camera_info", 1, [&](const sensor_msgs::CameraInfoConstPtr& msg) { left_info = msg; });
  ASSERT_TRUE(spinUntil([&] { return left_info != nullptr; }, 120.0)) << "no mono calibration published";
  EXPECT_NEAR(left_info->K[0], scene.rig.left.fx, 10.0);
  EXPECT_NEAR(left_info->K[2], scene.rig.left.cx, 15.0);
  EXPECT_NEAR(left_info->D[0], scene.rig.left.k1, 0.05);
  ros::master::V_TopicInfo topics;
  ASSERT_TRUE(ros::master::getTopics(topics));
  for (const ros::master::TopicInfo& topic : topics) EXPECT_NE(topic.name, "/mono/right/camera_info");
}

/// Boards messages without a partner and with malformed boards: throttled warnings on
/// /rosout, the node keeps serving.
TEST(StereoCalibratorNode, WarnsAboutUnpairedAndMalformedBoards) {
  BoardsPublisher boards("");
  ASSERT_TRUE(spinUntil([&] { return boards.connected(); }, 30.0));

  // Published until the warning shows: /rosout may connect to the node after its
  // first warning, and the warnings are throttled (5 s).
  int stamp_s = 100;
  EXPECT_TRUE(spinUntil(
      [&] {
        boards.detections.header.stamp = ros::Time(++stamp_s, 0);  // never a right partner
        boards.left.publish(boards.detections);
        return boards.warned("has no right/boards of the same stamp");
      },
      20.0));

  oneshot_calib::Board malformed;
  malformed.rows = 3;
  malformed.cols = 3;
  malformed.corners.resize(4);  // 9 expected
  boards.detections.boards.push_back(malformed);
  EXPECT_TRUE(spinUntil(
      [&] {
        boards.detections.header.stamp = ros::Time(++stamp_s, 0);
        boards.left.publish(boards.detections);
        boards.right.publish(boards.detections);
        return boards.warned("needs 9 corners");
      },
      20.0));

  ros::ServiceClient calibrate = ros::NodeHandle().serviceClient<std_srvs::Trigger>("/stereo_calibrator/calibrate");
  std_srvs::Trigger trigger;
  ASSERT_TRUE(calibrate.call(trigger));
}

/// The calibrator in namespace bounded (~max_frames 2, ~min_frames 0,
/// ~approximate_sync): boards 3 ms apart are paired, the accumulator keeps the newest
/// two frames with a warning, ~calibrate solves with those two.
TEST(StereoCalibratorNode, PairsCloseStampsAndKeepsAtMostMaxFrames) {
  BoardsPublisher boards("/bounded/");
  ASSERT_TRUE(spinUntil([&] { return boards.connected(); }, 30.0));
  int stamp_s = 500;
  EXPECT_TRUE(spinUntil(
      [&] {
        boards.detections.header.stamp = ros::Time(++stamp_s, 0);
        boards.left.publish(boards.detections);
        boards.detections.header.stamp += ros::Duration(0.003);
        boards.right.publish(boards.detections);
        return boards.warned("2 frames kept (~max_frames): the oldest frame dropped");
      },
      20.0))
      << "no warning about dropped frames";

  ros::ServiceClient calibrate =
      ros::NodeHandle().serviceClient<std_srvs::Trigger>("/bounded/stereo_calibrator/calibrate");
  ASSERT_TRUE(calibrate.waitForExistence(ros::Duration(10.0)));
  std_srvs::Trigger trigger;
  ASSERT_TRUE(calibrate.call(trigger));
  EXPECT_TRUE(trigger.response.success) << trigger.response.message;
  EXPECT_NE(trigger.response.message.find("solve of 2 frame(s)"), std::string::npos) << trigger.response.message;
}

}  // namespace
}  // namespace oneshot_calib

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "stereo_calibrator_test");
  return RUN_ALL_TESTS();
}
