/// Renders a scene with synth_scene (image pair and bag), runs calibrate on the pair,
/// the bag and the left image alone, and on unusable input; compare_calibration.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include "tool_run.h"

namespace fs = std::filesystem;
using oneshot_calib::testing_support::ToolRun;

namespace {

constexpr const char* kTopics =
    " --left-topic /kitti/camera_gray_left/image_raw --right-topic /kitti/camera_gray_right/image_raw";

class CalibrateCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  /// Renders scene/ (seed 2, 4x4 samples) with its bag.
  void render(const std::string& extra = "") {
    const ToolRun r = run("synth_scene", "--out " + path("scene") + " --seed 2 --supersampling 4 --bag " + extra);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::string pair() const { return "--left " + path("scene/left.png") + " --right " + path("scene/right.png"); }
};

TEST_F(CalibrateCli, PairAndBagGiveTheSameCalibrationCloseToTheTruth) {
  render("--bag-frames 1");  // one frame: exactly the pair's data
  const ToolRun from_pair = run("calibrate", pair() + " --square 0.06 --out " + path("pair"));
  ASSERT_EQ(from_pair.exit_code, 0) << from_pair.err;
  EXPECT_NE(from_pair.out.find("rms [px]"), std::string::npos) << from_pair.out;
  EXPECT_NE(from_pair.out.find("left.fx"), std::string::npos) << from_pair.out;
  for (const char* name : {"calib_cam_to_cam.txt", "left.yaml", "right.yaml", "report.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(path("pair/") + name)) << name;
  }
  const oneshot_calib::core::KittiCalibration kitti =
      oneshot_calib::core::readKittiCalibration(path("pair/calib_cam_to_cam.txt"));
  EXPECT_NEAR(kitti.stereo.rig.left.fx, 984.2439, 4.0);
  EXPECT_NEAR(kitti.stereo.rectification.baseline_m(), 0.5372, 0.002);
  EXPECT_EQ(kitti.stereo.rectification.size_rect_px, cv::Size(1242, 375));
  EXPECT_DOUBLE_EQ(kitti.corner_dist_m, 0.06);

  const ToolRun from_bag = run("calibrate", "--bag " + path("scene/scene.bag") + kTopics +
                                                " --square 0.06 --rect-size 1392x512 --out " + path("bag"));
  ASSERT_EQ(from_bag.exit_code, 0) << from_bag.err;
  // The same images give the same solution; the solver's floating-point sums may
  // differ in the last digits between runs, so compare the numbers, not the text.
  const oneshot_calib::core::KittiCalibration from_bag_kitti =
      oneshot_calib::core::readKittiCalibration(path("bag/calib_cam_to_cam.txt"));
  EXPECT_EQ(from_bag_kitti.stereo.rectification.size_rect_px, cv::Size(1392, 512));
  for (const auto& [a, b] : {std::pair{&kitti.stereo.rig.left, &from_bag_kitti.stereo.rig.left},
                             std::pair{&kitti.stereo.rig.right, &from_bag_kitti.stereo.rig.right}}) {
    EXPECT_NEAR(a->fx, b->fx, 1e-3);
    EXPECT_NEAR(a->fy, b->fy, 1e-3);
    EXPECT_NEAR(a->cx, b->cx, 1e-3);
    EXPECT_NEAR(a->cy, b->cy, 1e-3);
    EXPECT_NEAR(a->k1, b->k1, 1e-6);
    EXPECT_NEAR(a->k2, b->k2, 1e-6);
    EXPECT_NEAR(a->k3, b->k3, 1e-6);
  }
  EXPECT_NEAR((kitti.stereo.rig.t_right_left_m - from_bag_kitti.stereo.rig.t_right_left_m).norm(), 0.0, 1e-6);

  const ToolRun compared = run("compare_calibration",
                               "--truth " + path("scene/ground_truth.yaml") + " --report " + path("pair/report.yaml"));
  ASSERT_EQ(compared.exit_code, 0) << compared.err;
  EXPECT_NE(compared.out.find("baseline_m"), std::string::npos) << compared.out;
  EXPECT_NE(compared.out.find("extrinsics.tx"), std::string::npos) << compared.out;
  EXPECT_NE(compared.out.find("board sigma"), std::string::npos) << compared.out;  // the report has board sigmas
}

TEST_F(CalibrateCli, LeftImageAloneCalibratesTheLeftCamera) {
  render();
  const ToolRun r = run("calibrate", "--left " + path("scene/left.png") + " --square 0.06 --out " + path("mono"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("mono calibration"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(path("mono/calib_cam_to_cam.txt")));
  EXPECT_FALSE(fs::exists(path("mono/right.yaml")));
  EXPECT_NEAR(oneshot_calib::core::readCameraInfoYaml(path("mono/left.yaml")).model.fx, 984.2439, 15.0);
}

TEST_F(CalibrateCli, FixedParametersKeepTheirValues) {
  render();
  const ToolRun r =
      run("calibrate", pair() + " --square 0.06 --fix fx0,baseline --fx0 975.5 --baseline 0.54 --out " + path("fixed"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const oneshot_calib::core::KittiCalibration kitti =
      oneshot_calib::core::readKittiCalibration(path("fixed/calib_cam_to_cam.txt"));
  EXPECT_NEAR(kitti.stereo.rig.left.fx, 975.5, 1e-3);
  EXPECT_NEAR(kitti.stereo.rig.t_right_left_m.norm(), 0.54, 1e-6);
  // The same through --config with the schema's names (square_m, fixed).
  std::ofstream(path("calibration.yaml")) << "square_m: 0.06\nfixed: \"fx0=975.5,baseline_m=0.54\"\n";
  const ToolRun configured = run("calibrate", pair() + " --config " + path("calibration.yaml") + " --out " +
                                                  path("configured"));
  ASSERT_EQ(configured.exit_code, 0) << configured.err;
  const oneshot_calib::core::KittiCalibration from_config =
      oneshot_calib::core::readKittiCalibration(path("configured/calib_cam_to_cam.txt"));
  EXPECT_NEAR(from_config.stereo.rig.left.fx, 975.5, 1e-3);
  EXPECT_NEAR(from_config.stereo.rig.t_right_left_m.norm(), 0.54, 1e-6);
  EXPECT_DOUBLE_EQ(from_config.corner_dist_m, 0.06);
}

TEST_F(CalibrateCli, ColourImagesAndTheDetectorConfigAreAccepted) {
  render();
  cv::Mat left = cv::imread(path("scene/left.png"), cv::IMREAD_GRAYSCALE), colour;
  cv::cvtColor(left, colour, cv::COLOR_GRAY2BGR);
  ASSERT_TRUE(cv::imwrite(path("colour.png"), colour));
  const ToolRun r = run("calibrate", "--left " + path("colour.png") +
                                         " --square 0.06 --config config/detector.yaml --out " + path("colour"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(path("colour/left.yaml")));
}

TEST_F(CalibrateCli, UnusableInputExitsWith2AndOneLine) {
  render();
  const std::string out = " --out " + path("never");
  for (const std::string& args :
       {"--left " + path("missing.png") + out, "--left " + path("scene/ground_truth.yaml") + out,
        "--bag " + path("scene/scene.bag") + " --left-topic /nothing" + out,
        "--bag " + path("scene/left.png") + kTopics + out, "--kitti-raw " + path("scene") + out}) {
    const ToolRun r = run("calibrate", args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(path("never"))) << args;
  }
}

TEST_F(CalibrateCli, BadArgumentsExitWith1) {
  const std::string out = " --out " + path("never");
  EXPECT_EQ(run("calibrate", pair()).exit_code, 1);                       // no --out
  EXPECT_EQ(run("calibrate", pair() + " --fix fx0" + out).exit_code, 1);  // no --fx0 value
  EXPECT_EQ(run("calibrate", pair() + " --rect-size 12" + out).exit_code, 1);
  EXPECT_EQ(run("calibrate", pair() + " --square 0.06 --square_m 0.06" + out).exit_code, 1);
  EXPECT_EQ(run("calibrate", pair() + " --robust_loss tukey" + out).exit_code, 1);
  EXPECT_EQ(run("calibrate", pair() + " --fixed fx0=975,zz=1" + out).exit_code, 1);
  EXPECT_FALSE(fs::exists(path("never")));
}

TEST_F(CalibrateCli, ImpossibleCalibrationExitsWith3AndTheReason) {
  render("--boards 1");
  const ToolRun r = run("calibrate", pair() + " --square 0.06 --out " + path("one"));
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("fewer than two boards"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("one/report.yaml")));
}

}  // namespace
