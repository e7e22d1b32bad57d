// calibrate: one-shot stereo (or mono) calibration from images, a KITTI raw drive or
// a rosbag. Detects the boards, calibrates, writes calib_cam_to_cam.txt, left.yaml,
// right.yaml and report.yaml, prints a summary. Every field of DetectorOptions,
// CalibrationOptions and CalibrationOutputOptions is an option (and a --config key).
// See docs/calibration.md.
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "oneshot_calib/io/encoded_image.h"
#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/calibration/calibration_summary.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/detector_options_schema.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/calibration_output_options_schema.h"
#include "oneshot_calib/io/grey_image.h"
#include "support/command_line.h"
#include "support/fault_injection.h"
#include "support/image_sources.h"
#include "support/stereo_bag.h"

using namespace oneshot_calib;

namespace {

/// The shorthand name of the fixed baseline in --fix.
constexpr const char* kFixBaseline = "baseline";

tools::ToolUsage usage() {
  tools::ToolUsage usage(
      "calibrate (--left L.png [--right R.png] | --kitti-raw DRIVE_DIR | --bag FILE --left-topic T [--right-topic T]) "
      "--out DIR [options]",
      "One-shot stereo calibration (mono with --left alone or without --right-topic): detects the boards,\n"
      "calibrates, prints a summary and writes DIR/calib_cam_to_cam.txt (stereo), DIR/left.yaml,\n"
      "DIR/right.yaml (stereo) and DIR/report.yaml: links into DIR/latest, the newest complete folder of\n"
      "DIR/calibrations/ (the one before it: DIR/previous).");
  usage.option("left", "L.png", "left image (alone: mono calibration of the left camera)")
      .option("right", "R.png", "right image of the pair")
      .option("kitti-raw", "DRIVE_DIR", "image_00/data/*.png with image_01/data/*.png, paired by index")
      .option("bag", "FILE", "sensor_msgs/Image pairs of the same header stamp, read with the rosbag API")
      .option("left-topic", "T", "left image topic of --bag")
      .option("right-topic", "T", "right image topic of --bag (without it: mono)")
      .option("out", "DIR", "output folder, created if missing (required)")
      .option("fix", "NAME,...",
              "shorthand for --fixed: holds each NAME at the value of its --NAME VALUE (NAME: fx0 fy0 cx0 cy0 k10 k20 "
              "p10 p20 k30, the same ending in 1, baseline [m])");
  for (const std::string& name : core::fixableIntrinsicNames()) usage.option(name, "VALUE", "");
  usage.option(kFixBaseline, "VALUE", "")
      .alias("square", "square_m", "M")
      .alias("focal", "initial_focal_px", "F")
      .alias("robust", "robust_loss", "none|huber|cauchy")
      .alias("unweighted", "use_corner_covariances", "", "false")
      .alias("leave-one-out", "leave_one_board_out", "", "true")
      .alias("rect-size", "size_rect_px", "WxH")
      .options("detector options", core::DetectorOptions())
      .options("calibration options", core::CalibrationOptions())
      .options("output options", core::CalibrationOutputOptions());
  return usage;
}

/// The option `fixed` as "--fix NAME,... --NAME VALUE ..." gives it; none without --fix.
std::map<std::string, std::string> fixedFromShorthand(const tools::CommandLine& args) {
  if (!args.has("fix")) return {};
  if (args.has("fixed")) throw tools::UsageError("give --fix or --fixed, not both");
  std::istringstream list(args.value("fix"));
  std::string text;
  for (std::string name; std::getline(list, name, ',');) {
    if (!args.has(name)) throw tools::UsageError("--fix " + name + " needs its value as --" + name + " VALUE");
    text += (text.empty() ? "" : ",") + (name == kFixBaseline ? std::string("baseline_m") : name) + "=" +
            args.value(name);
  }
  return {{"fixed", text}};
}

/// The boards of one image pair (right empty in mono mode).
core::CalibrationFrame detectFrame(const core::BoardDetector& detector, const cv::Mat& left, const cv::Mat& right) {
  core::CalibrationFrame frame;
  frame.left_size_px = left.size();
  frame.left = detector.detect(left);
  if (!right.empty()) {
    frame.right_size_px = right.size();
    frame.right = detector.detect(right);
  }
  return frame;
}

/// The frames of the chosen source; sets *stereo.
std::vector<core::CalibrationFrame> readFrames(const tools::CommandLine& args, const core::BoardDetector& detector,
                                               bool* stereo) {
  const int sources = args.has("left") + args.has("kitti-raw") + args.has("bag");
  if (sources != 1) throw tools::UsageError("give exactly one of --left, --kitti-raw and --bag");
  if (args.has("right") && !args.has("left")) throw tools::UsageError("--right needs --left");
  if ((args.has("left-topic") || args.has("right-topic")) && !args.has("bag")) {
    throw tools::UsageError("--left-topic and --right-topic need --bag");
  }
  std::vector<core::CalibrationFrame> frames;
  if (args.has("left")) {
    *stereo = args.has("right");
    const cv::Mat left = core::toGrey(core::readImageFile(args.value("left")));
    const cv::Mat right = *stereo ? core::toGrey(core::readImageFile(args.value("right"))) : cv::Mat();
    frames.push_back(detectFrame(detector, left, right));
  } else if (args.has("kitti-raw")) {
    *stereo = true;
    for (const tools::ImagePairPaths& pair : tools::kittiRawPairs(args.value("kitti-raw"))) {
      frames.push_back(detectFrame(detector, core::toGrey(core::readImageFile(pair.left)),
                                    core::toGrey(core::readImageFile(pair.right))));
    }
  } else {
    *stereo = args.has("right-topic");
    const tools::BagImages images =
        tools::readBagImages(args.value("bag"), args.value("left-topic"), args.valueOr("right-topic", ""));
    if (images.unpaired > 0) {
      std::fprintf(stderr, "warning: %d bag images have no partner of the same stamp and are skipped\n",
                   images.unpaired);
    }
    for (size_t i = 0; i < images.left.size(); ++i) {
      frames.push_back(detectFrame(detector, images.left[i], *stereo ? images.right[i] : cv::Mat()));
    }
  }
  return frames;
}

int run(const tools::CommandLine& args) {
  const std::string out = args.value("out");
  const core::CalibrationWriteHook write_hook = tools::calibrationWriteHookFromEnvironment();
  core::DetectorOptions detector_options;
  core::CalibrationProblem problem;
  core::CalibrationOutputOptions output_options;
  args.apply(&detector_options);
  args.apply(&problem.options, fixedFromShorthand(args));
  args.apply(&output_options);

  problem.frames = readFrames(args, core::BoardDetector(detector_options), &problem.stereo);
  size_t left_boards = 0, right_boards = 0;
  for (const core::CalibrationFrame& frame : problem.frames) {
    left_boards += frame.left.size();
    right_boards += frame.right.size();
  }
  std::printf("%zu frame(s): %zu left boards", problem.frames.size(), left_boards);
  if (problem.stereo) std::printf(", %zu right boards", right_boards);
  std::printf("\n");

  const core::CalibrationResult result = core::StereoCalibrator().calibrate(problem);
  std::printf("%s", core::calibrationSummary(result).c_str());
  const core::PublishedCalibration published =
      core::writeCalibrationOutputs(out, result, output_options, write_hook);
  for (const std::string& path : published.paths) std::printf("wrote %s\n", path.c_str());
  std::printf("calibration folder %s (now %s/latest)\n", published.folder.c_str(), out.c_str());
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
