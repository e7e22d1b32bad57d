// synth_scene: renders a synthetic KITTI-like stereo scene with exact ground truth.
//
//   rosrun oneshot_calib synth_scene --out DIR [--seed N] [--blur S] [--noise S]
//       [--gain G] [--boards N] [--catalogue FILE.yaml] [--no-margin] [--no-clutter] [--roll-max-deg D]
//       [--supersampling N] [--bag] [--bag-frames N] [--cameras N]
//
// Writes DIR/left.png, DIR/right.png, DIR/ground_truth.yaml, the true rig as
// DIR/true_calib_cam_to_cam.txt and, with --bag, DIR/scene.bag: the pair as a static
// sequence of --bag-frames frames at 10 Hz (docs/synthetic_scenes.md). --cameras 3 or 4:
// KITTI's colour cameras too, DIR/camera_02.png (BGR), DIR/ground_truth_02.yaml, ...
// (in the bag as bgr8 on kitti2bag's colour topics).
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "oneshot_calib/io/board_catalogue_yaml.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "support/command_line.h"
#include "support/stereo_bag.h"
#include "support/synthetic_scene_files.h"

using namespace oneshot_calib;

namespace {

/// Time between the bag's frames [s] (KITTI's 10 Hz).
constexpr double kBagPeriodS = 0.1;
/// Cameras of KITTI's rig.
constexpr int kKittiCameras = 4;

struct Arguments {
  std::string out_dir;
  core::LayoutOptions layout;
  core::RenderOptions render;
  bool bag = false;
  /// Frames in the bag: a one-frame bag played with rosbag play --loop would be
  /// replayed as fast as it can be sent.
  int bag_frames = 10;
  /// Cameras of KITTI's rig rendered: 2 the grey pair, 3 or 4 the colour cameras too.
  int cameras = 2;
};

tools::ToolUsage usage() {
  const core::LayoutOptions layout;
  const core::RenderOptions render;
  const Arguments defaults;
  tools::ToolUsage usage(
      "synth_scene --out DIR [--seed N] [--blur S] [--noise S] [--gain G] [--boards N] [--catalogue FILE.yaml] "
      "[--no-margin] [--no-clutter] "
      "[--roll-max-deg D] [--supersampling N] [--bag] [--bag-frames N] [--cameras N]",
      "Renders a synthetic KITTI-like stereo pair with exact ground truth: DIR/left.png, DIR/right.png,\n"
      "DIR/ground_truth.yaml, DIR/true_calib_cam_to_cam.txt and with --bag DIR/scene.bag.");
  usage.option("out", "DIR", "output folder, created if missing (required)")
      .option("seed", "N", "seed of the layout, clutter and noise", std::to_string(layout.seed))
      .option("blur", "S", "Gaussian optical blur sigma [px]", core::optionText(render.blur_sigma_px))
      .option("noise", "S", "Gaussian noise sigma [grey levels]", core::optionText(render.noise_sigma))
      .option("gain", "G", "exposure gain; > 1 over-exposes (clips at 255)", core::optionText(render.gain))
      .option("boards", "N", "number of boards", std::to_string(layout.board_count))
      .option("catalogue", "FILE.yaml",
              "board catalogue (calibrate --boards): board i has entry i's grid and square, cyclically")
      .flag("no-margin", "no board has a white margin")
      .flag("no-clutter", "plain gradient background")
      .option("roll-max-deg", "D", "largest in-plane rotation of a board [deg]", core::optionText(layout.max_roll_deg))
      .option("supersampling", "N", "N x N samples per pixel", std::to_string(render.supersampling))
      .flag("bag", "also write the rosbag")
      .option("bag-frames", "N", "frames in the bag, 0.1 s apart", std::to_string(defaults.bag_frames))
      .option("cameras", "N",
              "cameras of KITTI's rig (2-4): 3 and 4 add the colour cameras 02, 03 (DIR/camera_02.png, "
              "DIR/ground_truth_02.yaml, ...; in the bag on kitti2bag's colour topics, bgr8)",
              std::to_string(defaults.cameras));
  return usage;
}

Arguments parseArguments(const tools::CommandLine& args) {
  Arguments a;
  a.out_dir = args.value("out");
  a.layout.seed = a.render.seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0));
  a.render.blur_sigma_px = args.number("blur", a.render.blur_sigma_px);
  a.render.noise_sigma = args.number("noise", a.render.noise_sigma);
  a.render.gain = args.number("gain", a.render.gain);
  a.layout.board_count = args.integer("boards", a.layout.board_count, 1);
  if (args.has("catalogue")) a.layout.catalogue = core::readBoardCatalogue(args.value("catalogue")).entries();
  if (args.has("no-margin")) a.layout.margin_squares = 0.0;
  if (args.has("no-clutter")) a.render.background.clutter = false;
  a.layout.max_roll_deg = args.number("roll-max-deg", a.layout.max_roll_deg);
  a.render.supersampling = args.integer("supersampling", a.render.supersampling, 1);
  a.bag = args.has("bag");
  a.bag_frames = args.integer("bag-frames", a.bag_frames, 1);
  a.cameras = args.integer("cameras", a.cameras, 2);
  if (a.cameras > kKittiCameras) throw tools::UsageError("--cameras: KITTI's rig has " + std::to_string(kKittiCameras));
  return a;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run(const tools::CommandLine& command_line) {
  const Arguments args = parseArguments(command_line);
  const auto start = std::chrono::steady_clock::now();
  // The boards are placed for the grey pair (makeKittiLikeScene on cameras 00, 01).
  core::MultiCameraRig rig = core::MultiCameraRig::kitti_2011_09_26();
  rig.cameras.resize(args.cameras);
  rig.R_cam_cam0.resize(args.cameras);
  rig.t_cam_cam0_m.resize(args.cameras);
  const core::MultiCameraScene multi = core::makeKittiLikeMultiCameraScene(rig, args.layout);
  const core::Scene scene = multi.pairScene(1);
  const double layout_s = secondsSince(start);
  const std::filesystem::path dir(args.out_dir);
  const tools::SceneFiles files = args.cameras > 2 ? tools::writeMultiCameraSceneFiles(dir.string(), multi, args.render)
                                                   : tools::writeSceneFiles(dir.string(), scene, args.render);
  const core::GroundTruth& truth = files.truth;
  if (args.bag) {
    tools::writeStereoBag((dir / "scene.bag").string(), files.left, files.right, ros::Time(tools::kSyntheticFirstStampSec, 0),
                          args.bag_frames, kBagPeriodS, files.colour);
  }

  int corners = 0;
  for (const core::BoardTarget& b : scene.boards) corners += b.cornerCount();
  std::printf("synth_scene: seed %llu, %zu boards, %d corners, %d in left / %d in right image, "
              "layout %.2f s, render %.2f s (%d views, %dx%d samples), wrote %s\n",
              static_cast<unsigned long long>(args.render.seed), scene.boards.size(), corners,
              truth.cornersInImage(core::CameraId::kLeft), truth.cornersInImage(core::CameraId::kRight),
              layout_s, files.render_s, args.cameras, args.render.supersampling, args.render.supersampling,
              dir.string().c_str());
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
