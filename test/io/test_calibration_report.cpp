#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <opencv2/core.hpp>

#include "oneshot_calib/io/calibration_report.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

CalibrationResult calibrated(bool stereo, bool leave_one_out) {
  synthetic::SyntheticScene scene = synthetic::makeKittiLikeScene(1, 0.03);
  for (cv::Point2d& c : scene.frame.left[2].corners_px) c.x += 0.02 * c.y - 0.01 * c.x;  // an outlier board
  CalibrationProblem problem = synthetic::makeProblem(scene, stereo);
  problem.options.leave_one_board_out = leave_one_out;
  return StereoCalibrator().calibrate(problem);
}

std::string tempPath(const char* name) { return std::string(::testing::TempDir()) + name; }

}  // namespace

TEST(CalibrationReport, StereoReportReadsBackWithFileStorage) {
  CalibrationResult result = calibrated(true, true);
  result.warnings.push_back("a \"quoted\" warning: with a colon");
  ASSERT_FALSE(result.weakly_constrained.empty());
  const std::string path = tempPath("report_stereo.yaml");
  writeCalibrationReport(path, result);
  cv::FileStorage fs(path, cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  for (const ParameterEstimate& p : result.parameters) {
    const cv::FileNode node = fs["parameters"][p.group][p.name];
    ASSERT_FALSE(node.empty()) << p.fullName();
    EXPECT_NEAR(static_cast<double>(node["value"]), p.value, 1e-9 * std::max(1.0, std::abs(p.value))) << p.fullName();
    EXPECT_NEAR(static_cast<double>(node["sigma"]), p.sigma, 1e-9 * std::max(1.0, p.sigma)) << p.fullName();
    ASSERT_FALSE(node["board_sigma"].empty()) << p.fullName();
    EXPECT_NEAR(static_cast<double>(node["board_sigma"]), p.board_sigma, 1e-9 * std::max(1.0, p.board_sigma))
        << p.fullName();
  }
  ASSERT_TRUE(result.board_sigmas);
  EXPECT_GT(result.parameter("left.fx").board_sigma, 0.0);
  EXPECT_NEAR(static_cast<double>(fs["rms_px"]["left"]), result.rms_left_px, 1e-9);
  EXPECT_NEAR(static_cast<double>(fs["rms_px"]["right"]), result.rms_right_px, 1e-9);
  EXPECT_NEAR(static_cast<double>(fs["rms_px"]["total"]), result.rms_total_px, 1e-9);
  const cv::FileNode boards = fs["boards"];
  ASSERT_EQ(boards.size(), result.boards.size());
  for (size_t i = 0; i < result.boards.size(); ++i) {
    EXPECT_EQ(static_cast<int>(boards[i]["id"]), result.boards[i].board_id);
    EXPECT_EQ(static_cast<std::string>(boards[i]["camera"]), cameraName(result.boards[i].camera));
    EXPECT_EQ(static_cast<int>(boards[i]["rows"]), result.boards[i].rows);
    EXPECT_EQ(static_cast<int>(boards[i]["cols"]), result.boards[i].cols);
    EXPECT_NEAR(static_cast<double>(boards[i]["rms_px"]), result.boards[i].rms_px, 1e-9);
    EXPECT_EQ(static_cast<std::string>(boards[i]["outlier"]), result.boards[i].outlier ? "true" : "false");
  }
  std::vector<std::string> weak, warnings;
  fs["weakly_constrained"] >> weak;
  fs["warnings"] >> warnings;
  EXPECT_EQ(weak, result.weakly_constrained);
  EXPECT_EQ(warnings, result.warnings);
  const cv::FileNode influence = fs["leave_one_board_out"];
  ASSERT_EQ(influence.size(), result.leave_one_out.size());
  const int fx = result.parameterIndex("right.fx");
  EXPECT_NEAR(static_cast<double>(influence[1]["shift"]["right"]["fx"]), result.leave_one_out[1].shift[fx],
              1e-10 * std::max(1.0, std::abs(result.leave_one_out[1].shift[fx])));
  std::remove(path.c_str());
}

TEST(CalibrationReport, MonoReportHasTheLeftCameraOnly) {
  const CalibrationResult result = calibrated(false, false);
  const std::string yaml = calibrationReportYaml(result);
  EXPECT_EQ(yaml.find("right"), std::string::npos);
  EXPECT_EQ(yaml.find("extrinsics"), std::string::npos);
  EXPECT_EQ(yaml.find("leave_one_board_out"), std::string::npos);
  cv::FileStorage fs(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  EXPECT_NEAR(static_cast<double>(fs["parameters"]["left"]["k1"]["value"]), result.parameter("left.k1").value, 1e-9);
  EXPECT_EQ(fs["boards"].size(), 12u);
}

TEST(CalibrationReport, UnwritablePathThrowsIoError) {
  EXPECT_THROW(writeCalibrationReport("/nonexistent/dir/report.yaml", CalibrationResult()), IoError);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
