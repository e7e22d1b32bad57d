// calibrate: one-shot stereo (or mono) calibration from images, a KITTI raw drive, a
// rosbag or saved detections (support/calibration_input.h). Detects the boards,
// calibrates, writes calib_cam_to_cam.txt, left.yaml, right.yaml and report.yaml,
// prints a summary. More than two cameras (--camera NN=IMAGE, a KITTI raw drive with
// image_02, image_03): one N-camera solve, calib_cam_to_cam.txt with every camera,
// camera_NN.yaml per camera and report_0k.yaml per pair (00, 0k). Every field of DetectorOptions,
// CalibrationOptions and CalibrationOutputOptions is an option (and a --config key).
// See docs/calibration.md.
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "oneshot_calib/detection/process_malloc_policy.h"
#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/calibration/calibration_summary.h"
#include "oneshot_calib/calibration/multi_camera_calibrator.h"
#include "oneshot_calib/calibration/stereo_calibrator.h"
#include "oneshot_calib/io/calibration_output_options_schema.h"
#include "oneshot_calib/io/multi_camera_outputs.h"
#include "support/calibration_input.h"
#include "support/command_line.h"
#include "support/fault_injection.h"

using namespace oneshot_calib;

namespace {

/// The shorthand name of the fixed baseline in --fix.
constexpr const char* kFixBaseline = "baseline";

tools::ToolUsage usage() {
  tools::ToolUsage usage(
      "calibrate (--left L.png [--right R.png] | --camera 00=IMAGE --camera 01=IMAGE ... | --kitti-raw DRIVE_DIR | "
      "--bag FILE --left-topic T [--right-topic T] | --detections LEFT.json[,RIGHT.json]) --out DIR [options]",
      "One-shot stereo calibration (mono with --left alone or without --right-topic): detects the boards,\n"
      "calibrates, prints a summary and writes DIR/calib_cam_to_cam.txt (stereo), DIR/left.yaml,\n"
      "DIR/right.yaml (stereo) and DIR/report.yaml: links into DIR/latest, the newest complete folder of\n"
      "DIR/calibrations/ (the one before it: DIR/previous). More than two cameras (--camera 02=..., a KITTI\n"
      "raw drive with image_02, image_03): one solve of all, DIR/calib_cam_to_cam.txt with every camera,\n"
      "DIR/camera_00.yaml ... and DIR/report_01.yaml ... (pair 00-0k).");
  tools::addCalibrationInputOptions(usage)
      .option("out", "DIR", "output folder, created if missing (required)")
      .option("fix", "NAME,...",
              "shorthand for --fixed: holds each NAME at the value of its --NAME VALUE (NAME: fx0 fy0 cx0 cy0 k10 k20 "
              "p10 p20 k30, the same ending in 1, in 2 and 3 for the colour cameras of --camera 02=..., 03=..., "
              "baseline [m])");
  for (const std::string& name : core::fixableIntrinsicNames()) usage.option(name, "VALUE", "");
  usage.option(kFixBaseline, "VALUE", "")
      .alias("square", "square_m", "M")
      .alias("focal", "initial_focal_px", "F")
      .alias("robust", "robust_loss", "none|huber|cauchy")
      .alias("unweighted", "use_corner_covariances", "", "false")
      .alias("leave-one-out", "leave_one_board_out", "", "true")
      .alias("rect-size", "size_rect_px", "WxH")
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

void printWritten(const core::PublishedCalibration& published, const std::string& out) {
  for (const std::string& path : published.paths) std::printf("wrote %s\n", path.c_str());
  std::printf("calibration folder %s (now %s/latest)\n", published.folder.c_str(), out.c_str());
}

void warnLeftOut(const core::CalibrationResult& result) {
  for (const core::LeftOutBoard& board : result.left_out_boards)
    std::fprintf(stderr, "warning: %s: left out\n", core::leftOutText(board).c_str());
}

/// More than two cameras: one N-camera solve, a summary per pair (00, 0k).
int runMultiCamera(const tools::CommandLine& args, std::vector<core::MultiCameraFrame> frames) {
  core::MultiCameraProblem problem;
  core::CalibrationOutputOptions output_options;
  args.apply(&problem.options, fixedFromShorthand(args));
  args.apply(&output_options);
  problem.boards = tools::readBoardCatalogueOption(args);
  problem.frames = std::move(frames);
  std::printf("%s", tools::multiCameraBoardCountLine(problem.frames).c_str());
  const core::MultiCameraResult result = core::MultiCameraCalibrator().calibrate(problem);
  for (size_t k = 1; k <= result.pairs.size(); ++k) {
    std::printf("cameras 00 (left) and %s (right):\n%s", core::kittiCameraNumber(static_cast<int>(k)).c_str(),
                core::calibrationSummary(result.pairs[k - 1]).c_str());
  }
  warnLeftOut(result.pairs.front());
  std::printf("RMS per camera [px]:");
  for (size_t k = 0; k < result.rms_px.size(); ++k)
    std::printf(" %s %.4f", core::kittiCameraNumber(static_cast<int>(k)).c_str(), result.rms_px[k]);
  std::printf("; %d board placements, %.2f s\n", result.num_targets, result.solve_time_s);
  const std::string out = args.value("out");
  printWritten(core::writeMultiCameraOutputs(out, result, output_options, tools::calibrationWriteHookFromEnvironment()),
               out);
  return tools::kExitSuccess;
}

int run(const tools::CommandLine& args) {
  std::optional<std::vector<core::MultiCameraFrame>> cameras = tools::readMultiCameraFrames(args);
  if (cameras) return runMultiCamera(args, std::move(*cameras));
  const std::string out = args.value("out");
  const core::CalibrationWriteHook write_hook = tools::calibrationWriteHookFromEnvironment();
  core::CalibrationProblem problem;
  core::CalibrationOutputOptions output_options;
  args.apply(&problem.options, fixedFromShorthand(args));
  args.apply(&output_options);

  problem.boards = tools::readBoardCatalogueOption(args);
  problem.frames = tools::readCalibrationFrames(args, &problem.stereo);
  std::printf("%s", tools::boardCountLine(problem.frames, problem.stereo).c_str());

  const core::CalibrationResult result = core::StereoCalibrator().calibrate(problem);
  std::printf("%s", core::calibrationSummary(result).c_str());
  warnLeftOut(result);
  printWritten(core::writeCalibrationOutputs(out, result, output_options, write_hook), out);
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  core::applyProcessMallocPolicy();  // before the tool starts: detection/process_malloc_policy.h
  return tools::runTool(argc, argv, usage(), run);
}
