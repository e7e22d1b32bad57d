// calibrate: one-shot stereo (or mono) calibration from images, a KITTI raw drive or
// a rosbag. Detects the boards with the default detector, calibrates, writes
// calib_cam_to_cam.txt, left.yaml, right.yaml and report.yaml, prints a summary.
// See docs/calibration.md.
#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/io/calibration_outputs.h"
#include "oneshot_calib/calibration/calibration_summary.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "support/command_line.h"
#include "support/image_sources.h"
#include "support/stereo_bag.h"

using namespace oneshot_calib;

namespace {

const char* const kUsage =
    "calibrate (--left L.png [--right R.png] | --kitti-raw DRIVE_DIR | --bag FILE --left-topic T [--right-topic T])\n"
    "          --out DIR [--square M] [--focal F] [--rect-size WxH] [--robust none|huber|cauchy] [--leave-one-out]\n"
    "          [--unweighted]\n"
    "          [--fix NAME,... --NAME VALUE ...]\n"
    "  NAME: fx0 fy0 cx0 cy0 k10 k20 p10 p20 k30 (left camera), the same ending in 1 (right), baseline [m]";

/// "fx0" ... "k31": an intrinsic of camera 0 (left) or 1 (right).
std::vector<std::string> intrinsicFixNames() {
  std::vector<std::string> names;
  for (const char* camera : {"0", "1"})
    for (int i = 0; i < core::kNumIntrinsics; ++i)
      names.push_back(std::string(core::intrinsicName(static_cast<core::Intrinsic>(i))) + camera);
  return names;
}

std::set<std::string> optionsWithValue() {
  std::set<std::string> options = {"left",   "right", "kitti-raw", "bag",   "left-topic", "right-topic",
                                   "out",    "square", "focal",    "rect-size", "fix",     "baseline", "robust"};
  for (const std::string& name : intrinsicFixNames()) options.insert(name);
  return options;
}

core::FixedParameters parseFixes(const tools::CommandLine& args) {
  core::FixedParameters fixed;
  if (!args.has("fix")) return fixed;
  const std::vector<std::string> intrinsics = intrinsicFixNames();
  std::istringstream list(args.value("fix"));
  std::string name;
  while (std::getline(list, name, ',')) {
    if (!args.has(name)) throw tools::UsageError("--fix " + name + " needs its value as --" + name + " VALUE");
    const double value = args.number(name, 0.0);
    if (name == "baseline") {
      fixed.baseline_m = value;
      continue;
    }
    bool known = false;
    for (const std::string& candidate : intrinsics) known = known || candidate == name;
    if (!known) throw tools::UsageError("--fix: unknown parameter '" + name + "'");
    core::CameraFixes& camera = name.back() == '0' ? fixed.left : fixed.right;
    camera.fix(core::intrinsicFromName(name.substr(0, name.size() - 1)), value);
  }
  return fixed;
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
std::vector<core::CalibrationFrame> readFrames(const tools::CommandLine& args, bool* stereo) {
  const int sources = args.has("left") + args.has("kitti-raw") + args.has("bag");
  if (sources != 1) throw tools::UsageError("give exactly one of --left, --kitti-raw and --bag");
  if (args.has("right") && !args.has("left")) throw tools::UsageError("--right needs --left");
  if ((args.has("left-topic") || args.has("right-topic")) && !args.has("bag")) {
    throw tools::UsageError("--left-topic and --right-topic need --bag");
  }
  const core::BoardDetector detector;
  std::vector<core::CalibrationFrame> frames;
  if (args.has("left")) {
    *stereo = args.has("right");
    const cv::Mat left = tools::readImageFile(args.value("left"));
    const cv::Mat right = *stereo ? tools::readImageFile(args.value("right")) : cv::Mat();
    frames.push_back(detectFrame(detector, left, right));
  } else if (args.has("kitti-raw")) {
    *stereo = true;
    for (const tools::ImagePairPaths& pair : tools::kittiRawPairs(args.value("kitti-raw"))) {
      frames.push_back(detectFrame(detector, tools::readImageFile(pair.left), tools::readImageFile(pair.right)));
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

int run(int argc, char** argv) {
  const tools::CommandLine args(argc, argv, optionsWithValue(), {"leave-one-out", "unweighted"});
  const std::string out = args.value("out");
  core::CalibrationProblem problem;
  problem.options.square_m = args.number("square", problem.options.square_m);
  problem.options.initial_focal_px = args.number("focal", problem.options.initial_focal_px);
  problem.options.fixed = parseFixes(args);
  problem.options.leave_one_board_out = args.has("leave-one-out");
  problem.options.use_corner_covariances = !args.has("unweighted");
  const std::string robust = args.choice("robust", {"none", "huber", "cauchy"}, "none");
  problem.options.robust_loss = robust == "huber"    ? core::RobustLoss::huber
                                : robust == "cauchy" ? core::RobustLoss::cauchy
                                                     : core::RobustLoss::none;
  core::CalibrationOutputOptions output_options;
  output_options.size_rect_px = args.imageSize("rect-size", output_options.size_rect_px);

  problem.frames = readFrames(args, &problem.stereo);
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
  for (const std::string& path : core::writeCalibrationOutputs(out, result, output_options)) {
    std::printf("wrote %s\n", path.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return tools::runTool(kUsage, [&] { return run(argc, argv); });
}
