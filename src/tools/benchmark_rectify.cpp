// benchmark_rectify: time of rectifying a KITTI-sized 1392x512 pair with
// StereoRectifier against the floor, two plain cv::remap calls with precomputed
// fixed-point maps (target ratio <= 1.5), plus the one-off map construction.
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "oneshot_calib/geometry/stereo_rectifier.h"
#include "support/command_line.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("benchmark_rectify [--iterations N] [--channels 1|3]",
                         "Time of rectifying a KITTI-sized 1392x512 pair against two plain cv::remap calls.");
  usage.option("iterations", "N", "timed runs (median)", "200").option("channels", "1|3", "image channels", "1");
  return usage;
}

template <typename F>
double medianMs(int iterations, F&& f) {
  std::vector<double> times;
  for (int i = 0; i < iterations; ++i) {
    const auto start = std::chrono::steady_clock::now();
    f();
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  return times[times.size() / 2];
}

/// The same fixed-point maps as the rectifier's, made directly by OpenCV.
void plainMaps(const core::RectifiedCamera& camera, cv::Mat* map_xy, cv::Mat* map_fraction) {
  cv::Mat R, K;
  cv::eigen2cv(camera.R_rect(), R);
  const Eigen::Matrix3d K_rect = camera.P_rect().leftCols<3>();
  cv::eigen2cv(K_rect, K);
  cv::initUndistortRectifyMap(camera.raw().K(), camera.raw().D(), R, K, camera.rectifiedSize(), CV_16SC2, *map_xy,
                              *map_fraction);
}

int run(const tools::CommandLine& args) {
  const int iterations = std::max(1, static_cast<int>(args.number("iterations", 200)));
  const int channels = args.choice("channels", {"1", "3"}, "1") == "3" ? 3 : 1;

  core::StereoCalibration calibration;
  calibration.rig = core::StereoRig::kitti_2011_09_26();
  calibration.rectification = core::computeRectification(calibration.rig);
  core::StereoCalibration other = calibration;
  other.rig.left.fx += 3.0;
  other.rig.right.cx -= 2.0;
  other.rectification = core::computeRectification(other.rig);

  cv::Mat left(512, 1392, CV_8UC(channels)), right(512, 1392, CV_8UC(channels));
  cv::RNG rng(1);
  rng.fill(left, cv::RNG::UNIFORM, 0, 256);
  rng.fill(right, cv::RNG::UNIFORM, 0, 256);

  std::vector<core::StereoRectifier> built;
  const double build_ms = medianMs(5, [&] { built.assign(1, core::StereoRectifier(calibration)); });
  const double build_re_ms = medianMs(3, [&] { built.assign(1, core::StereoRectifier(calibration, other)); });
  const core::StereoRectifier rectifier(calibration);

  cv::Mat left_xy, left_fraction, right_xy, right_fraction;
  plainMaps(core::RectifiedCamera::fromCalibration(calibration, core::CameraId::kLeft), &left_xy, &left_fraction);
  plainMaps(core::RectifiedCamera::fromCalibration(calibration, core::CameraId::kRight), &right_xy, &right_fraction);

  cv::Mat left_rect, right_rect;
  const double plain_ms = medianMs(iterations, [&] {
    cv::remap(left, left_rect, left_xy, left_fraction, cv::INTER_LINEAR);
    cv::remap(right, right_rect, right_xy, right_fraction, cv::INTER_LINEAR);
  });
  const double ours_ms = medianMs(iterations, [&] { rectifier.rectify(left, right, &left_rect, &right_rect); });

  std::printf("1392x512 pair, %d channel(s), bilinear, %d iterations, %d OpenCV threads (median times)\n", channels,
              iterations, cv::getNumThreads());
  std::printf("  %-44s %8.3f ms\n", "two cv::remap, precomputed fixed-point maps", plain_ms);
  std::printf("  %-44s %8.3f ms\n", "StereoRectifier::rectify", ours_ms);
  std::printf("  %-44s %8.2f (target <= 1.5)\n", "ratio", ours_ms / plain_ms);
  std::printf("  %-44s %8.1f ms\n", "build raw -> rectified maps (once)", build_ms);
  std::printf("  %-44s %8.1f ms\n", "build re-rectification maps A -> B (once)", build_re_ms);
  return ours_ms / plain_ms <= 1.5 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
