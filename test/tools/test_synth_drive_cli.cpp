/// Runs synth_drive on a short drive and checks KITTI raw's layout, the timestamps,
/// poses.txt (KITTI odometry ground truth), the true calibration, the calibration scene,
/// the progress bar, the bag, and that the images have trackable texture.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/odometry/pose_file.h"
#include "tool_run.h"

namespace core = oneshot_calib::core;
namespace fs = std::filesystem;

namespace {

using oneshot_calib::testing_support::ToolRun;

class SynthDriveCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  ToolRun run(const std::string& args) const { return ToolTest::run("synth_drive", args); }
};

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> result;
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

TEST_F(SynthDriveCli, WritesAShortDriveInKittiRawLayoutWithPosesCalibrationAndCalibrationScene) {
  const std::string out = path("drive");
  const ToolRun r = run("--out " + out + " --frames 5 --length-m 200");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("synth_drive: seed 1, 5 frames", 0), 0u) << r.out;
  EXPECT_NE(r.err.find("5/5 frames"), std::string::npos) << r.err;
  for (const char* camera : {"image_00", "image_01"}) {
    for (int k = 0; k < 5; ++k) {
      char name[32];
      std::snprintf(name, sizeof(name), "%010d.png", k);
      const cv::Mat image = cv::imread(out + "/" + camera + "/data/" + name, cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(image.empty()) << camera << " " << name;
      EXPECT_EQ(image.type(), CV_8UC1);
      EXPECT_EQ(image.cols, 1392);
      EXPECT_EQ(image.rows, 512);
    }
    EXPECT_FALSE(fs::exists(out + "/" + camera + "/data/0000000005.png"));
    const std::vector<std::string> stamps = lines(out + "/" + camera + "/timestamps.txt");
    ASSERT_EQ(stamps.size(), 5u);
    EXPECT_EQ(stamps[0], "2011-09-26 00:00:00.000000000");
    EXPECT_EQ(stamps[4], "2011-09-26 00:00:00.400000000");
  }
  const core::PoseSequence poses = core::readPoseFile(out + "/poses.txt");
  ASSERT_EQ(poses.size(), 5u);
  EXPECT_EQ(poses[0], Eigen::Matrix4d::Identity());
  // 0.4 s at 8 to 14 m/s, forward along the rectified camera's z axis.
  EXPECT_GT(poses[4](2, 3), 3.1);
  EXPECT_LT(poses[4](2, 3), 5.7);
  EXPECT_LT(std::abs(poses[4](0, 3)), 0.5);
  const core::KittiCalibration calib = core::readKittiCalibration(out + "/true_calib_cam_to_cam.txt");
  const core::StereoRig kitti = core::StereoRig::kitti_2011_09_26();
  EXPECT_NEAR(calib.stereo.rig.left.fx, kitti.left.fx, 1e-3);
  EXPECT_NEAR(calib.stereo.rig.t_right_left_m.x(), kitti.t_right_left_m.x(), 1e-6);
  EXPECT_EQ(calib.stereo.rectification.size_rect_px, cv::Size(1242, 375));
  for (const char* file : {"left.png", "right.png", "ground_truth.yaml", "true_calib_cam_to_cam.txt"})
    EXPECT_TRUE(fs::is_regular_file(out + "/calib_scene/" + file)) << file;
  EXPECT_FALSE(fs::exists(out + "/drive.bag"));

  // Trackable texture: Shi-Tomasi features spread over the image.
  const cv::Mat first = cv::imread(out + "/image_00/data/0000000000.png", cv::IMREAD_GRAYSCALE);
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(first, corners, 2000, 0.01, 10.0);
  EXPECT_GE(corners.size(), 300u);
  int quadrants[2][2] = {{0, 0}, {0, 0}};
  for (const cv::Point2f& c : corners) ++quadrants[c.y >= first.rows / 2][c.x >= first.cols / 2];
  for (const auto& row : quadrants)
    for (const int count : row) EXPECT_GE(count, 30) << "features in every quadrant";
}

TEST_F(SynthDriveCli, SameSeedSameImagesOtherSeedOthersAndABagOnRequest) {
  ASSERT_EQ(run("--out " + path("a") + " --frames 2 --length-m 100 --supersampling 1 --bag").exit_code, 0);
  ASSERT_EQ(run("--out " + path("b") + " --frames 2 --length-m 100 --supersampling 1").exit_code, 0);
  ASSERT_EQ(run("--out " + path("c") + " --frames 2 --length-m 100 --supersampling 1 --seed 2").exit_code, 0);
  const auto image = [&](const std::string& dir) {
    return cv::imread(path(dir) + "/image_01/data/0000000001.png", cv::IMREAD_GRAYSCALE);
  };
  EXPECT_EQ(cv::countNonZero(image("a") != image("b")), 0);
  EXPECT_GT(cv::countNonZero(image("a") != image("c")), 100000);
  ASSERT_TRUE(fs::is_regular_file(path("a") + "/drive.bag"));
  EXPECT_GT(fs::file_size(path("a") + "/drive.bag"), 4u * 1392u * 512u);  // two stereo pairs, uncompressed
  // Each image with its camera's camera_info (what the rectifier node takes).
  const std::string info = path("bag_info.txt");
  ASSERT_EQ(std::system(("rosbag info " + path("a") + "/drive.bag > " + info + " 2>&1").c_str()), 0);
  const std::string topics = oneshot_calib::testing_support::slurp(info);
  for (const char* topic : {"/kitti/camera_gray_left/camera_info ", "/kitti/camera_gray_right/camera_info "})
    EXPECT_NE(topics.find(topic), std::string::npos) << topics;
  EXPECT_NE(topics.find("messages:    8"), std::string::npos) << topics;  // 2 frames x (2 images + 2 camera_info)
  EXPECT_EQ(lines(path("a") + "/poses.txt"), lines(path("b") + "/poses.txt"));
}

}  // namespace
