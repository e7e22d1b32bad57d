// stereo_odometry: the built-in stereo visual odometry on a sequence of stereo pairs
// (raw images rectified with a calibration, or KITTI's rectified odometry sequences),
// poses written as a KITTI poses file. The front end's tracks can be cached (--tracks)
// and the back end re-run under another calibration. See docs/odometry.md.
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <optional>
#include <string>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/kitti_odometry_calibration.h"
#include "oneshot_calib/io/stereo_calibration_file.h"
#include "oneshot_calib/odometry/odometry_back_end.h"
#include "oneshot_calib/odometry/odometry_options_schema.h"
#include "oneshot_calib/odometry/track_converter.h"
#include "support/command_line.h"
#include "support/sequence_tracker.h"
#include "support/stereo_bag.h"

namespace fs = std::filesystem;
using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage(
      "stereo_odometry --calib CALIB (--left-dir DIR --right-dir DIR | --kitti-raw DRIVE_DIR | --bag BAG --left-topic "
      "T --right-topic T) [--reference-calib CALIB] [--tracks CACHE] --out POSES.txt\n"
      "       stereo_odometry --kitti-odometry SEQUENCE_DIR [--calib CALIB --reference-calib CALIB] [--tracks CACHE] "
      "--out POSES.txt",
      "Stereo visual odometry: features matched once in images rectified with the reference calibration (default\n"
      "--calib; raw images), then motion estimated under --calib, the tracks converted when the two differ. KITTI\n"
      "odometry sequences (image_0/, image_1/ rectified, calib.txt) run under calib.txt's P0/P1, or under --calib\n"
      "when --reference-calib names the calibration they were rectified with. --tracks caches the front end's\n"
      "tracks: written when missing, read (and checked against the reference) when present. Poses: KITTI format,\n"
      "T_0_k of the left camera rectified with --calib. CALIB: calib_cam_to_cam.txt or LEFT.yaml,RIGHT.yaml.");
  usage.option("calib", "CALIB", "the calibration the odometry runs under (required but for --kitti-odometry)")
      .option("reference-calib", "CALIB", "the calibration the features are matched under", "--calib")
      .option("left-dir", "DIR", "raw left images, numbered .png files")
      .option("right-dir", "DIR", "raw right images, the same names")
      .option("kitti-raw", "DRIVE_DIR", "raw images of a KITTI raw drive: image_00/data, image_01/data")
      .option("kitti-odometry", "SEQUENCE_DIR", "a KITTI odometry sequence: image_0/, image_1/, calib.txt")
      .option("bag", "BAG", "raw stereo pairs of a rosbag (pairs by header stamp)")
      .option("left-topic", "T", "the bag's left image topic", tools::kLeftImageTopic)
      .option("right-topic", "T", "the bag's right image topic", tools::kRightImageTopic)
      .option("tracks", "CACHE", "track cache: read when it exists, else written")
      .option("out", "POSES.txt", "the poses (required)")
      .flag("quiet", "no progress bar")
      .options("front end options", core::OdometryFrontEndOptions())
      .options("back end options", core::OdometryBackEndOptions());
  return usage;
}

/// The calibrations of a run: the reference (matching) and the target (motion). Without a
/// raw model (a KITTI odometry sequence alone) only the reference rectification is known.
struct Calibrations {
  core::StereoRectification reference_rectification;
  std::optional<core::StereoCalibration> reference, target;
  bool raw_images = true;
};

Calibrations calibrations(const tools::CommandLine& args) {
  Calibrations c;
  if (args.has("kitti-odometry")) {
    c.raw_images = false;
    const std::string calib_txt = (fs::path(args.value("kitti-odometry")) / "calib.txt").string();
    c.reference_rectification = core::readKittiOdometryCalibration(calib_txt);
    if (args.has("calib") != args.has("reference-calib")) {
      throw tools::UsageError("--kitti-odometry: give --calib and --reference-calib together, or neither");
    }
    if (!args.has("calib")) return c;
    c.reference = core::readStereoCalibration(args.value("reference-calib"));
    c.target = core::readStereoCalibration(args.value("calib"));
    const core::StereoRectification& given = c.reference->rectification;
    const double scale = given.P_rect_00.cwiseAbs().maxCoeff();
    if ((given.P_rect_00 - c.reference_rectification.P_rect_00).cwiseAbs().maxCoeff() > 1e-4 * scale ||
        (given.P_rect_01 - c.reference_rectification.P_rect_01).cwiseAbs().maxCoeff() > 1e-4 * scale) {
      throw core::InvalidInputError(calib_txt + ": P0/P1 are not the rectification of --reference-calib " +
                                    args.value("reference-calib"));
    }
    c.reference_rectification = given;
    return c;
  }
  if (!args.has("calib")) throw tools::UsageError("--calib is required");
  c.target = core::readStereoCalibration(args.value("calib"));
  c.reference = args.has("reference-calib") ? core::readStereoCalibration(args.value("reference-calib")) : *c.target;
  c.reference_rectification = c.reference->rectification;
  return c;
}

void checkOneInput(const tools::CommandLine& args) {
  const int inputs = args.has("left-dir") + args.has("kitti-raw") + args.has("kitti-odometry") + args.has("bag");
  if (inputs != 1 || args.has("left-dir") != args.has("right-dir")) {
    throw tools::UsageError("give one input: --left-dir and --right-dir, --kitti-raw, --kitti-odometry or --bag");
  }
}

tools::StereoFrameSource frameSource(const tools::CommandLine& args) {
  if (args.has("left-dir")) {
    return tools::StereoFrameSource(tools::numberedFramePairs(args.value("left-dir"), args.value("right-dir")));
  }
  if (args.has("kitti-raw")) {
    const fs::path drive = args.value("kitti-raw");
    return tools::StereoFrameSource(
        tools::numberedFramePairs((drive / "image_00" / "data").string(), (drive / "image_01" / "data").string()));
  }
  if (args.has("kitti-odometry")) {
    const fs::path sequence = args.value("kitti-odometry");
    return tools::StereoFrameSource(
        tools::numberedFramePairs((sequence / "image_0").string(), (sequence / "image_1").string()));
  }
  tools::BagImages bag = tools::readBagImages(args.value("bag"), args.valueOr("left-topic", tools::kLeftImageTopic),
                                              args.valueOr("right-topic", tools::kRightImageTopic));
  if (bag.unpaired > 0) {
    throw core::IoError(args.value("bag") + ": images without a partner of the same stamp on the other topic: " +
                        std::to_string(bag.unpaired) + " (the odometry needs every frame's pair)");
  }
  return tools::StereoFrameSource(std::move(bag.left), std::move(bag.right));
}

int run(const tools::CommandLine& args) {
  checkOneInput(args);
  core::OdometryFrontEndOptions front_options;
  core::OdometryBackEndOptions back_options;
  args.apply(&front_options);
  args.apply(&back_options);
  const Calibrations c = calibrations(args);
  tools::StereoFrameSource source = frameSource(args);
  const std::string cache = args.valueOr("tracks", "");
  core::TrackSet tracks;
  tools::SequenceTiming timing;
  if (!cache.empty() && fs::exists(cache)) {
    tracks = core::readTrackFile(cache);
    core::StereoRectification header = c.reference_rectification;
    if (header.size_rect_px.area() == 0) header.size_rect_px = tracks.size_rect_px;
    if (!core::tracksMatchRectification(tracks, header)) {
      throw core::IoError(cache + ": tracks of another reference calibration (delete the cache to match again)");
    }
    if (static_cast<int>(tracks.frames.size()) != source.size()) {
      throw core::IoError(cache + ": " + std::to_string(tracks.frames.size()) + " frames, the input has " +
                          std::to_string(source.size()));
    }
    std::printf("read %zu frames of tracks from %s\n", tracks.frames.size(), cache.c_str());
  } else {
    std::optional<core::StereoRectifier> rectifier;
    if (c.raw_images) rectifier.emplace(*c.reference);
    tracks = tools::trackSequence(source, rectifier ? &*rectifier : nullptr, c.reference_rectification, front_options,
                                  !args.has("quiet"), &timing);
    if (!cache.empty()) core::writeTrackFile(cache, tracks);
    std::printf("front end: %d frames, %.2f ms a frame (rectification + features), %.2f ms reading images\n",
                source.size(), timing.front_end_ms / source.size(), timing.read_ms / source.size());
  }
  const auto start = std::chrono::steady_clock::now();
  if (c.target && (c.raw_images ? args.has("reference-calib") : true)) {
    tracks = core::TrackConverter(*c.reference, *c.target).convert(tracks);
  }
  const core::OdometryResult result = core::OdometryBackEnd(back_options).run(tracks);
  const double back_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  core::writePoseFile(args.value("out"), result.poses);
  const double features = std::accumulate(tracks.frames.begin(), tracks.frames.end(), 0.0,
                                          [](double sum, const core::TrackedFrame& f) { return sum + f.size(); });
  std::printf("back end: %.3f ms a frame, %.0f features a frame, %d motions kept from the previous frame\n",
              back_ms / std::max<size_t>(1, tracks.frames.size()), features / std::max<size_t>(1, tracks.frames.size()),
              result.failed_frames);
  std::printf("wrote %zu poses to %s\n", result.poses.size(), args.value("out").c_str());
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
