#include "synthetic_frames.h"

#include "oneshot_calib/simulation/scene_layout.h"
#include "oneshot_calib/simulation/scene_renderer.h"

namespace oneshot_calib::tools {

std::vector<SyntheticFrame> renderStereoFrames(const ImagingCondition& condition, std::uint64_t seed) {
  core::LayoutOptions layout;
  layout.seed = seed;
  layout.max_roll_deg = condition.max_roll_deg;
  core::RenderOptions render;
  render.seed = seed;
  render.blur_sigma_px = condition.blur_sigma_px;
  render.noise_sigma = condition.noise_sigma;
  render.gain = condition.gain;
  render.supersampling = condition.supersampling;
  const core::Scene scene = core::makeKittiLikeScene(layout);
  const core::GroundTruth truth = core::makeGroundTruth(scene, render);
  std::vector<SyntheticFrame> frames;
  for (const core::CameraId camera : core::kStereoCameras) {
    SyntheticFrame frame;
    frame.seed = seed;
    frame.camera = camera;
    frame.image = core::renderView(scene, camera, render);
    frame.truth = core::trueBoardsInImage(truth, camera);
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace oneshot_calib::tools
