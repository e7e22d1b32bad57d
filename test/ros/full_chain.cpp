// rostest of the whole chain on a synthetic scene: the test renders a KITTI-like
// pair with exact ground truth, publishes it on kitti2bag's raw topics (again and
// again, one stamp), and checks what comes out: the calibration on left/camera_info
// and right/camera_info aligns the rows of the true corners (undistorted with the
// raw model, rotated with R, projected with P) within 0.1 px; left/rect/image and
// right/rect/image are the raw images rectified with that calibration to the
// rectified size 1242x375; rect/camera_info is its rectified camera_info;
// rect/image_lines carries the row lines; the files in ~output_dir (if set) hold the
// published calibration. Detectors, calibrator and rectifier are nodelets in one
// manager (full_chain.test).
#include <gtest/gtest.h>

#include <cv_bridge/cv_bridge.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/geometry/camera_rectifier.h"
#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "oneshot_calib/simulation/scene_renderer.h"
#include "oneshot_calib/evaluation/vertical_disparity.h"
#include "oneshot_calib/ros/camera_info_conversions.h"

namespace oneshot_calib {
namespace {

constexpr double kStampS = 1316995200.0;
constexpr int kRowLinesPx = 16;  ///< the launch file's row_lines_px
const char* const kSides[] = {"left", "right"};
const cv::Size kRectSizePx(1242, 375);  ///< the launch files' rect_width, rect_height

/// The latest message of each output of one camera.
struct Outputs {
  sensor_msgs::CameraInfoConstPtr info;  ///< the calibration (left/camera_info)
  sensor_msgs::ImageConstPtr image_rect;
  sensor_msgs::CameraInfoConstPtr info_rect;
  sensor_msgs::ImageConstPtr lines;
};

bool sameCalibration(const sensor_msgs::CameraInfo& a, const sensor_msgs::CameraInfo& b) {
  return a.width == b.width && a.height == b.height && a.K == b.K && a.D == b.D && a.R == b.R && a.P == b.P;
}

class FullChainTest : public testing::Test {
 protected:
  void SetUp() override {
    core::RenderOptions render;
    render.supersampling = 4;
    const core::Scene scene = core::makeKittiLikeScene(core::LayoutOptions());
    truth_ = core::makeGroundTruth(scene, render);
    raw_["left"] = core::renderView(scene, core::CameraId::kLeft, render);
    raw_["right"] = core::renderView(scene, core::CameraId::kRight, render);
    frame_ids_ = {{"left", "camera_gray_left"}, {"right", "camera_gray_right"}};
    raw_pubs_["left"] = nh_.advertise<sensor_msgs::Image>("/kitti/camera_gray_left/image_raw", 2);
    raw_pubs_["right"] = nh_.advertise<sensor_msgs::Image>("/kitti/camera_gray_right/image_raw", 2);
    for (const std::string side : kSides) {
      Outputs& out = outputs_[side];
      subs_.push_back(nh_.subscribe<sensor_msgs::CameraInfo>(
          side + "/camera_info", 1, [&out](const sensor_msgs::CameraInfoConstPtr& m) { out.info = m; }));
      subs_.push_back(nh_.subscribe<sensor_msgs::Image>(
          side + "/rect/image", 1, [&out](const sensor_msgs::ImageConstPtr& m) { out.image_rect = m; }));
      subs_.push_back(nh_.subscribe<sensor_msgs::CameraInfo>(
          side + "/rect/camera_info", 1, [&out](const sensor_msgs::CameraInfoConstPtr& m) { out.info_rect = m; }));
      subs_.push_back(nh_.subscribe<sensor_msgs::Image>(
          side + "/rect/image_lines", 1, [&out](const sensor_msgs::ImageConstPtr& m) { out.lines = m; }));
    }
  }

  void publishRawPair() {
    for (const std::string side : kSides) {
      std_msgs::Header header;
      header.stamp = ros::Time(kStampS);
      header.frame_id = frame_ids_[side];
      raw_pubs_[side].publish(cv_bridge::CvImage(header, "mono8", raw_[side]).toImageMsg());
    }
  }

  /// Both cameras have a calibration and outputs made with it.
  bool outputsUpToDate() const {
    for (const std::string side : kSides) {
      const Outputs& out = outputs_.at(side);
      if (!out.info || !out.image_rect || !out.info_rect || !out.lines) return false;
      if (out.info->P != out.info_rect->P) return false;
    }
    return true;
  }

  /// Publishes the pair every 0.5 s until the outputs are up to date; false on timeout.
  bool runUntilUpToDate(double timeout_s) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    ros::WallTime next_publish = ros::WallTime::now();
    while (ros::ok() && ros::WallTime::now() < end) {
      if (ros::WallTime::now() >= next_publish) {
        publishRawPair();
        next_publish = ros::WallTime::now() + ros::WallDuration(0.5);
      }
      ros::spinOnce();
      if (outputsUpToDate()) return true;
      ros::WallDuration(0.02).sleep();
    }
    return false;
  }

  /// Runs until the outputs are up to date and the calibration has stayed the same
  /// for 3 s (a calibrator may refine it with more frames); false on timeout.
  bool runUntilSettled(double timeout_s) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::WallTime::now() < end) {
      if (!runUntilUpToDate((end - ros::WallTime::now()).toSec())) return false;
      const sensor_msgs::CameraInfoConstPtr left = outputs_["left"].info, right = outputs_["right"].info;
      if (!runUntilUpToDate(3.0)) continue;
      ros::WallDuration(3.0).sleep();
      if (runUntilUpToDate(1.0) && sameCalibration(*outputs_["left"].info, *left) &&
          sameCalibration(*outputs_["right"].info, *right)) {
        return true;
      }
    }
    return false;
  }

  ros::NodeHandle nh_;
  core::GroundTruth truth_;
  std::map<std::string, cv::Mat> raw_;
  std::map<std::string, std::string> frame_ids_;
  std::map<std::string, ros::Publisher> raw_pubs_;
  std::vector<ros::Subscriber> subs_;
  std::map<std::string, Outputs> outputs_;
};

TEST_F(FullChainTest, RectifiedImagesAlignTheTrueCornersRows) {
  ASSERT_TRUE(runUntilSettled(180.0)) << "no calibration and rectified outputs for both cameras";

  std::map<std::string, core::CameraInfoCalibration> calibration;
  for (const std::string side : kSides) calibration[side] = fromMsg(*outputs_[side].info);
  // The calibrator's P_rect is for the rectified size, in camera_info of the raw size.
  const auto atRectSize = [&](const core::CameraInfoCalibration& info) {
    return core::RectifiedCamera(info.model, info.R, info.P, kRectSizePx);
  };
  const core::RectifiedCamera left = atRectSize(calibration["left"]);
  const core::RectifiedCamera right = atRectSize(calibration["right"]);
  const core::VerticalDisparity disparity = core::measureVerticalDisparity(truth_, left, right);
  std::printf("full chain: %d true corners, vertical disparity after rectification: RMS %.4g px, max %.4g px\n",
              disparity.corners, disparity.rms_px, disparity.max_abs_px);
  EXPECT_GT(disparity.corners, truth_.cornersInImage(core::CameraId::kLeft) / 2);
  EXPECT_LE(disparity.max_abs_px, 0.1);

  for (const std::string side : kSides) {
    const Outputs& out = outputs_[side];
    const core::RectifiedCamera& camera = side == "left" ? left : right;
    // The rectified camera_info of the calibration, with the images' stamp and frame.
    const sensor_msgs::CameraInfo& rect = *out.info_rect;
    EXPECT_EQ(rect.header.stamp, ros::Time(kStampS)) << side;
    EXPECT_EQ(rect.header.frame_id, frame_ids_[side]) << side;
    EXPECT_EQ(rect.width, static_cast<uint32_t>(kRectSizePx.width)) << side;
    EXPECT_EQ(rect.height, static_cast<uint32_t>(kRectSizePx.height)) << side;
    for (int i = 0; i < 9; ++i) EXPECT_EQ(rect.K[i], rect.P[i / 3 * 4 + i % 3]) << side << " K[" << i << "]";
    for (const double d : rect.D) EXPECT_EQ(d, 0.0) << side;
    for (int i = 0; i < 9; ++i) EXPECT_EQ(rect.R[i], i % 4 == 0 ? 1.0 : 0.0) << side << " R[" << i << "]";

    // The raw image rectified with that calibration, pixel for pixel.
    const sensor_msgs::Image& image = *out.image_rect;
    EXPECT_EQ(image.header.stamp, ros::Time(kStampS)) << side;
    EXPECT_EQ(image.header.frame_id, frame_ids_[side]) << side;
    ASSERT_EQ(image.encoding, "mono8") << side;
    const cv::Mat rectified = cv_bridge::toCvCopy(image)->image;
    const cv::Mat expected = core::CameraRectifier(camera).rectify(raw_[side]);
    EXPECT_EQ(cv::norm(rectified, expected, cv::NORM_INF), 0.0) << side;

    // The same image in colour, a green line every kRowLinesPx rows.
    const cv::Mat lines = cv_bridge::toCvCopy(out.lines)->image;
    ASSERT_EQ(out.lines->encoding, "bgr8") << side;
    ASSERT_EQ(lines.size(), rectified.size()) << side;
    cv::Mat grey_lines;
    cv::extractChannel(lines, grey_lines, 0);
    for (int row = 0; row < lines.rows; ++row) {
      if (row % kRowLinesPx == 0) {
        EXPECT_EQ(cv::norm(lines.row(row), cv::Mat(1, lines.cols, CV_8UC3, cv::Scalar(0, 255, 0)), cv::NORM_INF), 0.0)
            << side << " row " << row;
      } else {
        EXPECT_EQ(cv::norm(grey_lines.row(row), rectified.row(row), cv::NORM_INF), 0.0) << side << " row " << row;
      }
    }
  }

  // The calibrator's files hold the published calibration.
  const std::string output_dir = ros::NodeHandle("~").param<std::string>("output_dir", "");
  if (output_dir.empty()) return;
  for (const std::string side : kSides) {
    const std::string path = output_dir + "/" + side + ".yaml";
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    const core::CameraInfoCalibration file = core::readCameraInfoYaml(path);
    const sensor_msgs::CameraInfo from_file = toMsg(file);
    const sensor_msgs::CameraInfo& published = *outputs_[side].info;
    EXPECT_EQ(from_file.width, published.width) << path;
    EXPECT_EQ(from_file.height, published.height) << path;
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(from_file.K[i], published.K[i], 1e-9 * std::abs(published.K[0])) << path;
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(from_file.D[i], published.D[i], 1e-9) << path;
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(from_file.R[i], published.R[i], 1e-9) << path;
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(from_file.P[i], published.P[i], 1e-9 * std::abs(published.P[0])) << path;
    // The rectified camera_info is the one the file implies.
    const sensor_msgs::CameraInfo rect_from_file =
        toMsg(core::rectifiedCameraInfo(atRectSize(file), file.camera_name));
    for (int i = 0; i < 12; ++i)
      EXPECT_NEAR(rect_from_file.P[i], outputs_[side].info_rect->P[i], 1e-9 * std::abs(published.P[0])) << path;
  }
  const std::string kitti_path = output_dir + "/calib_cam_to_cam.txt";
  ASSERT_TRUE(std::filesystem::exists(kitti_path)) << kitti_path;
  const core::StereoCalibration kitti = core::readKittiCalibration(kitti_path).stereo;
  const core::StereoCalibration published = core::stereoFromCameraInfos(calibration["left"], calibration["right"]);
  EXPECT_LT((kitti.rig.R_right_left - published.rig.R_right_left).cwiseAbs().maxCoeff(), 1e-6) << kitti_path;
  EXPECT_LT((kitti.rig.t_right_left_m - published.rig.t_right_left_m).cwiseAbs().maxCoeff(), 1e-6) << kitti_path;
  EXPECT_NEAR(kitti.rig.left.fx, published.rig.left.fx, 1e-6 * published.rig.left.fx) << kitti_path;
  EXPECT_NEAR(kitti.rig.right.k1, published.rig.right.k1, 1e-6) << kitti_path;
  std::filesystem::remove_all(output_dir);
}

}  // namespace
}  // namespace oneshot_calib

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "full_chain_test");
  return RUN_ALL_TESTS();
}
