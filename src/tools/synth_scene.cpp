// synth_scene: renders a synthetic KITTI-like stereo scene with exact ground truth.
//
//   rosrun oneshot_calib synth_scene --out DIR [--seed N] [--blur S] [--noise S]
//       [--gain G] [--boards N] [--no-margin] [--no-clutter] [--roll-max-deg D]
//       [--supersampling N] [--bag] [--bag-frames N]
//
// Writes DIR/left.png, DIR/right.png, DIR/ground_truth.yaml, the true rig as
// DIR/true_calib_cam_to_cam.txt and, with --bag, DIR/scene.bag: the pair as a static
// sequence of --bag-frames frames at 10 Hz (docs/synthetic_scenes.md).
// Exit codes: 0 done, 1 failure, 2 bad arguments.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/io/kitti_calibration.h"
#include "oneshot_calib/simulation/scene_layout.h"
#include "oneshot_calib/simulation/scene_renderer.h"
#include "support/stereo_bag.h"

namespace core = oneshot_calib::core;

namespace {

constexpr const char* kUsage =
    "usage: synth_scene --out DIR [--seed N] [--blur S] [--noise S] [--gain G] [--boards N] "
    "[--no-margin] [--no-clutter] [--roll-max-deg D] [--supersampling N] [--bag] [--bag-frames N]";
/// Header stamp and bag time of the first frame: 2011-09-26 00:00:00 UTC (KITTI's
/// recording day), fixed so that the same seed gives the same bag.
constexpr std::uint32_t kStampSec = 1316995200;
/// Time between the bag's frames [s] (KITTI's 10 Hz).
constexpr double kBagPeriodS = 0.1;

struct Arguments {
  std::string out_dir;
  core::LayoutOptions layout;
  core::RenderOptions render;
  bool bag = false;
  /// Frames in the bag: a one-frame bag played with rosbag play --loop would be
  /// replayed as fast as it can be sent.
  int bag_frames = 10;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

double parseNumber(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
    throw UsageError(flag + " needs a number, got '" + text + "'");
  return value;
}

long long parseInteger(const std::string& flag, const std::string& text, long long min_value) {
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < min_value)
    throw UsageError(flag + " needs an integer >= " + std::to_string(min_value) + ", got '" + text + "'");
  return value;
}

Arguments parseArguments(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "--out") {
      a.out_dir = value();
    } else if (flag == "--seed") {
      a.layout.seed = a.render.seed = static_cast<std::uint64_t>(parseInteger(flag, value(), 0));
    } else if (flag == "--blur") {
      a.render.blur_sigma_px = parseNumber(flag, value());
    } else if (flag == "--noise") {
      a.render.noise_sigma = parseNumber(flag, value());
    } else if (flag == "--gain") {
      a.render.gain = parseNumber(flag, value());
    } else if (flag == "--boards") {
      a.layout.board_count = static_cast<int>(parseInteger(flag, value(), 1));
    } else if (flag == "--no-margin") {
      a.layout.margin_squares = 0.0;
    } else if (flag == "--no-clutter") {
      a.render.background.clutter = false;
    } else if (flag == "--roll-max-deg") {
      a.layout.max_roll_deg = parseNumber(flag, value());
    } else if (flag == "--supersampling") {
      a.render.supersampling = static_cast<int>(parseInteger(flag, value(), 1));
    } else if (flag == "--bag") {
      a.bag = true;
    } else if (flag == "--bag-frames") {
      a.bag_frames = static_cast<int>(parseInteger(flag, value(), 1));
    } else {
      throw UsageError("unknown argument '" + flag + "'");
    }
  }
  if (a.out_dir.empty()) throw UsageError("--out DIR is required");
  return a;
}

/// The scene's true rig with its rectification at KITTI's rectified size.
void writeTrueCalibration(const std::filesystem::path& path, const core::StereoRig& rig) {
  core::KittiCalibration calibration;
  calibration.calib_time = "synthetic scene (true rig)";
  calibration.stereo.rig = rig;
  calibration.stereo.rectification = core::computeRectification(rig);
  core::writeKittiCalibration(path.string(), calibration);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void writePng(const std::filesystem::path& path, const cv::Mat& image) {
  if (!cv::imwrite(path.string(), image)) throw core::IoError("cannot write " + path.string());
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  try {
    args = parseArguments(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "synth_scene: %s (%s)\n", e.what(), kUsage);
    return 2;
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    const core::Scene scene = core::makeKittiLikeScene(args.layout);
    const double layout_s = secondsSince(start);
    const auto render_start = std::chrono::steady_clock::now();
    const cv::Mat left = core::renderView(scene, core::CameraId::kLeft, args.render);
    const cv::Mat right = core::renderView(scene, core::CameraId::kRight, args.render);
    const double render_s = secondsSince(render_start);
    const core::GroundTruth truth = core::makeGroundTruth(scene, args.render);

    const std::filesystem::path dir(args.out_dir);
    std::filesystem::create_directories(dir);
    writePng(dir / "left.png", left);
    writePng(dir / "right.png", right);
    core::writeGroundTruth((dir / "ground_truth.yaml").string(), truth);
    writeTrueCalibration(dir / "true_calib_cam_to_cam.txt", scene.rig);
    if (args.bag) {
      oneshot_calib::tools::writeStereoBag((dir / "scene.bag").string(), left, right, ros::Time(kStampSec, 0),
                                           args.bag_frames, kBagPeriodS);
    }

    int corners = 0;
    for (const core::BoardTarget& b : scene.boards) corners += b.cornerCount();
    std::printf("synth_scene: seed %llu, %zu boards, %d corners, %d in left / %d in right image, "
                "layout %.2f s, render %.2f s (2 views, %dx%d samples), wrote %s\n",
                static_cast<unsigned long long>(args.render.seed), scene.boards.size(), corners,
                truth.cornersInImage(core::CameraId::kLeft), truth.cornersInImage(core::CameraId::kRight),
                layout_s, render_s, args.render.supersampling, args.render.supersampling,
                dir.string().c_str());
    return 0;
  } catch (const core::InvalidInputError& e) {
    std::fprintf(stderr, "synth_scene: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "synth_scene: %s\n", e.what());
    return 1;
  }
}
