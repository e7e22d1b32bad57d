// rectify: rectifies stereo pairs with a calibration, or re-rectifies pairs that
// were rectified with another calibration (one resampling). Writes the images and
// the calibration they now have (calib_cam_to_cam.txt, odometry calib.txt,
// rectified camera_info YAMLs). See docs/rectification.md.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "oneshot_calib/io/encoded_image.h"
#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/io/kitti_odometry_calibration.h"
#include "oneshot_calib/geometry/rectification_options_schema.h"
#include "oneshot_calib/geometry/stereo_rectifier.h"
#include "oneshot_calib/io/stereo_calibration_file.h"
#include "support/command_line.h"
#include "support/image_sources.h"

namespace fs = std::filesystem;
using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage(
      "rectify --calib CALIB [--input-calib CALIB] (--left L.png --right R.png | --kitti-raw DRIVE_DIR) --out DIR "
      "[options]",
      "Rectifies a stereo pair or a KITTI raw drive with a calibration (CALIB: calib_cam_to_cam.txt or\n"
      "LEFT.yaml,RIGHT.yaml), or re-rectifies images rectified with --input-calib (one resampling). Writes the\n"
      "images and their calibration: calib_cam_to_cam.txt, calib.txt, left_rect.yaml, right_rect.yaml.");
  usage.option("calib", "CALIB", "the calibration to rectify with (required)")
      .option("input-calib", "CALIB", "the inputs were rectified with this calibration")
      .option("left", "L.png", "left image of one pair")
      .option("right", "R.png", "right image of the pair")
      .option("kitti-raw", "DRIVE_DIR", "every frame of image_00/data and image_01/data")
      .option("out", "DIR", "output folder (required)")
      .alias("size", "size_rect_px", "WxH")
      .options("rectification options (given: the rectification of --calib is recomputed; size default: S_rect "
               "of --calib)",
               core::RectificationOptions())
      .options("rectifier options", core::RectifierOptions());
  return usage;
}

void writeCalibrations(const fs::path& out, const core::StereoCalibration& calibration) {
  core::KittiCalibration kitti;
  kitti.stereo = calibration;
  core::writeKittiCalibration((out / "calib_cam_to_cam.txt").string(), kitti);
  core::writeKittiOdometryCalibration((out / "calib.txt").string(), calibration.rectification);
  for (const core::CameraId side : core::kStereoCameras) {
    const std::string name = core::cameraName(side);
    core::writeCameraInfoYaml((out / (name + "_rect.yaml")).string(),
                              core::rectifiedCameraInfo(calibration, side, name));
  }
}

int run(const tools::CommandLine& args) {
  const bool raw_drive = args.has("kitti-raw");
  if (raw_drive == (args.has("left") || args.has("right"))) {
    throw tools::UsageError("give either --left and --right, or --kitti-raw");
  }
  core::RectifierOptions options;
  args.apply(&options);
  core::RectificationOptions rectification;
  const bool recompute = args.apply(&rectification) > 0;
  core::StereoCalibration target = core::readStereoCalibration(args.value("calib"));
  const cv::Size& size = rectification.size_rect_px;
  if (args.gives("size_rect_px") && static_cast<double>(size.width) * size.height > options.max_image_pixels) {
    throw tools::UsageError("--size_rect_px " + core::optionText(size) + " has more than max_image_pixels = " +
                            core::optionText(options.max_image_pixels) + " pixels");
  }
  if (recompute) {
    if (!args.gives("size_rect_px")) rectification.size_rect_px = target.rectification.size_rect_px;
    target.rectification = core::computeRectification(target.rig, rectification);
  }
  const core::StereoRectifier rectifier =
      args.has("input-calib")
          ? core::StereoRectifier(core::readStereoCalibration(args.value("input-calib")), target, options)
          : core::StereoRectifier(target, options);

  const fs::path out = args.value("out");
  cv::Mat left_rect, right_rect;
  if (!raw_drive) {
    const cv::Mat left = core::readImageFile(args.value("left")), right = core::readImageFile(args.value("right"));
    tools::makeDirectories(out.string());
    rectifier.rectify(left, right, &left_rect, &right_rect);
    tools::writeImageFile((out / "left.png").string(), left_rect);
    tools::writeImageFile((out / "right.png").string(), right_rect);
  } else {
    const fs::path drive = args.value("kitti-raw");
    const std::vector<std::string> names = tools::pngNames((drive / "image_00" / "data").string());
    if (tools::pngNames((drive / "image_01" / "data").string()) != names) {
      throw core::IoError(drive.string() + ": image_00/data and image_01/data hold different frames");
    }
    tools::makeDirectories((out / "image_00" / "data").string());
    tools::makeDirectories((out / "image_01" / "data").string());
    for (const std::string& name : names) {
      rectifier.rectify(core::readImageFile((drive / "image_00" / "data" / name).string()),
                        core::readImageFile((drive / "image_01" / "data" / name).string()), &left_rect, &right_rect);
      tools::writeImageFile((out / "image_00" / "data" / name).string(), left_rect);
      tools::writeImageFile((out / "image_01" / "data" / name).string(), right_rect);
    }
    std::printf("rectified %zu frames\n", names.size());
  }
  writeCalibrations(out, target);
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
