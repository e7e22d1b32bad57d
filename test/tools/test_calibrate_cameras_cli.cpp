/// calibrate --camera 00=IMAGE ... 03=IMAGE on KITTI's four-camera rig rendered by
/// synth_scene --cameras 4: one solve, calib_cam_to_cam.txt with four cameras, a
/// camera_info YAML per camera, a report per pair; --kitti-raw with image_00..03; the
/// two-camera shorthand and bad --camera arguments.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "support/text_file.h"
#include "tool_run.h"

namespace fs = std::filesystem;
using oneshot_calib::testing_support::ToolRun;
namespace core = oneshot_calib::core;

namespace {

class CalibrateCamerasCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  /// Renders scene/ with KITTI's four cameras (seed 2).
  void render() {
    const ToolRun r = run("synth_scene", "--out " + path("scene") + " --seed 2 --supersampling 4 --cameras 4");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::string cameras() const {
    return "--camera 00=" + path("scene/left.png") + " --camera 01=" + path("scene/right.png") + " --camera 02=" +
           path("scene/camera_02.png") + " --camera 03=" + path("scene/camera_03.png");
  }
};

TEST_F(CalibrateCamerasCli, FourCamerasInOneSolve) {
  render();
  const ToolRun r = run("calibrate", cameras() + " --square 0.06 --out " + path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("boards of camera 00: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cameras 00 (left) and 03 (right):"), std::string::npos) << r.out;
  const core::KittiCameras read = core::readKittiCameras(path("out/calib_cam_to_cam.txt"));
  const core::KittiCameras truth = core::readKittiCameras(path("scene/true_calib_cam_to_cam.txt"));
  ASSERT_EQ(read.cameras.rig.size(), 4);
  ASSERT_EQ(truth.cameras.rig.size(), 4);
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE("camera " + core::kittiCameraNumber(k));
    const core::CameraModel& estimate = read.cameras.rig.cameras[k];
    const core::CameraModel& camera = truth.cameras.rig.cameras[k];
    EXPECT_NEAR(estimate.fx, camera.fx, 4.0);
    EXPECT_NEAR(estimate.cx, camera.cx, 5.0);
    EXPECT_NEAR(estimate.cy, camera.cy, 4.0);
    EXPECT_NEAR(read.cameras.rig.t_cam_cam0_m[k].norm(), truth.cameras.rig.t_cam_cam0_m[k].norm(), 0.002);
    // Every camera on the common rectified plane: P_rect's 3x3 blocks are one K_rect.
    EXPECT_EQ(read.cameras.rectification.P_rect[k].leftCols<3>(), read.cameras.rectification.P_rect[0].leftCols<3>());
    const core::CameraInfoCalibration info =
        core::readCameraInfoYaml(path("out/camera_" + core::kittiCameraNumber(k) + ".yaml"));
    EXPECT_NEAR(info.model.fx, estimate.fx, 1e-3);
    EXPECT_LT((info.P - read.cameras.rectification.P_rect[k]).cwiseAbs().maxCoeff(), 1e-3);
  }
  for (const char* report : {"out/report_01.yaml", "out/report_02.yaml", "out/report_03.yaml"})
    EXPECT_TRUE(fs::exists(path(report))) << report;
  // Board-level sigmas for every pair, as for two cameras.
  EXPECT_NE(oneshot_calib::test::slurp(path("out/report_03.yaml")).find("board_sigma: "), std::string::npos);

  // --fix of a colour camera's parameter and --leave-one-out with four cameras.
  const double fx2 = truth.cameras.rig.cameras[2].fx + 3.0;
  const ToolRun fixed = run("calibrate", cameras() + " --square 0.06 --fix fx2 --fx2 " + std::to_string(fx2) +
                                             " --leave-one-out --out " + path("fixed"));
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  const core::KittiCameras held = core::readKittiCameras(path("fixed/calib_cam_to_cam.txt"));
  EXPECT_NEAR(held.cameras.rig.cameras[2].fx, fx2, 1e-3);
  EXPECT_GT(std::abs(held.cameras.rig.cameras[3].fx - fx2), 1e-2) << "camera 03's fx is free";
  for (const char* report : {"fixed/report_01.yaml", "fixed/report_02.yaml", "fixed/report_03.yaml"})
    EXPECT_NE(oneshot_calib::test::slurp(path(report)).find("leave_one_board_out:"), std::string::npos) << report;
}

TEST_F(CalibrateCamerasCli, KittiRawDriveWithFourCameraFolders) {
  render();
  const char* images[] = {"left.png", "right.png", "camera_02.png", "camera_03.png"};
  for (int k = 0; k < 4; ++k) {
    const fs::path dir = path("drive/image_" + core::kittiCameraNumber(k) + "/data");
    fs::create_directories(dir);
    fs::copy_file(path(std::string("scene/") + images[k]), dir / "0000000000.png");
  }
  const ToolRun r = run("calibrate", "--kitti-raw " + path("drive") + " --square 0.06 --out " + path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(core::readKittiCameras(path("out/calib_cam_to_cam.txt")).cameras.rig.size(), 4);
  // Without the colour folders: the stereo calibration of 00 and 01.
  fs::remove_all(path("drive/image_02"));
  fs::remove_all(path("drive/image_03"));
  const ToolRun stereo = run("calibrate", "--kitti-raw " + path("drive") + " --square 0.06 --out " + path("stereo"));
  ASSERT_EQ(stereo.exit_code, 0) << stereo.err;
  EXPECT_EQ(core::readKittiCameras(path("stereo/calib_cam_to_cam.txt")).cameras.rig.size(), 2);
  EXPECT_TRUE(fs::exists(path("stereo/left.yaml")));
}

TEST_F(CalibrateCamerasCli, TwoCamerasAreTheLeftRightShorthand) {
  render();
  const std::string pair = "--camera 00=" + path("scene/left.png") + " --camera 01=" + path("scene/right.png");
  const ToolRun r = run("calibrate", pair + " --square 0.06 --out " + path("a"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ToolRun same = run("calibrate", "--left " + path("scene/left.png") + " --right " + path("scene/right.png") +
                                            " --square 0.06 --out " + path("b"));
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(core::readKittiCalibration(path("a/calib_cam_to_cam.txt")).stereo.rig.left.fx,
            core::readKittiCalibration(path("b/calib_cam_to_cam.txt")).stereo.rig.left.fx);
}

TEST_F(CalibrateCamerasCli, BadCameraArgumentsAreUsageErrors) {
  const std::string out = " --out " + path("never");
  const struct {
    std::string arguments;
    std::string message;
  } cases[] = {
      {"--camera 00=a.png --camera 02=b.png --camera 03=c.png", "--camera 01 is missing"},
      {"--camera 01=a.png --camera 02=b.png --camera 03=c.png", "--camera 00 is missing"},
      {"--camera 00=a.png --camera 00=b.png --camera 01=c.png", "--camera 00 given twice"},
      {"--camera zero=a.png", "give NN=IMAGE"},
      {"--camera 00=a.png --left b.png", "give exactly one of"},
  };
  for (const auto& c : cases) {
    const ToolRun r = run("calibrate", c.arguments + out);
    EXPECT_EQ(r.exit_code, 1) << c.arguments << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.arguments << "\n" << r.err;
  }
  const ToolRun missing =
      run("calibrate", "--camera 00=" + path("no.png") + " --camera 01=" + path("no.png") + " --camera 02=" +
                           path("no.png") + out);
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_FALSE(fs::exists(path("never")));
}

}  // namespace
