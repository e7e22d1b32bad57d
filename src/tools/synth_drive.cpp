// synth_drive: renders a synthetic KITTI-like stereo drive through a seeded street
// world, with exact ground truth (docs/synthetic_drives.md).
//
//   rosrun oneshot_calib synth_drive --out DIR [--seed N] [--length-m M] [--frames N]
//       [--blur S] [--noise S] [--gain G] [--supersampling N] [--rig FILE] [--bag]
//
// Writes KITTI raw's layout (DIR/image_00/data/%010d.png, DIR/image_01/data/...,
// DIR/image_0X/timestamps.txt), DIR/poses.txt (KITTI odometry ground truth of the
// rectified left camera), DIR/true_calib_cam_to_cam.txt, the rig's one-shot calibration
// scene DIR/calib_scene/ (as synth_scene writes it) and with --bag DIR/drive.bag (the
// raw pairs and their camera_info, kitti2bag's topics).
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/io/text_file.h"
#include "oneshot_calib/simulation/drive_trajectory.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "oneshot_calib/simulation/street_renderer.h"
#include "support/command_line.h"
#include "support/image_sources.h"
#include "support/progress_bar.h"
#include "support/stereo_bag.h"
#include "support/synthetic_scene_files.h"

using namespace oneshot_calib;

namespace {

/// Road ahead of the last frame, so the last views are not empty [m].
constexpr double kLookaheadM = 200.0;

struct Arguments {
  std::string out_dir;
  std::uint64_t seed = 1;
  core::StreetWorldOptions world;
  core::DriveOptions drive;
  core::StreetRenderOptions render;
  std::string rig_file;  ///< empty: the built-in KITTI 2011_09_26 rig
  bool bag = false;
};

tools::ToolUsage usage() {
  const Arguments d;
  tools::ToolUsage usage(
      "synth_drive --out DIR [--seed N] [--length-m M] [--frames N] [--blur S] [--noise S] [--gain G] "
      "[--supersampling N] [--rig FILE] [--bag]",
      "Renders a synthetic KITTI-like stereo drive through a seeded street world with exact ground truth:\n"
      "DIR/image_00/data/%010d.png, DIR/image_01/data/..., timestamps.txt per camera, DIR/poses.txt (rectified\n"
      "left camera, KITTI odometry format), DIR/true_calib_cam_to_cam.txt, the rig's calibration scene\n"
      "DIR/calib_scene/ and with --bag DIR/drive.bag (the raw pairs and their camera_info).");
  usage.option("out", "DIR", "output folder, created if missing (required)")
      .option("seed", "N", "seed of the world, the drive and the noise", "1")
      .option("length-m", "M", "distance driven [m]", core::optionText(d.drive.length_m))
      .option("frames", "N", "stop after N frames (0: the whole length)", "0")
      .option("blur", "S", "Gaussian optical blur sigma [px]", core::optionText(d.render.blur_sigma_px))
      .option("noise", "S", "Gaussian noise sigma [grey levels]", core::optionText(d.render.noise_sigma))
      .option("gain", "G", "exposure gain; > 1 over-exposes (clips at 255)", core::optionText(d.render.gain))
      .option("supersampling", "N", "N x N samples per pixel", std::to_string(d.render.supersampling))
      .option("rig", "FILE", "calib_cam_to_cam.txt of the rig (cameras 00, 01)", "KITTI 2011_09_26, built in")
      .flag("bag", "also write DIR/drive.bag: raw pairs and camera_info on kitti2bag's topics");
  return usage;
}

Arguments parseArguments(const tools::CommandLine& args) {
  Arguments a;
  a.out_dir = args.value("out");
  a.seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0));
  a.world.seed = a.drive.seed = a.render.seed = a.seed;
  a.drive.length_m = args.number("length-m", a.drive.length_m);
  if (!(a.drive.length_m >= 1.0)) throw tools::UsageError("--length-m: need at least 1 m");
  a.drive.max_frames = args.integer("frames", 0, 0);
  a.render.blur_sigma_px = args.number("blur", a.render.blur_sigma_px);
  a.render.noise_sigma = args.number("noise", a.render.noise_sigma);
  a.render.gain = args.number("gain", a.render.gain);
  a.render.supersampling = args.integer("supersampling", a.render.supersampling, 1);
  a.rig_file = args.valueOr("rig", "");
  a.bag = args.has("bag");
  a.drive.start_s_m = a.world.path.lead_in_m;
  a.world.path.length_m = a.world.path.lead_in_m + a.drive.length_m + kLookaheadM;
  return a;
}

/// KITTI raw's timestamps.txt line for a time after 2011-09-26 00:00:00 (the bag's
/// first stamp, tools::kSyntheticFirstStampSec).
std::string kittiTimestamp(double time_s) {
  const auto ns = static_cast<long long>(std::llround(time_s * 1e9));
  const long long seconds = ns / 1000000000LL;
  char text[64];
  std::snprintf(text, sizeof(text), "2011-09-26 %02lld:%02lld:%02lld.%09lld", seconds / 3600, seconds / 60 % 60,
                seconds % 60, ns % 1000000000LL);
  return text;
}

int run(const tools::CommandLine& command_line) {
  const Arguments args = parseArguments(command_line);
  const core::StereoRig rig =
      args.rig_file.empty() ? core::StereoRig::kitti_2011_09_26() : core::readKittiCalibration(args.rig_file).stereo.rig;
  const auto start = std::chrono::steady_clock::now();
  const core::StreetWorld world = core::makeStreetWorld(args.world);
  const std::vector<core::DriveFrame> frames = core::makeDriveTrajectory(world.path, world.terrain, args.drive);
  const core::StreetRenderer left(rig.left, args.render), right(rig.right, args.render);
  const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::filesystem::path dir(args.out_dir);
  for (const char* camera : {"image_00", "image_01"}) tools::makeDirectories((dir / camera / "data").string());
  const core::StereoRectification rectification = core::computeRectification(rig);
  core::writePoseFile((dir / "poses.txt").string(), core::rectifiedCameraPoses(frames, rectification.R_rect_00));
  tools::writeTrueCalibration((dir / "true_calib_cam_to_cam.txt").string(), rig);
  std::string stamps;
  for (const core::DriveFrame& f : frames) stamps += kittiTimestamp(f.time_s) + "\n";
  for (const char* camera : {"image_00", "image_01"}) core::writeTextFile((dir / camera / "timestamps.txt").string(), stamps);

  core::LayoutOptions layout;
  layout.seed = args.seed;
  layout.rig = rig;
  core::RenderOptions scene_render;
  scene_render.seed = args.seed;
  scene_render.blur_sigma_px = args.render.blur_sigma_px;
  scene_render.noise_sigma = args.render.noise_sigma;
  scene_render.gain = args.render.gain;
  tools::writeSceneFiles((dir / "calib_scene").string(), core::makeKittiLikeScene(layout), scene_render);

  std::unique_ptr<tools::StereoBagWriter> bag;
  if (args.bag) {
    core::StereoCalibration calibration;
    calibration.rig = rig;
    calibration.rectification = rectification;
    bag = std::make_unique<tools::StereoBagWriter>((dir / "drive.bag").string(), calibration);
  }
  const auto render_start = std::chrono::steady_clock::now();
  const int count = static_cast<int>(frames.size());
  tools::ProgressBar progress(count);
  for (int k = 0; k < count; ++k) {
    const cv::Mat image_left = left.render(world, frames[k].T_world_cam0, 2 * static_cast<std::uint64_t>(k));
    const cv::Mat image_right =
        right.render(world, core::T_world_cam1(frames[k].T_world_cam0, rig), 2 * static_cast<std::uint64_t>(k) + 1);
    char name[32];
    std::snprintf(name, sizeof(name), "%010d.png", k);
    tools::writeImageFile((dir / "image_00" / "data" / name).string(), image_left);
    tools::writeImageFile((dir / "image_01" / "data" / name).string(), image_right);
    if (bag) bag->write(image_left, image_right, ros::Time(tools::kSyntheticFirstStampSec, 0) + ros::Duration(frames[k].time_s));
    progress.update(k + 1);
  }
  if (bag) bag->close();
  const double render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - render_start).count();
  std::printf("synth_drive: seed %llu, %d frames, %.1f m in %.1f s, %zu objects, setup %.2f s, render %.3f s per "
              "frame (2 views, %dx%d samples), wrote %s\n",
              static_cast<unsigned long long>(args.seed), count, count > 0 ? frames.back().s_m - frames.front().s_m : 0.0,
              count > 0 ? frames.back().time_s : 0.0, world.objects.size(), setup_s, count > 0 ? render_s / count : 0.0,
              args.render.supersampling, args.render.supersampling, dir.string().c_str());
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
