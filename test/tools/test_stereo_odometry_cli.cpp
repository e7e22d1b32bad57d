/// stereo_odometry on a small sequence with a known motion: a textured plane 8 m ahead,
/// the rig moving 0.1 m to the right a frame, as a KITTI odometry sequence (rectified
/// images, calib.txt) and as raw images with a distortion-free calibration; the track
/// cache; and every kind of unusable input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/io/kitti_odometry_calibration.h"
#include "oneshot_calib/odometry/pose_file.h"
#include "support/textured_images.h"
#include "tool_run.h"

namespace fs = std::filesystem;
namespace core = oneshot_calib::core;
using oneshot_calib::testing_support::ToolRun;
using oneshot_calib::testing_support::slurp;

namespace {

constexpr int kFrames = 12;
constexpr double kFx = 500.0, kBaseline = 0.5, kDepth = 8.0, kStep = 0.1;

class StereoOdometryCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  void SetUp() override {
    ToolTest::SetUp();
    const cv::Mat world = oneshot_calib::test::texture(cv::Size(800, 300), 11);
    const cv::Rect view(80, 30, 640, 240);
    fs::create_directories(path("seq/image_0"));
    fs::create_directories(path("seq/image_1"));
    for (int k = 0; k < kFrames; ++k) {
      const double du = -kFx * kStep * k / kDepth, disparity = kFx * kBaseline / kDepth;
      char name[32];
      std::snprintf(name, sizeof(name), "%06d.png", k);
      cv::imwrite(path("seq/image_0/") + name, oneshot_calib::test::shifted(world, du, 0.0)(view));
      cv::imwrite(path("seq/image_1/") + name, oneshot_calib::test::shifted(world, du - disparity, 0.0)(view));
    }
    core::KittiCalibration calibration;
    calibration.calib_time = "15-Dec-2026 10:00:00";
    core::CameraModel camera;
    camera.width_px = 640;
    camera.height_px = 240;
    camera.fx = camera.fy = kFx;
    camera.cx = 320.0;
    camera.cy = 120.0;
    calibration.stereo.rig.left = calibration.stereo.rig.right = camera;
    calibration.stereo.rig.t_right_left_m = Eigen::Vector3d(-kBaseline, 0.0, 0.0);
    core::StereoRectification& rect = calibration.stereo.rectification;
    rect.size_rect_px = cv::Size(640, 240);
    rect.P_rect_00 << kFx, 0, 320, 0, 0, kFx, 120, 0, 0, 0, 1, 0;
    rect.P_rect_01 = rect.P_rect_00;
    rect.P_rect_01(0, 3) = -kFx * kBaseline;
    core::writeKittiCalibration(path("calib_cam_to_cam.txt"), calibration);
    core::writeKittiOdometryCalibration(path("seq/calib.txt"), rect);
  }

  /// Expects the poses to follow the truth: 0.1 m to the right a frame.
  void expectTruth(const std::string& poses_path) const {
    const core::PoseSequence poses = core::readPoseFile(poses_path);
    ASSERT_EQ(poses.size(), static_cast<size_t>(kFrames));
    const Eigen::Vector3d end = poses.back().block<3, 1>(0, 3);
    EXPECT_NEAR(end.x(), kStep * (kFrames - 1), 0.02) << end.transpose();
    EXPECT_NEAR(end.y(), 0.0, 0.02);
    EXPECT_NEAR(end.z(), 0.0, 0.02);
  }
};

TEST_F(StereoOdometryCli, KittiOdometrySequenceFollowsTheMotionAndCachesItsTracks) {
  const ToolRun first = run("stereo_odometry", "--kitti-odometry " + path("seq") + " --tracks " + path("tracks.bin") +
                                                   " --out " + path("poses.txt"));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.err.find("12/12 frames"), std::string::npos) << first.err;
  EXPECT_NE(first.err.find(" fps, ETA "), std::string::npos) << first.err;
  expectTruth(path("poses.txt"));
  ASSERT_TRUE(fs::is_regular_file(path("tracks.bin")));

  const ToolRun cached = run("stereo_odometry", "--kitti-odometry " + path("seq") + " --tracks " +
                                                    path("tracks.bin") + " --out " + path("cached.txt"));
  ASSERT_EQ(cached.exit_code, 0) << cached.err;
  EXPECT_NE(cached.out.find("read 12 frames of tracks"), std::string::npos) << cached.out;
  EXPECT_EQ(slurp(path("cached.txt")), slurp(path("poses.txt")));
}

TEST_F(StereoOdometryCli, RawImagesAreRectifiedWithTheCalibration) {
  const ToolRun r = run("stereo_odometry", "--calib " + path("calib_cam_to_cam.txt") + " --left-dir " +
                                               path("seq/image_0") + " --right-dir " + path("seq/image_1") +
                                               " --quiet --out " + path("poses.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  expectTruth(path("poses.txt"));
}

TEST_F(StereoOdometryCli, BagOfAStaticSceneStaysStill) {
  const ToolRun scene =
      run("synth_scene", "--out " + path("scene") + " --seed 3 --supersampling 2 --bag --bag-frames 4");
  ASSERT_EQ(scene.exit_code, 0) << scene.err;
  const ToolRun r = run("stereo_odometry", "--calib " + path("scene/true_calib_cam_to_cam.txt") + " --bag " +
                                               path("scene/scene.bag") + " --out " + path("poses.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const core::PoseSequence poses = core::readPoseFile(path("poses.txt"));
  ASSERT_EQ(poses.size(), 4u);
  for (const Eigen::Matrix4d& pose : poses) EXPECT_LT((pose.block<3, 1>(0, 3).norm()), 0.01) << pose;
}

TEST_F(StereoOdometryCli, BagWithUnpairedImagesIsAnErrorNamingTheBag) {
  ASSERT_EQ(run("synth_scene", "--out " + path("scene") + " --seed 3 --supersampling 1 --bag --bag-frames 4").exit_code,
            0);
  // The right image of the last stamp left out (rosbag's own filter, no master).
  const std::string filter = "rosbag filter " + path("scene/scene.bag") + " " + path("uneven.bag") +
                             " \"topic != '/kitti/camera_gray_right/image_raw' or m.header.stamp.to_sec() < "
                             "1316995200.25\" > /dev/null 2>&1";
  ASSERT_EQ(std::system(filter.c_str()), 0) << filter;
  const ToolRun r = run("stereo_odometry", "--calib " + path("scene/true_calib_cam_to_cam.txt") + " --bag " +
                                               path("uneven.bag") + " --out " + path("poses.txt"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(path("uneven.bag") + ": images without a partner of the same stamp on the other topic: 1"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("poses.txt")));
}

TEST_F(StereoOdometryCli, UnusableInputsAreErrorsNamingTheFile) {
  const std::string raw = "--calib " + path("calib_cam_to_cam.txt") + " --left-dir " + path("seq/image_0") +
                          " --right-dir " + path("seq/image_1") + " --out " + path("poses.txt");
  const auto expectError = [&](const std::string& args, int code, const std::string& text) {
    const ToolRun r = run("stereo_odometry", args);
    EXPECT_EQ(r.exit_code, code) << args << ": " << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << "'" << text << "' not in: " << r.err;
  };
  expectError("--out " + path("poses.txt"), 1, "give one input");
  expectError("--calib " + path("missing.txt") + " --left-dir a --right-dir b --out x", 2, path("missing.txt"));
  expectError("--kitti-odometry " + path("nowhere") + " --out x", 2, path("nowhere") + "/calib.txt");

  std::ofstream(path("tracks.bin")) << "not a track file";
  expectError(raw + " --tracks " + path("tracks.bin"), 2, path("tracks.bin") + ": not a track file");

  std::ofstream(path("seq/image_0/000003.png")) << "not a png";
  expectError(raw, 2, path("seq/image_0/000003.png") + ": ");
  fs::copy_file(path("seq/image_1/000003.png"), path("seq/image_0/000003.png"), fs::copy_options::overwrite_existing);

  fs::remove(path("seq/image_1/000011.png"));
  expectError(raw, 2, path("seq/image_0") + " holds 12 images, " + path("seq/image_1") + " 11");
  fs::remove(path("seq/image_0/000011.png"));
  fs::remove(path("seq/image_0/000005.png"));
  fs::remove(path("seq/image_1/000005.png"));
  expectError(raw, 2, "000006.png follows 000004.png, a gap in the frame numbers");
  fs::remove_all(path("seq/image_1"));
  expectError(raw, 2, path("seq/image_1") + ": no such directory");
  fs::create_directories(path("seq/image_1"));
  expectError(raw, 2, path("seq/image_1") + ": no .png images");
}

}  // namespace
