#pragma once
/// Synthetic benchmark frames: KITTI-like scenes (core/scene_layout.h) rendered in
/// memory under one imaging condition, both cameras, with their true boards.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board.h"
#include "oneshot_calib/evaluation/ground_truth.h"

namespace oneshot_calib::tools {

/// How a scene is imaged (core::RenderOptions) and laid out.
struct ImagingCondition {
  std::string name;
  double blur_sigma_px = 0.7;  ///< optical blur [px]
  double noise_sigma = 1.5;    ///< sensor noise [grey levels]
  double gain = 1.0;           ///< exposure gain, > 1 over-exposes
  double max_roll_deg = 10.0;  ///< |in-plane rotation| of the boards [deg]
  int supersampling = 8;       ///< N x N samples per pixel (core::RenderOptions)
};

/// One rendered camera view and the boards it shows.
struct SyntheticFrame {
  std::uint64_t seed = 0;
  core::CameraId camera = core::CameraId::kLeft;
  cv::Mat image;                   ///< CV_8UC1
  std::vector<core::Board> truth;  ///< rows, cols and exact corners_px, board-frame order
};

/// Scene `seed` (layout and render seed alike, as synth_scene --seed) under the
/// condition, both cameras: {left, right}.
std::vector<SyntheticFrame> renderStereoFrames(const ImagingCondition& condition, std::uint64_t seed);

}  // namespace oneshot_calib::tools
