// rostest of kitti_four_cameras.launch (four board detectors + the calibrator with
// ~num_cameras 4, nodelets in one manager): a rendered four-camera KITTI scene (grey
// 00, 01; colour 02, 03 as bgr8) published once on kitti2bag's topics gives a latched
// camera_info per camera close to the true rig, every camera rectified to camera 00's
// plane, the static tf from camera 00 to each camera, markers for every camera in its
// own frame and calibrate --camera's files. A
// three-camera calibrator (namespace errors) fed by hand reports a camera without boards
// and a changed image size as errors and keeps serving.
#include <gtest/gtest.h>

#include <cv_bridge/cv_bridge.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <filesystem>
#include <string>
#include <vector>

#include "oneshot_calib/BoardDetections.h"
#include "oneshot_calib/simulation/multi_camera_scene.h"
#include "spin_until.h"

namespace fs = std::filesystem;

namespace oneshot_calib {
namespace {

using testing_support::spinUntil;

constexpr int kCameras = 4;
const char* const kFrames[kCameras] = {"camera_gray_left", "camera_gray_right", "camera_color_left",
                                       "camera_color_right"};

TEST(FourCameraCalibrator, CalibratesARenderedFourCameraSceneFromFourBoardTopics) {
  ros::NodeHandle nh;
  const std::string output_dir = ros::NodeHandle("~").param<std::string>("output_dir", "");
  ASSERT_FALSE(output_dir.empty());
  fs::remove_all(output_dir);

  // makeKittiLikeScene's boards (square 0.06 m, seed 1) before KITTI's four cameras.
  const core::MultiCameraScene scene = core::makeKittiLikeMultiCameraScene(core::MultiCameraRig::kitti_2011_09_26());
  core::RenderOptions render;
  render.supersampling = 4;

  std::vector<sensor_msgs::CameraInfoConstPtr> infos(kCameras);
  visualization_msgs::MarkerArrayConstPtr markers;
  const ros::Subscriber markers_sub = nh.subscribe<visualization_msgs::MarkerArray>(
      "board_markers", 1, [&](const visualization_msgs::MarkerArrayConstPtr& msg) { markers = msg; });
  std::vector<ros::Subscriber> info_subs;
  std::vector<ros::Publisher> image_pubs;
  for (int k = 0; k < kCameras; ++k) {
    info_subs.push_back(nh.subscribe<sensor_msgs::CameraInfo>(
        "cam_0" + std::to_string(k) + "/camera_info", 1,
        [&infos, k](const sensor_msgs::CameraInfoConstPtr& msg) { infos[k] = msg; }));
    image_pubs.push_back(nh.advertise<sensor_msgs::Image>(std::string("/kitti/") + kFrames[k] + "/image_raw", 1));
  }
  ASSERT_TRUE(spinUntil(
      [&] {
        for (const ros::Publisher& pub : image_pubs)
          if (pub.getNumSubscribers() == 0) return false;
        return true;
      },
      30.0))
      << "the detectors did not subscribe";
  const ros::Time stamp(1316995200, 0);
  for (int k = 0; k < kCameras; ++k) {
    std_msgs::Header header;
    header.stamp = stamp;
    header.frame_id = kFrames[k];
    const char* encoding = core::isKittiColourCamera(k) ? "bgr8" : "mono8";
    image_pubs[k].publish(cv_bridge::CvImage(header, encoding, core::renderCamera(scene, k, render)).toImageMsg());
  }

  ASSERT_TRUE(spinUntil(
      [&] {
        for (const auto& info : infos)
          if (!info) return false;
        return true;
      },
      200.0))
      << "no calibration published for every camera";
  tf2_ros::Buffer buffer;
  const tf2_ros::TransformListener listener(buffer);
  for (int k = 0; k < kCameras; ++k) {
    const core::CameraModel& truth = scene.rig.cameras[k];
    const sensor_msgs::CameraInfo& info = *infos[k];
    EXPECT_EQ(info.header.frame_id, kFrames[k]);
    EXPECT_EQ(info.header.stamp, stamp);
    // One shot leaves fx, cx, cy weak (sigma 1-1.3 px): a few px, not a fraction.
    EXPECT_NEAR(info.K[0], truth.fx, 4.0) << "camera " << k;
    EXPECT_NEAR(info.K[2], truth.cx, 8.0) << "camera " << k;
    EXPECT_NEAR(info.K[5], truth.cy, 8.0) << "camera " << k;
    // One common rectified plane: the same K_rect, a camera's offset in P's last column.
    EXPECT_EQ(info.P[0], infos[0]->P[0]) << "camera " << k;
    EXPECT_EQ(info.P[6], infos[0]->P[6]) << "camera " << k;
    if (k == 0) continue;
    // Camera k's centre in camera 0's frame: X_0 = R_k0^T (X_k - t_k0) at X_k = 0.
    const Eigen::Vector3d centre_m = -scene.rig.R_cam_cam0[k].transpose() * scene.rig.t_cam_cam0_m[k];
    // P_rect_0k's offset: -P[3] / fx is the centre's x on the rectified plane (01: the baseline).
    EXPECT_NEAR(-info.P[3] / info.P[0], centre_m.x(), 0.01) << "camera " << k;
    std::string error;
    ASSERT_TRUE(buffer.canTransform(kFrames[0], kFrames[k], ros::Time(0), ros::Duration(10.0), &error)) << error;
    const geometry_msgs::TransformStamped pose = buffer.lookupTransform(kFrames[0], kFrames[k], ros::Time(0));
    EXPECT_NEAR(pose.transform.translation.x, centre_m.x(), 0.01) << "camera " << k;
    EXPECT_NEAR(pose.transform.translation.y, centre_m.y(), 0.02) << "camera " << k;
    EXPECT_NEAR(pose.transform.translation.z, centre_m.z(), 0.02) << "camera " << k;
  }
  // The markers: every camera's frustum, name and lines of sight in its own frame.
  ASSERT_TRUE(spinUntil([&] { return markers != nullptr; }, 10.0)) << "no board_markers";
  for (int k = 0; k < kCameras; ++k) {
    const std::string ns = "cam_0" + std::to_string(k);
    int found = 0;
    for (const visualization_msgs::Marker& m : markers->markers) {
      if (m.ns != ns) continue;
      ++found;
      EXPECT_EQ(m.header.frame_id, kFrames[k]) << ns << " marker " << m.id;
    }
    EXPECT_EQ(found, 3) << ns << ": frustum, name, lines of sight";
  }
  for (const char* name : {"calib_cam_to_cam.txt", "camera_00.yaml", "camera_01.yaml", "camera_02.yaml",
                           "camera_03.yaml", "report_01.yaml", "report_02.yaml", "report_03.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::path(output_dir) / name)) << name;
  }
  fs::remove_all(output_dir);
}

/// Boards messages of cameras 00-02 for the calibrator in namespace errors, and every
/// error on /rosout.
class ThreeBoardTopics {
 public:
  ThreeBoardTopics() {
    log_sub_ = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 100, [this](const rosgraph_msgs::LogConstPtr& msg) {
      if (msg->level == rosgraph_msgs::Log::ERROR) errors_.push_back(msg->msg);
    });
    for (int k = 0; k < 3; ++k) pubs_.push_back(nh_.advertise<BoardDetections>("/errors/cam_0" + std::to_string(k) + "/boards", 30));
  }
  bool connected() const {
    for (const ros::Publisher& pub : pubs_)
      if (pub.getNumSubscribers() == 0) return false;
    return true;
  }
  bool erred(const std::string& text) const {
    for (const std::string& e : errors_)
      if (e.find(text) != std::string::npos) return true;
    return false;
  }
  /// One message per camera at stamp_s, camera k's image width widths[k], camera 0..2
  /// with a 3x3 board unless empty[k].
  void publish(int stamp_s, const std::vector<int>& widths, const std::vector<bool>& empty) {
    for (int k = 0; k < 3; ++k) {
      BoardDetections msg;
      msg.header.stamp = ros::Time(stamp_s, 0);
      msg.image_width = widths[k];
      msg.image_height = 512;
      if (!empty[k]) {
        oneshot_calib::Board board;
        board.rows = 3;
        board.cols = 3;
        for (int i = 0; i < 9; ++i) {
          geometry_msgs::Point p;
          p.x = 100 + 20 * (i % 3);
          p.y = 100 + 20 * (i / 3);
          board.corners.push_back(p);
        }
        board.covariances.assign(27, 0.0);
        for (int i = 0; i < 9; ++i) board.covariances[3 * i] = board.covariances[3 * i + 2] = 0.01;
        msg.boards.push_back(board);
      }
      pubs_[k].publish(msg);
    }
  }

 private:
  ros::NodeHandle nh_;
  ros::Subscriber log_sub_;
  std::vector<ros::Publisher> pubs_;
  std::vector<std::string> errors_;
};

TEST(FourCameraCalibrator, ReportsACameraWithoutBoardsAndAChangedImageSizeAndKeepsServing) {
  ThreeBoardTopics topics;
  ASSERT_TRUE(spinUntil([&] { return topics.connected(); }, 30.0));
  // Published until the error shows: /rosout may connect after the first one (throttled, 5 s).
  int stamp_s = 100;
  EXPECT_TRUE(spinUntil(
      [&] {
        topics.publish(++stamp_s, {1392, 1392, 1392}, {false, false, true});
        return topics.erred("cam_02/boards at");
      },
      20.0));
  EXPECT_TRUE(topics.erred("has no board: frame dropped"));
  // A frame kept, then camera 01 at another image size.
  EXPECT_TRUE(spinUntil(
      [&] {
        topics.publish(++stamp_s, {1392, 1392, 1392}, {false, false, false});
        topics.publish(++stamp_s, {1392, 1242, 1392}, {false, false, false});
        return topics.erred("is of a 1242x512 px image, the frames kept of 1392x512 px");
      },
      20.0));
  ros::ServiceClient calibrate = ros::NodeHandle().serviceClient<std_srvs::Trigger>("/errors/stereo_calibrator/calibrate");
  ASSERT_TRUE(calibrate.waitForExistence(ros::Duration(10.0)));
  std_srvs::Trigger trigger;
  ASSERT_TRUE(calibrate.call(trigger)) << "the node stopped serving";
  EXPECT_TRUE(trigger.response.success) << trigger.response.message;  // the one frame kept
}

}  // namespace
}  // namespace oneshot_calib

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "four_cameras_test");
  return RUN_ALL_TESTS();
}
