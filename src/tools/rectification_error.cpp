// rectification_error: how well a calibration aligns the rows of a synthetic scene.
// Maps the exact corners of the scene (ground_truth.yaml, both raw images) into the
// calibration's rectified images and prints the vertical disparity v_left - v_right
// (RMS, mean, max |.|) [px]. See docs/rectification.md.
#include <cstdio>

#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/io/stereo_calibration_file.h"
#include "oneshot_calib/evaluation/vertical_disparity.h"
#include "support/command_line.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("rectification_error --truth GROUND_TRUTH.yaml --calib CALIB",
                         "Maps the exact corners of a synth_scene scene into the rectified images of CALIB\n"
                         "(calib_cam_to_cam.txt or LEFT.yaml,RIGHT.yaml) and prints the vertical disparity [px].");
  usage.option("truth", "GROUND_TRUTH.yaml", "synth_scene's ground truth (required)")
      .option("calib", "CALIB", "the calibration (required)");
  return usage;
}

int run(const tools::CommandLine& args) {
  const core::GroundTruth truth = core::readGroundTruth(args.value("truth"));
  const core::StereoCalibration calibration = core::readStereoCalibration(args.value("calib"));
  const core::VerticalDisparity disparity = core::measureVerticalDisparity(
      truth, core::RectifiedCamera::fromCalibration(calibration, core::CameraId::kLeft),
      core::RectifiedCamera::fromCalibration(calibration, core::CameraId::kRight));
  std::printf("rectification_error: %d true corners in both images; vertical disparity v_left - v_right after "
              "rectification: RMS %.4g px, mean %+.4g px, max |.| %.4g px\n",
              disparity.corners, disparity.rms_px, disparity.mean_px, disparity.max_abs_px);
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
