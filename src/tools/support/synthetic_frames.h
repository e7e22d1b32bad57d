#pragma once
/// Synthetic benchmark frames: KITTI-like scenes (core/scene_layout.h) rendered in
/// memory under one imaging condition, both cameras, with their true boards.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board.h"
#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/geometry/camera_model.h"
#include "oneshot_calib/simulation/scene_layout.h"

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

/// The benchmarks' conditions: nominal (blur 0.7 px, noise 1.5), blurred (blur 1.3 px,
/// noise 3.0), overexposed (gain 1.6), rolled (in-plane rotation up to 30 deg).
const std::vector<ImagingCondition>& standardImagingConditions();

/// The standard conditions named in a comma-separated list ("nominal,blurred"), in
/// its order, and "blur1" (nominal with blur 1.0 px: the limit for complete
/// foreshortened boards; by name only); throws UsageError naming an unknown one, or for
/// an empty list.
std::vector<ImagingCondition> imagingConditions(const std::string& names);

/// One rendered camera view and the boards it shows.
struct SyntheticFrame {
  std::uint64_t seed = 0;
  core::CameraId camera = core::CameraId::kLeft;
  core::StereoRig rig;             ///< the rig it was rendered through (the truth)
  cv::Mat image;                   ///< CV_8UC1
  std::vector<core::Board> truth;  ///< rows, cols and exact corners_px, board-frame order
};

/// Scene `seed` (layout and render seed alike, as synth_scene --seed) under the
/// condition, both cameras: {left, right}. The layout is `layout` with the seed and the
/// condition's roll (by default synth_scene's).
std::vector<SyntheticFrame> renderStereoFrames(const ImagingCondition& condition, std::uint64_t seed,
                                               const core::LayoutOptions& layout = core::LayoutOptions());

}  // namespace oneshot_calib::tools
