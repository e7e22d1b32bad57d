#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <regex>
#include <string>

#include "oneshot_calib/io/calibration_outputs.h"
#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/geometry/stereo_rectification.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;
namespace fs = std::filesystem;

namespace {

CalibrationResult calibrated(bool stereo) {
  synthetic::SyntheticSceneOptions options;
  options.stereo = stereo;
  return StereoCalibrator().calibrate(synthetic::makeProblem(synthetic::makeKittiLikeScene(options), stereo));
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  return dir;
}

/// KITTI's "%e" keeps 7 significant digits.
void expectKittiNear(double read, double written) {
  EXPECT_NEAR(read, written, 1e-6 * std::max(1.0, std::abs(written)));
}

void expectCameraNear(const CameraModel& read, const CameraModel& written, double relative) {
  EXPECT_EQ(read.width_px, written.width_px);
  EXPECT_EQ(read.height_px, written.height_px);
  const double r[] = {read.fx, read.fy, read.cx, read.cy, read.k1, read.k2, read.p1, read.p2, read.k3};
  const double w[] = {written.fx, written.fy, written.cx, written.cy, written.k1,
                      written.k2, written.p1, written.p2, written.k3};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(r[i], w[i], relative * std::max(1.0, std::abs(w[i]))) << "parameter " << i;
}

template <typename A, typename B>
void expectMatrixNear(const A& read, const B& written, double relative) {
  ASSERT_EQ(read.rows(), written.rows());
  ASSERT_EQ(read.cols(), written.cols());
  for (int i = 0; i < read.rows(); ++i)
    for (int j = 0; j < read.cols(); ++j)
      EXPECT_NEAR(read(i, j), written(i, j), relative * std::max(1.0, std::abs(written(i, j)))) << i << "," << j;
}

}  // namespace

TEST(CalibrationOutputs, StereoFilesReadBackAsTheResult) {
  const CalibrationResult result = calibrated(true);
  const fs::path dir = freshDir("outputs_stereo");
  CalibrationOutputOptions options;
  options.size_rect_px = {1240, 370};
  const std::vector<std::string> written = writeCalibrationOutputs(dir.string(), result, options).paths;
  ASSERT_EQ(written.size(), 4u);
  for (const std::string& path : written) EXPECT_TRUE(fs::is_regular_file(path)) << path;  // through the links

  const KittiCalibration kitti = readKittiCalibration((dir / "calib_cam_to_cam.txt").string());
  EXPECT_TRUE(std::regex_match(kitti.calib_time, std::regex(R"(\d\d-[A-Z][a-z][a-z]-\d{4} \d\d:\d\d:\d\d)")))
      << kitti.calib_time;
  expectKittiNear(kitti.corner_dist_m, result.square_m);
  expectCameraNear(kitti.stereo.rig.left, result.rig.left, 1e-6);
  expectCameraNear(kitti.stereo.rig.right, result.rig.right, 1e-6);
  expectMatrixNear(kitti.stereo.rig.R_right_left, result.rig.R_right_left, 2e-6);
  expectMatrixNear(kitti.stereo.rig.t_right_left_m, result.rig.t_right_left_m, 1e-6);

  RectificationOptions rectification;
  rectification.size_rect_px = options.size_rect_px;
  const StereoRectification expected = computeRectification(result.rig, rectification);
  EXPECT_EQ(kitti.stereo.rectification.size_rect_px, options.size_rect_px);
  expectMatrixNear(kitti.stereo.rectification.R_rect_00, expected.R_rect_00, 1e-6);
  expectMatrixNear(kitti.stereo.rectification.R_rect_01, expected.R_rect_01, 1e-6);
  expectMatrixNear(kitti.stereo.rectification.P_rect_00, expected.P_rect_00, 1e-6);
  expectMatrixNear(kitti.stereo.rectification.P_rect_01, expected.P_rect_01, 1e-6);
  EXPECT_NEAR(kitti.stereo.rectification.baseline_m(), result.rig.t_right_left_m.norm(), 1e-6);

  const CameraInfoCalibration left = readCameraInfoYaml((dir / "left.yaml").string());
  const CameraInfoCalibration right = readCameraInfoYaml((dir / "right.yaml").string());
  EXPECT_EQ(left.camera_name, "camera_gray_left");
  EXPECT_EQ(right.camera_name, "camera_gray_right");
  expectCameraNear(left.model, result.rig.left, 1e-10);
  expectCameraNear(right.model, result.rig.right, 1e-10);
  expectMatrixNear(left.R, expected.R_rect_00, 1e-10);
  expectMatrixNear(right.R, expected.R_rect_01, 1e-10);
  expectMatrixNear(left.P, expected.P_rect_00, 1e-10);
  expectMatrixNear(right.P, expected.P_rect_01, 1e-10);

  const cv::FileStorage report((dir / "report.yaml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(report.isOpened());
  EXPECT_NEAR(static_cast<double>(report["parameters"]["right"]["fx"]["value"]), result.parameter("right.fx").value,
              1e-8);
  fs::remove_all(dir);
}

TEST(CalibrationOutputs, GivenCalibTimeIsWrittenAsIs) {
  CalibrationOutputOptions options;
  options.calib_time = "09-Jan-2012 13:57:47";
  EXPECT_EQ(makeCalibrationOutputs(calibrated(true), options).kitti->calib_time, options.calib_time);
}

TEST(CalibrationOutputs, MonoWritesTheLeftCameraOnly) {
  const CalibrationResult result = calibrated(false);
  const fs::path dir = freshDir("outputs_mono");
  const std::vector<std::string> written = writeCalibrationOutputs(dir.string(), result).paths;
  EXPECT_EQ(written.size(), 2u);
  EXPECT_FALSE(fs::exists(dir / "calib_cam_to_cam.txt"));
  EXPECT_FALSE(fs::exists(dir / "right.yaml"));
  ASSERT_TRUE(fs::is_regular_file(dir / "report.yaml"));
  const CameraInfoCalibration left = readCameraInfoYaml((dir / "left.yaml").string());
  expectCameraNear(left.model, result.rig.left, 1e-10);
  expectMatrixNear(left.R, Eigen::Matrix3d::Identity().eval(), 1e-12);
  EXPECT_EQ(left.P.col(3), Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(left.P(2, 2), 1.0);
  // alpha 0: the border of the undistorted image P describes maps into the raw image,
  // and comes close to it (barrel distortion: a shorter focal length than the raw one).
  const CameraModel& raw = result.rig.left;
  EXPECT_LT(left.P(0, 0), raw.fx);
  double closest_px = 1e9;
  for (const Eigen::Vector2d& border :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(raw.width_px - 1, 0), Eigen::Vector2d(0, raw.height_px - 1),
        Eigen::Vector2d(raw.width_px - 1, raw.height_px - 1), Eigen::Vector2d(0.5 * raw.width_px, 0),
        Eigen::Vector2d(0, 0.5 * raw.height_px)}) {
    const Eigen::Vector2d xy((border.x() - left.P(0, 2)) / left.P(0, 0), (border.y() - left.P(1, 2)) / left.P(1, 1));
    const Eigen::Vector2d xd = raw.distortNormalized(xy);
    const Eigen::Vector2d uv(raw.fx * xd.x() + raw.cx, raw.fy * xd.y() + raw.cy);
    EXPECT_TRUE(raw.inImage(uv, -1.0)) << border.transpose() << " -> " << uv.transpose();
    closest_px = std::min({closest_px, std::abs(uv.x() + 0.5), std::abs(uv.y() + 0.5),
                           std::abs(raw.width_px - 0.5 - uv.x()), std::abs(raw.height_px - 0.5 - uv.y())});
  }
  EXPECT_LT(closest_px, 3.0);
  fs::remove_all(dir);
}

TEST(CalibrationOutputs, UnwritableDirectoryIsAnIoErrorNamingIt) {
  const fs::path file = freshDir("outputs_blocker");
  fs::create_directories(file.parent_path());
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fclose(f);
  }
  try {
    writeCalibrationOutputs((file / "sub").string(), calibrated(false));
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("outputs_blocker"), std::string::npos) << e.what();
  }
  fs::remove(file);
}

// A calibration the project's readers would reject is never written: CalibrationError
// naming the defect, and the folder keeps the calibration it had.
TEST(CalibrationOutputs, ACalibrationTheReadersWouldRejectIsNotWritten) {
  const CalibrationResult good = calibrated(true);
  const fs::path dir = freshDir("outputs_rejected");
  writeCalibrationOutputs(dir.string(), good);
  const std::string before = fs::read_symlink(dir / "latest").string();
  struct Defect {
    const char* name;
    std::function<void(CalibrationResult*)> apply;
    const char* message;
  };
  const std::vector<Defect> defects = {
      {"negative focal", [](CalibrationResult* r) { r->rig.left.fx = -980.0; }, "focal length not positive"},
      {"NaN cx", [](CalibrationResult* r) { r->rig.right.cx = std::nan(""); }, "not finite"},
      {"huge k1", [](CalibrationResult* r) { r->rig.left.k1 = 1e6; }, "distortion coefficient"},
      {"NaN rotation", [](CalibrationResult* r) { r->rig.R_right_left(0, 1) = std::nan(""); }, "R_01"},
      {"infinite baseline", [](CalibrationResult* r) { r->rig.t_right_left_m.x() = -INFINITY; }, "T_01"},
      {"zero square", [](CalibrationResult* r) { r->square_m = 0.0; }, "corner_dist"}};
  for (const Defect& defect : defects) {
    CalibrationResult bad = good;
    defect.apply(&bad);
    try {
      writeCalibrationOutputs(dir.string(), bad);
      ADD_FAILURE() << defect.name << ": written";
    } catch (const CalibrationError& e) {
      EXPECT_NE(std::string(e.what()).find("nothing written"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(defect.message), std::string::npos) << defect.name << ": " << e.what();
    }
    EXPECT_EQ(fs::read_symlink(dir / "latest").string(), before) << defect.name;
  }
  CalibrationResult mono = calibrated(false);
  mono.rig.left.fy = 0.0;
  EXPECT_THROW(makeCalibrationOutputs(mono), CalibrationError);
  fs::remove_all(dir);
}
