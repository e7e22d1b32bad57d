/// Runs detect_boards on drawn images and checks its JSON, annotated image, messages,
/// options (flags, --config) and exit codes.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/drawn_checkerboard.h"
#include "oneshot_calib/io/detection_json.h"
#include "tool_run.h"

namespace core = oneshot_calib::core;

namespace {

using oneshot_calib::testing_support::ToolRun;

class DetectBoardsCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  ToolRun run(const std::string& args) const { return ToolTest::run("detect_boards", args); }
};

TEST_F(DetectBoardsCli, WritesJsonAndAnnotatedImage) {
  const auto board = oneshot_calib::test::drawCheckerboard(cv::Size(320, 240), cv::Point(70, 60), 5, 7, 20, 0.8);
  ASSERT_TRUE(cv::imwrite(path("board.png"), board.image));
  const ToolRun r = run(path("board.png") + " --json " + path("d.json") + " --annotated " + path("a.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const core::ImageDetections d = core::readDetectionsJson(path("d.json"));
  EXPECT_EQ(d.image, path("board.png"));
  EXPECT_EQ(d.width_px, 320);
  EXPECT_EQ(d.height_px, 240);
  EXPECT_GT(d.detect_ms, 0.0);
  ASSERT_EQ(d.boards.size(), 1u);
  EXPECT_EQ(d.boards[0].rows, 5);
  EXPECT_EQ(d.boards[0].cols, 7);
  ASSERT_EQ(d.boards[0].corners_px.size(), 35u);
  for (size_t i = 0; i < 35; ++i) EXPECT_LT(cv::norm(d.boards[0].corners_px[i] - board.truth.corners_px[i]), 0.1);
  const cv::Mat annotated = cv::imread(path("a.png"), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(annotated.type(), CV_8UC3);
  EXPECT_EQ(annotated.size(), board.image.size());
}

TEST_F(DetectBoardsCli, PrintsJsonToStdoutWithoutJsonOption) {
  const auto board = oneshot_calib::test::drawCheckerboard(cv::Size(200, 160), cv::Point(40, 30), 3, 4, 20, 0.8);
  ASSERT_TRUE(cv::imwrite(path("small.png"), board.image));
  const ToolRun r = run(path("small.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const core::ImageDetections d = core::detectionsFromJson(r.out);
  ASSERT_EQ(d.boards.size(), 1u);
  EXPECT_EQ(d.boards[0].rows, 3);
  EXPECT_EQ(d.boards[0].cols, 4);
}

TEST_F(DetectBoardsCli, NoBoardGivesAnEmptyListAndAWarning) {
  ASSERT_TRUE(cv::imwrite(path("blank.png"), cv::Mat(120, 160, CV_8UC1, cv::Scalar(128))));
  const ToolRun r = run(path("blank.png") + " --json " + path("d.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(core::readDetectionsJson(path("d.json")).boards.empty());
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("blank.png"), std::string::npos) << r.err;
}

TEST_F(DetectBoardsCli, UnreadableInputIsOneLineNamingTheFileAndExitCode2) {
  std::ofstream(path("text.png")) << "this is not an image\n";
  for (const std::string& name : {std::string("missing.png"), std::string("text.png")}) {
    const ToolRun r = run(path(name) + " --json " + path("d.json"));
    EXPECT_EQ(r.exit_code, 2) << name;
    EXPECT_NE(r.err.find(path(name)), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_FALSE(std::ifstream(path("d.json")).good()) << name;
  }
}

TEST_F(DetectBoardsCli, JsonDirWritesOneJsonPerImageEachWithItsOwnTime) {
  const auto a = oneshot_calib::test::drawCheckerboard(cv::Size(200, 160), cv::Point(40, 30), 3, 4, 20, 0.8);
  const auto b = oneshot_calib::test::drawCheckerboard(cv::Size(320, 240), cv::Point(70, 60), 5, 7, 20, 0.8);
  ASSERT_TRUE(cv::imwrite(path("first.png"), a.image));
  ASSERT_TRUE(cv::imwrite(path("second.png"), b.image));
  const ToolRun r = run(path("first.png") + " " + path("second.png") + " --json-dir " + path("") + " --detector_threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const core::ImageDetections first = core::readDetectionsJson(path("first.json"));
  const core::ImageDetections second = core::readDetectionsJson(path("second.json"));
  EXPECT_EQ(first.image, path("first.png"));
  EXPECT_EQ(second.image, path("second.png"));
  ASSERT_EQ(first.boards.size(), 1u);
  ASSERT_EQ(second.boards.size(), 1u);
  EXPECT_EQ(first.boards[0].cols, 4);
  EXPECT_EQ(second.boards[0].cols, 7);
  EXPECT_GT(first.detect_ms, 0.0);
  EXPECT_GT(second.detect_ms, 0.0);
  EXPECT_EQ(run(path("first.png") + " " + path("sub/first.png") + " --json-dir " + path("")).exit_code, 1);
}

TEST_F(DetectBoardsCli, BadArgumentsExitWith1) {
  EXPECT_EQ(run("").exit_code, 1);
  EXPECT_EQ(run("a.png --json").exit_code, 1);
  EXPECT_EQ(run("a.png --frobnicate").exit_code, 1);
  EXPECT_EQ(run("a.png b.png").exit_code, 1);
  EXPECT_EQ(run("a.png --detector_threads -1").exit_code, 1);
  EXPECT_EQ(run("a.png --json-dir d --json d.json").exit_code, 1);
  EXPECT_EQ(run("--help").exit_code, 0);
}

TEST_F(DetectBoardsCli, ColourImagesAreConvertedToGrey) {
  const auto board = oneshot_calib::test::drawCheckerboard(cv::Size(200, 160), cv::Point(40, 30), 3, 4, 20, 0.8);
  cv::Mat colour;
  cv::cvtColor(board.image, colour, cv::COLOR_GRAY2BGR);
  ASSERT_TRUE(cv::imwrite(path("colour.png"), colour));
  const ToolRun r = run(path("colour.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(core::detectionsFromJson(r.out).boards.size(), 1u);
}

TEST_F(DetectBoardsCli, OptionsComeFromFlagsAndConfigFlagsWinning) {
  const auto board = oneshot_calib::test::drawCheckerboard(cv::Size(200, 160), cv::Point(40, 30), 3, 4, 20, 0.8);
  ASSERT_TRUE(cv::imwrite(path("small.png"), board.image));
  // The package's detector configuration loads.
  const ToolRun with_config = run(path("small.png") + " --config config/detector.yaml");
  ASSERT_EQ(with_config.exit_code, 0) << with_config.err;
  EXPECT_EQ(core::detectionsFromJson(with_config.out).boards.size(), 1u);
  // A 3x4 board is dropped when boards need 4 rows, from a flag or from a file.
  EXPECT_TRUE(core::detectionsFromJson(run(path("small.png") + " --min_rows 4").out).boards.empty());
  std::ofstream(path("rows.yaml")) << "min_rows: 4\n";
  EXPECT_TRUE(core::detectionsFromJson(run(path("small.png") + " --config " + path("rows.yaml")).out).boards.empty());
  const ToolRun flag_wins = run(path("small.png") + " --config " + path("rows.yaml") + " --min_rows 3");
  ASSERT_EQ(flag_wins.exit_code, 0) << flag_wins.err;
  EXPECT_EQ(core::detectionsFromJson(flag_wins.out).boards.size(), 1u);
}

TEST_F(DetectBoardsCli, OptionOutOfRangeOrUnknownInConfigExitsWith1NamingIt) {
  ASSERT_TRUE(cv::imwrite(path("blank.png"), cv::Mat(120, 160, CV_8UC1, cv::Scalar(128))));
  const ToolRun out_of_range = run(path("blank.png") + " --gaussian_sigma_px -1");
  EXPECT_EQ(out_of_range.exit_code, 1);
  EXPECT_NE(out_of_range.err.find("gaussian_sigma_px = -1 is out of its range [0.1, 10] px"), std::string::npos)
      << out_of_range.err;
  EXPECT_EQ(run(path("blank.png") + " --min_rows three").exit_code, 1);
  std::ofstream(path("bad.yaml")) << "min_rows: 3\nsquare_m: 0.1\n";
  const ToolRun unknown = run(path("blank.png") + " --config " + path("bad.yaml"));
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("square_m"), std::string::npos) << unknown.err;
  EXPECT_EQ(run(path("blank.png") + " --config " + path("missing.yaml")).exit_code, 2);
}

TEST_F(DetectBoardsCli, UnwritableOutputExitsWith2) {
  ASSERT_TRUE(cv::imwrite(path("blank.png"), cv::Mat(120, 160, CV_8UC1, cv::Scalar(128))));
  EXPECT_EQ(run(path("blank.png") + " --json " + path("no/such/dir/d.json")).exit_code, 2);
}

}  // namespace
