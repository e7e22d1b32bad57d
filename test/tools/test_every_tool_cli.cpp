/// The tools' one front end: --help and -h on every tool (usage, every option, exit
/// codes; exit 0), unknown options exit 1, unreadable input or unwritable output exit 2
/// (stdout included), images above max_image_pixels exit 2, out of memory exit 4.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "support/huge_png.h"
#include "tool_run.h"

namespace {

using oneshot_calib::testing_support::ToolRun;

const std::vector<std::string> kTools = {
    "benchmark_board_loss",  "benchmark_calibration", "benchmark_detector",  "benchmark_matcher",   "benchmark_odometry",
    "benchmark_rectify",     "benchmark_sigmas",    "benchmark_stereo_opencv",
    "calibrate",             "compare_calibration", "convert_points",      "detect_boards",
    "evaluate_detections",   "evaluate_odometry",   "rectification_error", "rectify",
    "refine_worker",         "sensitivity",         "stereo_odometry",     "synth_drive",
    "synth_scene"};

class EveryToolCli : public oneshot_calib::testing_support::ToolTest {};

TEST_F(EveryToolCli, HelpPrintsTheUsageAndExitCodesAndExitsWith0) {
  for (const std::string& tool : kTools) {
    for (const char* option : {"--help", "-h"}) {
      const ToolRun r = run(tool, option);
      EXPECT_EQ(r.exit_code, 0) << tool << " " << option << ": " << r.err;
      EXPECT_EQ(r.out.rfind("usage: " + tool, 0), 0u) << tool << ": " << r.out;
      EXPECT_NE(r.out.find("exit codes: 0 success, 1 bad arguments"), std::string::npos) << tool;
      EXPECT_EQ(r.err, "") << tool;
    }
  }
}

TEST_F(EveryToolCli, UnknownOptionExitsWith1AndNamesIt) {
  for (const std::string& tool : kTools) {
    const ToolRun r = run(tool, "--frobnicate 1");
    EXPECT_EQ(r.exit_code, 1) << tool;
    EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << tool << ": " << r.err;
    EXPECT_NE(r.err.find("usage: " + tool), std::string::npos) << tool << ": " << r.err;
  }
}

TEST_F(EveryToolCli, HelpListsSchemaOptionsWithUnitDefaultAndRange) {
  const ToolRun calibrate = run("calibrate", "--help");
  for (const char* text : {"--config FILE.yaml", "--square_m", "[m] (default 0.0995, [0.001, 10])", "--fixed",
                           "--robust_loss", "none|huber|cauchy", "--gaussian_sigma_px", "--size_rect_px",
                           "(default 1242x375", "--square M", "shorthand for --square_m M"}) {
    EXPECT_NE(calibrate.out.find(text), std::string::npos) << text << " in\n" << calibrate.out;
  }
  const ToolRun rectify = run("rectify", "--help");
  for (const char* text : {"--interpolation", "nearest|linear|cubic|lanczos", "(default linear", "--alpha"}) {
    EXPECT_NE(rectify.out.find(text), std::string::npos) << text << " in\n" << rectify.out;
  }
  EXPECT_NE(run("detect_boards", "--help").out.find("--min_rows"), std::string::npos);
}

TEST_F(EveryToolCli, UnreadableInputExitsWith2) {
  const std::string missing = path("missing");
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"detect_boards", missing + ".png"},
      {"calibrate", "--left " + missing + ".png --out " + path("out")},
      {"compare_calibration", "--truth " + missing + ".yaml --report " + missing + ".yaml"},
      {"convert_points", "--calib " + missing + ".txt --camera left --from raw --to rect"},
      {"evaluate_detections", missing + ".yaml " + missing + ".json"},
      {"evaluate_odometry", "--gt " + missing + ".txt --result " + missing + ".txt"},
      {"rectification_error", "--truth " + missing + ".yaml --calib " + missing + ".txt"},
      {"rectify", "--calib " + missing + ".txt --left a.png --right b.png --out " + path("out")},
      {"synth_drive", "--out " + path("out") + " --rig " + missing + ".txt"},
      {"sensitivity", "--detections " + missing + ".json," + missing + "_r.json --out " + path("out")},
      {"refine_worker", "--cache " + path("cache") + " --stage " + missing + ".stage --task 0"},
      {"stereo_odometry", "--kitti-odometry " + missing + " --out " + path("poses.txt")},
  };
  for (const auto& [tool, args] : runs) {
    const ToolRun r = run(tool, args);
    EXPECT_EQ(r.exit_code, 2) << tool << " " << args << ": " << r.err;
    EXPECT_NE(r.err.find(missing), std::string::npos) << tool << ": " << r.err;
  }
}

TEST_F(EveryToolCli, UnwritableOutputExitsWith2) {
  std::ofstream(path("file")) << "a file, not a folder\n";
  const ToolRun r = run("synth_scene", "--out " + path("file/scene") + " --supersampling 1 --boards 2");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(EveryToolCli, BadOptionValuesExitWith1) {
  EXPECT_EQ(run("rectify", "--calib c.txt --left a.png --right b.png --out o --interpolation bicubic").exit_code, 1);
  EXPECT_EQ(run("rectify", "--calib c.txt --left a.png --right b.png --out o --alpha 2").exit_code, 1);
  EXPECT_EQ(run("synth_scene", "--out " + path("s") + " --boards 0").exit_code, 1);
  EXPECT_EQ(run("synth_drive", "--out " + path("s") + " --length-m 0").exit_code, 1);
  EXPECT_EQ(run("synth_drive", "--out " + path("s") + " --supersampling 0").exit_code, 1);
  EXPECT_EQ(run("evaluate_detections", "only_one.yaml").exit_code, 1);
  EXPECT_EQ(run("benchmark_detector", "--seeds 0").exit_code, 1);
}

}  // namespace

namespace {

class ToolLimitsCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  /// scene/ (2 boards, no supersampling): left.png and true_calib_cam_to_cam.txt.
  void render() {
    const ToolRun r = run("synth_scene", "--out " + path("scene") + " --supersampling 1 --boards 2");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
};

// Results go to stdout: a write that fails there (here /dev/full) is exit code 2 with
// one line, for every tool (runTool flushes and checks stdout once at the end).
TEST_F(ToolLimitsCli, AStdoutThatCannotBeWrittenExitsWith2) {
  render();
  std::ofstream(path("points.txt")) << "100 200\n300 100\n";
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"detect_boards", path("scene/left.png")},
      {"convert_points", "--calib " + path("scene/true_calib_cam_to_cam.txt") +
                             " --camera left --from raw --to rect < " + path("points.txt")},
      {"calibrate", "--left " + path("scene/left.png") + " --out " + path("mono")},
      {"rectification_error", "--truth " + path("scene/ground_truth.yaml") + " --calib " +
                                  path("scene/true_calib_cam_to_cam.txt")}};
  for (const auto& [tool, args] : runs) {
    const ToolRun r = run(tool, args, "/dev/full");
    EXPECT_EQ(r.exit_code, 2) << tool << ": " << r.err;
    EXPECT_NE(r.err.find(tool + ": error: cannot write to standard output"), std::string::npos) << tool << ": " << r.err;
  }
  for (const std::string& tool : kTools) {
    const ToolRun r = run(tool, "--help", "/dev/full");
    EXPECT_EQ(r.exit_code, 2) << tool << ": " << r.err;
  }
}

// A small PNG whose header declares 16000 x 16000 pixels (2 GB as 16-bit RGBA) is
// rejected before decoding; exit code 2 naming the bound.
TEST_F(ToolLimitsCli, AnImageAboveMaxImagePixelsExitsWith2BeforeDecoding) {
  oneshot_calib::test::writeBytes(path("huge.png"), oneshot_calib::test::hugePng(16000, 16000));
  for (const auto& [tool, args] : std::vector<std::pair<std::string, std::string>>{
           {"detect_boards", path("huge.png")}, {"calibrate", "--left " + path("huge.png") + " --out " + path("o")}}) {
    const ToolRun r = run(tool, args);
    EXPECT_EQ(r.exit_code, 2) << tool << ": " << r.err;
    EXPECT_NE(r.err.find("image of 16000x16000 pixels, more than 67108864 (max_image_pixels)"), std::string::npos)
        << tool << ": " << r.err;
  }
}

// Out of memory (address space limited to 400 MB, an 8000 x 8000 image the detector
// needs more than that for): one line and exit code 4, not an abort.
TEST_F(ToolLimitsCli, OutOfMemoryExitsWith4AndOneLine) {
  ASSERT_TRUE(cv::imwrite(path("big.png"), cv::Mat(8000, 8000, CV_8UC1, cv::Scalar(128))));
  const ToolRun r = run("detect_boards", path("big.png"), "", "ulimit -v 400000; ");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(r.err, "detect_boards: error: out of memory\n");
}

}  // namespace
