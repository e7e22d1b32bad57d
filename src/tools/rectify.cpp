// rectify: rectifies stereo pairs with a calibration, or re-rectifies pairs that
// were rectified with another calibration (one resampling). Writes the images and
// the calibration they now have (calib_cam_to_cam.txt, odometry calib.txt,
// rectified camera_info YAMLs). See docs/rectification.md.
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/io/kitti_odometry_calibration.h"
#include "oneshot_calib/geometry/stereo_rectifier.h"
#include "oneshot_calib/io/stereo_calibration_file.h"
#include "support/command_line.h"
#include "support/image_sources.h"

namespace fs = std::filesystem;
using namespace oneshot_calib;

namespace {

const char* const kUsage =
    "rectify --calib CALIB [--input-calib CALIB] (--left L.png --right R.png | --kitti-raw DRIVE_DIR) --out DIR\n"
    "        [--interpolation nearest|linear|cubic|lanczos] [--size WxH] [--alpha A]\n"
    "  CALIB: calib_cam_to_cam.txt or LEFT.yaml,RIGHT.yaml";

void writeImage(const std::string& path, const cv::Mat& image) {
  bool written = false;
  try {
    written = cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) throw core::IoError(path + ": cannot write image");
}

void makeDirectory(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) throw core::IoError(dir.string() + ": cannot create directory");
}

int interpolationFlag(const std::string& name) {
  if (name == "nearest") return cv::INTER_NEAREST;
  if (name == "cubic") return cv::INTER_CUBIC;
  if (name == "lanczos") return cv::INTER_LANCZOS4;
  return cv::INTER_LINEAR;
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

int run(int argc, char** argv) {
  const tools::CommandLine args(argc, argv,
                                {"calib", "input-calib", "left", "right", "kitti-raw", "out", "interpolation", "size",
                                 "alpha"});
  const bool raw_drive = args.has("kitti-raw");
  if (raw_drive == (args.has("left") || args.has("right"))) {
    throw tools::UsageError("give either --left and --right, or --kitti-raw");
  }
  core::StereoCalibration target = core::readStereoCalibration(args.value("calib"));
  if (args.has("size") || args.has("alpha")) {
    core::RectificationOptions options;
    options.size_rect_px = args.imageSize("size", target.rectification.size_rect_px);
    options.alpha = args.number("alpha", options.alpha);
    target.rectification = core::computeRectification(target.rig, options);
  }
  core::RectifierOptions options;
  options.interpolation =
      interpolationFlag(args.choice("interpolation", {"nearest", "linear", "cubic", "lanczos"}, "linear"));
  const core::StereoRectifier rectifier =
      args.has("input-calib")
          ? core::StereoRectifier(core::readStereoCalibration(args.value("input-calib")), target, options)
          : core::StereoRectifier(target, options);

  const fs::path out = args.value("out");
  cv::Mat left_rect, right_rect;
  if (!raw_drive) {
    const cv::Mat left = tools::readImageFile(args.value("left")), right = tools::readImageFile(args.value("right"));
    makeDirectory(out);
    rectifier.rectify(left, right, &left_rect, &right_rect);
    writeImage((out / "left.png").string(), left_rect);
    writeImage((out / "right.png").string(), right_rect);
  } else {
    const fs::path drive = args.value("kitti-raw");
    const std::vector<std::string> names = tools::pngNames((drive / "image_00" / "data").string());
    if (tools::pngNames((drive / "image_01" / "data").string()) != names) {
      throw core::IoError(drive.string() + ": image_00/data and image_01/data hold different frames");
    }
    makeDirectory(out / "image_00" / "data");
    makeDirectory(out / "image_01" / "data");
    for (const std::string& name : names) {
      rectifier.rectify(tools::readImageFile((drive / "image_00" / "data" / name).string()),
                        tools::readImageFile((drive / "image_01" / "data" / name).string()), &left_rect, &right_rect);
      writeImage((out / "image_00" / "data" / name).string(), left_rect);
      writeImage((out / "image_01" / "data" / name).string(), right_rect);
    }
    std::printf("rectified %zu frames\n", names.size());
  }
  writeCalibrations(out, target);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return tools::runTool(kUsage, [&] { return run(argc, argv); });
}
