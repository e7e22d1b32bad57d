// convert_points: moves pixel coordinates of one camera between its raw image and
// its rectified images ("u v" lines on stdin -> "u v" lines on stdout; points
// without an image become "nan nan", so lines stay paired; "nan nan" stays so).
// See docs/rectification.md.
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "oneshot_calib/geometry/point_converter.h"
#include "oneshot_calib/io/point_line.h"
#include "oneshot_calib/io/stereo_calibration_file.h"
#include "support/command_line.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage(
      "convert_points --calib A [--to-calib B] --camera left|right --from raw|rect --to raw|rect < in.txt > out.txt",
      "Moves pixel coordinates of one camera between its raw and rectified images: 'u v' lines on stdin [px],\n"
      "'u v' lines on stdout; a point without an image becomes 'nan nan'. A, B: calib_cam_to_cam.txt or\n"
      "LEFT.yaml,RIGHT.yaml.");
  usage.option("calib", "A", "the calibration of the input (required)")
      .option("to-calib", "B", "output 'rect' is B's rectified image", "A")
      .option("camera", "left|right", "the camera (required)")
      .option("from", "raw|rect", "input space; rect is A's rectified image (required)")
      .option("to", "raw|rect", "output space (required)");
  return usage;
}

int run(const tools::CommandLine& args) {
  const core::CameraId side = core::parseCameraName(args.choice("camera", {"left", "right"}, ""));
  const bool from_raw = args.choice("from", {"raw", "rect"}, "") == "raw";
  const bool to_raw = args.choice("to", {"raw", "rect"}, "") == "raw";
  const core::RectifiedCamera a =
      core::RectifiedCamera::fromCalibration(core::readStereoCalibration(args.value("calib")), side);
  const core::PointConverter converter =
      args.has("to-calib")
          ? core::PointConverter(a, core::RectifiedCamera::fromCalibration(
                                        core::readStereoCalibration(args.value("to-calib")), side))
          : core::PointConverter(a);
  const core::PixelSpace from = from_raw ? core::PixelSpace::kRaw : core::PixelSpace::kRectifiedA;
  const core::PixelSpace to = to_raw ? core::PixelSpace::kRaw : core::PixelSpace::kRectifiedB;

  std::string line;
  for (int number = 1; std::getline(std::cin, line); ++number) {
    const std::optional<Eigen::Vector2d> point = core::parsePointLine(line, number);
    if (!point) continue;
    Eigen::Vector2d converted;
    if (converter.convert(*point, from, to, &converted)) {
      std::printf("%.6f %.6f\n", converted.x(), converted.y());
    } else {
      std::printf("nan nan\n");
    }
  }
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
