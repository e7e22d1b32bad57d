/// calibrate --boards on a scene rendered by synth_scene --catalogue with boards of
/// three square sizes; left-out grids; bad catalogues and --boards with --square.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "oneshot_calib/io/kitti_calibration.h"
#include "tool_run.h"

namespace fs = std::filesystem;
using oneshot_calib::testing_support::ToolRun;

namespace {

constexpr const char* kCatalogue =
    "boards:\n"
    "  - {rows: 11, cols: 7, square_m: 0.09}\n"
    "  - {rows: 7, cols: 5, square_m: 0.05}\n"
    "  - {rows: 5, cols: 9, square_m: 0.07}\n";

class CalibrateBoardsCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  std::string writeFile(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  /// Renders scene/ (seed 3, 12 boards cycling through kCatalogue's entries).
  void render() {
    const ToolRun r = run("synth_scene", "--out " + path("scene") + " --seed 3 --supersampling 4 --catalogue " +
                                             writeFile("catalogue.yaml", kCatalogue));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::string pair() const { return "--left " + path("scene/left.png") + " --right " + path("scene/right.png"); }
};

TEST_F(CalibrateBoardsCli, MixedSquaresCalibrateWithTheCatalogue) {
  render();
  const ToolRun r = run("calibrate", pair() + " --boards " + path("catalogue.yaml") + " --out " + path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every board fits its entry; a partial detection (a sub-grid inside entries of
  // different squares) may be left out.
  EXPECT_EQ(r.err.find("fits no catalogue entry"), std::string::npos) << r.err;
  const oneshot_calib::core::KittiCalibration kitti =
      oneshot_calib::core::readKittiCalibration(path("out/calib_cam_to_cam.txt"));
  EXPECT_NEAR(kitti.stereo.rig.left.fx, 984.2439, 4.0);
  EXPECT_NEAR(kitti.stereo.rig.t_right_left_m.norm(), 0.5372, 0.002);
  const double corner_dist = kitti.corner_dist_m;
  EXPECT_TRUE(corner_dist == 0.09 || corner_dist == 0.05 || corner_dist == 0.07) << corner_dist;
  const std::string report = oneshot_calib::test::slurp(path("out/report.yaml"));
  for (const char* square : {"square_m: 0.09,", "square_m: 0.05,", "square_m: 0.07,"})
    EXPECT_NE(report.find(square), std::string::npos) << square << "\n" << report;

  // The same images with one square: the baseline is off by the squares' ratios.
  const ToolRun one = run("calibrate", pair() + " --square 0.05 --out " + path("one"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const oneshot_calib::core::KittiCalibration wrong =
      oneshot_calib::core::readKittiCalibration(path("one/calib_cam_to_cam.txt"));
  EXPECT_GT(std::abs(wrong.stereo.rig.t_right_left_m.norm() - 0.5372), 0.01);
}

TEST_F(CalibrateBoardsCli, AGridOfNoEntryIsLeftOutWithAWarning) {
  render();
  // No 11x7 entry: the 11x7 boards fit inside no entry (11 > 9).
  const std::string two = writeFile("two.yaml",
                                    "boards:\n  - {rows: 7, cols: 5, square_m: 0.05}\n"
                                    "  - {rows: 5, cols: 9, square_m: 0.07}\n");
  const ToolRun r = run("calibrate", pair() + " --boards " + two + " --out " + path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: left board"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(11x7): fits no catalogue entry: left out"), std::string::npos) << r.err;
  const std::string report = oneshot_calib::test::slurp(path("out/report.yaml"));
  EXPECT_NE(report.find("rows: 11, cols: 7, reason: \"fits no catalogue entry\""), std::string::npos) << report;
  EXPECT_EQ(report.find("rows: 11, cols: 7, square_m"), std::string::npos) << report;
}

TEST_F(CalibrateBoardsCli, BadCataloguesAndBothSquareOptionsAreRefused) {
  const std::string out = " --out " + path("never");
  const std::string images = "--left " + path("l.png") + " --right " + path("r.png");
  const std::string good = writeFile("good.yaml", kCatalogue);
  for (const char* square : {" --square 0.06", " --square_m 0.06"}) {
    const ToolRun r = run("calibrate", images + " --boards " + good + square + out);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("give --boards or --square"), std::string::npos) << r.err;
  }
  const std::string duplicate = writeFile("duplicate.yaml",
                                          "boards:\n  - {rows: 7, cols: 5, square_m: 0.05}\n"
                                          "  - {rows: 5, cols: 7, square_m: 0.06}\n");
  const std::string unknown = writeFile("unknown.yaml", "boards:\n  - {rows: 7, cols: 5, square_mm: 50}\n");
  for (const auto& [file, expected] : {std::pair{duplicate, std::string("entry 1 {rows: 5, cols: 7, square_m: 0.06}")},
                                       std::pair{unknown, std::string("entry 0 {rows: 7, cols: 5, square_mm: 50}")}}) {
    const ToolRun r = run("calibrate", images + " --boards " + file + out);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(path("never")));
}

}  // namespace
