// compare_calibration: the parameters of a calibration report (report.yaml, written by
// calibrate or stereo_calibrator_node) against the true rig of a synthetic scene
// (ground_truth.yaml, written by synth_scene): estimate, sigma, truth, error, error/sigma
// (and, where the report has them, the board-level sigma and error / the larger sigma).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/io/structured_text.h"
#include "support/command_line.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("compare_calibration --truth GROUND_TRUTH.yaml --report REPORT.yaml",
                         "Prints each parameter of a calibration report with its sigma against the true value of a\n"
                         "synth_scene scene: error and error/sigma, then the baseline and the RMS.");
  usage.option("truth", "GROUND_TRUTH.yaml", "synth_scene's ground truth (required)")
      .option("report", "REPORT.yaml", "report.yaml of calibrate or stereo_calibrator_node (required)");
  return usage;
}

Eigen::VectorXd truthValues(const core::StereoRig& rig, bool stereo) {
  core::CalibrationParameters parameters;
  parameters.left = core::intrinsicBlock(rig.left);
  parameters.right = core::intrinsicBlock(rig.right);
  parameters.setRightPose(rig.R_right_left, rig.t_right_left_m);
  return core::reportedValues(parameters, stereo);
}

int run(const tools::CommandLine& args) {
  const core::StereoRig rig = core::readGroundTruth(args.value("truth")).scene.rig;
  const std::string report_path = args.value("report");
  const cv::FileStorage report = core::openStructuredFile(report_path, core::StructuredFormat::kYaml);
  if (report["parameters"].empty())
    throw core::IoError(report_path + ": not a calibration report");
  const bool stereo = !report["parameters"]["right"].empty();
  const std::vector<std::string> groups = core::reportedParameterGroups(stereo);
  const std::vector<std::string> names = core::reportedParameterNames(stereo);
  const Eigen::VectorXd truth = truthValues(rig, stereo);

  // Reports with board-level sigmas: those too, and the error over the larger sigma.
  const bool board = !report["parameters"][groups[0]][names[0]]["board_sigma"].empty();
  std::printf("%-14s %14s %11s %14s %12s %8s", "parameter", "estimate", "sigma", "truth", "error", "err/sig");
  if (board) std::printf(" %11s %8s", "board sigma", "err/max");
  std::printf("\n");
  Eigen::Vector3d T_estimated = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < names.size(); ++i) {
    const cv::FileNode node = report["parameters"][groups[i]][names[i]];
    if (node.empty()) throw core::IoError(report_path + ": no parameter " + groups[i] + "." + names[i]);
    const double value = node["value"], sigma = node["sigma"];
    const double error = value - truth[i];
    const std::string name = groups[i] + "." + names[i];
    std::printf("%-14s %14.7g %11.3g %14.7g %12.4g", name.c_str(), value, sigma, truth[i], error);
    if (sigma > 0.0)
      std::printf(" %8.2f", error / sigma);
    else if (board)
      std::printf(" %8s", "-");
    if (board) {
      const double board_sigma = node["board_sigma"], larger = std::max(sigma, board_sigma);
      std::printf(" %11.3g", board_sigma);
      if (larger > 0.0) std::printf(" %8.2f", error / larger);
    }
    std::printf("\n");
    if (groups[i] == "extrinsics" && names[i][0] == 't') T_estimated[names[i][1] - 'x'] = value;
  }
  if (stereo) {
    std::printf("%-14s %14.7g %11s %14.7g %12.4g\n", "baseline_m", T_estimated.norm(), "", rig.t_right_left_m.norm(),
                T_estimated.norm() - rig.t_right_left_m.norm());
  }
  std::printf("rms_px: left %.4f", static_cast<double>(report["rms_px"]["left"]));
  if (stereo) std::printf(", right %.4f", static_cast<double>(report["rms_px"]["right"]));
  std::printf(", total %.4f\n", static_cast<double>(report["rms_px"]["total"]));
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
